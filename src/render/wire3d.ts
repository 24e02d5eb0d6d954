// A minimal 3D view for the transformation widgets: a camera from the core's lookAt and perspective, points projected
// to device pixels, a box drawn with flat-shaded faces (back faces culled, so a convex box needs no sorting) and
// arrows for axes. Scratch arrays at module scope: a frame allocates nothing.
import { mat4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { compose3, lookAt, perspective } from '../core';
import type { RGBA, View2D } from './scene2d';

const mvp = new Float64Array(16);
const pt = new Float64Array(3);
const faceX = new Float64Array(4);
const faceY = new Float64Array(4);
// The box's 8 corners projected: device x, y and clip w.
const cornerX = new Float64Array(8);
const cornerY = new Float64Array(8);
const cornerW = new Float64Array(8);
const shade: RGBA = { r: 0, g: 0, b: 0, a: 1 };

// Faces of the unit cube [-1, 1]³ as corner indices (corner i has x = bit 0, y = bit 1, z = bit 2), counter-clockwise
// seen from outside, with the axis their normal points along (0 = x, 1 = y, 2 = z).
const FACES: ReadonlyArray<readonly [number, number, number, number, number]> = [
  [1, 3, 7, 5, 0],
  [0, 4, 6, 2, 0],
  [2, 6, 7, 3, 1],
  [0, 1, 5, 4, 1],
  [4, 5, 7, 6, 2],
  [0, 2, 3, 1, 2],
];

export class Camera3D {
  /** projection · view */
  readonly viewProj = new Float64Array(16);
  /** Unit vector from the target towards the eye (the headlight's direction). */
  readonly toEye: [number, number, number] = [0, 0, 1];
  width = 1;
  height = 1;

  /** Looks from `eye` at `target`; fovY in radians; the aspect is taken from the framebuffer size. */
  set(
    eye: ReadonlyVec3,
    target: ReadonlyVec3,
    up: ReadonlyVec3,
    fovY: number,
    width: number,
    height: number,
  ): void {
    this.width = width;
    this.height = height;
    const { view, w } = lookAt(eye, target, up);
    this.toEye[0] = w[0] ?? 0;
    this.toEye[1] = w[1] ?? 0;
    this.toEye[2] = w[2] ?? 1;
    this.viewProj.set(compose3(perspective(fovY, width / height, 0.1, 100), view));
  }

  /** Projects model point p through viewProj·model into pt (device x, y; w); false behind the camera. */
  private project(m: ArrayLike<number>, x: number, y: number, z: number): boolean {
    const cx = (m[0] ?? 0) * x + (m[4] ?? 0) * y + (m[8] ?? 0) * z + (m[12] ?? 0);
    const cy = (m[1] ?? 0) * x + (m[5] ?? 0) * y + (m[9] ?? 0) * z + (m[13] ?? 0);
    const cw = (m[3] ?? 0) * x + (m[7] ?? 0) * y + (m[11] ?? 0) * z + (m[15] ?? 0);
    pt[2] = cw;
    if (!(cw > 1e-6)) return false;
    // NDC to device pixels, y down (as ndcToViewport).
    pt[0] = ((cx / cw + 1) / 2) * this.width;
    pt[1] = ((1 - cy / cw) / 2) * this.height;
    return true;
  }

  /** Device coordinates of a model point under `model`; [NaN, NaN] behind the camera. */
  toDevice(model: ReadonlyMat4, x: number, y: number, z: number): [number, number] {
    mat4.multiply(mvp, this.viewProj, model);
    return this.project(mvp, x, y, z) ? [pt[0] ?? NaN, pt[1] ?? NaN] : [NaN, NaN];
  }

  /** A segment between two model points. */
  line(view: View2D, model: ReadonlyMat4, a: ReadonlyVec3, b: ReadonlyVec3, c: RGBA, width = 2): void {
    mat4.multiply(mvp, this.viewProj, model);
    if (!this.project(mvp, a[0] ?? 0, a[1] ?? 0, a[2] ?? 0)) return;
    const ax = pt[0] ?? 0;
    const ay = pt[1] ?? 0;
    if (!this.project(mvp, b[0] ?? 0, b[1] ?? 0, b[2] ?? 0)) return;
    view.lineDev(ax, ay, pt[0] ?? 0, pt[1] ?? 0, c, width);
  }

  /** A polyline through n model points packed as x, y, z triples. */
  polyline(view: View2D, model: ReadonlyMat4, xyz: ArrayLike<number>, n: number, c: RGBA, width = 2): void {
    mat4.multiply(mvp, this.viewProj, model);
    let px = NaN;
    let py = NaN;
    for (let i = 0; i < n; i++) {
      const ok = this.project(mvp, xyz[3 * i] ?? 0, xyz[3 * i + 1] ?? 0, xyz[3 * i + 2] ?? 0);
      const x = ok ? (pt[0] ?? NaN) : NaN;
      const y = ok ? (pt[1] ?? NaN) : NaN;
      if (i > 0 && Number.isFinite(px) && Number.isFinite(x)) view.lineDev(px, py, x, y, c, width);
      px = x;
      py = y;
    }
  }

  /**
   * A box with half extents (hx, hy, hz) about the model origin: faces in the colour of the axis their normal
   * points along, darker the more they turn away; back faces are culled by their screen winding.
   */
  box(
    view: View2D,
    model: ReadonlyMat4,
    hx: number,
    hy: number,
    hz: number,
    axisColors: readonly [RGBA, RGBA, RGBA],
    edge: RGBA,
  ): void {
    mat4.multiply(mvp, this.viewProj, model);
    for (let i = 0; i < 8; i++) {
      const ok = this.project(mvp, i & 1 ? hx : -hx, i & 2 ? hy : -hy, i & 4 ? hz : -hz);
      cornerX[i] = ok ? (pt[0] ?? NaN) : NaN;
      cornerY[i] = ok ? (pt[1] ?? NaN) : NaN;
      cornerW[i] = pt[2] ?? 0;
    }
    for (const [a, b, c, d, axis] of FACES) {
      faceX[0] = cornerX[a] ?? NaN;
      faceY[0] = cornerY[a] ?? NaN;
      faceX[1] = cornerX[b] ?? NaN;
      faceY[1] = cornerY[b] ?? NaN;
      faceX[2] = cornerX[c] ?? NaN;
      faceY[2] = cornerY[c] ?? NaN;
      faceX[3] = cornerX[d] ?? NaN;
      faceY[3] = cornerY[d] ?? NaN;
      // Signed area in device pixels (y down): counter-clockwise from outside shows as negative when facing us.
      let area = 0;
      for (let k = 0, j = 3; k < 4; j = k++)
        area += (faceX[j] ?? 0) * (faceY[k] ?? 0) - (faceX[k] ?? 0) * (faceY[j] ?? 0);
      if (!(area < 0)) continue;
      const base = axisColors[axis] ?? edge;
      // Flat shading with a headlight: the face normal is the model's axis column, compared with the view direction.
      const nx = model[axis * 4] ?? 0;
      const ny = model[axis * 4 + 1] ?? 0;
      const nz = model[axis * 4 + 2] ?? 0;
      const nl = Math.hypot(nx, ny, nz) || 1;
      const w = 0.4 + 0.6 * Math.abs((nx * this.toEye[0] + ny * this.toEye[1] + nz * this.toEye[2]) / nl);
      shade.r = base.r * w;
      shade.g = base.g * w;
      shade.b = base.b * w;
      view.fillDev(faceX, faceY, 4, shade);
      for (let k = 0, j = 3; k < 4; j = k++)
        view.lineDev(faceX[j] ?? 0, faceY[j] ?? 0, faceX[k] ?? 0, faceY[k] ?? 0, edge, 1.5);
    }
  }

  /** An arrow from the model origin along `dir` (model units), with a head in device pixels. */
  arrow(view: View2D, model: ReadonlyMat4, dx: number, dy: number, dz: number, c: RGBA, width = 3): void {
    mat4.multiply(mvp, this.viewProj, model);
    if (!this.project(mvp, 0, 0, 0)) return;
    const ax = pt[0] ?? 0;
    const ay = pt[1] ?? 0;
    if (!this.project(mvp, dx, dy, dz)) return;
    const bx = pt[0] ?? 0;
    const by = pt[1] ?? 0;
    const len = Math.hypot(bx - ax, by - ay);
    view.lineDev(ax, ay, bx, by, c, width);
    if (len < 4) return;
    const ux = (bx - ax) / len;
    const uy = (by - ay) / len;
    const hl = Math.min(14, len * 0.4);
    faceX[0] = bx + ux * 2;
    faceY[0] = by + uy * 2;
    faceX[1] = bx - ux * hl - uy * hl * 0.45;
    faceY[1] = by - uy * hl + ux * hl * 0.45;
    faceX[2] = bx - ux * hl + uy * hl * 0.45;
    faceY[2] = by - uy * hl - ux * hl * 0.45;
    view.fillDev(faceX, faceY, 3, c);
  }
}
