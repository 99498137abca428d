/**
 * The app shell: loads the example data set, solves it with the rototrans
 * library (the same public API an outside page uses) and shows the
 * summary. Every shown number also carries its full value in `data-value`.
 * The page's state is in `#status[data-state]`: loading, solved or error.
 */
import { init, parse, solve } from '../lib/index';
import type { Solution } from '../lib/types';

/** The data set solved when the page opens (web/public/examples/). */
const DEFAULT_DATASET = 'examples/baden-wuerttemberg-7.csv';

/** The element with `id`; the page is broken without it. */
function byId(id: string): HTMLElement {
  const element = document.getElementById(id);
  if (!element) throw new Error(`index.html has no #${id}`);
  return element;
}

/** Sets the text and the full-precision value of `[data-field=name]`. */
function show(name: string, text: string, value: string = text): void {
  const field = document.querySelector<HTMLElement>(`[data-field="${name}"]`);
  if (!field) throw new Error(`index.html has no [data-field="${name}"]`);
  field.textContent = text;
  field.dataset['value'] = value;
}

function setStatus(state: 'loading' | 'solved' | 'error', text: string): void {
  const status = byId('status');
  status.dataset['state'] = state;
  status.textContent = text;
}

async function fetchText(url: string): Promise<string> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${response.statusText}`);
  return response.text();
}

function render(dataset: string, solution: Solution): void {
  const units = solution.sigma0_units;
  show('dataset', dataset);
  show('scale', solution.scale.toFixed(12), String(solution.scale));
  show('scale_ppm', `${solution.scale_ppm.toFixed(4)} ppm`, String(solution.scale_ppm));
  show(
    'translation',
    solution.translation.map((b) => b.toFixed(4)).join(', '),
    JSON.stringify(solution.translation),
  );
  show('sigma0', `${solution.sigma0.toFixed(4)} (${units} units)`, String(solution.sigma0));
  show('used', `${solution.used} of ${solution.residuals.count}, ${solution.dof} degrees of freedom`, String(solution.used));
  byId('solution').hidden = false;
  const warnings = solution.warnings.map((w) => ` Warning: ${w.message}`).join('');
  setStatus('solved', `Solved.${warnings}`);
}

async function main(): Promise<void> {
  try {
    await init();
    setStatus('loading', `Solving ${DEFAULT_DATASET} …`);
    const pairs = parse(await fetchText(DEFAULT_DATASET));
    render(DEFAULT_DATASET.split('/').pop() ?? DEFAULT_DATASET, solve(pairs));
  } catch (error) {
    setStatus('error', error instanceof Error ? error.message : String(error));
  }
}

void main();
