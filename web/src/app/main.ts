/**
 * The app: the library's panels, plot and worker client composed into one
 * page (the same parts `<rototrans-solver>` is made of). Input comes in as
 * text or files ({@link InputPanel}), is parsed and solved in the solver
 * worker, and the solution goes to every panel. Typing re-solves after a
 * pause of {@link DEBOUNCE_MS}; every other change (k, scale rule, a weight,
 * an exclusion) at once. State is kept in localStorage (see storage.ts).
 *
 * `#status[data-state]` says where the page is: loading, solved or error.
 * `window.__rototrans` exposes the live parts for diagnostics and tests.
 */

import './app.css';
import { DEFAULT_OPTIONS } from '../lib/index';
import type { PointPairs, Solution } from '../lib/types';
import { adoptStyles, ModelControls, PairsTable, ResultsPanel, type FullOptions, type PairsChange } from '../ui/index';
import type { AngleConvention } from '../ui/results-panel';
import { describeError } from '../widget/describe-error';
import { isSuperseded, SolverClient, type Progress } from '../worker/client';
import { ExportPanel } from './export-panel';
import { formatBytes } from './files';
import { InputPanel } from './input-panel';
import { inputName, inputSize, isLarge, type InputState } from './input-state';
import { PlotPanel, type PlotSettings } from './plot-panel';
import { renderPrintReport } from './print-report';
import { byId, count, setStatus, setSummaryStale, showProgress, showSummary } from './status';
import { clearSaved, loadSaved, save, saveNote, type PairEdits } from './storage';
import { TransformPanel } from './transform-panel';

/** The data set the page opens with (web/public/examples/). */
const EXAMPLE_URL = 'examples/baden-wuerttemberg-7.csv';
const EXAMPLE_NAME = 'baden-wuerttemberg-7.csv';
/** Typing pauses this long before the input is parsed and solved. */
const DEBOUNCE_MS = 250;
/** Inputs from this size on show a progress indicator. */
const PROGRESS_FROM_CHARS = 1_000_000;

const DEFAULTS: FullOptions = { ...DEFAULT_OPTIONS };

class App {
  private readonly client = new SolverClient({ onProgress: (p) => this.progress(p) });
  private readonly input = new InputPanel();
  private readonly controls = new ModelControls(DEFAULTS);
  private readonly results = new ResultsPanel();
  private readonly table = new PairsTable();
  private readonly plot = new PlotPanel();
  private readonly exporter = new ExportPanel();
  private readonly transform = new TransformPanel();
  private options: FullOptions = { ...DEFAULTS };
  private edits: PairEdits = { weights: {}, excluded: [] };
  private pairs: PointPairs | null = null;
  private solution: Solution | null = null;
  private dataset = EXAMPLE_NAME;
  private freshData = true;
  private showingProgress = false;
  private parseTimer = 0;
  private saveTimer = 0;
  private parseSeq = 0;
  private solveSeq = 0;
  private solveCount = 0;
  private failCount = 0;

  constructor() {
    adoptStyles(document);
    byId('input-mount').replaceWith(this.input.element);
    byId('controls-mount').replaceWith(this.controls.element);
    byId('results-mount').replaceWith(this.results.element);
    byId('plot-mount').replaceWith(this.plot.element);
    byId('export-mount').replaceWith(this.exporter.element);
    byId('table-mount').replaceWith(this.table.element);
    byId('transform-mount').replaceWith(this.transform.element);
    this.controls.element.classList.add('app-controls');
    this.table.element.classList.add('app-table');

    this.input.addEventListener('edit', (event) => {
      clearTimeout(this.parseTimer);
      const state = (event as CustomEvent<InputState>).detail;
      this.parseTimer = window.setTimeout(() => void this.parse(state, false), DEBOUNCE_MS);
      this.scheduleSave();
    });
    this.input.addEventListener('load', (event) => {
      this.edits = { weights: {}, excluded: [] };
      void this.parse((event as CustomEvent<InputState>).detail, true);
      this.scheduleSave();
    });
    this.input.addEventListener('reading', (event) => {
      const bytes = (event as CustomEvent<number>).detail;
      if (bytes < PROGRESS_FROM_CHARS) return;
      this.showingProgress = true;
      showProgress({ phase: 'reading', done: 0, total: bytes }, formatBytes(bytes));
      setStatus('loading', `Reading ${formatBytes(bytes)} …`);
    });
    this.controls.addEventListener('change', (event) => {
      this.options = { ...(event as CustomEvent<FullOptions>).detail };
      void this.solve();
      this.scheduleSave();
    });
    this.table.addEventListener('change', (event) => this.edited((event as CustomEvent<PairsChange>).detail));
    this.results.addEventListener('convention', () => this.scheduleSave());
    this.plot.addEventListener('settings', () => this.scheduleSave());
    this.plot.addEventListener('select', (event) => {
      const index = (event as CustomEvent<number | null>).detail;
      this.table.select(index);
      if (index !== null) this.table.scrollToIndex(index);
    });
    byId('reset-example').addEventListener('click', () => void this.resetToExample());
    window.addEventListener('pagehide', () => this.saveNow());
  }

  /** Restores the saved state, or opens the example. */
  async start(): Promise<void> {
    const saved = loadSaved();
    if (saved !== null) {
      this.options = saved.options;
      this.controls.value = saved.options;
      this.edits = saved.edits;
      this.results.convention = saved.convention as AngleConvention;
      this.plot.settings = saved.plot as PlotSettings;
    }
    try {
      const state = saved?.input ?? { mode: 'pairs', text: await fetchText(EXAMPLE_URL), file: EXAMPLE_NAME };
      this.input.value = state;
      this.input.setPersistNote(saveNote('saved'));
      await this.parse(state, true);
    } catch (error) {
      setStatus('error', error instanceof Error ? error.message : String(error));
    }
  }

  /** The live parts, for diagnostics. */
  get debug(): object {
    const app = this;
    return {
      get plot() {
        return app.plot.plot;
      },
      get plots() {
        return app.plot.history;
      },
      get pairs() {
        return app.pairs;
      },
      get solution() {
        return app.solution;
      },
      get options() {
        return { ...app.options };
      },
      /** Solutions shown so far. */
      get solves() {
        return app.solveCount;
      },
      /** Errors reported so far. */
      get failures() {
        return app.failCount;
      },
      client: this.client,
    };
  }

  private async parse(state: InputState, fresh: boolean): Promise<void> {
    clearTimeout(this.parseTimer);
    const seq = ++this.parseSeq;
    const size = inputSize(state);
    if (size >= PROGRESS_FROM_CHARS) {
      this.showingProgress = true;
      showProgress({ phase: 'parsing', done: 0, total: size }, formatBytes(size));
      setStatus('loading', `Parsing ${formatBytes(size)} …`);
    }
    try {
      const pairs = state.mode === 'pairs' ? await this.client.parse(state.text) : await this.client.parseTables(state.source, state.target);
      if (seq !== this.parseSeq) return;
      this.applyEdits(pairs);
      this.pairs = pairs;
      this.dataset = inputName(state);
      if (fresh) this.freshData = true;
      this.input.showError(null);
      this.input.showUnmatched(pairs);
      this.input.showCount(pairs.count);
      this.table.setPairs(pairs);
      await this.solve();
    } catch (error) {
      if (isSuperseded(error) || seq !== this.parseSeq) return;
      this.input.showError(error instanceof Error ? error : new Error(String(error)));
      this.failed(error, 'The input has an error');
    }
  }

  private async solve(): Promise<void> {
    const pairs = this.pairs;
    if (pairs === null) return;
    const seq = ++this.solveSeq;
    try {
      const solution = await this.client.solve(pairs, this.options);
      if (seq !== this.solveSeq || pairs !== this.pairs) return;
      this.solution = solution;
      this.solveCount += 1;
      this.results.setSolution(solution);
      this.table.setSolution(solution);
      this.exporter.setSolution(solution);
      this.transform.setSolution(solution);
      showSummary(this.dataset, solution);
      setSummaryStale(false);
      renderPrintReport(byId('print-report'), solution, this.dataset);
      const warnings = solution.warnings.map((w) => `  ⚠ Warning: ${w.message}`).join('');
      setStatus('solved', `Solved: ${count(solution.used)} of ${count(pairs.count)} pairs used, ${count(solution.dof)} degrees of freedom.${warnings}`);
      this.endProgress();
      const fresh = this.freshData;
      this.freshData = false;
      await this.plot.show(pairs, solution, fresh);
    } catch (error) {
      if (isSuperseded(error) || seq !== this.solveSeq) return;
      this.failed(error, 'The pairs cannot be solved');
    }
  }

  /** An error: status line, results and summary marked stale (the last good solution stays). */
  private failed(error: unknown, what: string): void {
    const text = error instanceof Error ? describeError(error) : String(error);
    this.failCount += 1;
    setStatus('error', `${what}: ${text}`);
    this.results.setStale(text);
    setSummaryStale(this.solution !== null);
    this.endProgress();
  }

  private edited(change: PairsChange): void {
    const id = this.pairs?.ids[change.index];
    if (id === undefined) return;
    if (change.kind === 'weight') this.edits.weights[id] = change.value;
    else if (change.value) this.edits.excluded = this.edits.excluded.filter((x) => x !== id);
    else if (!this.edits.excluded.includes(id)) this.edits.excluded.push(id);
    void this.solve();
    this.scheduleSave();
  }

  /** Puts the table edits kept by id onto freshly parsed pairs. */
  private applyEdits(pairs: PointPairs): void {
    const excluded = new Set(this.edits.excluded);
    const hasWeights = Object.keys(this.edits.weights).length > 0;
    if (excluded.size === 0 && !hasWeights) return;
    pairs.ids.forEach((id, i) => {
      const weight = this.edits.weights[id];
      if (weight !== undefined) pairs.weights[i] = weight;
      if (excluded.has(id)) pairs.used[i] = 0;
    });
  }

  private async resetToExample(): Promise<void> {
    clearSaved();
    this.options = { ...DEFAULTS };
    this.controls.value = DEFAULTS;
    this.results.convention = 'position_vector';
    this.plot.settings = { show: 'both', exaggeration: null };
    try {
      const text = await fetchText(EXAMPLE_URL);
      this.input.load({ mode: 'pairs', text, file: EXAMPLE_NAME }, 'the example data set');
    } catch (error) {
      setStatus('error', error instanceof Error ? error.message : String(error));
    }
  }

  private progress(p: Progress): void {
    if (!this.showingProgress && p.phase !== 'loading') return;
    if (p.done >= p.total && p.phase !== 'loading') return;
    const state = this.input.value;
    showProgress(p, p.phase === 'parsing' ? formatBytes(inputSize(state)) : p.phase === 'solving' ? `${p.total.toLocaleString('en-US')} pairs` : '');
  }

  private endProgress(): void {
    this.showingProgress = false;
    showProgress(null);
  }

  private scheduleSave(): void {
    clearTimeout(this.saveTimer);
    this.saveTimer = window.setTimeout(() => this.saveNow(), 300);
  }

  private saveNow(): void {
    clearTimeout(this.saveTimer);
    const outcome = save({
      input: this.input.value,
      options: this.options,
      edits: this.edits,
      convention: this.results.convention,
      plot: this.plot.settings,
    });
    this.input.setPersistNote(saveNote(isLarge(this.input.value) ? 'input-too-large' : outcome));
  }
}

async function fetchText(url: string): Promise<string> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  return response.text();
}

const app = new App();
(window as unknown as { __rototrans: object }).__rototrans = app.debug;
void app.start();
