// User story 11, hostile input: ids and all user text are shown as text,
// never parsed as HTML (table, plot tooltip, error messages, unmatched-id
// list), and the page runs under its strict Content-Security-Policy
// (no 'unsafe-inline', no 'unsafe-eval') without a single violation.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { afterNextSolve, exampleText, markerPosition, openApp, startBuiltApp, waitSolved } from './app-support.mjs';

const HOSTILE = '<img src=x onerror=window.__pwned=1>';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

const pwned = (page) => page.evaluate(() => /** @type {any} */ (window).__pwned);

test('a hostile id stays text everywhere; the strict CSP holds', async () => {
  const { page, errors, violations } = await openApp(app);
  await waitSolved(page);
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  assert.match(csp, /style-src 'self'(;|$)/);
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'/);

  const text = exampleText().replace(/^3,/m, `"${HOSTILE}",`);
  const area = page.getByRole('textbox', { name: 'Point pairs', exact: true });
  await afterNextSolve(page, () => area.fill(text));

  // The table.
  const cell = page.locator('.rt-pairs td.rt-id').nth(2);
  assert.equal(await cell.textContent(), HOSTILE);
  assert.equal(await page.locator('.rt-pairs img').count(), 0);

  // The plot tooltip.
  const at = await markerPosition(page, 2);
  await page.mouse.move(at.x, at.y);
  await page.waitForFunction(() => /** @type {any} */ (window).__rototrans.plot.tooltipText !== '');
  assert.ok((await page.locator('[data-plot-part="tooltip"]').textContent()).startsWith(HOSTILE));
  assert.equal(await page.locator('[data-role="plot"] img').count(), 0);

  // An error message that quotes the id (a duplicate).
  await area.fill(`${text}\n"${HOSTILE}",1,2,3,4,5,6\n`);
  const error = page.locator('[data-role="input-error"]');
  await error.waitFor({ state: 'visible' });
  assert.ok((await error.textContent()).includes(HOSTILE), await error.textContent());
  assert.ok((await page.locator('#status').textContent()).includes(HOSTILE));
  assert.ok((await page.locator('.rt-stale-note').textContent()).includes(HOSTILE));

  // The unmatched-id list of two tables.
  await page.getByRole('radio', { name: 'two tables, matched by id' }).check();
  await page.getByRole('textbox', { name: 'Source points' }).fill(`id x y z\n${text.split('\n').filter((l) => /^(\d|")/.test(l)).map((l) => l.split(',').slice(0, 4).join(' ')).join('\n')}\n`);
  await afterNextSolve(page, () =>
    page.getByRole('textbox', { name: 'Target points' }).fill(
      `id,X,Y,Z\n${text.split('\n').filter((l) => /^\d/.test(l)).map((l) => { const c = l.split(','); return [c[0], ...c.slice(4, 7)].join(','); }).join('\n')}\n`,
    ),
  );
  const unmatched = page.locator('[data-role="unmatched"]');
  assert.ok((await unmatched.textContent()).includes(`${HOSTILE} — only in the source table`), await unmatched.textContent());
  assert.equal(await page.locator('img').count(), 0, 'no <img> anywhere on the page');
  await app.screenshot(page, 'app-hostile');

  assert.equal(await pwned(page), undefined);
  assert.deepEqual(await violations(), [], 'CSP violations');
  assert.deepEqual(errors, []);
});
