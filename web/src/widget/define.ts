/**
 * Registers the element, once: if the name is taken (this module loaded
 * twice, or another definition got there first) it does nothing.
 */

import { RototransSolverElement } from './element';

/** The tag name. */
export const TAG_NAME = 'rototrans-solver';

/** Defines `<rototrans-solver>` (or `name`) unless already defined; returns whether it defined it now. */
export function defineRototransSolver(name: string = TAG_NAME): boolean {
  if (typeof customElements === 'undefined' || customElements.get(name) !== undefined) return false;
  try {
    customElements.define(name, class extends RototransSolverElement {});
    return true;
  } catch {
    // A race with another definition of the same name: it won; nothing to do.
    return false;
  }
}
