/**
 * Reading point pairs and points from text, with the Rust core's parser
 * (the same one the command line uses): comma, semicolon, tab or space
 * separated, optional header naming the columns, `#` comments, quoted
 * fields, decimal commas. Errors are {@link ParseError}s naming the line,
 * the column and (for two tables) the table.
 */

import { fromRaw, ParseError, type TableName } from './errors.js';
import { binding, idSeparator, type RawBinding } from './raw.js';
import type { ParsedPoints, PointPairs } from './types.js';

/** Options of {@link parse}. */
export interface ParseOptions {
  /**
   * Ids of pairs to leave out of the fit (`used = 0`): they still get
   * check residuals. An id that no pair has is a {@link ParseError}.
   */
  exclude?: Iterable<string>;
}

type RawPairs = ReturnType<RawBinding['parse_pairs']>;

/**
 * Point pairs from one table: `[id,] x, y, z, X, Y, Z[, weight]` per row,
 * or columns named in a header. All pairs are used unless excluded.
 *
 * @throws {ParseError} naming the line and column of the first problem.
 * @throws {NotInitializedError} before {@link init} has finished.
 */
export function parse(text: string, options: ParseOptions = {}): PointPairs {
  const raw = binding('parse');
  const pairs = pointPairs(call(() => raw.parse_pairs(checkText(text, 'text'))));
  if (options.exclude !== undefined) exclude(pairs, options.exclude);
  return pairs;
}

/**
 * Point pairs from two tables, `id, x, y, z[, weight]` each (source, then
 * target), matched by id in the order of the source table. Ids in one table
 * only are listed in `unmatched`.
 *
 * @throws {ParseError} with `table` set to the table at fault.
 * @throws {NotInitializedError} before {@link init} has finished.
 */
export function parseTables(sourceText: string, targetText: string): PointPairs {
  const raw = binding('parseTables');
  const source = checkText(sourceText, 'sourceText');
  const target = checkText(targetText, 'targetText');
  return pointPairs(call(() => raw.parse_two_tables(source, target)));
}

/**
 * Points to transform: `[id,] x, y, z` per row, or columns named in a
 * header. Repeated ids are allowed.
 *
 * @throws {ParseError} naming the line and column of the first problem.
 * @throws {NotInitializedError} before {@link init} has finished.
 */
export function parsePoints(text: string): ParsedPoints {
  const raw = binding('parsePoints');
  const output = call(() => raw.parse_points(checkText(text, 'text')));
  try {
    const count = output.count();
    return { count, ids: splitIds(output.ids(), count), points: output.take_points(), lines: output.take_lines() };
  } finally {
    output.free();
  }
}

function call<T>(run: () => T): T {
  try {
    return run();
  } catch (thrown) {
    throw fromRaw(thrown, 'parse');
  }
}

function checkText(text: unknown, name: string): string {
  if (typeof text !== 'string') throw new ParseError(`${name}: expected a string, got ${typeof text}`, 0, 0, null);
  return text;
}

function pointPairs(output: RawPairs): PointPairs {
  try {
    const count = output.count();
    return {
      count,
      ids: splitIds(output.ids(), count),
      source: output.take_source(),
      target: output.take_target(),
      weights: output.take_weights(),
      used: new Uint8Array(count).fill(1),
      hasWeights: output.has_weights(),
      unmatched: JSON.parse(output.unmatched()) as Array<{ id: string; table: TableName; line: number }>,
      lines: output.take_lines(),
    };
  } finally {
    output.free();
  }
}

function splitIds(joined: string, count: number): string[] {
  return count === 0 ? [] : joined.split(idSeparator());
}

function exclude(pairs: PointPairs, ids: Iterable<string>): void {
  const index = new Map<string, number>();
  pairs.ids.forEach((id, i) => index.set(id, i));
  const unknown: string[] = [];
  for (const id of ids) {
    const i = index.get(id);
    if (i === undefined) unknown.push(`"${id}"`);
    else pairs.used[i] = 0;
  }
  if (unknown.length > 0) {
    throw new ParseError(`exclude: unknown ${unknown.length === 1 ? 'id' : 'ids'} ${unknown.join(', ')}`, 0, 0, null);
  }
}
