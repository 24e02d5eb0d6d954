// Visibility and transparency: the back-face test in the summary's form, and alpha compositing ("over") in
// straight and premultiplied form.
import type { vec3 } from 'gl-matrix';
import type { RGB } from './colour';
import { requireFinite, requireFiniteVec } from './errors';

/** A colour with coverage; in `overPremultiplied` r, g, b are already multiplied by a. */
export interface RGBA {
  r: number;
  g: number;
  b: number;
  a: number;
}

/** The two numbers of the back-face test, for a widget that shows both forms. */
export interface BackFaceTest {
  /** n = (b − a) × (c − a): the front is the side from which a, b, c run counter-clockwise. */
  normal: [number, number, number];
  /** (eye − a) · n: the summary's "dot product > 0 is visible" with the vector towards the viewer. */
  towardsEye: number;
  backFace: boolean;
}

/** The back-face test with its intermediate numbers (vectors in any one space, e.g. world or camera). */
export function backFaceTest(a: vec3, b: vec3, c: vec3, eye: vec3): BackFaceTest {
  requireFiniteVec('a', a);
  requireFiniteVec('b', b);
  requireFiniteVec('c', c);
  requireFiniteVec('eye', eye);
  const ux = b[0] - a[0];
  const uy = b[1] - a[1];
  const uz = b[2] - a[2];
  const vx = c[0] - a[0];
  const vy = c[1] - a[1];
  const vz = c[2] - a[2];
  const normal: [number, number, number] = [uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx];
  const towardsEye = (eye[0] - a[0]) * normal[0] + (eye[1] - a[1]) * normal[1] + (eye[2] - a[2]) * normal[2];
  return { normal, towardsEye, backFace: towardsEye <= 0 };
}

/**
 * True when the triangle a, b, c turns its back to the eye: (eye − a) · n ≤ 0 with n = (b − a) × (c − a).
 * (With the viewing direction d = a − eye instead, the visible side is d · n < 0: the sign flips.)
 */
export function isBackFace(a: vec3, b: vec3, c: vec3, eye: vec3): boolean {
  return backFaceTest(a, b, c, eye).backFace;
}

function requireUnit(name: string, v: number): number {
  requireFinite(name, v);
  if (v < 0 || v > 1) throw new RangeError(`${name} must lie in [0, 1], got ${v}`);
  return v;
}

/** The summary's P = (1 − α)·B + α·O per channel: object O with opacity α over the background B. */
export function blendOver(background: RGB, object: RGB, alpha: number): RGB {
  requireUnit('alpha', alpha);
  for (const k of ['r', 'g', 'b'] as const) {
    requireFinite(`background.${k}`, background[k]);
    requireFinite(`object.${k}`, object[k]);
  }
  const t = 1 - alpha;
  return {
    r: t * background.r + alpha * object.r,
    g: t * background.g + alpha * object.g,
    b: t * background.b + alpha * object.b,
  };
}

/** Porter and Duff's "src over dst" on premultiplied colours: C = C_src + (1 − a_src)·C_dst, likewise a. */
export function overPremultiplied(src: RGBA, dst: RGBA): RGBA {
  requireUnit('src.a', src.a);
  requireUnit('dst.a', dst.a);
  for (const k of ['r', 'g', 'b'] as const) {
    requireFinite(`src.${k}`, src[k]);
    requireFinite(`dst.${k}`, dst[k]);
  }
  const t = 1 - src.a;
  return { r: src.r + t * dst.r, g: src.g + t * dst.g, b: src.b + t * dst.b, a: src.a + t * dst.a };
}

/** A straight (non-premultiplied) colour with opacity, premultiplied. */
export function premultiply(c: RGB, alpha: number): RGBA {
  requireUnit('alpha', alpha);
  return { r: c.r * alpha, g: c.g * alpha, b: c.b * alpha, a: alpha };
}
