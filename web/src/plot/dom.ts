/**
 * Small DOM helpers for the overlays. Styles are set through the CSSOM
 * (element.style), which a strict Content-Security-Policy allows, and text
 * through textContent only: ids are user text and never become markup.
 */

/** Style properties to assign, camel-cased as in CSSStyleDeclaration. */
export type Style = Partial<Record<keyof CSSStyleDeclaration & string, string>>;

/** Creates an element with styles and optional text, appended to `parent` if given. */
export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  style: Style,
  text?: string,
  parent?: HTMLElement,
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  applyStyle(node, style);
  if (text !== undefined) node.textContent = text;
  if (parent) parent.appendChild(node);
  return node;
}

/** Assigns styles to an element. */
export function applyStyle(node: HTMLElement, style: Style): void {
  const target = node.style as unknown as Record<string, string>;
  for (const [key, value] of Object.entries(style)) {
    if (value !== undefined) target[key] = value;
  }
}

/** The overlays' common look: light text on a translucent dark panel. */
export const PANEL: Style = {
  position: 'absolute',
  background: 'rgba(20, 22, 28, 0.82)',
  color: '#e9eaee',
  font: '12px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif',
  borderRadius: '4px',
  padding: '6px 8px',
  pointerEvents: 'none',
  userSelect: 'none',
};
