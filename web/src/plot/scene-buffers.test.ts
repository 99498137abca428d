import { describe, expect, it } from 'vitest';
import { autoExaggeration, buildSceneBuffers, fillVectorPositions, MARKER_EXCLUDED, MARKER_TARGET } from './scene-buffers';
import type { PlotData } from './types';
import { validatePlotData } from './validate';

/** n pairs on a 10 km patch about a geocentric point, residuals up to `scale` metres. */
function geocentricData(n: number, scale = 0.01): PlotData {
  const origin = [4_157_222.5, 671_437.25, 4_774_876.75];
  const target = new Float64Array(3 * n);
  const predicted = new Float64Array(3 * n);
  const misclosure = new Float64Array(3 * n);
  const used = new Uint8Array(n).fill(1);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) {
      const offset = 10_000 * Math.sin(1.7 * i + 2.3 * c) + 0.123_456 * c;
      const e = scale * Math.cos(0.9 * i + c);
      target[3 * i + c] = origin[c]! + offset;
      misclosure[3 * i + c] = e;
      predicted[3 * i + c] = origin[c]! + offset - e;
    }
  }
  if (n > 2) used[2] = 0;
  return { count: n, ids: Array.from({ length: n }, (_, i) => `P${i}`), target, predicted, misclosure, used };
}

describe('buildSceneBuffers', () => {
  it('reduces geocentric coordinates to the centroid before float32, keeping millimetres', () => {
    const data = geocentricData(1000);
    const b = buildSceneBuffers(data, 1);
    let worst = 0;
    let naive = 0;
    for (let i = 0; i < data.count; i++) {
      const slot = b.slotOf[i]!;
      for (let c = 0; c < 3; c++) {
        const exact = data.predicted[3 * i + c]!;
        const drawn = b.centroid[c]! + b.markerPositions[6 * slot + c]!;
        worst = Math.max(worst, Math.abs(drawn - exact));
        naive = Math.max(naive, Math.abs(Math.fround(exact) - exact));
      }
    }
    // Float32 of the raw coordinate is off by decimetres; reduced, by about a millimetre at 10 km.
    expect(naive).toBeGreaterThan(0.05);
    expect(worst).toBeLessThan(1.5e-3);
  });

  it('computes the centroid of 1e5 geocentric points to well below a micrometre', () => {
    const data = geocentricData(100_000);
    const b = buildSceneBuffers(data, 1);
    for (let c = 0; c < 3; c++) {
      let sum = 0;
      for (let i = 0; i < data.count; i++) sum += data.target[3 * i + c]! - data.target[c]!;
      expect(Math.abs(b.centroid[c]! - (data.target[c]! + sum / data.count))).toBeLessThan(1e-6);
    }
  });

  it('stores pairs in a fixed shuffled slot order whose prefixes sample the whole set', () => {
    const data = geocentricData(10_000);
    const a = buildSceneBuffers(data, 1);
    const b = buildSceneBuffers(data, 1);
    expect(a.order).toEqual(b.order);
    const seen = new Uint8Array(data.count);
    for (let j = 0; j < data.count; j++) {
      seen[a.order[j]!] = 1;
      expect(a.slotOf[a.order[j]!]).toBe(j);
    }
    expect(seen.every((v) => v === 1)).toBe(true);
    // The first 10% of slots: pair indices spread over the whole range, not the first tenth.
    let mean = 0;
    for (let j = 0; j < 1000; j++) mean += a.order[j]! / 1000;
    expect(Math.abs(mean - 5000)).toBeLessThan(300);
  });

  it('draws each vector from the transformed source point to predicted + ×e, with the target marker on the tip', () => {
    const data = geocentricData(50);
    const b = buildSceneBuffers(data, 1);
    fillVectorPositions(data, b, 2000);
    const i = 7;
    const j = b.slotOf[i]!;
    for (let c = 0; c < 3; c++) {
      const start = data.predicted[3 * i + c]! - b.centroid[c]!;
      const e = data.misclosure[3 * i + c]!;
      expect(b.vectorPositions[6 * j + c]).toBeCloseTo(start, 2);
      expect(b.vectorPositions[6 * j + 3 + c]! - b.vectorPositions[6 * j + c]!).toBeCloseTo(2000 * e, 2);
      expect(b.markerPositions[6 * j + 3 + c]).toBe(b.vectorPositions[6 * j + 3 + c]);
    }
  });

  it('flags target and excluded markers, dashes excluded vectors, and greys them', () => {
    const data = geocentricData(5);
    const b = buildSceneBuffers(data, 1);
    const j = b.slotOf[2]!;
    expect(b.markerFlags[2 * j]).toBe(MARKER_EXCLUDED);
    expect(b.markerFlags[2 * j + 1]).toBe(MARKER_TARGET + MARKER_EXCLUDED);
    expect([b.vectorAlong[2 * j], b.vectorAlong[2 * j + 1]]).toEqual([0, 1]);
    const k = b.slotOf[0]!;
    expect(b.markerFlags[2 * k]).toBe(0);
    expect(b.vectorAlong[2 * k]).toBe(-1);
    const grey = Array.from(b.markerColors.subarray(6 * j, 6 * j + 3));
    expect(grey[0]).toBeCloseTo(grey[1]!, 6);
    expect(grey[1]).toBeCloseTo(grey[2]!, 6);
  });

  it('takes the colour scale and the extent from the data, and up from the geocentric direction', () => {
    const data = geocentricData(200);
    const b = buildSceneBuffers(data, 1);
    let max = 0;
    for (let i = 0; i < data.count; i++) {
      if (!data.used[i]) continue;
      max = Math.max(max, Math.hypot(data.misclosure[3 * i]!, data.misclosure[3 * i + 1]!, data.misclosure[3 * i + 2]!));
    }
    expect(b.maxNorm).toBe(max);
    expect(b.extent).toBeGreaterThan(19_000);
    expect(b.extent).toBeLessThan(20_100);
    expect(Math.hypot(...b.up)).toBeCloseTo(1, 12);
    expect(b.up[2]).toBeCloseTo(b.centroid[2] / Math.hypot(...b.centroid), 12);
  });

  it('handles no pairs and a single pair', () => {
    const empty: PlotData = { count: 0, ids: [], target: new Float64Array(), predicted: new Float64Array(), misclosure: new Float64Array(), used: new Uint8Array() };
    const b0 = buildSceneBuffers(empty, 1);
    expect(b0.extent).toBe(1);
    expect(b0.markerPositions.length).toBe(0);
    const b1 = buildSceneBuffers(geocentricData(1, 0), 1);
    expect(b1.extent).toBe(1);
    expect(Array.from(b1.markerPositions)).toEqual([0, 0, 0, 0, 0, 0]);
  });
});

describe('autoExaggeration', () => {
  it('draws the largest residual at ≈ 15% of the extent, rounded to two digits', () => {
    expect(autoExaggeration(1000, 0.01)).toBe(15000);
    expect(autoExaggeration(20_000, 0.0803)).toBe(37000);
    expect(autoExaggeration(1, 1)).toBe(0.15);
    expect(autoExaggeration(1000, 0)).toBe(1);
  });
});

describe('validatePlotData', () => {
  it('names the field, pair, id and axis of a bad number', () => {
    const data = geocentricData(4);
    data.target[3 * 3 + 1] = Infinity;
    expect(() => validatePlotData(data)).toThrow('PlotData.target[10] (pair 3, id "P3", y) is not a finite number: Infinity');
  });
  it('checks every length against count', () => {
    const data = geocentricData(4);
    expect(() => validatePlotData({ ...data, used: new Uint8Array(3) })).toThrow('PlotData.used has 3 entries, count is 4');
    expect(() => validatePlotData({ ...data, predicted: new Float64Array(11) })).toThrow(
      'PlotData.predicted has 11 numbers, expected 3·count = 12',
    );
    expect(() => validatePlotData({ ...data, count: 1.5 })).toThrow('PlotData.count must be a whole number');
    expect(() => validatePlotData(data)).not.toThrow();
  });
});
