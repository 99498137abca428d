// User story 5, the results: the PV/CF toggle flips the angles' signs; a copy
// button puts the full-precision value on the clipboard.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { fieldValue, openApp, resultText, startBuiltApp, waitSolved } from './app-support.mjs';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

test('angle convention toggle and copy to the clipboard', async () => {
  const { page, context, errors } = await openApp(app);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(app.url).origin });
  await waitSolved(page);
  const pv = ['rx', 'ry', 'rz'];
  const positionVector = await Promise.all(pv.map((n) => resultText(page, n)));
  await page.getByRole('radio', { name: 'Coordinate Frame (EPSG 1032)' }).check();
  const coordinateFrame = await Promise.all(pv.map((n) => resultText(page, n)));
  positionVector.forEach((text, i) => {
    assert.ok(Math.abs(Number(text) + Number(coordinateFrame[i])) < 1e-9, `${pv[i]}: PV ${text}, CF ${coordinateFrame[i]}`);
  });
  assert.ok(positionVector.some((t) => Number(t) !== 0), 'the example has a rotation');

  await page.getByRole('button', { name: 'Copy scale', exact: true }).click();
  await page.waitForFunction(() => document.querySelector('.rt-copy[data-copied]') !== null);
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(copied, await fieldValue(page, 'scale'));
  assert.ok(copied.length > 14, `full precision: ${copied}`);
  await app.screenshot(page, 'app-results');
  assert.deepEqual(errors, []);
});
