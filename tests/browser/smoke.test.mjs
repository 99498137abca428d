// Smoke test: the built page opens with the example data set already
// solved, and shows the scale, translation and σ0 the native Rust core
// computes for the same file.

import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { ROOT, startApp } from './harness.mjs';
import { nativeSolution } from './reference.mjs';

const DATASET = path.join(ROOT, 'web', 'public', 'examples', 'baden-wuerttemberg-7.csv');

/** Relative difference, safe at zero. */
function relative(a, b) {
  return Math.abs(a - b) / Math.max(Math.abs(b), Number.MIN_VALUE);
}

let app;
before(async () => {
  app = await startApp();
});
after(async () => {
  await app?.close();
});

test('the page opens with the example data set solved by the core', async () => {
  const expected = nativeSolution(DATASET);
  const { page, errors } = await app.open('/');
  await page.waitForSelector('#status[data-state="solved"], #status[data-state="error"]', { timeout: 30_000 });
  const status = await page.locator('#status').textContent();
  assert.equal(await page.getAttribute('#status', 'data-state'), 'solved', `the page says: ${status}`);

  const value = async (field) => page.getAttribute(`[data-field="${field}"]`, 'data-value');
  const text = async (field) => (await page.locator(`[data-field="${field}"]`).textContent())?.trim();

  const scale = Number(await value('scale'));
  assert.ok(relative(scale, expected.scale) < 1e-12, `scale ${scale} vs core ${expected.scale}`);
  assert.equal(await text('scale'), expected.scale.toFixed(12));
  assert.ok(Math.abs(Number(await value('scale_ppm')) - expected.scale_ppm) < 1e-6, 'scale in ppm');

  const translation = JSON.parse((await value('translation')) ?? 'null');
  assert.equal(translation.length, 3);
  translation.forEach((b, i) => {
    assert.ok(Math.abs(b - expected.translation[i]) < 1e-6, `translation[${i}] ${b} vs core ${expected.translation[i]}`);
  });
  const sigma0 = Number(await value('sigma0'));
  assert.ok(relative(sigma0, expected.sigma0) < 1e-9, `σ0 ${sigma0} vs core ${expected.sigma0}`);
  assert.equal(Number(await value('used')), expected.used);

  await app.screenshot(page, 'smoke-default-solution');
  assert.deepEqual(errors, [], 'the page logged errors');
});
