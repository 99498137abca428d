/**
 * Virtual scrolling over rows of one fixed height: which rows to render for
 * a scroll position, and the spacer heights above and below them. Browsers
 * cap element heights (Firefox near 1.8e7 px), so beyond
 * {@link MAX_SCROLL_PX} the scrollbar is scaled: its fraction maps to the
 * fraction of the rows, and the rendered rows sit at the top of the view.
 */

/** The tallest scroll content used; past it the scrollbar is scaled. */
export const MAX_SCROLL_PX = 8_000_000;

/** The rows to render and where. */
export interface RowWindow {
  /** Position (in display order) of the first rendered row. */
  start: number;
  /** How many rows to render. */
  rows: number;
  /** Height of the spacer above them. */
  topPx: number;
  /** Height of the spacer below them. */
  bottomPx: number;
}

/** Geometry of a scrolling list. */
export interface ListGeometry {
  count: number;
  rowHeight: number;
  /** Rows that fit in the view. */
  viewRows: number;
  /** Rows rendered beyond the view. */
  overscan: number;
}

function rendered(g: ListGeometry): number {
  return Math.min(g.count, g.viewRows + g.overscan);
}

/** The rows to render at `scrollTop`. */
export function visibleWindow(g: ListGeometry, scrollTop: number): RowWindow {
  const rows = rendered(g);
  const total = g.count * g.rowHeight;
  const height = Math.min(total, MAX_SCROLL_PX);
  let start: number;
  let topPx: number;
  if (total <= MAX_SCROLL_PX) {
    start = Math.min(Math.floor(Math.max(0, scrollTop) / g.rowHeight), Math.max(0, g.count - rows));
    topPx = start * g.rowHeight;
  } else {
    const range = MAX_SCROLL_PX - g.viewRows * g.rowHeight;
    const fraction = Math.min(1, Math.max(0, scrollTop / range));
    start = Math.round(fraction * (g.count - rows));
    topPx = Math.max(0, Math.min(scrollTop, MAX_SCROLL_PX - rows * g.rowHeight));
  }
  return { start, rows, topPx, bottomPx: Math.max(0, height - topPx - rows * g.rowHeight) };
}

/** The scrollTop that renders the row at `position` near the middle of the view. */
export function scrollTopFor(g: ListGeometry, position: number): number {
  const first = Math.max(0, position - Math.floor(g.viewRows / 2));
  if (g.count * g.rowHeight <= MAX_SCROLL_PX) return first * g.rowHeight;
  const range = MAX_SCROLL_PX - g.viewRows * g.rowHeight;
  return (Math.min(first, g.count - rendered(g)) / Math.max(1, g.count - rendered(g))) * range;
}
