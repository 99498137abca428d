// User story 2, upload: the file picker and drag-and-drop take one file
// (pairs) or two (source and target, first by name is the source, with a
// swap); unmatched ids are listed; the loaded text goes into the text area
// and what was there can be restored.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { afterNextSolve, exampleText, fieldValue, openApp, startBuiltApp, tempFiles, waitSolved } from './app-support.mjs';

let app;
before(async () => {
  app = await startBuiltApp();
});
after(async () => {
  await app?.close();
});

/** The example as two tables, `id,x,y,z`, each with one id of its own. */
function twoTables() {
  const rows = exampleText()
    .split('\n')
    .filter((line) => /^\d+,/.test(line))
    .map((line) => line.split(','));
  const source = ['id,x,y,z', ...rows.map((r) => r.slice(0, 4).join(',')), 'S99,1,2,3'].join('\n');
  const target = ['id,X,Y,Z', 'T42,4,5,6', ...rows.reverse().map((r) => [r[0], ...r.slice(4, 7)].join(','))].join('\n');
  return { source, target };
}

test('one file replaces the text, with "Restore previous input"', async () => {
  const { page, errors, violations } = await openApp(app);
  await waitSolved(page);
  const area = page.getByRole('textbox', { name: 'Point pairs', exact: true });
  const original = await area.inputValue();
  const five = exampleText((id) => Number(id) <= 5);
  const files = tempFiles({ 'five.csv': five });
  try {
    await afterNextSolve(page, () => page.setInputFiles('#file-input', files.paths));
    assert.equal(await area.inputValue(), five);
    assert.equal(await fieldValue(page, 'used'), '5');
    assert.match(await page.locator('[data-field="dataset"]').textContent(), /five\.csv/);
    const undo = page.locator('[data-role="undo"]');
    assert.ok(await undo.isVisible(), 'the undo control is shown');
    await afterNextSolve(page, () => page.getByRole('button', { name: /Restore previous input/ }).click());
    assert.equal(await area.inputValue(), original);
    assert.equal(await fieldValue(page, 'used'), '7');
  } finally {
    files.remove();
  }
  assert.deepEqual(await violations(), []);
  assert.deepEqual(errors, []);
});

test('two files: source and target by name, unmatched ids listed, swap', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  const scaleOne = Number(await fieldValue(page, 'scale'));
  const { source, target } = twoTables();
  // Given in the "wrong" order: the app orders by name.
  const files = tempFiles({ 'b-target.csv': target, 'a-source.txt': source });
  try {
    await afterNextSolve(page, () => page.setInputFiles('#file-input', [files.paths[0], files.paths[1]]));
    assert.equal(await page.getByRole('textbox', { name: 'Source points' }).inputValue(), source);
    assert.equal(await page.getByRole('textbox', { name: 'Target points' }).inputValue(), target);
    assert.equal(await fieldValue(page, 'used'), '7');
    const scale = Number(await fieldValue(page, 'scale'));
    assert.ok(Math.abs(scale - scaleOne) < 1e-12, `matched by id: scale ${scale} vs ${scaleOne}`);
    const unmatched = await page.locator('[data-role="unmatched"]').textContent();
    assert.match(unmatched, /S99 — only in the source table, line 9/);
    assert.match(unmatched, /T42 — only in the target table, line 2/);
    assert.match(await page.locator('.app-input-panel').textContent(), /a-source\.txt is read as the source, b-target\.csv as the target/);
    await app.screenshot(page, 'app-upload');

    await afterNextSolve(page, () => page.getByRole('button', { name: /Swap source and target/ }).click());
    const swapped = Number(await fieldValue(page, 'scale'));
    assert.ok(Math.abs(swapped * scaleOne - 1) < 1e-9, `swapped: scale ${swapped}, 1/ρ = ${1 / scaleOne}`);
    assert.equal(await page.getByRole('textbox', { name: 'Source points' }).inputValue(), target);
  } finally {
    files.remove();
  }
  assert.deepEqual(errors, []);
});

test('drag and drop of a file loads it', async () => {
  const { page, errors } = await openApp(app);
  await waitSolved(page);
  const six = exampleText((id) => id !== '4');
  const transfer = await page.evaluateHandle((text) => {
    const data = new DataTransfer();
    data.items.add(new File([text], 'dropped.csv', { type: 'text/csv' }));
    return data;
  }, six);
  await afterNextSolve(page, () => page.dispatchEvent('.app-input-panel', 'drop', { dataTransfer: transfer }));
  assert.equal(await page.getByRole('textbox', { name: 'Point pairs', exact: true }).inputValue(), six);
  assert.equal(await fieldValue(page, 'used'), '6');
  assert.deepEqual(errors, []);
});

test('three files are refused with a message', async () => {
  const { page } = await openApp(app);
  await waitSolved(page);
  const files = tempFiles({ 'a.csv': 'x', 'b.csv': 'y', 'c.csv': 'z' });
  try {
    await page.setInputFiles('#file-input', files.paths);
    await page.getByText(/choose one file \(point pairs\) or two/).waitFor();
  } finally {
    files.remove();
  }
});
