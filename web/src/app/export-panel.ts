/**
 * `ExportPanel`: the solution out of the page. "Download JSON" writes the
 * document of schema `rototrans.solution/1` (what `rototrans solve --json`
 * writes, via `toSolutionDocument`), "Download residuals CSV" the residual
 * table (`residualsCsv`), "Print report" the page through its print
 * stylesheet, with a full table of the residuals (see {@link PrintReport}).
 */

import { residualsCsv, toSolutionDocument } from '../lib/index';
import type { Solution } from '../lib/types';
import { h } from '../ui/dom';
import { download } from './download';

/** The three export buttons. */
export class ExportPanel {
  /** The panel's root element. */
  readonly element: HTMLElement;
  private solution: Solution | null = null;
  private readonly buttons: HTMLButtonElement[];

  constructor() {
    const json = h('button', { text: '⤓ Download JSON', attrs: { type: 'button', 'data-action': 'download-json' } });
    const csv = h('button', { text: '⤓ Download residuals CSV', attrs: { type: 'button', 'data-action': 'download-csv' } });
    const print = h('button', { text: 'Print report', attrs: { type: 'button', 'data-action': 'print' } });
    json.addEventListener('click', () => {
      if (this.solution) download('rototrans-solution.json', `${JSON.stringify(toSolutionDocument(this.solution), null, 2)}\n`, 'application/json');
    });
    csv.addEventListener('click', () => {
      if (this.solution) download('rototrans-residuals.csv', residualsCsv(this.solution), 'text/csv');
    });
    print.addEventListener('click', () => window.print());
    this.buttons = [json, csv, print];
    this.element = h(
      'section',
      { class: 'app-card app-export', attrs: { 'aria-labelledby': 'export-title' } },
      h('h2', { text: 'Export', attrs: { id: 'export-title' } }),
      h('div', { class: 'app-row' }, json, csv, print),
      h('p', {
        class: 'app-hint',
        text: 'JSON: the solution with every pair, in the schema of `rototrans solve --json` (rototrans.solution/1). CSV: one row per pair, full precision.',
      }),
    );
    this.setSolution(null);
  }

  /** The solution to export, or null (buttons disabled). */
  setSolution(solution: Solution | null): void {
    this.solution = solution;
    for (const button of this.buttons) button.disabled = solution === null;
  }
}
