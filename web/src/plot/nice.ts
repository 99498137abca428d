/**
 * Round numbers for people: the scale-bar length, the auto exaggeration,
 * and lengths written with a unit that keeps them short.
 */

/** The largest 1, 2 or 5 × 10ⁿ not above x (x > 0, finite). */
export function niceFloor(x: number): number {
  const exponent = Math.floor(Math.log10(x));
  const base = 10 ** exponent;
  const m = x / base;
  // A tiny tolerance so that 5.0000000001 · 10ⁿ from rounding stays 5.
  const step = m >= 5 - 1e-9 ? 5 : m >= 2 - 1e-9 ? 2 : 1;
  return step * base;
}

/** x rounded to two significant digits (x > 0, finite). */
export function twoDigits(x: number): number {
  const exponent = Math.floor(Math.log10(x)) - 1;
  const base = 10 ** exponent;
  // Round on the integer mantissa to avoid 1.2000000000000002.
  const mantissa = Math.round(x / base);
  return exponent >= 0 ? mantissa * base : mantissa / 10 ** -exponent;
}

/** A length in metres with a unit chosen so the number stays short: km, m, mm or µm. */
export function formatLength(metres: number, digits = 3): string {
  const a = Math.abs(metres);
  if (!Number.isFinite(metres)) return String(metres);
  if (a === 0) return '0 m';
  if (a >= 1000) return `${trim(metres / 1000, digits)} km`;
  if (a >= 1) return `${trim(metres, digits)} m`;
  if (a >= 1e-3) return `${trim(metres * 1000, digits)} mm`;
  return `${trim(metres * 1e6, digits)} µm`;
}

/** A factor such as 25000 written with thin grouping: "25 000". */
export function formatFactor(x: number): string {
  if (x >= 1e9 || x < 1e-3) return x.toExponential(1);
  const rounded = x >= 100 ? Math.round(x) : Number(x.toPrecision(3));
  const [whole = '', frac] = String(rounded).split('.');
  const grouped = whole.replace(/\B(?=(\d{3})+(?!\d))/g, '\u2009');
  return frac === undefined ? grouped : `${grouped}.${frac}`;
}

/** Signed number with up to `digits` significant digits, no trailing zeros. */
function trim(x: number, digits: number): string {
  const s = Number(x.toPrecision(digits));
  return String(s).replace('-', '\u2212');
}
