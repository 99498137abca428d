/**
 * `PlotPanel`: the 3D residual plot with its controls: the exaggeration
 * factor (typed, or automatic) and which markers to show (transformed
 * source, target, or both). The plot (three.js, loaded on first use) is
 * replaced, its GPU resources disposed, when a new data set comes in;
 * re-solves of the same data only swap its buffers.
 */

import type { PointPairs, Solution } from '../lib/types';
import type { ResidualPlot } from '../plot/index';
import type { PlotPick, PlotShow } from '../plot/types';
import { h } from '../ui/dom';
import { parsePositive } from '../ui/format';

/**
 * The plot draws at most this many pairs; larger sets are thinned to every
 * n-th pair (said under the plot), so that drawing stays quick even without
 * a GPU. The table and the exports always hold every pair.
 */
export const PLOT_MAX_PAIRS = 100_000;

const SHOWS: Array<{ value: PlotShow; label: string }> = [
  { value: 'both', label: 'both' },
  { value: 'predicted', label: 'transformed source' },
  { value: 'target', label: 'target' },
];

/** Settings of the plot that persist. */
export interface PlotSettings {
  show: PlotShow;
  /** A fixed factor, or null for automatic. */
  exaggeration: number | null;
}

/** The plot and its controls. Events: `settings` (detail: PlotSettings), `select` (detail: index or null). */
export class PlotPanel extends EventTarget {
  /** The panel's root element. */
  readonly element: HTMLElement;
  /** Every plot this panel created, newest last (for diagnostics: disposed ones have no renderer). */
  readonly history: ResidualPlot[] = [];
  private plotValue: ResidualPlot | null = null;
  private readonly box: HTMLElement;
  private readonly factor: HTMLInputElement;
  private readonly auto: HTMLInputElement;
  private readonly showInputs = new Map<PlotShow, HTMLInputElement>();
  private settingsValue: PlotSettings = { show: 'both', exaggeration: null };
  private data: { pairs: PointPairs; solution: Solution } | null = null;
  private generation = 0;
  /** Input index of each drawn pair when the set is thinned, else null. */
  private drawn: Uint32Array | null = null;
  private readonly thinNote: HTMLElement;

  constructor() {
    super();
    this.factor = h('input', {
      attrs: { type: 'text', inputmode: 'decimal', id: 'plot-exaggeration', size: '7', spellcheck: 'false', autocomplete: 'off' },
    });
    this.auto = h('input', { attrs: { type: 'checkbox', id: 'plot-auto' } });
    this.auto.checked = true;
    this.factor.addEventListener('input', () => {
      const value = parsePositive(this.factor.value);
      if (value === null) {
        this.factor.setAttribute('aria-invalid', 'true');
        return;
      }
      this.factor.removeAttribute('aria-invalid');
      this.update({ exaggeration: value });
    });
    this.factor.addEventListener('blur', () => this.renderControls());
    this.auto.addEventListener('change', () => {
      const plot = this.plotValue;
      this.update({ exaggeration: this.auto.checked ? null : (plot?.exaggerationUsed ?? 1) });
    });
    const shows = h('div', { class: 'app-row', attrs: { role: 'radiogroup', 'aria-label': 'Markers shown' } }, h('span', { text: 'Show:' }));
    for (const { value, label } of SHOWS) {
      const input = h('input', { attrs: { type: 'radio', name: 'plot-show', value } });
      input.addEventListener('change', () => {
        if (input.checked) this.update({ show: value });
      });
      this.showInputs.set(value, input);
      shows.append(h('label', {}, input, ` ${label}`));
    }
    this.box = h('div', { class: 'app-plot-box', attrs: { 'data-role': 'plot' } });
    this.thinNote = h('p', { class: 'app-hint', attrs: { 'data-role': 'plot-thinned' } });
    this.element = h(
      'section',
      { class: 'app-card app-plot', attrs: { 'aria-labelledby': 'plot-title' } },
      h('h2', { text: '3D residuals', attrs: { id: 'plot-title' } }),
      h(
        'div',
        { class: 'app-row app-plot-controls' },
        h('label', { text: 'Exaggeration ×', attrs: { for: 'plot-exaggeration' } }),
        this.factor,
        h('label', {}, this.auto, ' auto'),
        shows,
      ),
      this.box,
      this.thinNote,
      h('p', {
        class: 'app-hint',
        text: 'Drag to rotate, right-drag or shift-drag to pan, wheel or pinch to zoom; hover or tap a point for its id and residual. Excluded pairs are drawn hollow and grey.',
      }),
    );
    this.renderControls();
  }

  /** The plot now shown, or null before the first one is ready. */
  get plot(): ResidualPlot | null {
    return this.plotValue;
  }

  /** The settings (a copy). */
  get settings(): PlotSettings {
    return { ...this.settingsValue };
  }

  /** Applies saved settings without emitting `settings`. */
  set settings(value: PlotSettings) {
    this.settingsValue = { ...value };
    this.applySettings();
    this.renderControls();
  }

  /**
   * Shows a solution. With `fresh` (a new data set), the old plot is
   * disposed and a new one created; otherwise the plot swaps its buffers.
   */
  async show(pairs: PointPairs, solution: Solution, fresh: boolean): Promise<void> {
    this.data = { pairs, solution };
    const plot = fresh || this.plotValue === null ? await this.replace() : this.plotValue;
    if (plot === null || this.data?.solution !== solution) return;
    this.draw(plot);
  }

  /** Disposes the plot. */
  dispose(): void {
    this.generation += 1;
    this.plotValue?.dispose();
    this.plotValue = null;
    this.element.remove();
  }

  private async replace(): Promise<ResidualPlot | null> {
    const generation = ++this.generation;
    const { ResidualPlot } = await import('../plot/index');
    if (generation !== this.generation) return null;
    this.plotValue?.dispose();
    const plot = new ResidualPlot(this.box);
    plot.addEventListener('change', () => this.renderControls());
    plot.addEventListener('select', (event: CustomEvent<PlotPick | null>) => {
      const index = event.detail?.index;
      const input = index === undefined ? null : this.drawn === null ? index : (this.drawn[index] ?? null);
      this.dispatchEvent(new CustomEvent<number | null>('select', { detail: input }));
    });
    this.plotValue = plot;
    this.history.push(plot);
    this.applySettings();
    return plot;
  }

  private draw(plot: ResidualPlot): void {
    const d = this.data;
    if (d === null || d.solution.residuals.count !== d.pairs.count) return;
    const count = d.pairs.count;
    const r = d.solution.residuals;
    if (count <= PLOT_MAX_PAIRS) {
      this.drawn = null;
      this.thinNote.textContent = '';
      plot.setData({ count, ids: d.pairs.ids, target: d.pairs.target, predicted: r.predicted, misclosure: r.misclosure, used: r.used });
    } else {
      const step = Math.ceil(count / PLOT_MAX_PAIRS);
      const n = Math.ceil(count / step);
      const drawn = new Uint32Array(n);
      const pick3 = (from: Float64Array): Float64Array => {
        const out = new Float64Array(3 * n);
        for (let j = 0; j < n; j++) out.set(from.subarray(3 * j * step, 3 * j * step + 3), 3 * j);
        return out;
      };
      const used = new Uint8Array(n);
      const ids = new Array<string>(n);
      for (let j = 0; j < n; j++) {
        drawn[j] = j * step;
        used[j] = r.used[j * step] ?? 0;
        ids[j] = d.pairs.ids[j * step] ?? '';
      }
      this.drawn = drawn;
      this.thinNote.textContent = `The plot shows every ${step}th pair: ${n.toLocaleString('en-US')} of ${count.toLocaleString('en-US')}. The table and the downloads have all of them.`;
      plot.setData({ count: n, ids, target: pick3(d.pairs.target), predicted: pick3(r.predicted), misclosure: pick3(r.misclosure), used });
    }
    this.renderControls();
  }

  private update(change: Partial<PlotSettings>): void {
    this.settingsValue = { ...this.settingsValue, ...change };
    this.applySettings();
    this.renderControls();
    this.dispatchEvent(new CustomEvent<PlotSettings>('settings', { detail: this.settings }));
  }

  private applySettings(): void {
    const plot = this.plotValue;
    if (plot === null) return;
    plot.show = this.settingsValue.show;
    if (this.settingsValue.exaggeration === null) plot.autoExaggeration = true;
    else plot.exaggeration = this.settingsValue.exaggeration;
  }

  private renderControls(): void {
    const s = this.settingsValue;
    for (const [value, input] of this.showInputs) input.checked = value === s.show;
    this.auto.checked = s.exaggeration === null;
    if (document.activeElement !== this.factor) {
      const used = s.exaggeration ?? this.plotValue?.exaggerationUsed ?? null;
      this.factor.value = used === null ? '' : String(Number(used.toPrecision(4)));
      this.factor.removeAttribute('aria-invalid');
    }
  }
}
