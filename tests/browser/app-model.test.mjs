// User story 4, the model controls: the k log slider "k" with typed input and
// presets, the scale rule; any change re-solves at once.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { afterNextSolve, fieldValue, openApp, resultText, startBuiltApp, waitSolved } from './app-support.mjs';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

test('presets, typed k, slider and scale rule re-solve', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  await afterNextSolve(page, () => page.getByRole('button', { name: 'target exact (k = ∞)' }).click());
  assert.equal(await resultText(page, 'k'), '∞');
  const scaleInf = await fieldValue(page, 'scale');
  await afterNextSolve(page, () => page.getByRole('button', { name: 'source exact (k = 0)' }).click());
  assert.equal(await resultText(page, 'k'), '0');
  const scaleZero = await fieldValue(page, 'scale');
  assert.notEqual(scaleInf, scaleZero, 'k = ∞ and k = 0 give different scales');

  await afterNextSolve(page, () => page.getByRole('textbox', { name: 'k value' }).fill('0.01'));
  assert.equal(await resultText(page, 'k'), '0.01');

  const slider = page.getByRole('slider', { name: 'k', exact: true });
  await slider.focus();
  await afterNextSolve(page, () => page.keyboard.press('End'));
  assert.equal(await resultText(page, 'k'), '∞');
  assert.equal(await fieldValue(page, 'scale'), scaleInf);

  await afterNextSolve(page, () => page.getByRole('radio', { name: 'Horn √(S/R)' }).check());
  assert.match(await page.locator('.rt-results').textContent(), /scale rule: horn/);
  await afterNextSolve(page, () => page.getByRole('textbox', { name: 'fixed scale value' }).fill('1'));
  assert.equal(Number(await fieldValue(page, 'scale')), 1);
  await app.screenshot(page, 'app-model');
  assert.deepEqual(errors, []);
});
