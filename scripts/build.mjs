// `npm run build`: bootstrap, the WebAssembly package (web/pkg/), then the
// app with Vite (dist/).

import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { bootstrap } from './bootstrap.mjs';
import { buildWasm } from './build-wasm.mjs';
import { run } from './lib/run.mjs';

/** Builds web/pkg/ and dist/; expects nothing but a bootstrapped machine. */
export async function build() {
  await bootstrap();
  console.log('\n━━ wasm-pack ━━');
  await buildWasm();
  console.log('\n━━ vite build ━━');
  await run('vite', ['build']);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  build().catch((error) => {
    console.error(error instanceof Error ? error.message : error);
    process.exit(1);
  });
}
