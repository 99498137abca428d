/**
 * The golden cases, shared with the Rust tests: every folder of
 * tests/golden/ holds `input.csv`, `cases.json` (the option sets) and one
 * `expected-<name>.json` per case, written by the Rust core. The library,
 * through WebAssembly, must give the same document, so the two sides can
 * never drift apart.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { init, parse, solve, toSolutionDocument, type ScaleRule, type SolveOptions } from './index.js';
import { ROOT } from './test-data.js';

const GOLDEN = process.env['ROTOTRANS_GOLDEN_DIR'] ?? `${ROOT}tests/golden`;

/**
 * Relative tolerance. The same code runs native and as wasm: measured on the
 * Baden-Württemberg cases every number is bit-identical except the angles
 * (`asin`/`atan2` of two libms), which differ by 1-2 ulp.
 */
const TOLERANCE = 1e-12;

interface GoldenCase {
  name: string;
  options: SolveOptions;
  exclude: string[];
}

type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

function folders(): string[] {
  if (!existsSync(GOLDEN)) return [];
  return readdirSync(GOLDEN, { withFileTypes: true })
    .filter((entry) => entry.isDirectory() && existsSync(`${GOLDEN}/${entry.name}/cases.json`))
    .map((entry) => entry.name)
    .sort();
}

/** The option sets of cases.json: an array of cases, `{cases: [...]}`, or `{name: options}`. */
function cases(folder: string): GoldenCase[] {
  const doc = JSON.parse(readFileSync(`${GOLDEN}/${folder}/cases.json`, 'utf8')) as Json;
  const list: Array<[string | undefined, Json]> = Array.isArray(doc)
    ? doc.map((entry) => [undefined, entry])
    : isObject(doc) && Array.isArray(doc['cases'])
      ? doc['cases'].map((entry) => [undefined, entry])
      : isObject(doc)
        ? Object.entries(doc)
        : [];
  return list.map(([key, entry]) => normalise(key, isObject(entry) ? entry : {}));
}

function normalise(key: string | undefined, entry: { [key: string]: Json }): GoldenCase {
  const args = Array.isArray(entry['args']) ? entry['args'].map(String) : [];
  const flag = (name: string): Json | undefined => {
    const i = args.indexOf(name);
    return i >= 0 ? (args[i + 1] ?? null) : undefined;
  };
  const source = isObject(entry['options']) ? entry['options'] : entry;
  const name = String(entry['name'] ?? key ?? 'unnamed');
  const options: SolveOptions = {};
  const k = source['k'] ?? flag('--k');
  if (k !== undefined && k !== null) options.k = k === 'inf' || k === 'Infinity' ? Infinity : Number(k);
  const scale = source['scale'] ?? source['scale_rule'] ?? flag('--scale');
  if (typeof scale === 'string') {
    const [rule, value] = scale.split('=');
    options.scale = rule as ScaleRule;
    if (value !== undefined) options.fixedScale = Number(value);
  }
  const fixed = source['fixedScale'] ?? source['fixed_scale'];
  if (typeof fixed === 'number') options.fixedScale = fixed;
  const exclude = source['exclude'] ?? flag('--exclude');
  const ids = Array.isArray(exclude) ? exclude.map(String) : typeof exclude === 'string' ? exclude.split(',') : [];
  return { name, options, exclude: ids };
}

function isObject(value: Json | undefined): value is { [key: string]: Json } {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** Every difference between `actual` and `expected`, by path; numbers within TOLERANCE. */
function differences(actual: unknown, expected: Json, path: string, out: string[]): string[] {
  if (typeof expected === 'number') {
    const ok = typeof actual === 'number' && Math.abs(actual - expected) <= TOLERANCE * Math.max(Math.abs(expected), 1e-300);
    if (!ok && !(actual === expected)) out.push(`${path}: ${String(actual)} ≠ ${expected}`);
  } else if (Array.isArray(expected)) {
    if (!Array.isArray(actual) || actual.length !== expected.length) out.push(`${path}: length ${String((actual as unknown[])?.length)} ≠ ${expected.length}`);
    else expected.forEach((item, i) => differences(actual[i], item, `${path}[${i}]`, out));
  } else if (isObject(expected)) {
    if (typeof actual !== 'object' || actual === null) out.push(`${path}: missing`);
    else for (const [key, value] of Object.entries(expected)) differences((actual as Record<string, unknown>)[key], value, `${path}.${key}`, out);
  } else if (actual !== expected) {
    out.push(`${path}: ${JSON.stringify(actual)} ≠ ${JSON.stringify(expected)}`);
  }
  return out;
}

const found = folders();

describe('golden cases: the library gives the Rust core\'s documents', () => {
  beforeAll(() => init());

  if (found.length === 0) it.todo(`golden cases: none in ${GOLDEN} yet`);

  for (const folder of found) {
    for (const golden of cases(folder)) {
      it(`${folder} / ${golden.name}`, () => {
        const text = readFileSync(`${GOLDEN}/${folder}/input.csv`, 'utf8');
        const expected = JSON.parse(readFileSync(`${GOLDEN}/${folder}/expected-${golden.name}.json`, 'utf8')) as Json;
        expect(isObject(expected) && expected['schema']).toBe('rototrans.solution/1');
        const doc = toSolutionDocument(solve(parse(text, { exclude: golden.exclude }), golden.options));
        expect(differences(doc, expected, '', [])).toEqual([]);
        if (isObject(expected)) {
          // No key of the document is missing from the golden file, nor the other way round.
          expect(Object.keys(doc).filter((key) => !(key in expected) && key !== 'pairs')).toEqual([]);
        }
      });
    }
  }
});
