// Stereo rendering: the two eyes' cameras (parallel with off-axis frusta, or toed in), screen parallax and the
// vergence angle.
import { mat4 } from 'gl-matrix';
import { requireFinite } from './errors';

export interface StereoParams {
  /** Interocular distance (scene units, e.g. metres: 0.063). */
  ipd: number;
  /** Distance of the zero-parallax (screen) plane in front of the head. */
  convergence: number;
  /** Vertical field of view of the symmetric (head) frustum, radians. */
  fovY: number;
  aspect: number;
  near: number;
  far: number;
  mode: 'off-axis' | 'toe-in';
}

function check(p: StereoParams): void {
  requireFinite('ipd', p.ipd);
  requireFinite('convergence', p.convergence);
  requireFinite('fovY', p.fovY);
  requireFinite('aspect', p.aspect);
  requireFinite('near', p.near);
  requireFinite('far', p.far);
  if (p.ipd < 0) throw new RangeError(`ipd must not be negative, got ${p.ipd}`);
  if (p.convergence <= 0) throw new RangeError(`convergence must be positive, got ${p.convergence}`);
  if (!(p.fovY > 0 && p.fovY < Math.PI)) throw new RangeError(`fovY must lie in (0, π), got ${p.fovY}`);
  if (p.aspect <= 0) throw new RangeError(`aspect must be positive, got ${p.aspect}`);
  if (!(p.near > 0 && p.far > p.near)) {
    throw new RangeError(`need 0 < near < far, got near ${p.near}, far ${p.far}`);
  }
  if (p.mode !== 'off-axis' && p.mode !== 'toe-in') {
    throw new RangeError(`mode must be 'off-axis' or 'toe-in', got ${String(p.mode)}`);
  }
}

/**
 * One eye's view and projection. The head sits at the origin looking down −z, y up; the eye at x = −ipd/2
 * (left) or +ipd/2 (right). 'off-axis': parallel eyes whose asymmetric frusta share the window of the
 * symmetric frustum at distance `convergence` (no vertical parallax anywhere). 'toe-in': each eye's symmetric
 * frustum turned to look at (0, 0, −convergence) (keystone and vertical parallax off the centre).
 */
export function stereoCamera(eye: 'left' | 'right', p: StereoParams): { view: mat4; projection: mat4 } {
  check(p);
  if (eye !== 'left' && eye !== 'right')
    throw new RangeError(`eye must be 'left' or 'right', got ${String(eye)}`);
  const ex = eye === 'left' ? -p.ipd / 2 : p.ipd / 2;
  const view = mat4.create();
  const projection = mat4.create();
  if (p.mode === 'toe-in') {
    mat4.lookAt(view, [ex, 0, 0], [0, 0, -p.convergence], [0, 1, 0]);
    mat4.perspective(projection, p.fovY, p.aspect, p.near, p.far);
    return { view, projection };
  }
  mat4.fromTranslation(view, [-ex, 0, 0]);
  // The shared window at z = −convergence, in the eye's own x, scaled back to the near plane.
  const halfH = p.convergence * Math.tan(p.fovY / 2);
  const halfW = halfH * p.aspect;
  const s = p.near / p.convergence;
  mat4.frustum(projection, (-halfW - ex) * s, (halfW - ex) * s, -halfH * s, halfH * s, p.near, p.far);
  return { view, projection };
}

/** Screen parallax ipd·(1 − screenDistance / objectDistance): 0 on the screen, → ipd far away, < 0 in front. */
export function screenParallax(ipd: number, screenDistance: number, objectDistance: number): number {
  requireFinite('ipd', ipd);
  requireFinite('screenDistance', screenDistance);
  requireFinite('objectDistance', objectDistance);
  if (screenDistance <= 0) throw new RangeError(`screenDistance must be positive, got ${screenDistance}`);
  if (objectDistance <= 0) throw new RangeError(`objectDistance must be positive, got ${objectDistance}`);
  return ipd * (1 - screenDistance / objectDistance);
}

/** The angle between the two eyes' lines of sight to a point straight ahead: 2·atan(ipd / (2·distance)). */
export function vergenceAngle(ipd: number, distance: number): number {
  requireFinite('ipd', ipd);
  requireFinite('distance', distance);
  if (ipd < 0) throw new RangeError(`ipd must not be negative, got ${ipd}`);
  if (distance <= 0) throw new RangeError(`distance must be positive, got ${distance}`);
  return 2 * Math.atan(ipd / (2 * distance));
}

export type Eye = 'left' | 'right';
export type V3 = readonly [number, number, number];

/**
 * Where a world point lands in one eye's image: NDC x and y (y up, [−1, 1] across the image) and the clip w
 * (the point's depth in front of that eye). Null when the point is not in front of the eye (w ≤ 0).
 */
export function stereoProject(
  eye: Eye,
  p: StereoParams,
  point: V3,
): { x: number; y: number; w: number } | null {
  const { view, projection } = stereoCamera(eye, p);
  const m = mat4.multiply(mat4.create(), projection, view);
  const [x, y, z] = point;
  requireFinite('point x', x);
  requireFinite('point y', y);
  requireFinite('point z', z);
  const cx = (m[0] ?? 0) * x + (m[4] ?? 0) * y + (m[8] ?? 0) * z + (m[12] ?? 0);
  const cy = (m[1] ?? 0) * x + (m[5] ?? 0) * y + (m[9] ?? 0) * z + (m[13] ?? 0);
  const cw = (m[3] ?? 0) * x + (m[7] ?? 0) * y + (m[11] ?? 0) * z + (m[15] ?? 0);
  if (!(cw > 0)) return null;
  return { x: cx / cw, y: cy / cw, w: cw };
}

/**
 * The corners of the window both eyes share in 'off-axis' mode: the symmetric head frustum's cross-section at
 * z = −convergence, in the order bottom-left, bottom-right, top-right, top-left.
 */
export function screenWindow(p: StereoParams): [number, number, number][] {
  check(p);
  const halfH = p.convergence * Math.tan(p.fovY / 2);
  const halfW = halfH * p.aspect;
  const z = -p.convergence;
  return [
    [-halfW, -halfH, z],
    [halfW, -halfH, z],
    [halfW, halfH, z],
    [-halfW, halfH, z],
  ];
}

/**
 * Parallax of a world point between the two images, in pixels of a `widthPx × heightPx` image: horizontal
 * x_right − x_left and vertical y_left − y_right (y up). Off-axis gives vertical 0 everywhere; toe-in gives
 * vertical parallax off the image's centre lines (the keystone). Null when the point is behind either eye.
 */
export function stereoParallaxPx(
  p: StereoParams,
  point: V3,
  widthPx: number,
  heightPx: number,
): { horizontal: number; vertical: number } | null {
  requireFinite('widthPx', widthPx);
  requireFinite('heightPx', heightPx);
  if (!(widthPx > 0 && heightPx > 0)) throw new RangeError('the image size must be positive');
  const l = stereoProject('left', p, point);
  const r = stereoProject('right', p, point);
  if (l === null || r === null) return null;
  return { horizontal: ((r.x - l.x) * widthPx) / 2, vertical: ((l.y - r.y) * heightPx) / 2 };
}

/**
 * The distances at which the vergence angle differs from the screen's by `maxAngle` (radians; the "1° rule"
 * uses 1°): objects between `near` and `far` are comfortable to fuse. `far` is Infinity where even parallel
 * lines of sight stay within the limit.
 */
export function comfortRange(
  ipd: number,
  screenDistance: number,
  maxAngle: number,
): { near: number; far: number } {
  requireFinite('maxAngle', maxAngle);
  if (!(maxAngle > 0 && maxAngle < Math.PI / 2))
    throw new RangeError(`maxAngle must lie in (0, π/2), got ${maxAngle}`);
  const screen = vergenceAngle(ipd, screenDistance);
  if (ipd === 0) return { near: 0, far: Infinity };
  const toDistance = (angle: number): number => ipd / (2 * Math.tan(angle / 2));
  const near = screen + maxAngle >= Math.PI ? 0 : toDistance(screen + maxAngle);
  const far = screen - maxAngle <= 0 ? Infinity : toDistance(screen - maxAngle);
  return { near, far };
}

/** The vergence–accommodation conflict in dioptres: |1/D_object − 1/D_screen| (the eye focuses on the screen). */
export function accommodationConflict(screenDistance: number, objectDistance: number): number {
  requireFinite('screenDistance', screenDistance);
  requireFinite('objectDistance', objectDistance);
  if (screenDistance <= 0 || objectDistance <= 0) throw new RangeError('distances must be positive');
  return Math.abs(1 / objectDistance - 1 / screenDistance);
}
