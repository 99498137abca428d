/**
 * `solve`: point pairs in, a {@link Solution} out. The work is the Rust
 * core's (through the binding); this module checks the shape of the input,
 * moves the columns across the boundary and frees the wasm result at once.
 */

import { fromRaw, SolveError } from './errors.js';
import { DEFAULT_OPTIONS } from './options.js';
import { binding, idSeparator, type RawSolveOutput } from './raw.js';
import type { PointPairs, Residuals, Solution, SolveOptions } from './types.js';

/**
 * Solves for `s = b + ρBr` by Sansò's closed form, least squares on the
 * corrections of both systems with weights p and weight ratio k.
 *
 * @param pairs the point pairs (as {@link parse} returns them); pairs with
 *   `used[i] = 0` get check residuals but do not take part in the fit.
 * @param options k, scale rule, fixed scale; each defaults to {@link DEFAULT_OPTIONS}.
 * @throws {SolveError} for bad options or pairs (the pair's row, id and
 *   field are named) and for too few or degenerate points.
 * @throws {NotInitializedError} before {@link init} has finished.
 */
export function solve(pairs: PointPairs, options: SolveOptions = {}): Solution {
  const raw = binding('solve');
  const { k, scale, fixedScale } = { ...DEFAULT_OPTIONS, ...defined(options) };
  checkOptions(k, scale, fixedScale);
  const ids = joinIds(pairs);
  checkShape(pairs);
  let output: RawSolveOutput;
  try {
    output = raw.solve(
      ids,
      pairs.source,
      pairs.target,
      pairs.weights,
      pairs.used,
      k,
      scale,
      scale === 'fixed' ? fixedScale : DEFAULT_OPTIONS.fixedScale,
    );
  } catch (thrown) {
    throw fromRaw(thrown, 'solve');
  }
  try {
    const summary = JSON.parse(output.summary()) as Omit<Solution, 'residuals'>;
    const residuals: Residuals = {
      count: pairs.count,
      // Copies, so that the solution shares no buffer with the input.
      ids: pairs.ids.slice(),
      used: pairs.used.slice(),
      weights: pairs.weights.slice(),
      predicted: output.take_predicted(),
      misclosure: output.take_misclosure(),
      misclosureNorm: output.take_misclosure_norm(),
      sourceCorrection: output.take_source_correction(),
      sourceCorrectionNorm: output.take_source_correction_norm(),
      targetCorrection: output.take_target_correction(),
      targetCorrectionNorm: output.take_target_correction_norm(),
    };
    return { ...summary, residuals };
  } finally {
    output.free();
  }
}

/** The options without keys set to undefined (so that defaults apply). */
function defined(options: SolveOptions): SolveOptions {
  return Object.fromEntries(Object.entries(options).filter(([, value]) => value !== undefined));
}

function checkOptions(k: unknown, scale: unknown, fixedScale: unknown): asserts k is number {
  if (typeof k !== 'number') {
    throw new SolveError(`k must be a number in [0, inf], got ${String(k)}`, 'bad-k', { field: 'k' });
  }
  if (typeof scale !== 'string') {
    throw new SolveError(`scale must be "estimated", "horn" or "fixed", got "${String(scale)}"`, 'bad-scale-rule', {
      field: 'scale',
    });
  }
  if (scale === 'fixed' && typeof fixedScale !== 'number') {
    throw new SolveError(`a fixed scale must be a positive finite number, got ${String(fixedScale)}`, 'bad-fixed-scale', {
      field: 'fixedScale',
    });
  }
}

function joinIds(pairs: PointPairs): string {
  const separator = idSeparator();
  if (!Array.isArray(pairs.ids)) throw shapeError('ids', 'ids: expected an array of strings');
  pairs.ids.forEach((id, index) => {
    if (String(id).includes(separator)) {
      throw new SolveError(`pair ${index + 1} (id "${String(id)}"): the id contains the control character U+001F`, 'bad-input', {
        row: index + 1,
        field: 'ids',
      });
    }
  });
  return pairs.ids.join(separator);
}

function checkShape(pairs: PointPairs): void {
  const { count } = pairs;
  if (!Number.isInteger(count) || count < 0) {
    throw shapeError('count', `count: expected a whole number of pairs, got ${String(count)}`);
  }
  const columns: Array<[keyof PointPairs, { length: number } | undefined, number]> = [
    ['ids', pairs.ids, 1],
    ['source', pairs.source, 3],
    ['target', pairs.target, 3],
    ['weights', pairs.weights, 1],
    ['used', pairs.used, 1],
  ];
  for (const [name, column, perPair] of columns) {
    const length = column?.length;
    if (length !== perPair * count) {
      throw shapeError(name, `${name}: expected ${perPair * count} values for ${count} pairs, got ${String(length)}`);
    }
  }
}

function shapeError(field: string, message: string): SolveError {
  return new SolveError(message, 'bad-input', { field });
}
