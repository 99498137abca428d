// `npm run build`: bootstrap, the WebAssembly package (web/pkg/), then the
// app with Vite (dist/), the embeddable <rototrans-solver> (dist/widget/)
// and the npm package of the library (dist/package/).

import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { bootstrap } from './bootstrap.mjs';
import { buildPackage } from './build-package.mjs';
import { buildWasm } from './build-wasm.mjs';
import { run } from './lib/run.mjs';

/** The Vite builds, in order: the app empties dist/, so it goes first. */
export const VITE_BUILDS = [
  ['vite build (app)', ['build']],
  ['vite build (widget)', ['build', '-c', 'vite.widget.config.ts']],
];

/** Builds web/pkg/ and dist/; expects nothing but a bootstrapped machine. */
export async function build() {
  await bootstrap();
  console.log('\n━━ wasm-pack ━━');
  await buildWasm();
  for (const [name, args] of VITE_BUILDS) {
    console.log(`\n━━ ${name} ━━`);
    await run('vite', args);
  }
  console.log('\n━━ npm package ━━');
  await buildPackage();
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  build().catch((error) => {
    console.error(error instanceof Error ? error.message : error);
    process.exit(1);
  });
}
