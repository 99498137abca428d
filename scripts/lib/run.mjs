// Running child processes from the build scripts: stream their output,
// time them, and turn a failure into an Error that names the command.
// Node built-ins only: the bootstrap uses this before node_modules exists.

import { spawn, spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

/** The repository root (this file is scripts/lib/run.mjs). */
export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

/** A command line as one printable string. */
export function show(command, args) {
  return [command, ...args].map((a) => (/\s/.test(a) ? JSON.stringify(a) : a)).join(' ');
}

/**
 * Runs a command with inherited stdio (its output goes straight to ours),
 * in the repository root unless `cwd` says otherwise. Resolves on exit 0,
 * rejects with the command and exit code otherwise.
 */
export function run(command, args = [], { cwd = ROOT, env = process.env } = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { cwd, env, stdio: 'inherit' });
    child.on('error', (error) => reject(new Error(`${show(command, args)}: ${error.message}`)));
    child.on('exit', (code, signal) => {
      if (code === 0) resolve();
      else reject(new Error(`${show(command, args)} failed (${signal ?? `exit code ${code}`})`));
    });
  });
}

/**
 * Runs a short command and returns its trimmed stdout, or null if it cannot
 * be started or exits non-zero. For probes such as `wasm-pack --version`.
 */
export function capture(command, args = [], { cwd = ROOT, env = process.env } = {}) {
  const result = spawnSync(command, args, { cwd, env, encoding: 'utf8' });
  if (result.error || result.status !== 0) return null;
  return result.stdout.trim();
}

/** Seconds since `start` (a `performance.now()` value), as "12.3 s". */
export function seconds(start) {
  return `${((performance.now() - start) / 1000).toFixed(1)} s`;
}
