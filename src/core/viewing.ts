// The viewing transformation (camera basis u, v, w) and OpenGL-style projection matrices, clip space to NDC to viewport.
//
// OpenGL conventions: the camera looks down -z, near and far are positive distances, NDC is [-1, 1]^3 with
// depth -1 at the near plane. Column vectors, column-major storage, as everywhere in the core.
import type { mat4, ReadonlyMat4, ReadonlyVec3, ReadonlyVec4, vec3, vec4 } from 'gl-matrix';
import { requireFinite } from './errors';
import {
  cross3,
  dot3,
  length3,
  mat4FromRows,
  readMat4,
  readVec,
  readVec3,
  toVec3,
  type Vec3Tuple,
} from './linalg';

/** The camera basis and the viewing matrix (world -> camera). */
interface LookAt {
  u: vec3;
  v: vec3;
  w: vec3;
  view: mat4;
}

/**
 * The lecture's viewing transformation: g = target - eye, w = -g/|g|, u = (up x w)/|up x w|, v = w x u.
 * The view matrix has rows u, v, w and translation (-u.e, -v.e, -w.e): dot products with the whole eye
 * vector (the summary's "-uᵀe_x" lost that). eye == target, or up parallel to g (or zero), throws a RangeError.
 */
export function lookAt(eye: ReadonlyVec3, target: ReadonlyVec3, up: ReadonlyVec3): LookAt {
  const e = readVec3('eye', eye);
  const t = readVec3('target', target);
  const up3 = readVec3('up', up);
  const g: Vec3Tuple = [t[0] - e[0], t[1] - e[1], t[2] - e[2]];
  const gl = length3(g);
  if (!(gl > 0))
    throw new RangeError('eye and target must differ: the viewing direction g = target - eye is zero');
  const w: Vec3Tuple = [-g[0] / gl, -g[1] / gl, -g[2] / gl];
  const ux = cross3(up3, w);
  const ul = length3(ux);
  // Relative test: |up x w| = |up| sin(angle), so this asks for an angle of more than ~1e-10 rad.
  if (!(ul > 1e-10 * length3(up3))) {
    throw new RangeError('up must be non-zero and not parallel to the viewing direction g = target - eye');
  }
  const u: Vec3Tuple = [ux[0] / ul, ux[1] / ul, ux[2] / ul];
  const v = cross3(w, u);
  const view = mat4FromRows([
    [u[0], u[1], u[2], -dot3(u, e)],
    [v[0], v[1], v[2], -dot3(v, e)],
    [w[0], w[1], w[2], -dot3(w, e)],
    [0, 0, 0, 1],
  ]);
  return { u: toVec3(u), v: toVec3(v), w: toVec3(w), view };
}

function requireDistinct(nameA: string, a: number, nameB: string, b: number): void {
  if (a === b) throw new RangeError(`${nameA} and ${nameB} must differ, both are ${a}`);
}

function requireNearFar(n: number, f: number): void {
  if (!(n > 0)) throw new RangeError(`near must be a positive distance, got ${n}`);
  if (!(f > n)) throw new RangeError(`far must be greater than near (${n}), got ${f}`);
}

/**
 * Orthographic projection of the box [l, r] x [b, t] x [-n, -f] onto NDC [-1, 1]^3 (the same numbers as
 * gl-matrix's mat4.ortho). The last row is 0 0 0 1 (the summary's ± belongs to the perspective matrix).
 * n and f are distances in front of the camera, 0 <= n < f (n = 0 is allowed here: no division by z);
 * glOrtho would also take a negative near, the app does not, so depth always grows away from the camera.
 */
export function ortho(l: number, r: number, b: number, t: number, n: number, f: number): mat4 {
  for (const [name, v] of [
    ['l', l],
    ['r', r],
    ['b', b],
    ['t', t],
    ['n', n],
    ['f', f],
  ] as const)
    requireFinite(name, v);
  requireDistinct('l', l, 'r', r);
  requireDistinct('b', b, 't', t);
  if (!(n >= 0)) throw new RangeError(`near must be a distance >= 0 in front of the camera, got ${n}`);
  if (!(f > n)) throw new RangeError(`far must be greater than near (${n}), got ${f}`);
  return mat4FromRows([
    [2 / (r - l), 0, 0, -(r + l) / (r - l)],
    [0, 2 / (t - b), 0, -(t + b) / (t - b)],
    [0, 0, 2 / (n - f), -(f + n) / (f - n)],
    [0, 0, 0, 1],
  ]);
}

/**
 * Perspective projection of the frustum with near-plane window [l, r] x [b, t] at z = -n and far plane at
 * z = -f (gl-matrix's mat4.frustum). The last row is (0, 0, -1, 0): w_clip = -z, the distance in front of
 * the camera. Needs 0 < n < f, l != r, b != t.
 */
export function frustum(l: number, r: number, b: number, t: number, n: number, f: number): mat4 {
  for (const [name, v] of [
    ['l', l],
    ['r', r],
    ['b', b],
    ['t', t],
    ['n', n],
    ['f', f],
  ] as const)
    requireFinite(name, v);
  requireDistinct('l', l, 'r', r);
  requireDistinct('b', b, 't', t);
  requireNearFar(n, f);
  return mat4FromRows([
    [(2 * n) / (r - l), 0, (r + l) / (r - l), 0],
    [0, (2 * n) / (t - b), (t + b) / (t - b), 0],
    [0, 0, -(f + n) / (f - n), (-2 * f * n) / (f - n)],
    [0, 0, -1, 0],
  ]);
}

/**
 * Symmetric perspective projection (gl-matrix's mat4.perspective with a finite far plane): fovY is the
 * full vertical field of view in radians, 0 < fovY < π; aspect = width / height > 0; 0 < n < f.
 */
export function perspective(fovY: number, aspect: number, n: number, f: number): mat4 {
  for (const [name, v] of [
    ['fovY', fovY],
    ['aspect', aspect],
    ['n', n],
    ['f', f],
  ] as const)
    requireFinite(name, v);
  if (!(fovY > 0 && fovY < Math.PI))
    throw new RangeError(`fovY must lie strictly between 0 and π radians, got ${fovY}`);
  if (!(aspect > 0)) throw new RangeError(`aspect (width / height) must be positive, got ${aspect}`);
  requireNearFar(n, f);
  const t = n * Math.tan(fovY / 2);
  const r = t * aspect;
  return frustum(-r, r, -t, t, n, f);
}

/** M · (x, y, z, 1) for a point (vec3) or M · p for a homogeneous vec4: the clip coordinates, not divided. */
export function transformPoint4(m: ReadonlyMat4, p: ReadonlyVec3 | ReadonlyVec4): vec4 {
  const a = readMat4('m', m);
  const q = p.length === 3 ? [...readVec3('p', p), 1] : readVec('p', p, 4);
  const out = new Float64Array(4);
  for (let r = 0; r < 4; r++) {
    let s = 0;
    for (let c = 0; c < 4; c++) s += (a[c * 4 + r] ?? 0) * (q[c] ?? 0);
    out[r] = s;
  }
  return out;
}

/** The perspective divide: (x, y, z) / w. w = 0 throws a RangeError (clip such points before dividing). */
export function clipToNdc(clip: ReadonlyVec4): vec3 {
  const [x = 0, y = 0, z = 0, w = 0] = readVec('clip', clip, 4);
  if (w === 0)
    throw new RangeError(
      'clip w must be non-zero for the perspective divide (the point lies in the camera plane)',
    );
  return Float64Array.from([x / w, y / w, z / w]);
}

/** True when an NDC point lies in the view volume [-1, 1]^3 (within `eps`). */
export function insideNdc(ndc: ReadonlyVec3, eps = 0): boolean {
  return readVec3('ndc', ndc).every((c) => c >= -1 - eps && c <= 1 + eps);
}

/**
 * NDC -> viewport in the framebuffer's y-down screen coordinates: x to the right, y downwards, depth in
 * [0, 1] (0 at the near plane, as glDepthRange(0, 1)). Pixel (i, j) is the unit cell centred on (i, j), so the
 * viewport spans [-0.5, width - 0.5] x [-0.5, height - 0.5]: NDC (-1, 1) is the top-left corner of pixel
 * (0, 0), and pixel centres sit where OpenGL puts them. width and height must be positive integers.
 */
export function ndcToViewport(ndc: ReadonlyVec3, width: number, height: number): vec3 {
  const [x, y, z] = readVec3('ndc', ndc);
  for (const [name, v] of [
    ['width', width],
    ['height', height],
  ] as const) {
    if (!Number.isInteger(v) || v <= 0)
      throw new RangeError(`${name} must be a positive integer, got ${String(v)}`);
  }
  return Float64Array.from([((x + 1) / 2) * width - 0.5, ((1 - y) / 2) * height - 0.5, (z + 1) / 2]);
}

/** The planes of the summary's two simple projections, before any frustum: z = 0 and z = 1. */
export type SimplePlane = 'z0' | 'z1';

/**
 * The summary's simple projection matrices: onto the plane z = 0 along z (orthographic: drop z, the third row
 * is zero) and through the origin onto the plane z = 1 (perspective: the last row copies z into w, so the
 * divide by w = z gives (x/z, y/z, 1)). Here the eye looks along +z, as the summary's +1 in the last row says.
 */
export function simpleProjectionMatrix(plane: SimplePlane): mat4 {
  return plane === 'z0'
    ? mat4FromRows([
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 0, 0],
        [0, 0, 0, 1],
      ])
    : mat4FromRows([
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 1, 0],
      ]);
}

interface SimpleProjection {
  /** M · (x, y, z, 1), before the divide. */
  homogeneous: vec4;
  /** The image on the plane (homogeneous / w), or null where w = 0 (a point in the eye's plane z = 0). */
  point: vec3 | null;
  /** w < 0: the point lies behind the eye (z < 0); its image on z = 1 is mirrored through the origin. */
  behind: boolean;
}

/**
 * A point through one of the summary's simple projections: 'z0' gives (x, y, 0) for every point; 'z1' gives
 * (x/z, y/z, 1) for z ≠ 0 (null for z = 0, behind for z < 0). A non-finite coordinate throws a RangeError.
 */
export function projectOntoPlane(plane: SimplePlane, p: ReadonlyVec3): SimpleProjection {
  const homogeneous = transformPoint4(simpleProjectionMatrix(plane), p);
  const w = homogeneous[3] ?? 0;
  const point = w === 0 ? null : clipToNdc(homogeneous);
  return { homogeneous, point, behind: w < 0 };
}
