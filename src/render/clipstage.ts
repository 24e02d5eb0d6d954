// The clip stage of the 3D rasterisers (pipeline.ts, texpipe.ts), written once: outcodes against the near and
// far planes and a guard band in homogeneous clip space, a triangle's trivial reject, Sutherland-Hodgman
// clipping of one triangle (core clipPolygonPlane per plane), and back-face culling of the screen polygon.
//
// Vertices in clip space are x, y, z, w followed by the caller's attributes (`stride` floats in all); the
// clipped polygon's new vertices interpolate every float linearly in clip space. Allocation-free.
import { clipPolygonPlane, NEAR_PLANE } from '../core/clip';
import { TRIANGLE_COORD_LIMIT } from './triangles';

export type Cull = 'none' | 'back' | 'front';

/** The outcode of a vertex that is not finite: every bit, so that its triangles are rejected, never drawn. */
export const OUTSIDE = 63;

type Plane = [number, number, number, number];
const guardL: Plane = [1, 0, 0, 1]; // guard band, G set per render: x >= -G w
const guardR: Plane = [-1, 0, 0, 1];
const guardB: Plane = [0, 1, 0, 1];
const guardT: Plane = [0, -1, 0, 1];
/** The planes in the order of the outcode bits: near (z >= -w), far (z <= w), then the guard band. */
const planes: readonly Plane[] = [[0, 0, 1, 1], [0, 0, -1, 1], guardL, guardR, guardB, guardT];

/**
 * Sets the guard band for a W×H viewport and returns it, G: |x|, |y| <= G·w in clip space keeps screen
 * coordinates well inside setupTriangle's limit of 2^14 pixels.
 */
export function setGuardBand(W: number, H: number): number {
  const G = Math.max(1, Math.min(64, (TRIANGLE_COORD_LIMIT / Math.max(W, H)) * 0.9 - 1));
  guardL[3] = guardR[3] = guardB[3] = guardT[3] = G;
  return G;
}

/** Outcode bits: near, far, then the four guard-band planes (G from setGuardBand). */
export function outcode(x: number, y: number, z: number, w: number, G: number): number {
  let c = 0;
  if (z + w < 0) c |= 1;
  if (w - z < 0) c |= 2;
  const gw = G * w;
  if (x < -gw) c |= 4;
  if (x > gw) c |= 8;
  if (y < -gw) c |= 16;
  if (y > gw) c |= 32;
  return c;
}

/** The vertex indices of the triangle that triangleCodes looked at. */
export const CORNERS = new Int32Array(3);

/**
 * Triangle t of `indices`: its vertex indices into CORNERS, and the OR of their outcodes (0: inside, no
 * clipping), or -1 when all three are outside one plane (trivially rejected). A RangeError for an index past
 * the nv vertices.
 */
export function triangleCodes(indices: Uint32Array, t: number, nv: number, codes: Uint8Array): number {
  const ia = indices[t * 3] ?? 0;
  const ib = indices[t * 3 + 1] ?? 0;
  const ic = indices[t * 3 + 2] ?? 0;
  if (ia >= nv || ib >= nv || ic >= nv)
    throw new RangeError(`mesh.indices: triangle ${t} names a vertex beyond ${nv - 1}`);
  CORNERS[0] = ia;
  CORNERS[1] = ib;
  CORNERS[2] = ic;
  const ca = codes[ia] ?? OUTSIDE;
  const cb = codes[ib] ?? OUTSIDE;
  const cc = codes[ic] ?? OUTSIDE;
  return (ca & cb & cc) !== 0 ? -1 : ca | cb | cc;
}

/**
 * Copies vertex i into slot `slot` of a clip polygon: its clip position (4 floats at clip[4i]) and its
 * `attrs` attributes (at attr[attrs·i]), 4 + attrs floats a slot.
 */
export function loadClipVertex(
  poly: Float64Array,
  slot: number,
  i: number,
  clip: ArrayLike<number>,
  attr: ArrayLike<number>,
  attrs: number,
): void {
  const o = slot * (4 + attrs);
  for (let k = 0; k < 4; k++) poly[o + k] = clip[i * 4 + k] ?? 0;
  for (let k = 0; k < attrs; k++) poly[o + 4 + k] = attr[i * attrs + k] ?? 0;
}

/**
 * Sutherland-Hodgman of the n-vertex polygon in `poly` against every plane whose outcode bit is in `mask`;
 * the result is back in `poly` (`tmp` is scratch of the same size: 9 vertices at most for a triangle).
 * Returns its vertex count (below 3: nothing is left).
 */
export function clipPolygon(
  poly: Float64Array,
  tmp: Float64Array,
  n: number,
  stride: number,
  mask: number,
): number {
  let src = poly;
  let dst = tmp;
  for (let k = 0; k < 6 && n > 0; k++) {
    if ((mask & (1 << k)) === 0) continue;
    n = clipPolygonPlane(src, n, stride, planes[k] ?? NEAR_PLANE, dst);
    const t = src;
    src = dst;
    dst = t;
  }
  if (src !== poly) poly.set(src.subarray(0, n * stride));
  return n;
}

/** Whether `cull` drops a polygon of this doubled signed area in y-down pixels (front faces are negative). */
function dropped(area: number, cull: Cull): boolean {
  // Counter-clockwise in NDC (y up) is clockwise, negative area, in these y-down pixels.
  return cull === 'back' ? area >= 0 : cull === 'front' ? area <= 0 : false;
}

/** Whether `cull` drops the screen triangle at offsets oa, ob, oc of `verts` (x, y there, pixels, y down). */
export function culled(verts: ArrayLike<number>, oa: number, ob: number, oc: number, cull: Cull): boolean {
  const xa = verts[oa] ?? 0;
  const ya = verts[oa + 1] ?? 0;
  const area =
    ((verts[ob] ?? 0) - xa) * ((verts[oc + 1] ?? 0) - ya) -
    ((verts[ob + 1] ?? 0) - ya) * ((verts[oc] ?? 0) - xa);
  return dropped(area, cull);
}

/** Whether `cull` drops the screen polygon of n vertices (x, y first, `stride` floats each): its fan's area. */
export function fanCulled(verts: ArrayLike<number>, n: number, stride: number, cull: Cull): boolean {
  if (cull === 'none') return false;
  const x0 = verts[0] ?? 0;
  const y0 = verts[1] ?? 0;
  let area = 0;
  for (let k = 1; k + 1 < n; k++) {
    const s1 = k * stride;
    const s2 = s1 + stride;
    area +=
      ((verts[s1] ?? 0) - x0) * ((verts[s2 + 1] ?? 0) - y0) -
      ((verts[s1 + 1] ?? 0) - y0) * ((verts[s2] ?? 0) - x0);
  }
  return dropped(area, cull);
}
