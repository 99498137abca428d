// Builds the WebAssembly package: web/wasm compiled by wasm-pack (release,
// wasm-opt from the binaryen npm package) into web/pkg/rototrans_wasm*.
// The TypeScript library imports ../../pkg/rototrans_wasm.js.
//
//     node scripts/build-wasm.mjs     (npm run build:wasm; bootstraps first)

import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { bootstrap } from './bootstrap.mjs';
import { run } from './lib/run.mjs';

/** The wasm-pack command line (tools must already be on PATH). */
export const WASM_PACK_ARGS = [
  'build',
  'web/wasm',
  '--target',
  'web',
  '--release',
  // Use the wasm-bindgen and wasm-opt on PATH; never download tools.
  '--mode',
  'no-install',
  '--out-dir',
  '../pkg',
  '--out-name',
  'rototrans_wasm',
];

/** Runs wasm-pack; expects bootstrap() to have put the tools on PATH. */
export function buildWasm() {
  return run('wasm-pack', WASM_PACK_ARGS);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  bootstrap()
    .then(buildWasm)
    .catch((error) => {
      console.error(error instanceof Error ? error.message : error);
      process.exit(1);
    });
}
