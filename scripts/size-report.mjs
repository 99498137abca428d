// The size of what a page downloads: the wasm module (web/pkg/) and the
// built app (dist/), raw, gzip and brotli. Run after a build:
//
//     node scripts/size-report.mjs

import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { brotliCompressSync, gzipSync } from 'node:zlib';
import { ROOT } from './lib/run.mjs';

/** Every file under `dir`, recursively. */
function files(dir) {
  return readdirSync(dir).flatMap((name) => {
    const full = path.join(dir, name);
    return statSync(full).isDirectory() ? files(full) : [full];
  });
}

function kib(bytes) {
  return `${(bytes / 1024).toFixed(1)} KiB`.padStart(11);
}

/** Prints one row per .wasm/.js/.css/.html file; returns the rows. */
export function sizeReport() {
  const dirs = ['web/pkg', 'dist'].map((d) => path.join(ROOT, d)).filter((d) => existsSync(d));
  if (dirs.length === 0) {
    console.log('size report: nothing built yet (npm run build)');
    return [];
  }
  const rows = dirs
    .flatMap(files)
    .filter((file) => /\.(wasm|js|css|html)$/.test(file))
    .map((file) => {
      const bytes = readFileSync(file);
      return {
        file: path.relative(ROOT, file),
        raw: bytes.length,
        gzip: gzipSync(bytes, { level: 9 }).length,
        brotli: brotliCompressSync(bytes).length,
      };
    });
  const width = Math.max(...rows.map((r) => r.file.length));
  console.log(`${'file'.padEnd(width)}  ${'raw'.padStart(11)}  ${'gzip'.padStart(11)}  ${'brotli'.padStart(11)}`);
  for (const r of rows) console.log(`${r.file.padEnd(width)}  ${kib(r.raw)}  ${kib(r.gzip)}  ${kib(r.brotli)}`);
  return rows;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  sizeReport();
}
