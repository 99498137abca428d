/**
 * Screen-space nearest search: which marker lies closest to a pointer.
 *
 * Projects the marker positions with the camera's view-projection matrix
 * and keeps the nearest within a pixel radius (ties go to the one nearer
 * the camera). A linear pass: ~1e5 markers take about a millisecond,
 * and it runs at most once per animation frame.
 */

import type { Matrix4 } from 'three';
import type { PlotData, PlotPick } from './types';

/** Where to look, in CSS pixels on a viewport of width × height. */
export interface PickQuery {
  x: number;
  y: number;
  width: number;
  height: number;
  radiusPx: number;
}

/**
 * Index of the pair whose visible marker is nearest, or −1. `positions`
 * holds two markers per slot (transformed source, then target) and
 * `order[slot]` is the pair in each slot.
 */
export function pickNearest(
  positions: Float32Array,
  order: Uint32Array,
  viewProjection: Matrix4,
  query: PickQuery,
  showPredicted: boolean,
  showTarget: boolean,
): number {
  const m = viewProjection.elements;
  const { x, y, width, height } = query;
  let best = -1;
  let bestD2 = query.radiusPx * query.radiusPx;
  let bestDepth = Infinity;
  const first = showPredicted ? 0 : 1;
  const step = showPredicted && showTarget ? 1 : 2;
  const last = showPredicted || showTarget ? 2 * order.length : 0;
  for (let v = first; v < last; v += step) {
    const px = positions[3 * v]!;
    const py = positions[3 * v + 1]!;
    const pz = positions[3 * v + 2]!;
    const w = m[3]! * px + m[7]! * py + m[11]! * pz + m[15]!;
    const nx = (m[0]! * px + m[4]! * py + m[8]! * pz + m[12]!) / w;
    const ny = (m[1]! * px + m[5]! * py + m[9]! * pz + m[13]!) / w;
    const nz = (m[2]! * px + m[6]! * py + m[10]! * pz + m[14]!) / w;
    if (nz < -1 || nz > 1) continue;
    const dx = ((nx + 1) / 2) * width - x;
    const dy = ((1 - ny) / 2) * height - y;
    const d2 = dx * dx + dy * dy;
    if (d2 < bestD2 || (d2 === bestD2 && nz < bestDepth)) {
      best = v;
      bestD2 = d2;
      bestDepth = nz;
    }
  }
  return best < 0 ? -1 : order[best >> 1]!;
}

/** The event detail for pair `index` (null for −1 or out of range). */
export function pickDetail(data: PlotData, norms: Float64Array, index: number): PlotPick | null {
  if (index < 0 || index >= data.count) return null;
  const e = data.misclosure;
  return {
    index,
    id: data.ids[index] ?? '',
    residual: [e[3 * index]!, e[3 * index + 1]!, e[3 * index + 2]!],
    norm: norms[index]!,
  };
}
