/**
 * `SolverClient`: the library's parse and solve, run in a same-origin Web
 * Worker (no blob: it works under `worker-src 'self'`), behind promises.
 *
 * - Typed arrays come back transferred, never copied; the coordinates of a
 *   point set go to the worker once (parsed there, or sent with the first
 *   solve) and later solves of the same arrays send only weights and `used`.
 *   Treat `source` and `target` as immutable: to change coordinates, assign
 *   new arrays.
 * - Errors are the library's classes, rebuilt (`ParseError` keeps `line`,
 *   `column`, `table`).
 * - A newer request of the same kind (parse, solve, apply) supersedes an
 *   older one still pending: the older promise rejects with an error named
 *   `AbortError` (see {@link isSuperseded}) and its result is discarded.
 * - `onProgress` hears the phases: loading, parsing, solving, applying.
 *
 * @example
 * const client = new SolverClient({ onProgress: (p) => console.log(p.phase) });
 * const pairs = await client.parse(text);
 * const solution = await client.solve(pairs, { k: Infinity });
 * client.terminate();
 */

import type { PointPairs, Solution, SolveOptions, Transform } from '../lib/types';
import { channelOf } from './channel';
import { rebuildError, STALE_GEOMETRY, SupersededError } from './errors';
import type { Phase, Reply, Request, RequestType } from './protocol';

/** A progress report from the worker. */
export interface Progress {
  phase: Phase;
  /** Units done (characters while parsing, pairs while solving). */
  done: number;
  total: number;
}

/** Options of a {@link SolverClient}. */
export interface SolverClientOptions {
  /** Called with each progress report of the current requests. */
  onProgress?: (progress: Progress) => void;
  /** Whether a newer request rejects an older pending one of the same kind. Default true. */
  supersede?: boolean;
  /** The worker to talk to; default: a new module worker from `solver.worker.ts`. */
  worker?: Worker;
}

interface Pending {
  type: RequestType;
  resolve: (value: unknown) => void;
  reject: (error: unknown) => void;
  after?: (value: unknown, geometry: number | undefined) => unknown;
}

/** Whether a rejection only says that a newer request took over. */
export function isSuperseded(error: unknown): boolean {
  return error instanceof SupersededError;
}

/** The creator of the default worker: a separate same-origin module file. */
export function createSolverWorker(): Worker {
  return new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module', name: 'rototrans-solver' });
}

/** Parse and solve in a Web Worker. One client, one worker; `terminate()` frees it. */
export class SolverClient {
  /** Called with each progress report. */
  onProgress: ((progress: Progress) => void) | undefined;
  private readonly worker: Worker;
  private readonly supersede: boolean;
  private readonly pending = new Map<number, Pending>();
  private readonly current = new Map<string, number>();
  /** Which arrays the worker holds as its geometry, and under which number. */
  private geometry: { id: number; source: Float64Array; target: Float64Array; ids: string[] } | null = null;
  private nextId = 1;
  private terminated = false;

  constructor(options: SolverClientOptions = {}) {
    this.onProgress = options.onProgress;
    this.supersede = options.supersede ?? true;
    this.worker = options.worker ?? createSolverWorker();
    this.worker.addEventListener('message', (event: MessageEvent<Reply>) => this.receive(event.data));
    this.worker.addEventListener('error', (event: ErrorEvent) => {
      event.preventDefault();
      this.failAll(new Error(`the solver worker failed: ${event.message || 'it could not be loaded'}`));
    });
  }

  /** Parses one table of pairs (`id,x,y,z,X,Y,Z[,weight]`), in the worker. */
  parse(text: string): Promise<PointPairs> {
    return this.request({ id: 0, type: 'parse', text }, [], (value, geometry) => this.adopt(value as PointPairs, geometry));
  }

  /** Parses a source table and a target table and matches them by id, in the worker. */
  parseTables(source: string, target: string): Promise<PointPairs> {
    return this.request({ id: 0, type: 'parseTables', source, target }, [], (value, geometry) =>
      this.adopt(value as PointPairs, geometry),
    );
  }

  /** Solves, in the worker. The pairs stay usable on this side (nothing of theirs is transferred). */
  solve(pairs: PointPairs, options: SolveOptions = {}): Promise<Solution> {
    return this.solveOnce(pairs, options, true).catch((error: unknown) => {
      if (error instanceof Error && error.name === STALE_GEOMETRY) return this.solveOnce(pairs, options, false);
      throw error;
    });
  }

  private solveOnce(pairs: PointPairs, options: SolveOptions, byReference: boolean): Promise<Solution> {
    const g = byReference ? this.geometry : null;
    const cached =
      g !== null && g.source === pairs.source && g.target === pairs.target && g.ids === pairs.ids && pairs.count * 3 === g.source.length;
    const request: Request = cached
      ? {
          id: 0,
          type: 'solve',
          pairs: { kind: 'cached', geometry: g.id, weights: pairs.weights, used: pairs.used },
          options: { ...options },
        }
      : { id: 0, type: 'solve', pairs: { kind: 'full', pairs: plainPairs(pairs) }, options: { ...options } };
    return this.request(request, [], (value, geometry) => {
      const solution = value as Solution;
      solution.residuals.ids = pairs.ids;
      if (!cached && geometry !== undefined) {
        this.geometry = { id: geometry, source: pairs.source, target: pairs.target, ids: pairs.ids };
      }
      return solution;
    });
  }

  /**
   * Applies a solution's transformation (or its inverse) to points
   * (interleaved x,y,z), in the worker. Returns new points; `points` is copied, not taken.
   */
  apply(solution: Transform & { inverse?: Transform }, points: Float64Array, options: { inverse?: boolean } = {}): Promise<Float64Array> {
    const transform: Transform & { inverse?: Transform } = {
      scale: solution.scale,
      quaternion: solution.quaternion,
      rotation: solution.rotation,
      translation: solution.translation,
      ...(solution.inverse ? { inverse: solution.inverse } : {}),
    };
    return this.request({ id: 0, type: 'apply', transform, points, inverse: options.inverse ?? false }, []) as Promise<Float64Array>;
  }

  /** Stops the worker and frees everything it holds; pending promises reject. */
  terminate(): void {
    if (this.terminated) return;
    this.terminated = true;
    this.worker.terminate();
    this.geometry = null;
    this.failAll(new Error('the solver was terminated'));
  }

  /** Whether {@link terminate} has been called. */
  get isTerminated(): boolean {
    return this.terminated;
  }

  private request<T>(
    message: Request,
    transfer: Transferable[],
    after?: (value: unknown, geometry: number | undefined) => unknown,
  ): Promise<T> {
    if (this.terminated) return Promise.reject(new Error('the solver was terminated'));
    const id = this.nextId++;
    message.id = id;
    const channel = channelOf(message.type);
    if (this.supersede) {
      const older = this.current.get(channel);
      const pending = older === undefined ? undefined : this.pending.get(older);
      if (older !== undefined && pending !== undefined) {
        this.pending.delete(older);
        pending.reject(new SupersededError(pending.type));
      }
      this.current.set(channel, id);
    }
    return new Promise<T>((resolve, reject) => {
      const entry: Pending = { type: message.type, resolve: resolve as (value: unknown) => void, reject };
      if (after) entry.after = after;
      this.pending.set(id, entry);
      this.worker.postMessage(message, transfer);
    });
  }

  private receive(reply: Reply): void {
    const pending = this.pending.get(reply.id);
    if (pending === undefined) return; // superseded or terminated: discard
    switch (reply.type) {
      case 'progress':
        this.onProgress?.({ phase: reply.phase, done: reply.done, total: reply.total });
        return;
      case 'result':
        this.pending.delete(reply.id);
        try {
          pending.resolve(pending.after ? pending.after(reply.value, reply.geometry) : reply.value);
        } catch (error) {
          pending.reject(error);
        }
        return;
      case 'error':
        this.pending.delete(reply.id);
        pending.reject(rebuildError(reply.error));
        return;
      case 'superseded':
        this.pending.delete(reply.id);
        pending.reject(new SupersededError(pending.type));
        return;
    }
  }

  private adopt(pairs: PointPairs, geometry: number | undefined): PointPairs {
    if (geometry !== undefined) {
      this.geometry = { id: geometry, source: pairs.source, target: pairs.target, ids: pairs.ids };
    }
    return pairs;
  }

  private failAll(error: Error): void {
    const entries = [...this.pending.values()];
    this.pending.clear();
    for (const entry of entries) entry.reject(error);
  }
}

/** The pairs as plain data (drops anything a caller may have attached). */
function plainPairs(pairs: PointPairs): PointPairs {
  return {
    count: pairs.count,
    ids: pairs.ids,
    source: pairs.source,
    target: pairs.target,
    weights: pairs.weights,
    used: pairs.used,
    hasWeights: pairs.hasWeights,
    unmatched: pairs.unmatched,
  };
}
