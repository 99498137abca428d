/**
 * The messages between {@link SolverClient} (main thread) and the solver
 * worker. Every request carries an `id`; the worker answers with exactly one
 * `result`, `error` or `superseded` message for that id, possibly preceded
 * by `progress` messages.
 *
 * Geometry caching: the worker keeps the last point set it parsed or was
 * sent (its "geometry", numbered `geometry`), so a solve of the same points
 * with new weights or exclusions sends only `weights` and `used`.
 */

import type { PointPairs, SolveOptions, Transform } from '../lib/types';

/** What a request asks the worker to do. */
export type RequestType = 'parse' | 'parseTables' | 'solve' | 'apply';

/** The phases a progress message can report. */
export type Phase = 'loading' | 'parsing' | 'solving' | 'applying';

/** Point pairs as sent for a solve: in full, or by reference to the cached geometry. */
export type PairsPayload =
  | { kind: 'full'; pairs: PointPairs }
  | { kind: 'cached'; geometry: number; weights: Float64Array; used: Uint8Array };

/** A request, main thread → worker. */
export type Request =
  | { id: number; type: 'parse'; text: string }
  | { id: number; type: 'parseTables'; source: string; target: string }
  | { id: number; type: 'solve'; pairs: PairsPayload; options: SolveOptions }
  | {
      id: number;
      type: 'apply';
      transform: Transform & { inverse?: Transform };
      points: Float64Array;
      inverse: boolean;
    };

/** An error as it crosses the thread boundary: the library's fields, flattened. */
export interface SerializedError {
  name: string;
  message: string;
  line?: number;
  column?: number;
  table?: string;
  /** Any other own enumerable fields of the original error (row, field, …). */
  extra?: Record<string, unknown>;
}

/** A reply, worker → main thread. */
export type Reply =
  | { id: number; type: 'progress'; phase: Phase; done: number; total: number }
  | { id: number; type: 'result'; value: unknown; geometry?: number }
  | { id: number; type: 'error'; error: SerializedError }
  | { id: number; type: 'superseded' };

/**
 * The buffers of all typed arrays reachable in `value` (depth-first, plain
 * objects and arrays only), each once, for a zero-copy `postMessage`.
 * Arrays that are views on part of a larger buffer (or on wasm memory) are
 * left out: they are copied by the structured clone, as they must be.
 */
export function transferables(value: unknown, out: ArrayBuffer[] = [], seen = new Set<unknown>()): ArrayBuffer[] {
  if (value === null || typeof value !== 'object' || seen.has(value)) return out;
  seen.add(value);
  if (ArrayBuffer.isView(value)) {
    const buffer = value.buffer;
    if (
      buffer instanceof ArrayBuffer &&
      value.byteOffset === 0 &&
      value.byteLength === buffer.byteLength &&
      !out.includes(buffer)
    ) {
      out.push(buffer);
    }
    return out;
  }
  for (const item of Array.isArray(value) ? value : Object.values(value)) transferables(item, out, seen);
  return out;
}
