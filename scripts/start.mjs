// `npm start`: build everything (bootstrap, wasm-pack, vite build), then
// serve the built app on 127.0.0.1 (port 5173, or the next free one; PORT
// overrides) until Ctrl-C.

import path from 'node:path';
import { build } from './build.mjs';
import { ROOT } from './lib/run.mjs';

async function main() {
  await build();
  // Imported only now: the bootstrap is what installs node_modules.
  const { preview } = await import('vite');
  const port = process.env.PORT ? Number(process.env.PORT) : undefined;
  const server = await preview({
    configFile: path.join(ROOT, 'vite.config.ts'),
    preview: port ? { port, strictPort: true } : {},
  });
  const url = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5173/';
  console.log(`\n  rototrans is running at ${url}\n  (Ctrl-C stops it)\n`);
}

main().catch((error) => {
  console.error(error instanceof Error ? error.message : error);
  process.exit(1);
});
