// 2D and 3D affine transformations in homogeneous coordinates, Euler angles, axis-angle (Rodrigues) and quaternions.
//
// Convention, everywhere: column vectors, p' = M · p, matrices stored column-major (gl-matrix). In a product
// M1 · M2 · ... · Mk the last factor acts first. Angles are radians. Every builder returns a new Float64Array.
import type {
  mat3,
  mat4,
  quat,
  ReadonlyMat3,
  ReadonlyMat4,
  ReadonlyQuat,
  ReadonlyVec2,
  ReadonlyVec3,
  vec2,
  vec3,
} from 'gl-matrix';
import { requireFinite } from './errors';
import {
  identityN,
  mat3FromRows,
  mat4FromRows,
  multiplyN,
  normalize3,
  readMat3,
  readMat4,
  readVec,
  readVec3,
  toVec3,
  type Vec3Tuple,
} from './linalg';

type Axis2 = 'x' | 'y';
export type Axis3 = 'x' | 'y' | 'z';
export type Plane3 = 'xy' | 'yz' | 'xz';

function oneOf<T extends string>(name: string, v: T, allowed: readonly T[]): T {
  if (!allowed.includes(v)) {
    throw new RangeError(
      `${name} must be one of ${allowed.map((a) => `'${a}'`).join(', ')}, got ${String(v)}`,
    );
  }
  return v;
}

// ---------------------------------------------------------------------------------------------------------
// 2D (homogeneous mat3)

/** Translation by (tx, ty): the last column holds t. */
export function translate2(tx: number, ty: number): mat3 {
  requireFinite('tx', tx);
  requireFinite('ty', ty);
  return mat3FromRows([
    [1, 0, tx],
    [0, 1, ty],
    [0, 0, 1],
  ]);
}

/** Scaling by sx, sy about the origin. */
export function scale2(sx: number, sy: number): mat3 {
  requireFinite('sx', sx);
  requireFinite('sy', sy);
  return mat3FromRows([
    [sx, 0, 0],
    [0, sy, 0],
    [0, 0, 1],
  ]);
}

/** Counter-clockwise rotation by phi (radians) about the origin. */
export function rotate2(phi: number): mat3 {
  requireFinite('phi', phi);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  return mat3FromRows([
    [c, -s, 0],
    [s, c, 0],
    [0, 0, 1],
  ]);
}

/** 'x' mirrors across the x-axis (y -> -y), 'y' across the y-axis (x -> -x). */
export function reflect2(axis: Axis2): mat3 {
  oneOf('axis', axis, ['x', 'y']);
  return axis === 'x' ? scale2(1, -1) : scale2(-1, 1);
}

/** 'x': x' = x + n*y (the y column tilts towards x); 'y': y' = y + n*x. */
export function shear2(dir: Axis2, n: number): mat3 {
  oneOf('dir', dir, ['x', 'y']);
  requireFinite('n', n);
  return dir === 'x'
    ? mat3FromRows([
        [1, n, 0],
        [0, 1, 0],
        [0, 0, 1],
      ])
    : mat3FromRows([
        [1, 0, 0],
        [n, 1, 0],
        [0, 0, 1],
      ]);
}

/** The product M1 * M2 * ... * Mk (the last one acts first); no factors gives the identity. */
export function compose2(...ms: ReadonlyMat3[]): mat3 {
  let acc: number[] = [...identityN(3)];
  ms.forEach((m, i) => {
    acc = [...multiplyN(acc, readMat3(`ms[${i}]`, m), 3)];
  });
  return Float64Array.from(acc);
}

/**
 * Applies a homogeneous 2D transform to the point (x, y, 1) and divides by the resulting w.
 * A w of 0 (the point maps to infinity, only possible for a non-affine matrix) throws a RangeError.
 */
export function applyMat3ToPoint(m: ReadonlyMat3, p: ReadonlyVec2): vec2 {
  const a = readMat3('m', m);
  const [x = 0, y = 0] = readVec('p', p, 2);
  const col = (r: number): number => (a[r] ?? 0) * x + (a[3 + r] ?? 0) * y + (a[6 + r] ?? 0);
  const w = col(2);
  if (w === 0)
    throw new RangeError('the point maps to w = 0 (a point at infinity); only w != 0 can be divided out');
  return Float64Array.from([col(0) / w, col(1) / w]);
}

// ---------------------------------------------------------------------------------------------------------
// 3D (homogeneous mat4)

/** Translation by (tx, ty, tz). */
export function translate3(tx: number, ty: number, tz: number): mat4 {
  requireFinite('tx', tx);
  requireFinite('ty', ty);
  requireFinite('tz', tz);
  return mat4FromRows([
    [1, 0, 0, tx],
    [0, 1, 0, ty],
    [0, 0, 1, tz],
    [0, 0, 0, 1],
  ]);
}

/** Scaling by sx, sy, sz about the origin. */
export function scale3(sx: number, sy: number, sz: number): mat4 {
  requireFinite('sx', sx);
  requireFinite('sy', sy);
  requireFinite('sz', sz);
  return mat4FromRows([
    [sx, 0, 0, 0],
    [0, sy, 0, 0],
    [0, 0, sz, 0],
    [0, 0, 0, 1],
  ]);
}

/** Rotation by phi about a coordinate axis, counter-clockwise when looking down the axis towards the origin. */
export function rotate3(axis: Axis3, phi: number): mat4 {
  oneOf('axis', axis, ['x', 'y', 'z']);
  requireFinite('phi', phi);
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  switch (axis) {
    case 'x':
      return mat4FromRows([
        [1, 0, 0, 0],
        [0, c, -s, 0],
        [0, s, c, 0],
        [0, 0, 0, 1],
      ]);
    case 'y':
      // The sign of sin sits in the lower-left here: z x x = y, so +phi turns z towards x.
      return mat4FromRows([
        [c, 0, s, 0],
        [0, 1, 0, 0],
        [-s, 0, c, 0],
        [0, 0, 0, 1],
      ]);
    default:
      return mat4FromRows([
        [c, -s, 0, 0],
        [s, c, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]);
  }
}

/** Mirror in a coordinate plane: 'xy' negates z, 'yz' negates x, 'xz' negates y. */
export function reflect3(plane: Plane3): mat4 {
  oneOf('plane', plane, ['xy', 'yz', 'xz']);
  if (plane === 'xy') return scale3(1, 1, -1);
  if (plane === 'yz') return scale3(-1, 1, 1);
  return scale3(1, -1, 1);
}

/**
 * The lecture's shear matrices: the named axis's column tilts, the other columns stay.
 * 'x': y' = y + a*x, z' = z + b*x    'y': x' = x + a*y, z' = z + b*y    'z': x' = x + a*z, y' = y + b*z
 */
export function shear3(axis: Axis3, a: number, b: number): mat4 {
  oneOf('axis', axis, ['x', 'y', 'z']);
  requireFinite('a', a);
  requireFinite('b', b);
  switch (axis) {
    case 'x':
      return mat4FromRows([
        [1, 0, 0, 0],
        [a, 1, 0, 0],
        [b, 0, 1, 0],
        [0, 0, 0, 1],
      ]);
    case 'y':
      return mat4FromRows([
        [1, a, 0, 0],
        [0, 1, 0, 0],
        [0, b, 1, 0],
        [0, 0, 0, 1],
      ]);
    default:
      return mat4FromRows([
        [1, 0, a, 0],
        [0, 1, b, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]);
  }
}

/** The product M1 * M2 * ... * Mk (the last one acts first); no factors gives the identity. */
export function compose3(...ms: ReadonlyMat4[]): mat4 {
  let acc: number[] = [...identityN(4)];
  ms.forEach((m, i) => {
    acc = [...multiplyN(acc, readMat4(`ms[${i}]`, m), 4)];
  });
  return Float64Array.from(acc);
}

/** Applies a mat4 to the point (x, y, z, 1) and divides by w; w = 0 throws a RangeError. */
export function applyMat4ToPoint(m: ReadonlyMat4, p: ReadonlyVec3): vec3 {
  const a = readMat4('m', m);
  const [x, y, z] = readVec3('p', p);
  const row = (r: number): number =>
    (a[r] ?? 0) * x + (a[4 + r] ?? 0) * y + (a[8 + r] ?? 0) * z + (a[12 + r] ?? 0);
  const w = row(3);
  if (w === 0)
    throw new RangeError('the point maps to w = 0 (a point at infinity); only w != 0 can be divided out');
  return Float64Array.from([row(0) / w, row(1) / w, row(2) / w]);
}

// ---------------------------------------------------------------------------------------------------------
// Inverses

/** Inverse of an n x n column-major matrix by Gauss-Jordan with partial pivoting; throws when singular. */
function invertN(name: string, a: number[], n: number): Float64Array {
  const m = a.slice();
  const inv = [...identityN(n)];
  const at = (arr: number[], r: number, c: number): number => arr[c * n + r] ?? 0;
  const set = (arr: number[], r: number, c: number, v: number): void => {
    arr[c * n + r] = v;
  };
  // Relative to the largest entry, so a tiny but well-conditioned matrix (a scale by 1e-8) still inverts.
  const scale = Math.max(...a.map(Math.abs));
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(at(m, r, col)) > Math.abs(at(m, pivot, col))) pivot = r;
    const pv = at(m, pivot, col);
    if (scale === 0 || Math.abs(pv) <= 1e-12 * scale) {
      throw new RangeError(`${name} is singular (not invertible): its columns are linearly dependent`);
    }
    for (let c = 0; c < n; c++) {
      const t1 = at(m, col, c);
      set(m, col, c, at(m, pivot, c));
      set(m, pivot, c, t1);
      const t2 = at(inv, col, c);
      set(inv, col, c, at(inv, pivot, c));
      set(inv, pivot, c, t2);
    }
    for (let c = 0; c < n; c++) {
      set(m, col, c, at(m, col, c) / pv);
      set(inv, col, c, at(inv, col, c) / pv);
    }
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = at(m, r, col);
      if (f === 0) continue;
      for (let c = 0; c < n; c++) {
        set(m, r, c, at(m, r, c) - f * at(m, col, c));
        set(inv, r, c, at(inv, r, c) - f * at(inv, col, c));
      }
    }
  }
  return Float64Array.from(inv);
}

/** The inverse of a 2D homogeneous transform; a singular matrix (e.g. scale by 0) throws a RangeError. */
export function invert2(m: ReadonlyMat3): mat3 {
  return invertN('m', readMat3('m', m), 3);
}

/** The inverse of a 3D homogeneous transform; a singular matrix throws a RangeError. */
export function invert3(m: ReadonlyMat4): mat4 {
  return invertN('m', readMat4('m', m), 4);
}

// ---------------------------------------------------------------------------------------------------------
// Euler angles

/** Rx(alpha) * Ry(beta) * Rz(gamma): applied to a point, the z rotation acts first. */
export function eulerXYZ(alpha: number, beta: number, gamma: number): mat4 {
  return compose3(rotate3('x', alpha), rotate3('y', beta), rotate3('z', gamma));
}

/**
 * True when beta is within `tolerance` of ±90° (|cos beta| < tolerance): then Rx(alpha) and Rz(gamma) turn
 * about the same axis, one degree of freedom is lost and only alpha ± gamma is determined (gimbal lock).
 */
export function isGimbalLock(beta: number, tolerance = 1e-6): boolean {
  requireFinite('beta', beta);
  requireFinite('tolerance', tolerance);
  return Math.abs(Math.cos(beta)) < tolerance;
}

/**
 * Angles (alpha, beta, gamma) with eulerXYZ(alpha, beta, gamma) equal to the rotation part of m, beta in
 * [-90°, 90°]. In gimbal lock (|cos beta| < tolerance) gamma is set to 0 and alpha carries the whole turn.
 * m is assumed to be a rotation (its upper 3x3 orthonormal with determinant 1).
 */
export function eulerFromMat4(
  m: ReadonlyMat4,
  tolerance = 1e-6,
): { alpha: number; beta: number; gamma: number; gimbalLock: boolean } {
  const a = readMat4('m', m);
  const e = (r: number, c: number): number => a[c * 4 + r] ?? 0;
  // Row 0 of Rx Ry Rz is (cos b cos g, -cos b sin g, sin b); column 2 is (sin b, -sin a cos b, cos a cos b).
  const sb = Math.max(-1, Math.min(1, e(0, 2)));
  const cb = Math.hypot(e(0, 0), e(0, 1));
  const beta = Math.atan2(sb, cb);
  if (cb < tolerance) {
    // With gamma = 0: row 1 col 1 is cos a, row 2 col 1 is sin a, whatever the sign of sin b.
    return { alpha: Math.atan2(e(2, 1), e(1, 1)), beta, gamma: 0, gimbalLock: true };
  }
  return {
    alpha: Math.atan2(-e(1, 2), e(2, 2)),
    beta,
    gamma: Math.atan2(-e(0, 1), e(0, 0)),
    gimbalLock: false,
  };
}

// ---------------------------------------------------------------------------------------------------------
// Axis and angle (Rodrigues)

/** The pieces of Rodrigues' formula R = P + (I - P) cos(alpha) + Q sin(alpha), for the widget to show. */
interface RodriguesParts {
  /** The unit axis. */
  n: vec3;
  /** n nᵀ: projects onto the axis (the part that does not turn). */
  P: mat3;
  /** I - P: projects onto the plane perpendicular to the axis. */
  IminusP: mat3;
  /** [n]x, the cross-product matrix: Q v = n x v. */
  Q: mat3;
  cos: number;
  sin: number;
  /** The sum, as a 3x3 rotation. */
  R: mat3;
}

function unitAxis(axis: ReadonlyVec3): Vec3Tuple {
  const a = readVec3('axis', axis);
  return normalize3('axis', a);
}

/** The parts of Rodrigues' formula for a (not necessarily unit) axis; a zero axis throws a RangeError. */
export function rodriguesParts(axis: ReadonlyVec3, alpha: number): RodriguesParts {
  const n = unitAxis(axis);
  requireFinite('alpha', alpha);
  const [x, y, z] = n;
  const c = Math.cos(alpha);
  const s = Math.sin(alpha);
  const P = [
    [x * x, x * y, x * z],
    [y * x, y * y, y * z],
    [z * x, z * y, z * z],
  ];
  const Q = [
    [0, -z, y],
    [z, 0, -x],
    [-y, x, 0],
  ];
  const IminusP = P.map((row, r) => row.map((v, col) => (r === col ? 1 : 0) - v));
  const R = P.map((row, r) => row.map((v, col) => v + (IminusP[r]?.[col] ?? 0) * c + (Q[r]?.[col] ?? 0) * s));
  return {
    n: toVec3(n),
    P: mat3FromRows(P),
    IminusP: mat3FromRows(IminusP),
    Q: mat3FromRows(Q),
    cos: c,
    sin: s,
    R: mat3FromRows(R),
  };
}

/** Rotation by alpha about `axis` (normalised first) through the origin, by Rodrigues; a zero axis throws. */
export function axisAngle(axis: ReadonlyVec3, alpha: number): mat4 {
  const R = rodriguesParts(axis, alpha).R;
  const out = new Float64Array(16);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) out[c * 4 + r] = R[c * 3 + r] ?? 0;
  out[15] = 1;
  return out;
}

// ---------------------------------------------------------------------------------------------------------
// Quaternions (gl-matrix order: x, y, z, w)

function readQuat(name: string, q: ReadonlyQuat): [number, number, number, number] {
  const [x = 0, y = 0, z = 0, w = 0] = readVec(name, q, 4);
  const len = Math.hypot(x, y, z, w);
  if (!(len > 1e-300)) throw new RangeError(`${name} must be a non-zero quaternion`);
  return [x / len, y / len, z / len, w / len];
}

/** (x, y, z, w) = (n sin(alpha/2), cos(alpha/2)) with n = axis / |axis|; a zero axis throws a RangeError. */
export function quatFromAxisAngle(axis: ReadonlyVec3, alpha: number): quat {
  const [x, y, z] = unitAxis(axis);
  requireFinite('alpha', alpha);
  const s = Math.sin(alpha / 2);
  return Float64Array.from([x * s, y * s, z * s, Math.cos(alpha / 2)]);
}

/** The rotation matrix of q; q is normalised first (a zero quaternion throws), so q and -q give the same. */
export function quatToMat4(q: ReadonlyQuat): mat4 {
  const [x, y, z, w] = readQuat('q', q);
  return mat4FromRows([
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0],
    [0, 0, 0, 1],
  ]);
}

/**
 * Spherical linear interpolation along the shorter arc: when a . b < 0, b is replaced by -b (the same
 * rotation), so t = 1 may give -b. Inputs are normalised first; the result has unit length. For nearly
 * equal quaternions sin(theta) vanishes, and normalised linear interpolation is used instead (error ~ theta²).
 */
export function slerp(a: ReadonlyQuat, b: ReadonlyQuat, t: number): quat {
  const qa = readQuat('a', a);
  let qb = readQuat('b', b);
  requireFinite('t', t);
  let d = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
  if (d < 0) {
    qb = [-qb[0], -qb[1], -qb[2], -qb[3]];
    d = -d;
  }
  let wa: number;
  let wb: number;
  if (d > 1 - 1e-10) {
    wa = 1 - t;
    wb = t;
  } else {
    const theta = Math.acos(d);
    const s = Math.sin(theta);
    wa = Math.sin((1 - t) * theta) / s;
    wb = Math.sin(t * theta) / s;
  }
  const out = qa.map((v, i) => wa * v + wb * (qb[i] ?? 0));
  const len = Math.hypot(...out);
  return Float64Array.from(out.map((v) => v / len));
}

// ---------------------------------------------------------------------------------------------------------
// Display

/** The entries of a mat3 row by row (as the lecture prints it), e.g. for a matrix table in a widget. */
export function mat3Rows(m: ReadonlyMat3): number[][] {
  const a = readMat3('m', m);
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => a[c * 3 + r] ?? 0));
}

/** The entries of a mat4 row by row. */
export function mat4Rows(m: ReadonlyMat4): number[][] {
  const a = readMat4('m', m);
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => a[c * 4 + r] ?? 0));
}
