// User story 12, field use on a phone: at 390×844 with touch the layout is
// one column without horizontal scrolling, and a tap on the plot shows the
// pair's tooltip.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { markerPosition, openApp, startBuiltApp, waitSolved } from './app-support.mjs';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

test('reflows to one column at 390 px and the plot answers a tap', async () => {
  const { page, errors, violations } = await openApp(app, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  await waitSolved(page);
  await markerPosition(page, 0);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `the page is ${width} px wide`);
  // One column: the input sits above the results.
  const input = await page.locator('.app-input-panel').boundingBox();
  const results = await page.locator('.rt-results').boundingBox();
  assert.ok(input && results && results.y > input.y + input.height - 1, 'results below the input');
  // Nothing sticks out of the viewport.
  const wide = await page.evaluate(() =>
    [...document.querySelectorAll('body *')].filter((el) => el.getBoundingClientRect().right > 391 && el.closest('.rt-table-scroll, .rt-results, .app-transform-out, textarea') === null).map((el) => el.className || el.tagName),
  );
  assert.deepEqual(wide, [], 'elements wider than the screen');

  // The plot legend starts folded on a phone, so it does not cover the data;
  // a tap unfolds it.
  const toggle = page.locator('[data-plot-part="legend-toggle"]');
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
  const folded = await page.locator('[data-plot-part="legend"]').boundingBox();
  const plotBox = await page.locator('[data-plot-part="canvas"]').boundingBox();
  assert.ok(folded && plotBox && folded.height < plotBox.height * 0.25, `the folded legend is ${folded?.height} px of ${plotBox?.height}`);
  await toggle.tap();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
  assert.ok(await page.locator('[data-plot-part="scale-bar"]').isVisible(), 'the unfolded legend shows the scale bar');
  await toggle.tap();
  assert.equal(await toggle.getAttribute('aria-expanded'), 'false');

  const at = await markerPosition(page, 4);
  await page.touchscreen.tap(at.x, at.y);
  await page.waitForFunction(() => /** @type {any} */ (window).__rototrans.plot.tooltipText !== '');
  const tip = await page.evaluate(() => /** @type {any} */ (window).__rototrans.plot.tooltipText);
  assert.match(tip, /^5\n\|e\| /, tip);
  await app.screenshot(page, 'app-phone');
  assert.deepEqual(await violations(), []);
  assert.deepEqual(errors, []);
});
