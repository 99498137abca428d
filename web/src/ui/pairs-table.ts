/**
 * `PairsTable`: the point pairs with their weights, use/exclude switches and
 * residuals. Only the rows in view exist in the DOM (virtual scrolling over
 * a fixed row height), so 1e6 pairs scroll like 10. Headers sort (click or
 * Enter/Space on the header button; again to reverse; a third time back to
 * input order). The worst used pairs are marked three ways: background,
 * bold, and the text "▲ worst n".
 *
 * Edits change the pairs in place (`weights[i]`, `used[i]`) and emit
 * `change` with `{ kind: 'weight' | 'used', index, value }`; clicking a row
 * emits `select` with `{ index }`.
 */

import type { PointPairs, Residuals, Solution } from '../lib/types';
import { h } from './dom';
import * as fmt from './format';
import { columns, startsDescending, type Column, type SortKey } from './pairs-columns';
import { norms, sortOrder, worstPairs, identity, type Direction } from './pairs-order';

/** Options of a {@link PairsTable}. */
export interface PairsTableOptions {
  /** Row height in CSS pixels (all rows are this tall). Default 28. */
  rowHeight?: number;
  /** Show the six coordinate columns. Default true. */
  showCoordinates?: boolean;
  /** How many of the worst pairs to mark. Default 3. */
  worstCount?: number;
}

/** What a `change` event reports. */
export type PairsChange = { kind: 'weight'; index: number; value: number } | { kind: 'used'; index: number; value: boolean };

/** Browsers cap element heights (Firefox near 1.8e7 px): beyond this the scrollbar is scaled. */
const MAX_SCROLL_PX = 8_000_000;
/** Rows rendered beyond the visible ones, below. */
const OVERSCAN = 4;

interface RowRefs {
  tr: HTMLTableRowElement;
  cells: HTMLTableCellElement[];
  weight: HTMLInputElement | null;
  used: HTMLInputElement | null;
}

/** A virtualised, sortable table of point pairs and their residuals. */
export class PairsTable extends EventTarget {
  /** The panel's root element. */
  readonly element: HTMLElement;
  private readonly rowHeight: number;
  private readonly worstCount: number;
  private readonly cols: Column[];
  private readonly scroller: HTMLDivElement;
  private readonly tbody: HTMLTableSectionElement;
  private readonly headers = new Map<SortKey, HTMLTableCellElement>();
  private readonly topSpacer: HTMLTableCellElement;
  private readonly bottomSpacer: HTMLTableCellElement;
  private readonly summary: HTMLElement;
  private readonly rows: RowRefs[] = [];
  private pairs: PointPairs | null = null;
  private residuals: { residuals: Residuals; vNorm: Float64Array; wNorm: Float64Array } | null = null;
  private order: Uint32Array = new Uint32Array(0);
  private sort: { key: SortKey; direction: Direction } = { key: 'input', direction: 'ascending' };
  private worst = new Map<number, number>();
  private selected: number | null = null;
  private resortPending = false;
  private frame = 0;
  private readonly onScroll = (): void => this.schedule();

  constructor(options: PairsTableOptions = {}) {
    super();
    this.rowHeight = options.rowHeight ?? 28;
    this.worstCount = options.worstCount ?? 3;
    this.cols = columns(options.showCoordinates ?? true);

    const headRow = h('tr', { attrs: { 'aria-rowindex': '1' } });
    for (const col of this.cols) {
      const th = h('th', { class: col.kind === 'id' || col.kind === 'flag' ? 'rt-text' : '', attrs: { scope: 'col', title: col.title } });
      if (col.sort !== undefined) {
        const key = col.sort;
        th.setAttribute('aria-sort', 'none');
        const button = h('button', { text: col.label, attrs: { type: 'button', 'aria-label': `${col.label}: sort by ${col.title}` } });
        button.addEventListener('click', () => this.cycleSort(key));
        th.append(button);
        this.headers.set(key, th);
      } else {
        th.textContent = col.label;
      }
      headRow.append(th);
    }
    this.topSpacer = h('td', { attrs: { colspan: String(this.cols.length) } });
    this.bottomSpacer = h('td', { attrs: { colspan: String(this.cols.length) } });
    this.tbody = h(
      'tbody',
      {},
      h('tr', { class: 'rt-spacer', attrs: { 'aria-hidden': 'true' } }, this.topSpacer),
      h('tr', { class: 'rt-spacer', attrs: { 'aria-hidden': 'true' } }, this.bottomSpacer),
    );
    const table = h('table', { attrs: { 'aria-label': 'Point pairs', 'aria-rowcount': '1' } }, h('thead', {}, headRow), this.tbody);
    this.scroller = h('div', { class: 'rt-table-scroll', attrs: { tabindex: '0', role: 'region', 'aria-label': 'Point pairs (scrolls)' } }, table);
    this.scroller.style.setProperty('--rt-row-height', `${this.rowHeight}px`);
    this.summary = h('span', { class: 'rt-muted' });
    this.element = h(
      'section',
      { class: 'rt-panel rt-pairs', attrs: { 'aria-label': 'Point pairs', part: 'table' } },
      h('div', { class: 'rt-pairs-bar' }, h('h2', { text: 'Point pairs' }), this.summary),
      this.scroller,
    );

    this.scroller.addEventListener('scroll', this.onScroll, { passive: true });
    this.tbody.addEventListener('input', (event) => this.onInput(event));
    this.tbody.addEventListener('change', (event) => this.onToggle(event));
    this.tbody.addEventListener('click', (event) => this.onClick(event));
    this.tbody.addEventListener('focusout', () => {
      if (this.resortPending) queueMicrotask(() => this.resortIfIdle());
    });
    this.render();
  }

  /** Shows these pairs (residuals are cleared until the next solution). */
  setPairs(pairs: PointPairs | null): void {
    this.pairs = pairs;
    this.residuals = null;
    this.worst = new Map();
    this.selected = null;
    this.sort = { key: 'input', direction: 'ascending' };
    this.order = identity(pairs?.count ?? 0);
    this.render();
  }

  /** Shows a solution's residuals next to the pairs (same order and count), or none. */
  setSolution(solution: Solution | null): void {
    const r = solution?.residuals;
    if (!r || this.pairs === null || r.count !== this.pairs.count) {
      this.residuals = null;
      this.worst = new Map();
    } else {
      this.residuals = {
        residuals: r,
        vNorm: r.sourceCorrectionNorm ?? norms(r.sourceCorrection),
        wNorm: r.targetCorrectionNorm ?? norms(r.targetCorrection),
      };
      this.worst = worstPairs(r, this.worstCount, noiseFloor(solution));
    }
    if (this.sort.key !== 'input' && this.sort.key !== 'id' && this.sort.key !== 'weight') {
      this.resortPending = true;
      this.resortIfIdle();
    }
    this.render();
  }

  /** The current sort. */
  get sorting(): { key: SortKey; direction: Direction } {
    return { ...this.sort };
  }

  /** Sorts by a column key. */
  sortBy(key: SortKey, direction: Direction = startsDescending(key) ? 'descending' : 'ascending'): void {
    this.sort = { key, direction };
    this.resortPending = false;
    this.order = this.pairs ? sortOrder(this.pairs, key, direction, this.residuals) : new Uint32Array(0);
    this.render();
  }

  /** Marks one pair as selected (e.g. picked in the plot), or none. */
  select(index: number | null): void {
    this.selected = index;
    this.render();
  }

  /** Scrolls so that the pair with this input index is in view. */
  scrollToIndex(index: number): void {
    const position = this.order.indexOf(index);
    if (position < 0) return;
    const view = this.viewRows();
    const count = this.order.length;
    const total = count * this.rowHeight;
    const target = Math.max(0, position - Math.floor(view / 2));
    this.scroller.scrollTop =
      total <= MAX_SCROLL_PX ? target * this.rowHeight : (target / Math.max(1, count - view)) * (MAX_SCROLL_PX - view * this.rowHeight);
    this.render();
  }

  /** The input indices of the rows currently in the DOM, top to bottom. */
  get renderedIndices(): number[] {
    return this.rows.filter((row) => row.tr.isConnected).map((row) => Number(row.tr.dataset['index']));
  }

  /** Removes listeners and the element. */
  dispose(): void {
    cancelAnimationFrame(this.frame);
    this.scroller.removeEventListener('scroll', this.onScroll);
    this.element.remove();
    this.pairs = null;
    this.residuals = null;
  }

  /** A click on a header: first direction, the other, then input order; back to the top to show the extreme. */
  private cycleSort(key: SortKey): void {
    const first: Direction = startsDescending(key) ? 'descending' : 'ascending';
    this.scroller.scrollTop = 0;
    if (this.sort.key !== key) this.sortBy(key, first);
    else if (this.sort.direction === first) this.sortBy(key, first === 'descending' ? 'ascending' : 'descending');
    else this.sortBy('input', 'ascending');
  }

  private resortIfIdle(): void {
    if (!this.resortPending || this.pairs === null) return;
    const active = (this.element.getRootNode() as Document | ShadowRoot).activeElement;
    if (active && this.tbody.contains(active)) return; // do not move the row being edited
    this.sortBy(this.sort.key, this.sort.direction);
  }

  private schedule(): void {
    if (this.frame !== 0) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  private viewRows(): number {
    const height = this.scroller.clientHeight || 20 * this.rowHeight;
    return Math.max(1, Math.ceil(height / this.rowHeight));
  }

  private render(): void {
    const pairs = this.pairs;
    const count = pairs?.count ?? 0;
    for (const [key, th] of this.headers) th.setAttribute('aria-sort', key === this.sort.key && key !== 'input' ? this.sort.direction : 'none');
    this.tbody.parentElement?.setAttribute('aria-rowcount', String(count + 1));
    this.summary.textContent = this.summaryText();
    const view = this.viewRows();
    const wanted = Math.min(count, view + OVERSCAN);
    const total = count * this.rowHeight;
    const top = this.scroller.scrollTop;
    let start: number;
    let topPx: number;
    if (total <= MAX_SCROLL_PX) {
      start = Math.min(Math.floor(top / this.rowHeight), Math.max(0, count - wanted));
      topPx = start * this.rowHeight;
    } else {
      const range = MAX_SCROLL_PX - view * this.rowHeight;
      const fraction = Math.min(1, Math.max(0, top / range));
      start = Math.round(fraction * (count - wanted));
      topPx = Math.min(top, MAX_SCROLL_PX - wanted * this.rowHeight);
    }
    const height = Math.min(total, MAX_SCROLL_PX);
    this.topSpacer.style.height = `${topPx}px`;
    this.bottomSpacer.style.height = `${Math.max(0, height - topPx - wanted * this.rowHeight)}px`;
    while (this.rows.length < wanted) this.rows.push(this.createRow());
    const bottomRow = this.bottomSpacer.parentElement as HTMLTableRowElement;
    for (let slot = 0; slot < this.rows.length; slot += 1) {
      const row = this.rows[slot];
      if (row === undefined) continue;
      if (slot >= wanted || pairs === null) {
        row.tr.remove();
        continue;
      }
      const position = start + slot;
      this.fillRow(row, this.order[position] ?? 0, position);
      // Rows in the DOM are always slots 0…m−1 in order: new ones go last.
      if (row.tr.parentElement !== this.tbody) this.tbody.insertBefore(row.tr, bottomRow);
    }
  }

  private summaryText(): string {
    const pairs = this.pairs;
    if (pairs === null) return 'no data';
    let used = 0;
    for (let i = 0; i < pairs.count; i += 1) used += pairs.used[i] === 1 ? 1 : 0;
    const sorted = this.sort.key === 'input' ? '' : `; sorted by ${this.cols.find((c) => c.sort === this.sort.key)?.label ?? this.sort.key}, ${this.sort.direction}`;
    const stale = this.resortPending ? ' (order from before the last solve)' : '';
    return `${pairs.count} pairs, ${used} used${sorted}${stale}`;
  }

  private createRow(): RowRefs {
    const tr = h('tr');
    const refs: RowRefs = { tr, cells: [], weight: null, used: null };
    for (const col of this.cols) {
      const td = h('td', { class: cellClass(col) });
      if (col.kind === 'weight') {
        refs.weight = h('input', { attrs: { type: 'text', inputmode: 'decimal', spellcheck: 'false', autocomplete: 'off' } });
        td.append(refs.weight);
      } else if (col.kind === 'used') {
        refs.used = h('input', { attrs: { type: 'checkbox' } });
        td.append(refs.used);
      }
      if (col.kind === 'flag') td.classList.add('rt-flag');
      refs.cells.push(td);
      tr.append(td);
    }
    return refs;
  }

  private fillRow(row: RowRefs, index: number, position: number): void {
    const pairs = this.pairs;
    if (pairs === null) return;
    const id = pairs.ids[index] ?? '';
    const used = pairs.used[index] === 1;
    const rank = this.worst.get(index);
    const r = this.residuals;
    row.tr.dataset['index'] = String(index);
    row.tr.setAttribute('aria-rowindex', String(position + 2));
    row.tr.classList.toggle('rt-excluded', !used);
    row.tr.classList.toggle('rt-worst', rank !== undefined);
    row.tr.classList.toggle('rt-selected', this.selected === index);
    this.cols.forEach((col, c) => {
      const td = row.cells[c];
      if (td === undefined) return;
      switch (col.kind) {
        case 'index':
          td.textContent = String(index + 1);
          break;
        case 'id':
          td.textContent = id;
          td.title = id;
          break;
        case 'coordinate': {
          const axis = col.axis ?? 0;
          const value = axis < 3 ? pairs.source[3 * index + axis] : pairs.target[3 * index + axis - 3];
          td.textContent = value === undefined ? '' : fmt.length(value, 3);
          break;
        }
        case 'weight': {
          const input = row.weight;
          if (input === null) break;
          input.setAttribute('aria-label', `weight of pair ${id}`);
          if (input !== activeIn(td)) {
            input.value = String(pairs.weights[index] ?? 1);
            input.removeAttribute('aria-invalid');
          }
          break;
        }
        case 'used': {
          const input = row.used;
          if (input === null) break;
          input.setAttribute('aria-label', `use pair ${id}`);
          input.checked = used;
          break;
        }
        case 'residual':
          td.textContent = r === null ? '' : fmt.length(this.residualValue(col, index, r));
          break;
        case 'flag':
          td.textContent = rank !== undefined ? `▲ worst ${rank}` : used ? '' : 'excluded';
          break;
      }
    });
  }

  private residualValue(col: Column, index: number, r: { residuals: Residuals; vNorm: Float64Array; wNorm: Float64Array }): number {
    switch (col.sort) {
      case 'e':
        return r.residuals.misclosureNorm[index] ?? NaN;
      case 'v':
        return r.vNorm[index] ?? NaN;
      case 'w':
        return r.wNorm[index] ?? NaN;
      default:
        return r.residuals.misclosure[3 * index + (col.axis ?? 0)] ?? NaN;
    }
  }

  private indexOf(event: Event): number | null {
    const tr = (event.target as HTMLElement | null)?.closest('tr');
    const value = tr?.dataset['index'];
    return value === undefined ? null : Number(value);
  }

  private onInput(event: Event): void {
    const input = event.target as HTMLInputElement;
    const index = this.indexOf(event);
    if (this.pairs === null || index === null || input.type !== 'text') return;
    const value = fmt.parsePositive(input.value);
    if (value === null) {
      input.setAttribute('aria-invalid', 'true');
      input.title = 'a weight must be a positive number';
      return;
    }
    input.removeAttribute('aria-invalid');
    input.removeAttribute('title');
    this.pairs.weights[index] = value;
    this.dispatchEvent(new CustomEvent<PairsChange>('change', { detail: { kind: 'weight', index, value } }));
  }

  private onToggle(event: Event): void {
    const input = event.target as HTMLInputElement;
    const index = this.indexOf(event);
    if (this.pairs === null || index === null || input.type !== 'checkbox') return;
    this.pairs.used[index] = input.checked ? 1 : 0;
    this.render();
    this.dispatchEvent(new CustomEvent<PairsChange>('change', { detail: { kind: 'used', index, value: input.checked } }));
  }

  private onClick(event: Event): void {
    const target = event.target as HTMLElement;
    if (target.closest('input')) return;
    const index = this.indexOf(event);
    if (index === null) return;
    this.select(index);
    this.dispatchEvent(new CustomEvent<{ index: number }>('select', { detail: { index } }));
  }
}

/**
 * Misclosures below this are rounding, not misfit: a few units in the last
 * place of the target coordinates (exact data must not get "worst" marks).
 */
function noiseFloor(solution: Solution | null): number {
  const c = solution?.centroids.target ?? [0, 0, 0];
  return 1e-13 * Math.max(1, Math.hypot(c[0], c[1], c[2]), Math.sqrt((solution?.S ?? 0) / Math.max(1, solution?.weight_sum ?? 1)));
}

function cellClass(col: Column): string {
  if (col.kind === 'id') return 'rt-text rt-id';
  if (col.kind === 'flag') return 'rt-text';
  return col.kind === 'weight' || col.kind === 'used' ? '' : 'rt-num';
}

function activeIn(td: HTMLElement): Element | null {
  const root = td.getRootNode() as Document | ShadowRoot;
  return root.activeElement ?? null;
}
