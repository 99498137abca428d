// Shared by the widget's browser tests: where the built <rototrans-solver>
// comes from.

import { execFileSync } from 'node:child_process';
import { cpSync, existsSync } from 'node:fs';
import path from 'node:path';
import { DIST, ROOT } from './harness.mjs';

/**
 * Puts the built widget at `target`: a copy of dist/widget/ when it has been
 * built, else a fresh build of vite.widget.config.ts straight into `target`
 * (so a test needs nothing but web/pkg/, and parallel test files never
 * write the same directory).
 */
export function placeWidget(target) {
  const built = path.join(DIST, 'widget');
  if (existsSync(path.join(built, 'rototrans-solver.js'))) {
    cpSync(built, target, { recursive: true });
    return;
  }
  execFileSync(path.join(ROOT, 'node_modules', '.bin', 'vite'), ['build', '-c', 'vite.widget.config.ts', '--outDir', target, '--logLevel', 'warn'], {
    cwd: ROOT,
    stdio: ['ignore', 'inherit', 'inherit'],
  });
}
