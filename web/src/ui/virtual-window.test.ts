import { describe, expect, it } from 'vitest';
import { MAX_SCROLL_PX, scrollTopFor, visibleWindow, type ListGeometry } from './virtual-window';

const small: ListGeometry = { count: 1000, rowHeight: 28, viewRows: 10, overscan: 4 };
const huge: ListGeometry = { count: 1_000_000, rowHeight: 28, viewRows: 10, overscan: 4 };

describe('visibleWindow', () => {
  it('renders the rows under the scroll position, spacers keeping the full height', () => {
    const w = visibleWindow(small, 28 * 100 + 5);
    expect(w).toEqual({ start: 100, rows: 14, topPx: 2800, bottomPx: 28 * (1000 - 114) });
    expect(w.topPx + w.rows * 28 + w.bottomPx).toBe(28 * 1000);
  });

  it('stops at the end and renders all of a short list', () => {
    expect(visibleWindow(small, 1e9).start).toBe(1000 - 14);
    expect(visibleWindow({ ...small, count: 3 }, 0)).toEqual({ start: 0, rows: 3, topPx: 0, bottomPx: 0 });
    expect(visibleWindow({ ...small, count: 0 }, 0).rows).toBe(0);
  });

  it('scales the scrollbar beyond the height cap: fraction of scroll = fraction of rows', () => {
    const range = MAX_SCROLL_PX - 10 * 28;
    expect(visibleWindow(huge, 0).start).toBe(0);
    expect(visibleWindow(huge, range).start).toBe(1_000_000 - 14);
    const mid = visibleWindow(huge, range / 2);
    expect(Math.abs(mid.start - (1_000_000 - 14) / 2)).toBeLessThanOrEqual(1);
    expect(mid.topPx + mid.rows * 28 + mid.bottomPx).toBe(MAX_SCROLL_PX);
  });
});

describe('scrollTopFor', () => {
  it('brings a row into the rendered window, in both regimes', () => {
    for (const g of [small, huge]) {
      for (const position of [0, 7, Math.floor(g.count / 3), g.count - 1]) {
        const w = visibleWindow(g, scrollTopFor(g, position));
        expect(position, `${g.count}: ${position}`).toBeGreaterThanOrEqual(w.start);
        expect(position).toBeLessThan(w.start + w.rows);
      }
    }
  });
});
