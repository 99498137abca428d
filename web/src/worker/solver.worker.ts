/**
 * The solver worker: loads the wasm through the library's `init()` and
 * answers {@link Request}s one at a time, so that parsing and solving a
 * million pairs never blocks the page.
 *
 * Requests queue up; before each one starts, the worker skips it if a newer
 * request of the same kind has arrived meanwhile (its answer would be
 * discarded anyway). Results go back with their typed arrays transferred.
 * The worker keeps the last point set it saw (its geometry) so that a
 * re-solve with new weights or exclusions costs no copy of the coordinates.
 */

import { apply, init, parse, parseTables, solve } from '../lib/index';
import type { PointPairs, Solution } from '../lib/types';
import { serializeError, STALE_GEOMETRY } from './errors';
import { transferables, type Phase, type Reply, type Request } from './protocol';
import { channelOf } from './channel';

interface Scope {
  postMessage(message: Reply, transfer?: Transferable[]): void;
  addEventListener(type: 'message', listener: (event: MessageEvent<Request>) => void): void;
}
const scope = self as unknown as Scope;

let ready: Promise<unknown> | null = null;
/** Point sets the worker holds, by number; the two most recent. */
const geometries = new Map<number, PointPairs>();
const KEEP_GEOMETRIES = 2;
let nextGeometry = 1;
const queue: Request[] = [];
const latest = new Map<string, number>();
let pumping = false;

scope.addEventListener('message', (event) => {
  const request = event.data;
  const channel = channelOf(request.type);
  latest.set(channel, Math.max(latest.get(channel) ?? 0, request.id));
  queue.push(request);
  if (!pumping) {
    pumping = true;
    setTimeout(pump, 0);
  }
});

/** Runs queued requests one by one, yielding between them so new messages arrive. */
async function pump(): Promise<void> {
  const request = queue.shift();
  if (request === undefined) {
    pumping = false;
    return;
  }
  if (request.id < (latest.get(channelOf(request.type)) ?? 0)) {
    scope.postMessage({ id: request.id, type: 'superseded' });
  } else {
    await run(request);
  }
  setTimeout(pump, 0);
}

async function run(request: Request): Promise<void> {
  const progress = (phase: Phase, done: number, total: number): void =>
    scope.postMessage({ id: request.id, type: 'progress', phase, done, total });
  try {
    if (ready === null) {
      progress('loading', 0, 1);
      ready = init();
    }
    await ready;
    switch (request.type) {
      case 'parse': {
        progress('parsing', 0, request.text.length);
        const pairs = await parse(request.text);
        progress('parsing', request.text.length, request.text.length);
        reply(request.id, pairs, keep(pairs));
        break;
      }
      case 'parseTables': {
        const total = request.source.length + request.target.length;
        progress('parsing', 0, total);
        const pairs = await parseTables(request.source, request.target);
        progress('parsing', total, total);
        reply(request.id, pairs, keep(pairs));
        break;
      }
      case 'solve': {
        const payload = request.pairs;
        let pairs: PointPairs;
        let geometry: number;
        if (payload.kind === 'full') {
          pairs = payload.pairs;
          geometry = hold(pairs);
        } else {
          const held = geometries.get(payload.geometry);
          if (held === undefined) {
            const error = new Error('the solver worker no longer holds these points; send them again');
            error.name = STALE_GEOMETRY;
            throw error;
          }
          geometry = payload.geometry;
          pairs = { ...held, weights: payload.weights, used: payload.used };
        }
        progress('solving', 0, pairs.count);
        const solution = (await solve(pairs, request.options)) as Solution;
        progress('solving', pairs.count, pairs.count);
        // The client has the ids already: do not clone a million strings back.
        const residuals = { ...solution.residuals, ids: [] as string[] };
        reply(request.id, { ...solution, residuals: own(residuals) }, geometry);
        break;
      }
      case 'apply': {
        progress('applying', 0, request.points.length / 3);
        const { transform, points, inverse } = request;
        const out = await apply(transform as unknown as Solution, points, { inverse });
        reply(request.id, out);
        break;
      }
    }
  } catch (error) {
    scope.postMessage({ id: request.id, type: 'error', error: serializeError(error) });
  }
}

/** Caches a copy of freshly parsed geometry; the original goes to the page. */
function keep(pairs: PointPairs): number {
  // Weights and `used` come with every solve; the originals are transferred away.
  return hold({
    ...pairs,
    ids: pairs.ids.slice(),
    source: pairs.source.slice(),
    target: pairs.target.slice(),
    weights: new Float64Array(0),
    used: new Uint8Array(0),
  });
}

/** Holds a point set under a new number, forgetting the oldest beyond {@link KEEP_GEOMETRIES}. */
function hold(pairs: PointPairs): number {
  const id = nextGeometry++;
  geometries.set(id, pairs);
  for (const old of geometries.keys()) {
    if (geometries.size <= KEEP_GEOMETRIES) break;
    geometries.delete(old);
  }
  return id;
}

function reply(id: number, value: unknown, geometryId?: number): void {
  const message: Reply = geometryId === undefined ? { id, type: 'result', value } : { id, type: 'result', value, geometry: geometryId };
  scope.postMessage(message, transferables(value));
}

/** Copies typed arrays that are views on wasm memory, so they can be transferred. */
function own<T extends object>(value: T): T {
  const out: Record<string, unknown> = { ...(value as Record<string, unknown>) };
  for (const [key, item] of Object.entries(out)) {
    if (ArrayBuffer.isView(item) && !(item instanceof DataView)) {
      const view = item as unknown as { buffer: ArrayBufferLike; byteOffset: number; byteLength: number; slice(): unknown };
      if (!(view.buffer instanceof ArrayBuffer) || view.byteOffset !== 0 || view.byteLength !== view.buffer.byteLength) {
        out[key] = view.slice();
      }
    }
  }
  return out as T;
}
