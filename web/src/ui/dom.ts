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
