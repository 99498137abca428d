// Bundled by Vite in the test's fresh project: `import … from 'rototrans'`
// resolved through node_modules, the .wasm copied and its URL rewritten.
import { init, parse, solve, apply } from 'rototrans';
import input from '../data/input.csv?raw';

const out = document.getElementById('result');
try {
  await init();
  const solution = solve(parse(input), { k: 1 });
  const back = apply(solution, apply(solution, [[4157222.5, 664789.3, 4774952.1]]), { inverse: true });
  out.textContent = JSON.stringify({ scale: solution.scale, used: solution.used, back: Array.from(back) });
  out.dataset.state = 'done';
} catch (error) {
  out.textContent = String(error);
  out.dataset.state = 'failed';
}
