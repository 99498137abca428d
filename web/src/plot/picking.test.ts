import { Matrix4, OrthographicCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { pickNearest } from './picking';

/** A camera looking down −z on the square [−1, 1]², on a 200 × 200 px viewport. */
function topView(): Matrix4 {
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  camera.position.set(0, 0, 5);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
}

// Slots: pair 1 at slot 0, pair 0 at slot 1. Source markers at (−0.5, 0) and (0.5, 0);
// target markers at (−0.5, 0.5) and (0.5, 0.5).
const positions = new Float32Array([-0.5, 0, 0, -0.5, 0.5, 0, 0.5, 0, 0, 0.5, 0.5, 0]);
const order = new Uint32Array([1, 0]);
const query = (x: number, y: number) => ({ x, y, width: 200, height: 200, radiusPx: 10 });

describe('pickNearest', () => {
  const vp = topView();
  it('finds the pair whose marker is under the pointer, through the slot order', () => {
    expect(pickNearest(positions, order, vp, query(50, 100), true, true)).toBe(1);
    expect(pickNearest(positions, order, vp, query(153, 98), true, true)).toBe(0);
    expect(pickNearest(positions, order, vp, query(150, 50), true, true)).toBe(0);
  });
  it('returns −1 beyond the radius', () => {
    expect(pickNearest(positions, order, vp, query(100, 100), true, true)).toBe(-1);
    expect(pickNearest(positions, order, vp, query(50, 112), true, true)).toBe(-1);
  });
  it('ignores hidden markers', () => {
    expect(pickNearest(positions, order, vp, query(50, 50), true, false)).toBe(-1);
    expect(pickNearest(positions, order, vp, query(50, 50), false, true)).toBe(1);
    expect(pickNearest(positions, order, vp, query(50, 100), false, true)).toBe(-1);
    expect(pickNearest(positions, order, vp, query(50, 100), false, false)).toBe(-1);
  });
});
