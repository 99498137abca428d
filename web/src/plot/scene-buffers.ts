/**
 * Float32 GPU buffers from float64 pair data, reduced to the centroid.
 *
 * Geocentric coordinates are ~6.4e6 m; float32 keeps 24 bits, a step of
 * ~0.5 m there, so markers would jitter and millimetre vectors vanish.
 * The centroid of the target points is subtracted in float64 first, and
 * only the small reduced numbers are rounded to float32.
 *
 * Layout: pairs are stored in a shuffled order of slots (`order[slot]` is
 * the pair, `slotOf[pair]` its slot), so that the first m slots are a fair
 * sample of the data and a moving view can draw just those. Slot j owns
 * marker vertices 2j (transformed source point) and 2j + 1 (target point,
 * on the vector tip, see `fillVectorPositions`) and vector vertices 2j
 * (start) and 2j + 1 (end).
 */

import { colorAt, EXCLUDED_RGB } from './colormap';
import { twoDigits } from './nice';
import type { PlotData } from './types';

/** Marker flag bits, as floats for the shader: kind + 2·excluded. */
export const MARKER_TARGET = 1;
/** Flag added to excluded pairs' markers. */
export const MARKER_EXCLUDED = 2;

/** Everything the GPU and the picking need, derived once per setData. */
export interface SceneBuffers {
  /** The float64 centroid that was subtracted (metres). */
  centroid: [number, number, number];
  /** Unit vector for "up" on screen: the local vertical for geocentric data, else +z. */
  up: [number, number, number];
  /** Largest side of the bounding box of all points (metres, > 0). */
  extent: number;
  /** Centre of the bounding box, reduced (metres). */
  center: [number, number, number];
  /** The pair drawn in each slot (a fixed shuffle of 0..count−1). */
  order: Uint32Array;
  /** The slot of each pair: order[slotOf[i]] = i. */
  slotOf: Uint32Array;
  /** |e| per pair. */
  norms: Float64Array;
  /** Largest |e| over used pairs (over all pairs when none is used). */
  maxNorm: number;
  markerPositions: Float32Array;
  markerColors: Float32Array;
  markerFlags: Float32Array;
  vectorPositions: Float32Array;
  vectorColors: Float32Array;
  /** Per vector vertex: −1 solid, else 0 at the start and 1 at the end (dashed). */
  vectorAlong: Float32Array;
}

/** Distance from the earth's centre beyond which data is taken as geocentric. */
const GEOCENTRIC_RADIUS = 5e6;

/** Builds all buffers; vectors are drawn × exaggeration. Data must be validated. */
export function buildSceneBuffers(data: PlotData, exaggeration: number): SceneBuffers {
  const n = data.count;
  const centroid = centroidOf(data.target, n);
  const norms = new Float64Array(n);
  let maxUsed = 0;
  let maxAll = 0;
  for (let i = 0; i < n; i++) {
    const e = data.misclosure;
    const norm = Math.hypot(e[3 * i]!, e[3 * i + 1]!, e[3 * i + 2]!);
    norms[i] = norm;
    if (norm > maxAll) maxAll = norm;
    if (data.used[i] && norm > maxUsed) maxUsed = norm;
  }
  const maxNorm = maxUsed > 0 ? maxUsed : maxAll;

  const { order, slotOf } = shuffledSlots(n);
  const markerPositions = new Float32Array(6 * n);
  const markerColors = new Float32Array(6 * n);
  const markerFlags = new Float32Array(2 * n);
  const vectorColors = new Float32Array(6 * n);
  const vectorAlong = new Float32Array(2 * n);
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  const rgb = [0, 0, 0];
  for (let j = 0; j < n; j++) {
    const i = order[j]!;
    const used = data.used[i] === 1;
    if (used) colorAt(maxNorm > 0 ? norms[i]! / maxNorm : 0, rgb);
    else rgb.splice(0, 3, ...EXCLUDED_RGB);
    for (let c = 0; c < 3; c++) {
      const p = data.predicted[3 * i + c]! - centroid[c]!;
      const t = data.target[3 * i + c]! - centroid[c]!;
      lo[c] = Math.min(lo[c]!, p, t);
      hi[c] = Math.max(hi[c]!, p, t);
      // Both markers and both vector ends of a slot share the colour.
      for (let k = 0; k < 2; k++) {
        markerColors[6 * j + 3 * k + c] = rgb[c]!;
        vectorColors[6 * j + 3 * k + c] = rgb[c]!;
      }
    }
    const excluded = used ? 0 : MARKER_EXCLUDED;
    markerFlags[2 * j] = excluded;
    markerFlags[2 * j + 1] = MARKER_TARGET + excluded;
    vectorAlong[2 * j] = used ? -1 : 0;
    vectorAlong[2 * j + 1] = used ? -1 : 1;
  }
  const sides = [0, 1, 2].map((c) => (n > 0 ? hi[c]! - lo[c]! : 0));
  const side = Math.max(...sides);
  const extent = side > 0 ? side : maxNorm > 0 ? maxNorm : 1;
  const center: [number, number, number] =
    n > 0 ? [0, 1, 2].map((c) => (lo[c]! + hi[c]!) / 2) as [number, number, number] : [0, 0, 0];

  const buffers: SceneBuffers = {
    centroid,
    up: upOf(centroid),
    extent,
    center,
    order,
    slotOf,
    norms,
    maxNorm,
    markerPositions,
    markerColors,
    markerFlags,
    vectorPositions: new Float32Array(6 * n),
    vectorColors,
    vectorAlong,
  };
  fillVectorPositions(data, buffers, exaggeration);
  return buffers;
}

/**
 * Vector of pair i: from its transformed source point along e × exaggeration,
 * so with ×1 it ends on the target point. The target marker sits on the
 * tip: at the plot's scale the true target lies under the source marker,
 * and on the tip it shows which way the vector points. Computed in float64.
 */
export function fillVectorPositions(
  data: PlotData,
  buffers: SceneBuffers,
  exaggeration: number,
): void {
  const { centroid, vectorPositions, markerPositions, order } = buffers;
  for (let j = 0; j < data.count; j++) {
    const i = order[j]!;
    for (let c = 0; c < 3; c++) {
      const start = data.predicted[3 * i + c]! - centroid[c]!;
      const tip = start + exaggeration * data.misclosure[3 * i + c]!;
      vectorPositions[6 * j + c] = start;
      vectorPositions[6 * j + 3 + c] = tip;
      markerPositions[6 * j + c] = start;
      markerPositions[6 * j + 3 + c] = tip;
    }
  }
}

/** Largest residual ≈ `fraction` of the extent, rounded to two digits; 1 with no residual. */
export function autoExaggeration(extent: number, maxNorm: number, fraction = 0.15): number {
  if (!(maxNorm > 0) || !(extent > 0)) return 1;
  return twoDigits((fraction * extent) / maxNorm);
}

function centroidOf(points: Float64Array, n: number): [number, number, number] {
  if (n === 0) return [0, 0, 0];
  // Two passes: a rough mean, then the mean of the small differences,
  // so that the sum of 1e5 values of 6.4e6 m keeps its millimetres.
  const rough = [points[0]!, points[1]!, points[2]!];
  let sx = 0;
  let sy = 0;
  let sz = 0;
  for (let i = 0; i < n; i++) {
    sx += points[3 * i]! - rough[0]!;
    sy += points[3 * i + 1]! - rough[1]!;
    sz += points[3 * i + 2]! - rough[2]!;
  }
  return [rough[0]! + sx / n, rough[1]! + sy / n, rough[2]! + sz / n];
}

function upOf(centroid: [number, number, number]): [number, number, number] {
  const r = Math.hypot(...centroid);
  if (r < GEOCENTRIC_RADIUS) return [0, 0, 1];
  return centroid.map((v) => v / r) as [number, number, number];
}

/**
 * A Fisher–Yates shuffle of 0..n−1 from a fixed-seed xorshift generator:
 * the same data always gets the same order.
 */
function shuffledSlots(n: number): { order: Uint32Array; slotOf: Uint32Array } {
  const order = new Uint32Array(n);
  for (let i = 0; i < n; i++) order[i] = i;
  let state = 0x9e3779b9;
  for (let i = n - 1; i > 0; i--) {
    state ^= state << 13;
    state ^= state >>> 17;
    state ^= state << 5;
    const j = (state >>> 0) % (i + 1);
    const swap = order[i]!;
    order[i] = order[j]!;
    order[j] = swap;
  }
  const slotOf = new Uint32Array(n);
  for (let j = 0; j < n; j++) slotOf[order[j]!] = j;
  return { order, slotOf };
}
