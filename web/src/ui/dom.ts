/**
 * A tiny element builder. Text goes in only as text nodes or `textContent`,
 * attributes only through `setAttribute`: nothing a user typed (point ids,
 * file contents) is ever parsed as HTML.
 */

/** Attributes and text of a new element. */
export interface Props {
  class?: string;
  text?: string;
  attrs?: Record<string, string>;
}

/** Creates `<tag>` with props and children (strings become text nodes). */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: Array<Node | string>
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  if (props.class !== undefined) element.className = props.class;
  if (props.attrs) for (const [name, value] of Object.entries(props.attrs)) element.setAttribute(name, value);
  if (props.text !== undefined) element.textContent = props.text;
  for (const child of children) element.append(typeof child === 'string' ? document.createTextNode(child) : child);
  return element;
}

let counter = 0;

/** A document-unique id for label/aria wiring. */
export function uid(prefix: string): string {
  counter += 1;
  return `${prefix}-${counter}`;
}

const SVG = 'http://www.w3.org/2000/svg';

/** A small "copy" icon (two overlapping sheets), drawn in currentColor; hidden from assistive tech. */
export function copyIcon(): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '11');
  svg.setAttribute('height', '11');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('focusable', 'false');
  for (const [x, y] of [
    [5, 1],
    [1, 5],
  ]) {
    const rect = document.createElementNS(SVG, 'rect');
    rect.setAttribute('x', String(x));
    rect.setAttribute('y', String(y));
    rect.setAttribute('width', '10');
    rect.setAttribute('height', '10');
    rect.setAttribute('rx', '1.5');
    rect.setAttribute('fill', x === 1 ? 'var(--rototrans-bg, #fff)' : 'none');
    rect.setAttribute('stroke', 'currentColor');
    rect.setAttribute('stroke-width', '1.6');
    svg.append(rect);
  }
  return svg;
}
