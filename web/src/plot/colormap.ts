/**
 * Viridis, the colour-blind-safe sequential colour map (van der Walt &
 * Smith, matplotlib), as 9 sRGB stops with linear interpolation between
 * them. Lightness rises monotonically, so magnitude reads in grey scale too.
 *
 * The darkest 30 % is left out: on the plot's dark background thin purple
 * and blue lines vanish (seen on the example data, whose residuals sit in
 * the lower half of the range). `COLORMAP_START` is where the used range
 * begins; the rest still rises monotonically in lightness.
 */

/** sRGB stops of viridis at t = 0, 1/8, …, 1 (0–255). */
const VIRIDIS: ReadonlyArray<readonly [number, number, number]> = [
  [68, 1, 84],
  [71, 44, 122],
  [59, 81, 139],
  [44, 113, 142],
  [33, 144, 141],
  [39, 173, 129],
  [92, 200, 99],
  [170, 220, 50],
  [253, 231, 37],
];

/** Fraction of viridis skipped at the dark end. */
export const COLORMAP_START = 0.3;

/** Grey for excluded pairs (together with hollow markers and dashes). */
export const EXCLUDED_RGB: readonly [number, number, number] = [0.62, 0.62, 0.62];

/**
 * The colour of a magnitude t ∈ [0, 1] (clamped; NaN counts as 0) written
 * into `out` at `offset` as three floats in 0..1.
 */
export function colorAt(t: number, out: Float32Array | number[], offset = 0): void {
  const clamped = t > 0 ? (t < 1 ? t : 1) : 0;
  const x = (COLORMAP_START + (1 - COLORMAP_START) * clamped) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const f = x - i;
  const a = VIRIDIS[i]!;
  const b = VIRIDIS[i + 1]!;
  for (let c = 0; c < 3; c++) {
    out[offset + c] = (a[c]! + (b[c]! - a[c]!) * f) / 255;
  }
}

/** A CSS colour for t ∈ [0, 1]. */
export function cssColorAt(t: number): string {
  const rgb = [0, 0, 0];
  colorAt(t, rgb);
  const [r, g, b] = rgb.map((v) => Math.round(v * 255));
  return `rgb(${r}, ${g}, ${b})`;
}

/** A CSS linear-gradient (left to right) of the used range. */
export function cssGradient(steps = 8): string {
  const stops: string[] = [];
  for (let i = 0; i <= steps; i++) {
    const t = i / steps;
    stops.push(`${cssColorAt(t)} ${(t * 100).toFixed(1)}%`);
  }
  return `linear-gradient(to right, ${stops.join(', ')})`;
}
