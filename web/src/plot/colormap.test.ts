import { describe, expect, it } from 'vitest';
import { colorAt, cssGradient, EXCLUDED_RGB } from './colormap';

/** Relative luminance (WCAG) of an sRGB colour in 0..1. */
function luminance(rgb: number[]): number {
  const lin = rgb.map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
  return 0.2126 * lin[0]! + 0.7152 * lin[1]! + 0.0722 * lin[2]!;
}

describe('colorAt (viridis)', () => {
  it('rises in lightness from 0 to 1, so magnitude reads without hue', () => {
    let last = -1;
    for (let i = 0; i <= 64; i++) {
      const rgb = [0, 0, 0];
      colorAt(i / 64, rgb);
      const y = luminance(rgb);
      expect(y).toBeGreaterThan(last);
      last = y;
    }
  });
  it('ends on viridis yellow, clamps outside [0, 1], and treats NaN as 0', () => {
    const top = [0, 0, 0];
    colorAt(1, top);
    expect(top.map((v) => Math.round(v * 255))).toEqual([253, 231, 37]);
    const over = [0, 0, 0];
    colorAt(7, over);
    expect(over).toEqual(top);
    const low = [0, 0, 0];
    const nan = [0, 0, 0];
    colorAt(-1, low);
    colorAt(NaN, nan);
    expect(nan).toEqual(low);
  });
  it('writes at an offset into a Float32Array', () => {
    const out = new Float32Array(6);
    colorAt(1, out, 3);
    expect(out[0]).toBe(0);
    expect(out[3]).toBeCloseTo(253 / 255, 6);
  });
  it('has a grey for excluded pairs and a CSS gradient for the legend', () => {
    expect(new Set(EXCLUDED_RGB).size).toBe(1);
    expect(cssGradient()).toMatch(/^linear-gradient\(to right, rgb\(\d+, \d+, \d+\) 0\.0%, .* rgb\(253, 231, 37\) 100\.0%\)$/);
  });
});
