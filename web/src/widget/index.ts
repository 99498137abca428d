/**
 * The embeddable build's entry: one `<script type="module">` of it defines
 * `<rototrans-solver>` and gives the whole library API
 * (`init`, `parse`, `solve`, `apply`, …), the worker client and the element
 * class.
 *
 * @example
 * <script type="module" src="./widget/rototrans-solver.js"></script>
 * <rototrans-solver k="inf" src="points.csv"></rototrans-solver>
 */

import { defineRototransSolver } from './define';

export * from '../lib/index';
export { RototransSolverElement, AttributeError } from './element';
export { defineRototransSolver, TAG_NAME } from './define';
export { SolverClient, isSuperseded, type Progress, type SolverClientOptions } from '../worker/client';

defineRototransSolver();
