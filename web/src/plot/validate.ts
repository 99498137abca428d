/**
 * Checks a PlotData before anything is drawn: array lengths against
 * `count`, and every coordinate finite. Errors name the field, the pair
 * (index and id) and the axis, so bad input never reaches the GPU as NaN.
 */

import type { PlotData } from './types';

const AXES = ['x', 'y', 'z'] as const;

/** Throws a RangeError naming the first field that does not fit. */
export function validatePlotData(data: PlotData): void {
  const n = data.count;
  if (!Number.isInteger(n) || n < 0) {
    throw new RangeError(`PlotData.count must be a whole number ≥ 0, got ${String(n)}`);
  }
  if (data.ids.length !== n) {
    throw new RangeError(`PlotData.ids has ${data.ids.length} entries, count is ${n}`);
  }
  if (data.used.length !== n) {
    throw new RangeError(`PlotData.used has ${data.used.length} entries, count is ${n}`);
  }
  for (const field of ['target', 'predicted', 'misclosure'] as const) {
    const values = data[field];
    if (values.length !== 3 * n) {
      throw new RangeError(
        `PlotData.${field} has ${values.length} numbers, expected 3·count = ${3 * n}`,
      );
    }
    for (let j = 0; j < values.length; j++) {
      if (!Number.isFinite(values[j])) {
        const i = Math.floor(j / 3);
        throw new RangeError(
          `PlotData.${field}[${j}] (pair ${i}, id ${JSON.stringify(data.ids[i] ?? '')}, ` +
            `${AXES[j % 3]}) is not a finite number: ${String(values[j])}`,
        );
      }
    }
  }
}
