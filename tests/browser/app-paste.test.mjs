// User story 1, paste: the text area "Point pairs" takes every format the
// core reads; the solution follows the typing (debounced, no button); an
// error shows inline with its line and column, and the last good solution
// stays, marked stale.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { ROOT } from './harness.mjs';
import { afterNextSolve, fieldValue, openApp, startBuiltApp, waitSolved } from './app-support.mjs';
import { nativeSolution } from './reference.mjs';

const FORMATS = ['baden-wuerttemberg-7.csv', 'comma-header.csv', 'named-columns.csv', 'semicolon-decimal-comma.csv', 'tab.tsv', 'weights.csv', 'whitespace-decimal-comma.txt', 'whitespace.txt'];

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

test('every format the core reads solves as the native core solves it', async () => {
  const { page, errors, violations } = await openApp(app);
  await waitSolved(page);
  const area = page.getByRole('textbox', { name: 'Point pairs', exact: true });
  for (const name of FORMATS) {
    const file = path.join(ROOT, 'tests', 'parse', name);
    const expected = nativeSolution(file);
    await afterNextSolve(page, () => area.fill(readFileSync(file, 'utf8')));
    await waitSolved(page);
    const scale = Number(await fieldValue(page, 'scale'));
    assert.ok(Math.abs(scale - expected.scale) <= 1e-12 * Math.abs(expected.scale), `${name}: scale ${scale} vs core ${expected.scale}`);
    assert.equal(Number(await fieldValue(page, 'used')), expected.used, `${name}: pairs used`);
  }
  assert.deepEqual(await violations(), []);
  assert.deepEqual(errors, []);
});

test('typing re-solves after a pause; an error shows its line and column and keeps the last solution, stale', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  const area = page.getByRole('textbox', { name: 'Point pairs', exact: true });
  const scaleBefore = await fieldValue(page, 'scale');
  const text = await area.inputValue();
  const lines = text.split('\n');
  const row = lines.findIndex((line) => line.startsWith('7,'));
  assert.ok(row > 0, 'the example has pair 7');

  // Drop pair 7 by typing: no button, the solution follows.
  const started = Date.now();
  await afterNextSolve(page, async () => {
    await area.fill(lines.filter((_, i) => i !== row).join('\n'));
  });
  const took = Date.now() - started;
  assert.equal(await fieldValue(page, 'used'), '6');
  assert.notEqual(await fieldValue(page, 'scale'), scaleBefore);
  console.log(`typing to solution: ${took} ms (debounce 250 ms)`);

  // A bad number on line row+1, field 4: inline error with line and column.
  const goodScale = await fieldValue(page, 'scale');
  const bad = lines.filter((_, i) => i !== row);
  bad[row - 1] = bad[row - 1].replace(/^(\d+,[^,]+,[^,]+,)[^,]+/, '$1x12');
  await area.fill(bad.join('\n'));
  const error = page.locator('[data-role="input-error"]');
  await error.waitFor({ state: 'visible' });
  const message = await error.textContent();
  assert.match(message, new RegExp(`line ${row}, column 4`), message);
  assert.equal(await page.getAttribute('#status', 'data-state'), 'error');
  assert.equal(await area.getAttribute('aria-invalid'), 'true');
  // The last good solution stays, marked stale.
  assert.equal(await fieldValue(page, 'scale'), goodScale);
  assert.ok(await page.locator('.rt-results.rt-stale').isVisible(), 'results marked stale');
  assert.match(await page.locator('.rt-stale-note').textContent(), /last good solution/);
  assert.ok(await page.locator('#solution.app-stale').isVisible(), 'summary marked stale');
  await app.screenshot(page, 'app-paste');

  // "Go to the line" selects the bad line in the text area.
  await page.getByRole('button', { name: 'Go to the line' }).click();
  const selected = await area.evaluate((el) => el.value.slice(el.selectionStart, el.selectionEnd));
  assert.equal(selected, bad[row - 1]);

  // Fixing it clears the error and the stale mark.
  await afterNextSolve(page, () => area.fill(lines.join('\n')));
  assert.equal(await fieldValue(page, 'scale'), scaleBefore);
  assert.equal(await error.isVisible(), false);
  assert.equal(await page.locator('.rt-results.rt-stale').count(), 0);
  assert.deepEqual(errors, []);
});
