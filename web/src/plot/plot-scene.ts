/**
 * The GPU side of the plot: one scene with one THREE.Points for every
 * marker and one THREE.LineSegments for every residual vector, their
 * materials, and how a frame is drawn from them. Owns and frees all of it.
 */

import {
  BufferAttribute,
  BufferGeometry,
  LineSegments,
  type OrthographicCamera,
  Points,
  Scene,
  type ShaderMaterial,
  type WebGLRenderer,
} from 'three';
import { createMarkerMaterial, createVectorMaterial } from './materials';
import type { SceneBuffers } from './scene-buffers';
import type { PlotShow } from './types';

/** What one frame shows. */
export interface FrameState {
  /** Marker size, device pixels. */
  pointSizePx: number;
  show: PlotShow;
  /** Slot whose markers are ringed, or −1. */
  highlightSlot: number;
  /** Draw only the first this many slots (Infinity: all). */
  slots: number;
}

/** The scene, its two objects and their materials. */
export class PlotScene {
  readonly #scene = new Scene();
  readonly #markerMaterial: ShaderMaterial = createMarkerMaterial(1);
  readonly #vectorMaterial: ShaderMaterial = createVectorMaterial();
  #markers: Points | null = null;
  #vectors: LineSegments | null = null;

  /** Replaces the geometries (freeing the old ones) with new buffers. */
  setBuffers(b: SceneBuffers): void {
    this.#removeObjects();
    const markerGeometry = new BufferGeometry();
    markerGeometry.setAttribute('position', new BufferAttribute(b.markerPositions, 3));
    markerGeometry.setAttribute('aColor', new BufferAttribute(b.markerColors, 3));
    markerGeometry.setAttribute('aFlags', new BufferAttribute(b.markerFlags, 1));
    const vectorGeometry = new BufferGeometry();
    vectorGeometry.setAttribute('position', new BufferAttribute(b.vectorPositions, 3));
    vectorGeometry.setAttribute('aColor', new BufferAttribute(b.vectorColors, 3));
    vectorGeometry.setAttribute('aAlong', new BufferAttribute(b.vectorAlong, 1));
    this.#vectors = new LineSegments(vectorGeometry, this.#vectorMaterial);
    this.#markers = new Points(markerGeometry, this.#markerMaterial);
    // Bounds change with the exaggeration; the camera frames the data anyway.
    this.#vectors.frustumCulled = false;
    this.#markers.frustumCulled = false;
    this.#markers.renderOrder = 1;
    this.#scene.add(this.#vectors, this.#markers);
  }

  /** The position buffers were rewritten (new exaggeration): upload them again. */
  positionsChanged(): void {
    for (const object of [this.#vectors, this.#markers]) {
      const attribute = object?.geometry.getAttribute('position');
      if (attribute) attribute.needsUpdate = true;
    }
  }

  /** Draws one frame. */
  draw(renderer: WebGLRenderer, camera: OrthographicCamera, state: FrameState): void {
    const u = this.#markerMaterial.uniforms;
    u['uSize']!.value = state.pointSizePx;
    u['uShowPredicted']!.value = state.show === 'target' ? 0 : 1;
    u['uShowTarget']!.value = state.show === 'predicted' ? 0 : 1;
    u['uHighlight']!.value = state.highlightSlot;
    const vertices = Number.isFinite(state.slots) ? 2 * Math.floor(state.slots) : Infinity;
    this.#markers?.geometry.setDrawRange(0, vertices);
    this.#vectors?.geometry.setDrawRange(0, vertices);
    renderer.render(this.#scene, camera);
  }

  /** Frees the geometries and materials. */
  dispose(): void {
    this.#removeObjects();
    this.#markerMaterial.dispose();
    this.#vectorMaterial.dispose();
  }

  #removeObjects(): void {
    for (const object of [this.#markers, this.#vectors]) {
      if (!object) continue;
      this.#scene.remove(object);
      object.geometry.dispose();
    }
    this.#markers = null;
    this.#vectors = null;
  }
}
