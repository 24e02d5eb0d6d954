// Rotations compared: a quaternion from a rotation matrix, Euler-angle interpolation beside slerp, and the
// gimbal-lock reading of Rx(α)·Ry(±90°)·Rz(γ). Convention: column vectors, gl-matrix storage, quaternions (x, y, z, w).
import type { mat4, quat, ReadonlyMat4, ReadonlyQuat } from 'gl-matrix';
import { requireFinite } from './errors';
import { readMat4, readVec } from './linalg';
import { eulerXYZ, quatToMat4, slerp } from './transform';

/**
 * The unit quaternion (x, y, z, w) of a rotation matrix (its upper 3×3), with w ≥ 0 (of q and −q, the one with the
 * non-negative scalar). Shepperd's method: divide by the largest of the four candidates, so no small divisor.
 */
export function quatFromMat4(m: ReadonlyMat4): quat {
  const a = readMat4('m', m);
  const e = (r: number, c: number): number => a[c * 4 + r] ?? 0;
  const m00 = e(0, 0),
    m11 = e(1, 1),
    m22 = e(2, 2);
  const tr = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tr > 0) {
    const s = 2 * Math.sqrt(tr + 1);
    w = s / 4;
    x = (e(2, 1) - e(1, 2)) / s;
    y = (e(0, 2) - e(2, 0)) / s;
    z = (e(1, 0) - e(0, 1)) / s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    x = s / 4;
    w = (e(2, 1) - e(1, 2)) / s;
    y = (e(0, 1) + e(1, 0)) / s;
    z = (e(0, 2) + e(2, 0)) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    y = s / 4;
    w = (e(0, 2) - e(2, 0)) / s;
    x = (e(0, 1) + e(1, 0)) / s;
    z = (e(1, 2) + e(2, 1)) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    z = s / 4;
    w = (e(1, 0) - e(0, 1)) / s;
    x = (e(0, 2) + e(2, 0)) / s;
    y = (e(1, 2) + e(2, 1)) / s;
  }
  const len = Math.hypot(x, y, z, w);
  const sg = w < 0 ? -1 : 1;
  return Float64Array.from([(sg * x) / len, (sg * y) / len, (sg * z) / len, (sg * w) / len]);
}

export type EulerAngles = readonly [alpha: number, beta: number, gamma: number];

/** The rotation halfway (fraction t) between two Euler triples by interpolating the three angles linearly. */
export function lerpEuler(a: EulerAngles, b: EulerAngles, t: number): mat4 {
  requireFinite('t', t);
  const [a0 = 0, a1 = 0, a2 = 0] = readVec('a', a, 3);
  const [b0 = 0, b1 = 0, b2 = 0] = readVec('b', b, 3);
  return eulerXYZ(a0 + (b0 - a0) * t, a1 + (b1 - a1) * t, a2 + (b2 - a2) * t);
}

/** The same two orientations joined by slerp of their quaternions (the shorter arc). */
export function slerpEuler(a: EulerAngles, b: EulerAngles, t: number): { q: quat; m: mat4 } {
  const qa = quatFromMat4(eulerXYZ(a[0], a[1], a[2]));
  const qb = quatFromMat4(eulerXYZ(b[0], b[1], b[2]));
  const q = slerp(qa, qb, t);
  return { q, m: quatToMat4(q) };
}

/** The rotation angle of a unit quaternion (the turn it makes, in [0, π]). */
export function quatAngle(q: ReadonlyQuat): number {
  const [x = 0, y = 0, z = 0, w = 0] = readVec('q', q, 4);
  const len = Math.hypot(x, y, z, w);
  if (!(len > 0)) throw new RangeError('q must be a non-zero quaternion');
  return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w));
}

/**
 * At β = ±90°, Rx(α)·Ry(β)·Rz(γ) = Rx(α ± γ)·Ry(β): α and γ turn about the same axis and only their sum (β = +90°)
 * or difference (β = −90°) matters. Returns that combined angle, or null away from gimbal lock.
 */
export function gimbalCombined(alpha: number, beta: number, gamma: number, tolerance = 1e-6): number | null {
  requireFinite('alpha', alpha);
  requireFinite('gamma', gamma);
  if (Math.abs(Math.cos(beta)) >= tolerance) return null;
  return Math.sin(beta) > 0 ? alpha + gamma : alpha - gamma;
}
