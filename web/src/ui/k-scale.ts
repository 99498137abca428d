/**
 * The logarithmic k slider's positions: 0 is k = 0 (source exact), the
 * last is k = ∞ (target exact), and in between ten steps per decade from
 * 1e-4 to 1e4. Typed values beyond that range stay exact; the slider shows
 * the nearest end of the log range.
 */

/** Lowest and highest decade on the slider. */
export const K_MIN_EXPONENT = -4;
export const K_MAX_EXPONENT = 4;
/** Slider steps per decade. */
export const K_STEPS_PER_DECADE = 10;
/** The slider's last position (k = ∞). */
export const K_LAST_POSITION = (K_MAX_EXPONENT - K_MIN_EXPONENT) * K_STEPS_PER_DECADE + 2;

/** The k at a slider position. */
export function kAt(position: number): number {
  if (position <= 0) return 0;
  if (position >= K_LAST_POSITION) return Infinity;
  const exponent = K_MIN_EXPONENT + (position - 1) / K_STEPS_PER_DECADE;
  return Number((10 ** exponent).toPrecision(12));
}

/** The slider position nearest to k. */
export function positionOf(k: number): number {
  if (k <= 0) return 0;
  if (k === Infinity) return K_LAST_POSITION;
  const p = Math.round((Math.log10(k) - K_MIN_EXPONENT) * K_STEPS_PER_DECADE) + 1;
  return Math.min(Math.max(p, 1), K_LAST_POSITION - 1);
}
