// User story 13, accessible: every interactive control is reached with Tab
// and shows a visible focus style; the state is never told by colour alone
// (the status and the warnings carry words and icons).

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { openApp, startBuiltApp, waitSolved } from './app-support.mjs';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

test('Tab reaches every control, each with a visible focus style', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  await page.waitForFunction(() => /** @type {any} */ (window).__rototrans.plot != null);
  const controls = await page.evaluate(() => {
    const all = [...document.querySelectorAll('button, input, textarea, select, a[href], [tabindex="0"], canvas[tabindex]')];
    const w = /** @type {any} */ (window);
    w.__controls = all.filter((el) => {
      const box = el.getBoundingClientRect();
      const style = getComputedStyle(el);
      return !el.disabled && box.width > 0 && box.height > 0 && style.visibility !== 'hidden' && el.closest('[hidden]') === null;
    });
    // Radio groups take one Tab stop: count a group once.
    const seen = new Set();
    w.__stops = w.__controls.filter((el) => {
      if (el.type !== 'radio') return true;
      if (seen.has(el.name)) return false;
      seen.add(el.name);
      return true;
    });
    return w.__stops.length;
  });
  assert.ok(controls > 30, `${controls} tab stops`);

  const reached = new Set();
  const unstyled = [];
  await page.evaluate(() => document.activeElement instanceof HTMLElement && document.activeElement.blur());
  for (let i = 0; i < controls + 10; i++) {
    await page.keyboard.press('Tab');
    const info = await page.evaluate(() => {
      const w = /** @type {any} */ (window);
      const el = document.activeElement;
      if (!el || el === document.body) return null;
      const style = getComputedStyle(el);
      const visible = (style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) > 0) || style.boxShadow !== 'none';
      const index = w.__stops.indexOf(el);
      const group = el.type === 'radio' ? w.__stops.findIndex((s) => s.type === 'radio' && s.name === el.name) : -1;
      return { index: index >= 0 ? index : group, visible, name: el.getAttribute('aria-label') || el.id || el.textContent?.trim().slice(0, 30) || el.tagName };
    });
    if (info === null) continue;
    if (info.index >= 0) reached.add(info.index);
    if (!info.visible) unstyled.push(info.name);
  }
  const missed = await page.evaluate((got) => {
    const w = /** @type {any} */ (window);
    return w.__stops.filter((_, i) => !got.includes(i)).map((el) => el.getAttribute('aria-label') || el.id || el.textContent?.trim().slice(0, 30) || el.tagName);
  }, [...reached]);
  assert.deepEqual(missed, [], 'controls Tab never reached');
  assert.deepEqual(unstyled, [], 'controls without a visible focus style');
  await page.keyboard.press('Shift+Tab');
  await app.screenshot(page, 'app-keyboard');
  assert.deepEqual(errors, []);
});

test('status and errors say it in words and icons, not by colour alone', async () => {
  const { page } = await openApp(app);
  await waitSolved(page);
  assert.match(await page.locator('#status').textContent(), /^✓ Solved/);
  await page.getByRole('textbox', { name: 'Point pairs', exact: true }).fill('id,x,y,z,X,Y,Z\n1,0,0,0,0,0,zz\n');
  await page.waitForSelector('#status[data-state="error"]');
  assert.match(await page.locator('#status').textContent(), /^✗ The input has an error: line 2, column 7/);
  assert.match(await page.locator('[data-role="input-error"]').textContent(), /^✗ line 2, column 7/);
  // A mirror image (x and y swapped in the target) is warned of with ⚠ and words.
  const { readFileSync } = await import('node:fs');
  const mirror = readFileSync(new URL('../cli/bw-mirror.csv', import.meta.url), 'utf8');
  await page.getByRole('textbox', { name: 'Point pairs', exact: true }).fill(mirror);
  await page.waitForSelector('#status[data-state="solved"]');
  assert.match(await page.locator('#status').textContent(), /⚠ Warning: /);
  assert.match(await page.locator('.rt-warnings').textContent(), /^⚠ /);
});
