/**
 * Mouse, touch and keyboard input on the plot's canvas, turned into view
 * operations. Pointer events cover mouse, pen and touch alike:
 *
 * - one finger or the left button drags to orbit; the right or middle
 *   button, or shift + left, drags to pan;
 * - two fingers pinch to zoom and drag to pan; the wheel zooms at the cursor;
 * - a tap or click (little movement, short) selects; a mouse without
 *   buttons hovers;
 * - with focus on the canvas, arrow keys orbit, + and − zoom, 0 resets.
 *
 * The element shows a focus ring while it has focus from the keyboard
 * (not after a click or tap). Every listener is registered with one
 * AbortSignal, so `dispose` removes them all at once.
 */

/** What the controls drive; offsets and positions are CSS pixels on the canvas. */
export interface ControlHandlers {
  orbit(dxPx: number, dyPx: number): void;
  pan(dxPx: number, dyPx: number): void;
  /** Zoom by `factor` (< 1 in) keeping the point at (x, y) in place. */
  zoomAt(factor: number, x: number, y: number): void;
  /** Orbit by angles in radians (keyboard). */
  orbitBy(dAzimuth: number, dElevation: number): void;
  reset(): void;
  hover(x: number, y: number): void;
  leave(): void;
  tap(x: number, y: number, pointerType: string): void;
}

/** Keyboard focus ring (drawn inside: a plot filling its page would clip one outside). */
const FOCUS_OUTLINE = '2px solid #8fc3ff';
const FOCUS_OFFSET = '-3px';

/** A tap moves at most this many CSS pixels … */
const TAP_SLOP_PX = 6;
/** … and lasts at most this long. */
const TAP_MS = 500;
/** Keyboard steps. */
const KEY_ANGLE = (5 * Math.PI) / 180;
const KEY_ZOOM = 1.25;

interface Held {
  x: number;
  y: number;
}

/** Pointer, wheel and key listeners on one canvas. */
export class PlotControls {
  readonly #element: HTMLElement;
  readonly #handlers: ControlHandlers;
  readonly #abort = new AbortController();
  readonly #held = new Map<number, Held>();
  #mode: 'none' | 'orbit' | 'pan' | 'pinch' = 'none';
  #pinchDistance = 0;
  #pinchMid: Held = { x: 0, y: 0 };
  #tapStart: (Held & { time: number; moved: number; valid: boolean }) | null = null;
  #pointerFocus = false;

  constructor(element: HTMLElement, handlers: ControlHandlers) {
    this.#element = element;
    this.#handlers = handlers;
    const options = { signal: this.#abort.signal };
    element.addEventListener('pointerdown', (e) => this.#down(e), options);
    element.addEventListener('pointermove', (e) => this.#move(e), options);
    element.addEventListener('pointerup', (e) => this.#up(e, true), options);
    element.addEventListener('pointercancel', (e) => this.#up(e, false), options);
    element.addEventListener('pointerleave', (e) => this.#leave(e), options);
    element.addEventListener('wheel', (e) => this.#wheel(e), {
      signal: this.#abort.signal,
      passive: false,
    });
    element.addEventListener('contextmenu', (e) => e.preventDefault(), options);
    element.addEventListener('keydown', (e) => this.#key(e), options);
    element.style.outlineOffset = FOCUS_OFFSET;
    element.addEventListener('focus', () => this.#ring(!this.#pointerFocus), options);
    element.addEventListener('blur', () => {
      this.#pointerFocus = false;
      this.#ring(false);
    }, options);
  }

  #ring(on: boolean): void {
    this.#element.style.outline = on ? FOCUS_OUTLINE : 'none';
  }

  /** Removes every listener. */
  dispose(): void {
    this.#abort.abort();
    this.#held.clear();
  }

  #local(e: PointerEvent | WheelEvent): Held {
    const rect = this.#element.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  }

  #down(e: PointerEvent): void {
    this.#pointerFocus = true;
    const p = this.#local(e);
    this.#held.set(e.pointerId, p);
    try {
      this.#element.setPointerCapture(e.pointerId);
    } catch {
      // A synthetic pointer cannot always be captured; dragging still works inside.
    }
    if (this.#held.size === 1) {
      const panButton = e.button === 1 || e.button === 2 || e.shiftKey;
      this.#mode = panButton ? 'pan' : 'orbit';
      this.#tapStart = { ...p, time: performance.now(), moved: 0, valid: e.button === 0 };
    } else if (this.#held.size === 2) {
      this.#startPinch();
      this.#tapStart = null;
    }
    if (e.pointerType !== 'mouse') this.#handlers.leave();
  }

  #startPinch(): void {
    const [a, b] = [...this.#held.values()];
    if (!a || !b) return;
    this.#mode = 'pinch';
    this.#pinchDistance = Math.hypot(a.x - b.x, a.y - b.y);
    this.#pinchMid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  }

  #move(e: PointerEvent): void {
    const p = this.#local(e);
    const before = this.#held.get(e.pointerId);
    if (!before) {
      if (e.pointerType === 'mouse' && this.#held.size === 0) this.#handlers.hover(p.x, p.y);
      return;
    }
    this.#held.set(e.pointerId, p);
    const dx = p.x - before.x;
    const dy = p.y - before.y;
    if (this.#tapStart) this.#tapStart.moved += Math.hypot(dx, dy);
    if (this.#mode === 'orbit') this.#handlers.orbit(dx, dy);
    else if (this.#mode === 'pan') this.#handlers.pan(dx, dy);
    else if (this.#mode === 'pinch') this.#pinch();
  }

  #pinch(): void {
    const [a, b] = [...this.#held.values()];
    if (!a || !b) return;
    const distance = Math.hypot(a.x - b.x, a.y - b.y);
    const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
    if (distance > 0 && this.#pinchDistance > 0) {
      this.#handlers.zoomAt(this.#pinchDistance / distance, mid.x, mid.y);
    }
    this.#handlers.pan(mid.x - this.#pinchMid.x, mid.y - this.#pinchMid.y);
    this.#pinchDistance = distance;
    this.#pinchMid = mid;
  }

  #up(e: PointerEvent, completed: boolean): void {
    if (!this.#held.delete(e.pointerId)) return;
    const tap = this.#tapStart;
    if (this.#held.size === 0) {
      this.#mode = 'none';
      this.#tapStart = null;
      const quick = tap && performance.now() - tap.time <= TAP_MS;
      if (completed && tap && tap.valid && quick && tap.moved <= TAP_SLOP_PX) {
        const p = this.#local(e);
        this.#handlers.tap(p.x, p.y, e.pointerType);
      }
    } else if (this.#held.size === 1) {
      // One finger left of a pinch: carry on orbiting from where it is.
      this.#mode = 'orbit';
    }
  }

  #leave(e: PointerEvent): void {
    if (e.pointerType === 'mouse' && this.#held.size === 0) this.#handlers.leave();
  }

  #wheel(e: WheelEvent): void {
    e.preventDefault();
    // Lines and pages to pixels, roughly, so every device zooms alike.
    const scale = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const delta = Math.max(-200, Math.min(200, e.deltaY * scale));
    const p = this.#local(e);
    this.#handlers.zoomAt(Math.exp(delta * 0.002), p.x, p.y);
  }

  #key(e: KeyboardEvent): void {
    // Keys after a click: from now on the keyboard is in use, show where focus is.
    this.#pointerFocus = false;
    this.#ring(true);
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const h = this.#handlers;
    switch (e.key) {
      case 'ArrowLeft':
        h.orbitBy(-KEY_ANGLE, 0);
        break;
      case 'ArrowRight':
        h.orbitBy(KEY_ANGLE, 0);
        break;
      case 'ArrowUp':
        h.orbitBy(0, KEY_ANGLE);
        break;
      case 'ArrowDown':
        h.orbitBy(0, -KEY_ANGLE);
        break;
      case '+':
      case '=':
        h.zoomAt(1 / KEY_ZOOM, NaN, NaN);
        break;
      case '-':
      case '_':
        h.zoomAt(KEY_ZOOM, NaN, NaN);
        break;
      case '0':
      case 'Home':
        h.reset();
        break;
      default:
        return;
    }
    e.preventDefault();
  }
}
