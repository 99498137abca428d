/**
 * ResidualPlot: a three.js view of the residuals of a fitted
 * roto-translation, in the style of a three.js add-on (flat defaulted
 * properties, `{ type: 'change' }` events, `dispose()`).
 *
 * One THREE.Points holds every marker and one THREE.LineSegments every
 * residual vector, with colours as attributes, so 1e5 pairs stay
 * interactive. Frames are drawn on demand (after a change, once per
 * animation frame), never in a loop. Without WebGL the container shows a
 * plain message instead.
 */

import { Matrix4, OrthographicCamera, Vector3, WebGLRenderer } from 'three';
import { PlotControls } from './controls';
import { Legend } from './legend';
import { OrbitView } from './orbit-view';
import { pickDetail, pickNearest } from './picking';
import { PlotScene } from './plot-scene';
import { autoExaggeration, buildSceneBuffers, fillVectorPositions, type SceneBuffers } from './scene-buffers';
import { Tooltip } from './tooltip';
import type { PlotData, PlotPick, PlotShow, ResidualPlotEventMap } from './types';
import { validatePlotData } from './validate';
import { noWebGLMessage, probeWebGL } from './webgl-probe';

/** Background of the canvas (sRGB). */
const BACKGROUND = 0x15171c;
/** A pointer within this many CSS pixels of a marker picks it. */
const PICK_RADIUS_PX = 10;
const SHOWS: readonly PlotShow[] = ['both', 'predicted', 'target'];
/** Default interactiveLimit with a GPU: every set of up to this size is drawn whole. */
const INTERACTIVE_LIMIT_GPU = 250_000;
/** Default interactiveLimit for a software rasteriser (~2 µs per marker there). */
const INTERACTIVE_LIMIT_SOFTWARE = 10_000;
/** The view counts as resting this long after the last orbit, pan or zoom, ms. */
const REST_MS = 200;

export interface ResidualPlot {
  addEventListener<K extends keyof ResidualPlotEventMap>(
    type: K,
    listener: (event: ResidualPlotEventMap[K]) => void,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | AddEventListenerOptions,
  ): void;
  removeEventListener<K extends keyof ResidualPlotEventMap>(
    type: K,
    listener: (event: ResidualPlotEventMap[K]) => void,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: boolean | EventListenerOptions,
  ): void;
}

/** A 3D residual plot inside a container element (which should have a size). */
export class ResidualPlot extends EventTarget {
  readonly #container: HTMLElement;
  readonly #savedPosition: string;
  #renderer: WebGLRenderer | null = null;
  #canvas: HTMLCanvasElement | null = null;
  #message: HTMLElement | null = null;
  #scene: PlotScene | null = null;
  #camera = new OrthographicCamera();
  #view = new OrbitView();
  #controls: PlotControls | null = null;
  #legend: Legend | null = null;
  #tooltip: Tooltip | null = null;
  #resizeObserver: ResizeObserver | null = null;
  #data: PlotData | null = null;
  #buffers: SceneBuffers | null = null;
  #excluded = 0;
  #exaggeration = 1;
  #auto = true;
  #show: PlotShow = 'both';
  #pointSize = 7;
  #interactiveLimit = INTERACTIVE_LIMIT_GPU;
  #moving = false;
  #restTimer: ReturnType<typeof setTimeout> | undefined;
  #width = 0;
  #height = 0;
  #frame = 0;
  #hoverFrame = 0;
  #hoverAt: { x: number; y: number } | null = null;
  #hovered = -1;
  #selected = -1;
  #disposed = false;

  constructor(container: HTMLElement) {
    super();
    this.#container = container;
    this.#savedPosition = container.style.position;
    if (getComputedStyle(container).position === 'static') container.style.position = 'relative';
    const probe = probeWebGL();
    try {
      this.#renderer = probe.webgl2 ? new WebGLRenderer({ antialias: !probe.software }) : null;
      if (probe.software) this.#interactiveLimit = INTERACTIVE_LIMIT_SOFTWARE;
    } catch {
      this.#renderer = null;
    }
    if (!this.#renderer) {
      this.#message = noWebGLMessage(container);
      return;
    }
    const renderer = this.#renderer;
    renderer.setClearColor(BACKGROUND, 1);
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    const canvas = renderer.domElement;
    this.#canvas = canvas;
    Object.assign(canvas.style, { display: 'block', width: '100%', height: '100%', touchAction: 'none', outline: 'none' });
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', 'Residual plot');
    canvas.dataset['plotPart'] = 'canvas';
    container.appendChild(canvas);

    this.#scene = new PlotScene();
    this.#legend = new Legend(container);
    this.#tooltip = new Tooltip(container);
    this.#controls = new PlotControls(canvas, {
      // As three.js OrbitControls: the scene turns with the drag; dragging down raises the eye.
      orbit: (dx, dy) => this.#orbitBy((2 * Math.PI * dx) / this.#heightPx(), (Math.PI * dy) / this.#heightPx()),
      orbitBy: (da, de) => this.#orbitBy(da, de),
      pan: (dx, dy) => this.#pan(dx, dy),
      zoomAt: (f, x, y) => this.#zoomAt(f, x, y),
      reset: () => this.resetView(),
      hover: (x, y) => this.#queueHover(x, y),
      leave: () => this.#setHover(-1, 0, 0),
      tap: (x, y, type) => this.#tap(x, y, type),
    });
    this.#resizeObserver = new ResizeObserver(() => this.#resize());
    this.#resizeObserver.observe(container);
    this.#resize();
  }

  /** Vectors are drawn × this factor. Setting it turns autoExaggeration off and re-draws. */
  get exaggeration(): number {
    return this.#exaggeration;
  }

  set exaggeration(value: number) {
    if (!(typeof value === 'number' && Number.isFinite(value) && value > 0)) {
      throw new RangeError(`ResidualPlot.exaggeration must be a finite number > 0, got ${String(value)}`);
    }
    this.#auto = false;
    this.#exaggeration = value;
    this.#redrawVectors();
  }

  /** When true (default), the largest residual is drawn ≈ 15% of the data's extent. */
  get autoExaggeration(): boolean {
    return this.#auto;
  }

  set autoExaggeration(value: boolean) {
    this.#auto = Boolean(value);
    if (this.#auto) this.#redrawVectors();
  }

  /** The factor the vectors are drawn with now. */
  get exaggerationUsed(): number {
    return this.#exaggeration;
  }

  /** Which markers are drawn: 'both' (default), 'predicted' (transformed source) or 'target'. */
  get show(): PlotShow {
    return this.#show;
  }

  set show(value: PlotShow) {
    if (!SHOWS.includes(value)) {
      throw new RangeError(`ResidualPlot.show must be one of ${SHOWS.join(', ')}, got ${String(value)}`);
    }
    this.#show = value;
    this.#setHover(-1, 0, 0);
    this.#changed();
  }

  /** Marker size in CSS pixels (default 7). */
  get pointSize(): number {
    return this.#pointSize;
  }

  set pointSize(value: number) {
    if (!(Number.isFinite(value) && value > 0)) {
      throw new RangeError(`ResidualPlot.pointSize must be a finite number > 0, got ${String(value)}`);
    }
    this.#pointSize = value;
    this.#changed();
  }

  /**
   * While the view moves, at most this many pairs are drawn (a fixed random
   * sample), so that large sets stay responsive on slow GPUs; all are drawn
   * once the view rests. Default 250 000 with a GPU, 10 000 with a
   * software rasteriser; Infinity always draws all.
   */
  get interactiveLimit(): number {
    return this.#interactiveLimit;
  }

  set interactiveLimit(value: number) {
    if (!(value >= 1)) {
      throw new RangeError(`ResidualPlot.interactiveLimit must be a number ≥ 1, got ${String(value)}`);
    }
    this.#interactiveLimit = value;
  }

  /** The WebGL renderer, or null without WebGL or after dispose (for diagnostics). */
  get renderer(): WebGLRenderer | null {
    return this.#renderer;
  }

  /** Whether a WebGL renderer could be created. */
  get webgl(): boolean {
    return this.#renderer !== null || this.#disposed;
  }

  /** The tooltip's text, or '' when none is shown. */
  get tooltipText(): string {
    return this.#tooltip?.text ?? '';
  }

  /**
   * Shows new data (replacing and freeing the old buffers). The view is
   * kept when the new data lies where the old did, else it is re-framed.
   * Throws a RangeError naming the field when the data is inconsistent.
   */
  setData(data: PlotData): void {
    if (this.#disposed) throw new Error('ResidualPlot.setData called after dispose()');
    validatePlotData(data);
    const old = this.#buffers;
    const buffers = buildSceneBuffers(data, this.#exaggeration);
    this.#data = data;
    this.#buffers = buffers;
    this.#selected = -1;
    this.#excluded = data.used.reduce((sum, u) => sum + (u === 1 ? 0 : 1), 0);
    if (this.#auto) {
      this.#exaggeration = autoExaggeration(buffers.extent, buffers.maxNorm);
      fillVectorPositions(data, buffers, this.#exaggeration);
    }
    this.#setHover(-1, 0, 0);
    if (!this.#renderer) return;
    this.#canvas?.setAttribute('aria-label',
      `3D residual plot of ${data.count} point pairs. Arrow keys rotate, plus and minus zoom, 0 resets the view.`);
    this.#scene?.setBuffers(buffers);
    if (old && sameNeighbourhood(old, buffers)) {
      // Re-express the view target in the new reduced coordinates.
      const t = this.#view.target;
      t.set(t.x + old.centroid[0] - buffers.centroid[0], t.y + old.centroid[1] - buffers.centroid[1],
        t.z + old.centroid[2] - buffers.centroid[2]);
      this.#view.extent = buffers.extent;
    } else {
      this.#view.setUp(buffers.up);
      this.#view.frame(buffers.center, buffers.extent, this.#aspect());
    }
    this.#changed();
  }

  /**
   * Where a pair's marker is drawn now, in CSS pixels relative to the
   * container, or null when there is no such pair or no view.
   */
  screenPositionOf(index: number, which: 'predicted' | 'target' = 'predicted'): [number, number] | null {
    const b = this.#buffers;
    const data = this.#data;
    if (!b || !data || !this.#canvas || !Number.isInteger(index) || index < 0 || index >= data.count) return null;
    if (this.#width === 0 || this.#height === 0) return null;
    this.#view.apply(this.#camera, this.#aspect());
    const v = 2 * b.slotOf[index]! + (which === 'target' ? 1 : 0);
    const p = new Vector3(b.markerPositions[3 * v], b.markerPositions[3 * v + 1], b.markerPositions[3 * v + 2]);
    p.project(this.#camera);
    return [
      ((p.x + 1) / 2) * this.#width + this.#canvas.offsetLeft,
      ((1 - p.y) / 2) * this.#height + this.#canvas.offsetTop,
    ];
  }

  /** Back to the default view of the data. */
  resetView(): void {
    const b = this.#buffers;
    if (!b) return;
    this.#view.setUp(b.up);
    this.#view.frame(b.center, b.extent, this.#aspect());
    this.#setHover(-1, 0, 0);
    this.#changed();
  }

  /** Draws a frame now (normally frames are drawn on demand by themselves). */
  render(): void {
    const renderer = this.#renderer;
    if (!renderer || this.#width === 0 || this.#height === 0) return;
    this.#view.apply(this.#camera, this.#aspect());
    const count = this.#data?.count ?? 0;
    const ringed = this.#hovered >= 0 ? this.#hovered : this.#selected;
    this.#scene?.draw(renderer, this.#camera, {
      pointSizePx: this.#pointSize * renderer.getPixelRatio(),
      show: this.#show,
      highlightSlot: ringed >= 0 && this.#buffers ? this.#buffers.slotOf[ringed]! : -1,
      slots: this.#moving && count > this.#interactiveLimit ? this.#interactiveLimit : Infinity,
    });
    this.#legend?.update({
      exaggeration: this.#exaggeration,
      metresPerPx: this.#view.metresPerPx(this.#height),
      maxNorm: this.#buffers?.maxNorm ?? 0,
      count: this.#data?.count ?? 0,
      excluded: this.#excluded,
      show: this.#show,
    });
  }

  /** Frees every GPU buffer, material, the renderer and its canvas, and removes every listener. */
  dispose(): void {
    if (this.#disposed) return;
    this.#disposed = true;
    cancelAnimationFrame(this.#frame);
    cancelAnimationFrame(this.#hoverFrame);
    clearTimeout(this.#restTimer);
    this.#controls?.dispose();
    this.#resizeObserver?.disconnect();
    this.#scene?.dispose();
    this.#legend?.dispose();
    this.#tooltip?.dispose();
    this.#message?.remove();
    if (this.#renderer) {
      this.#renderer.renderLists.dispose();
      this.#renderer.dispose();
      this.#renderer.forceContextLoss();
    }
    this.#canvas?.remove();
    this.#container.style.position = this.#savedPosition;
    this.#renderer = null;
    this.#canvas = null;
    this.#controls = null;
    this.#legend = null;
    this.#tooltip = null;
    this.#resizeObserver = null;
    this.#data = null;
    this.#buffers = null;
    this.#scene = null;
  }

  #redrawVectors(): void {
    const data = this.#data;
    const b = this.#buffers;
    if (!data || !b) return;
    if (this.#auto) this.#exaggeration = autoExaggeration(b.extent, b.maxNorm);
    fillVectorPositions(data, b, this.#exaggeration);
    this.#scene?.positionsChanged();
    this.#changed();
  }

  #changed(): void {
    this.#requestRender();
    this.dispatchEvent(new Event('change'));
  }

  #requestRender(): void {
    if (this.#frame || !this.#renderer) return;
    this.#frame = requestAnimationFrame(() => {
      this.#frame = 0;
      this.render();
    });
  }

  #resize(): void {
    const renderer = this.#renderer;
    const canvas = this.#canvas;
    if (!renderer || !canvas) return;
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    if (width === this.#width && height === this.#height) return;
    this.#width = width;
    this.#height = height;
    if (width > 0 && height > 0) renderer.setSize(width, height, false);
    this.#legend?.fit(width);
    this.#changed();
  }

  #aspect(): number {
    return this.#height > 0 ? this.#width / this.#height : 1;
  }

  #heightPx(): number {
    return Math.max(1, this.#height);
  }

  /** Marks the view as moving until REST_MS pass without another move. */
  #moved(): void {
    this.#moving = true;
    clearTimeout(this.#restTimer);
    this.#restTimer = setTimeout(() => {
      this.#moving = false;
      this.#requestRender();
    }, REST_MS);
  }

  #orbitBy(dAzimuth: number, dElevation: number): void {
    this.#moved();
    this.#view.orbit(dAzimuth, dElevation);
    this.#setHover(-1, 0, 0);
    this.#changed();
  }

  #pan(dx: number, dy: number): void {
    this.#moved();
    this.#view.apply(this.#camera, this.#aspect());
    this.#view.panPx(dx, dy, this.#height, this.#camera);
    this.#setHover(-1, 0, 0);
    this.#changed();
  }

  #zoomAt(factor: number, x: number, y: number): void {
    this.#moved();
    this.#view.apply(this.#camera, this.#aspect());
    this.#view.zoomAtPx(factor, x, y, this.#width, this.#height, this.#camera);
    this.#setHover(-1, 0, 0);
    this.#changed();
  }

  #queueHover(x: number, y: number): void {
    this.#hoverAt = { x, y };
    if (this.#hoverFrame) return;
    this.#hoverFrame = requestAnimationFrame(() => {
      this.#hoverFrame = 0;
      const at = this.#hoverAt;
      if (at) this.#setHover(this.#pick(at.x, at.y), at.x, at.y);
    });
  }

  #tap(x: number, y: number, pointerType: string): void {
    const index = this.#pick(x, y);
    this.#selected = index;
    if (pointerType !== 'mouse') this.#setHover(index, x, y);
    this.#requestRender();
    this.dispatchEvent(new CustomEvent('select', { detail: this.#pickDetail(index) }));
  }

  #pick(x: number, y: number): number {
    const b = this.#buffers;
    const data = this.#data;
    if (!b || !data || data.count === 0 || this.#width === 0) return -1;
    this.#view.apply(this.#camera, this.#aspect());
    const viewProjection = new Matrix4().multiplyMatrices(this.#camera.projectionMatrix, this.#camera.matrixWorldInverse);
    return pickNearest(b.markerPositions, b.order, viewProjection,
      { x, y, width: this.#width, height: this.#height, radiusPx: PICK_RADIUS_PX },
      this.#show !== 'target', this.#show !== 'predicted');
  }

  #pickDetail(index: number): PlotPick | null {
    return this.#data && this.#buffers ? pickDetail(this.#data, this.#buffers.norms, index) : null;
  }

  #setHover(index: number, x: number, y: number): void {
    const detail = this.#pickDetail(index);
    if (detail && this.#canvas) {
      this.#tooltip?.show(detail, this.#data?.used[index] === 1,
        x + this.#canvas.offsetLeft, y + this.#canvas.offsetTop);
    } else {
      this.#tooltip?.hide();
    }
    if (index === this.#hovered) return;
    this.#hovered = index;
    this.#requestRender();
    this.dispatchEvent(new CustomEvent('hover', { detail }));
  }
}

/** Whether new buffers lie where the old ones did, so the view can stay. */
function sameNeighbourhood(a: SceneBuffers, b: SceneBuffers): boolean {
  const shift = Math.hypot(a.centroid[0] - b.centroid[0], a.centroid[1] - b.centroid[1], a.centroid[2] - b.centroid[2]);
  const ratio = b.extent / a.extent;
  return shift < 0.25 * a.extent && ratio > 0.5 && ratio < 2;
}
