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

/** The viewing-direction form of the test: d · n with d = a − eye (from the viewer); visible when d · n < 0. */
export function viewDirectionDot(a: vec3, b: vec3, c: vec3, direction: vec3): number {
  requireFiniteVec('direction', direction);
  const { normal } = backFaceTest(a, b, c, a);
  return direction[0] * normal[0] + direction[1] * normal[1] + direction[2] * normal[2];
}

/**
 * The winding test in screen space: twice the signed area of the triangle's perspective image, for a pinhole
 * camera at `eye` looking along `forward` with `up` (screen x to the right, y up, image plane at distance 1).
 * Positive is counter-clockwise on screen: a front face. Its sign equals that of (eye − a) · n whenever all
 * three vertices lie in front of the eye; null when one does not (the pipeline clips those first).
 */
export function screenWinding(a: vec3, b: vec3, c: vec3, eye: vec3, forward: vec3, up: vec3): number | null {
  for (const [name, v] of [
    ['a', a],
    ['b', b],
    ['c', c],
    ['eye', eye],
    ['forward', forward],
    ['up', up],
  ] as const)
    requireFiniteVec(name, v);
  const fl = Math.hypot(forward[0], forward[1], forward[2]);
  if (fl === 0) throw new RangeError('forward must not be the zero vector');
  const f = [forward[0] / fl, forward[1] / fl, forward[2] / fl];
  // right = forward × up, then up' = right × forward: an orthonormal camera basis.
  let rx = f[1]! * up[2] - f[2]! * up[1];
  let ry = f[2]! * up[0] - f[0]! * up[2];
  let rz = f[0]! * up[1] - f[1]! * up[0];
  const rl = Math.hypot(rx, ry, rz);
  if (rl === 0) throw new RangeError('up must not be parallel to forward');
  rx /= rl;
  ry /= rl;
  rz /= rl;
  const ux = ry * f[2]! - rz * f[1]!;
  const uy = rz * f[0]! - rx * f[2]!;
  const uz = rx * f[1]! - ry * f[0]!;
  const project = (p: vec3): [number, number] | null => {
    const px = p[0] - eye[0];
    const py = p[1] - eye[1];
    const pz = p[2] - eye[2];
    const depth = px * f[0]! + py * f[1]! + pz * f[2]!;
    if (!(depth > 0)) return null;
    return [(px * rx + py * ry + pz * rz) / depth, (px * ux + py * uy + pz * uz) / depth];
  };
  const pa = project(a);
  const pb = project(b);
  const pc = project(c);
  if (pa === null || pb === null || pc === null) return null;
  return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
}

/** One layer of a stack of transparent layers: a straight colour and its opacity. */
export interface BlendLayer {
  color: RGB;
  alpha: number;
}

/** One step of compositing back to front: the colour before and after laying `layer` over it. */
export interface BlendStep {
  layer: number;
  before: RGB;
  after: RGB;
  alpha: number;
}

/** The summary's P = (1 − α)·B + α·O applied layer by layer, back (first) to front (last). */
export function* blendSteps(background: RGB, layers: readonly BlendLayer[]): Generator<BlendStep> {
  let c = blendOver(background, background, 0);
  for (let i = 0; i < layers.length; i++) {
    const l = layers[i] as BlendLayer;
    const after = blendOver(c, l.color, l.alpha);
    yield { layer: i, before: c, after, alpha: l.alpha };
    c = after;
  }
}

/** The colour after compositing all layers, back (first) to front (last), over an opaque background. */
export function blendLayers(background: RGB, layers: readonly BlendLayer[]): RGB {
  let c = blendOver(background, background, 0);
  for (const s of blendSteps(background, layers)) c = s.after;
  return c;
}
