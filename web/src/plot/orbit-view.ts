/**
 * The camera state of the plot: an orthographic camera orbiting a target
 * point, described by azimuth and elevation about an "up" direction.
 *
 * Orthographic, so that one metre is the same number of pixels everywhere
 * in the view and the scale bar holds for every point, near or far. For
 * geocentric data "up" is the local vertical (the centroid's direction),
 * and azimuth 0 looks from the south towards the north; otherwise up is +z.
 */

import { OrthographicCamera, Vector3 } from 'three';

/** Elevation stays this far (radians) from ±90°, where lookAt degenerates. */
const POLE_MARGIN = 0.01;

/** Default view: from the south, 40° above the horizon. */
export const DEFAULT_AZIMUTH = 0;
/** Default elevation, radians. */
export const DEFAULT_ELEVATION = (40 * Math.PI) / 180;

/** Camera state, applied to an OrthographicCamera by `apply`. */
export class OrbitView {
  /** The point orbited, in reduced coordinates (metres). */
  readonly target = new Vector3();
  /** Unit up direction. */
  readonly up = new Vector3(0, 0, 1);
  /** Radians, about `up`; 0 looks north. */
  azimuth = DEFAULT_AZIMUTH;
  /** Radians above the plane normal to `up`. */
  elevation = DEFAULT_ELEVATION;
  /** Half the visible height, metres. */
  halfHeight = 1;
  /** Size of the data, metres: bounds the zoom and places near/far. */
  extent = 1;

  readonly #east = new Vector3(1, 0, 0);
  readonly #north = new Vector3(0, 1, 0);

  /** Sets the up direction and the horizontal basis east/north derived from it. */
  setUp(up: readonly [number, number, number]): void {
    this.up.set(up[0], up[1], up[2]).normalize();
    // East ⟂ earth axis and up; falls back to x when up is the axis itself.
    this.#east.set(0, 0, 1).cross(this.up);
    if (this.#east.lengthSq() < 1e-12) this.#east.set(1, 0, 0);
    this.#east.normalize();
    this.#north.copy(this.up).cross(this.#east).normalize();
  }

  /** Frames a data set: centre, size, default angles. */
  frame(center: readonly [number, number, number], extent: number, aspect: number): void {
    this.target.set(center[0], center[1], center[2]);
    this.extent = extent;
    this.azimuth = DEFAULT_AZIMUTH;
    this.elevation = DEFAULT_ELEVATION;
    this.halfHeight = 0.62 * extent * Math.max(1, 1 / Math.max(aspect, 1e-6));
  }

  /** Turns the view by angles in radians; elevation is clamped short of the poles. */
  orbit(dAzimuth: number, dElevation: number): void {
    this.azimuth = (this.azimuth + dAzimuth) % (2 * Math.PI);
    const limit = Math.PI / 2 - POLE_MARGIN;
    this.elevation = Math.min(limit, Math.max(-limit, this.elevation + dElevation));
  }

  /** Zooms by a factor on the visible height (< 1 zooms in), within bounds of the extent. */
  zoom(factor: number): void {
    const min = this.extent * 1e-6;
    const max = this.extent * 1e3;
    this.halfHeight = Math.min(max, Math.max(min, this.halfHeight * factor));
  }

  /** Moves the target by a screen offset in metres (right, up). */
  pan(right: number, up: number, camera: OrthographicCamera): void {
    const r = new Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const u = new Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    this.target.addScaledVector(r, right).addScaledVector(u, up);
  }

  /** Metres per CSS pixel on a viewport `heightPx` tall. */
  metresPerPx(heightPx: number): number {
    return (2 * this.halfHeight) / Math.max(1, heightPx);
  }

  /** Pans so that the content follows a pointer moved by (dx, dy) CSS pixels. */
  panPx(dx: number, dy: number, heightPx: number, camera: OrthographicCamera): void {
    const mpp = this.metresPerPx(heightPx);
    this.pan(-dx * mpp, dy * mpp, camera);
  }

  /**
   * Zooms by `factor` keeping the point (x, y) in place, CSS pixels on a
   * width × height viewport; about the centre when x or y is NaN.
   */
  zoomAtPx(factor: number, x: number, y: number, width: number, height: number, camera: OrthographicCamera): void {
    const before = this.metresPerPx(height);
    this.zoom(factor);
    const shift = before - this.metresPerPx(height);
    if (Number.isFinite(x) && Number.isFinite(y)) {
      this.pan((x - width / 2) * shift, -(y - height / 2) * shift, camera);
    }
  }

  /** Writes the state into the camera for a viewport of the given aspect (width / height). */
  apply(camera: OrthographicCamera, aspect: number): void {
    const distance = 20 * this.extent;
    const ce = Math.cos(this.elevation);
    const offset = new Vector3()
      .addScaledVector(this.#east, ce * Math.sin(this.azimuth) * -1)
      .addScaledVector(this.#north, -ce * Math.cos(this.azimuth))
      .addScaledVector(this.up, Math.sin(this.elevation))
      .multiplyScalar(distance);
    camera.position.copy(this.target).add(offset);
    camera.up.copy(this.up);
    camera.lookAt(this.target);
    camera.top = this.halfHeight;
    camera.bottom = -this.halfHeight;
    camera.left = -this.halfHeight * aspect;
    camera.right = this.halfHeight * aspect;
    camera.near = 0;
    camera.far = 2 * distance;
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();
  }
}
