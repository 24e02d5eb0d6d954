// The "Interpolating rotations" model: two orientations as Euler angles, the fraction t, and the paths that lerp of
// the angles and slerp of the quaternions take between them.
import type { mat4, quat } from 'gl-matrix';
import { degToRad, type EulerAngles, eulerXYZ, lerpEuler, quatFromMat4, slerpEuler } from '../../core';
import { defaults, num, type ParamValues } from '../../services/params';

export const params = {
  a1: num(0, -180, 180, 'a1', 1),
  b1: num(0, -90, 90, 'b1', 1),
  c1: num(0, -180, 180, 'c1', 1),
  a2: num(-120, -180, 180, 'a2', 1),
  b2: num(60, -90, 90, 'b2', 1),
  c2: num(-150, -180, 180, 'c2', 1),
  t: num(0.5, 0, 1, 't', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type Key = keyof Params;
export interface State {
  p: Params;
}
export type Action = { type: 'set'; key: Key; value: number } | { type: 'swap' };

/** The stepper walks t in twentieths. */
export const T_STEPS = 20;

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set':
      return { p: { ...s.p, [a.key]: params[a.key].coerce(a.value) } };
    case 'swap':
      return { p: { ...s.p, a1: s.p.a2, b1: s.p.b2, c1: s.p.c2, a2: s.p.a1, b2: s.p.b1, c2: s.p.c1 } };
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

export function startAngles(p: Params): EulerAngles {
  return [degToRad(p.a1), degToRad(p.b1), degToRad(p.c1)];
}
export function endAngles(p: Params): EulerAngles {
  return [degToRad(p.a2), degToRad(p.b2), degToRad(p.c2)];
}

export type Method = 'lerp' | 'slerp';

/** The orientation at t by either method. */
export function orientationAt(p: Params, method: Method, t: number): mat4 {
  return method === 'lerp'
    ? lerpEuler(startAngles(p), endAngles(p), t)
    : slerpEuler(startAngles(p), endAngles(p), t).m;
}

/** The rotation angle (radians) from the start orientation to R: from the trace of R_startᵀ·R. */
export function turnedFromStart(p: Params, R: mat4): number {
  const S = eulerXYZ(...startAngles(p));
  let tr = 0;
  // trace(Sᵀ R) = Σ over the 3×3 entries of S ⊙ R.
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) tr += (S[c * 4 + r] ?? 0) * (R[c * 4 + r] ?? 0);
  return Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2)));
}

/** The path of the tip of the body's x-axis (length `len`) for t from 0 to 1 in n samples, packed xyz. */
export function tipPath(p: Params, method: Method, n = 65, len = 1.7): Float64Array {
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const m = orientationAt(p, method, i / (n - 1));
    out[3 * i] = (m[0] ?? 0) * len;
    out[3 * i + 1] = (m[1] ?? 0) * len;
    out[3 * i + 2] = (m[2] ?? 0) * len;
  }
  return out;
}

/** The two end quaternions (x, y, z, w) with w ≥ 0, and the angle θ between them on the 4D sphere (shorter arc). */
export function endQuats(p: Params): { qa: quat; qb: quat; theta: number } {
  const qa = quatFromMat4(eulerXYZ(...startAngles(p)));
  const qb = quatFromMat4(eulerXYZ(...endAngles(p)));
  let d = 0;
  for (let i = 0; i < 4; i++) d += (qa[i] ?? 0) * (qb[i] ?? 0);
  return { qa, qb, theta: Math.acos(Math.min(1, Math.abs(d))) };
}
