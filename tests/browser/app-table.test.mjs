// User story 3, the pairs table: editing a weight or toggling a pair
// re-solves at once.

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

test('excluding a pair drops the redundancy; a weight changes the solution', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  const dof = Number(await resultText(page, 'dof'));
  assert.equal(dof, 3 * 7 - 7);
  await afterNextSolve(page, () => page.getByRole('checkbox', { name: 'use pair 3' }).uncheck());
  assert.equal(Number(await resultText(page, 'dof')), dof - 3);
  assert.equal(await fieldValue(page, 'used'), '6');
  assert.match(await page.locator('.rt-pairs tr[data-index="2"]').textContent(), /excluded/);

  const scale = await fieldValue(page, 'scale');
  await afterNextSolve(page, () => page.getByRole('textbox', { name: 'weight of pair 1' }).fill('25'));
  assert.notEqual(await fieldValue(page, 'scale'), scale, 'a weight of 25 on pair 1 moves the scale');
  await app.screenshot(page, 'app-table');

  await afterNextSolve(page, () => page.getByRole('checkbox', { name: 'use pair 3' }).check());
  assert.equal(Number(await resultText(page, 'dof')), dof);
  assert.deepEqual(errors, []);
});

test('a bad weight is marked and does not solve', async () => {
  const { page } = await openApp(app);
  await waitSolved(page);
  const before = await page.evaluate(() => window.__rototrans.solves);
  const weight = page.getByRole('textbox', { name: 'weight of pair 2' });
  await weight.fill('-1');
  assert.equal(await weight.getAttribute('aria-invalid'), 'true');
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => window.__rototrans.solves), before);
});
