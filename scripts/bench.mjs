// `npm run bench`: the solver benchmarks (criterion, `cargo bench`), then
// the size of what a page downloads (scripts/size-report.mjs).

import { bootstrap } from './bootstrap.mjs';
import { run } from './lib/run.mjs';
import { sizeReport } from './size-report.mjs';

async function main() {
  await bootstrap();
  console.log('\n━━ cargo bench ━━');
  await run('cargo', ['bench', '-p', 'rototrans']);
  console.log('\n━━ download size ━━');
  sizeReport();
}

main().catch((error) => {
  console.error(error instanceof Error ? error.message : error);
  process.exit(1);
});
