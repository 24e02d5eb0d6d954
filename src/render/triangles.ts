// Fast path for triangles: edge functions in fixed point, depth test and Gouraud colour, straight into a framebuffer.
import { LITTLE_ENDIAN, type Framebuffer } from './framebuffer';

/** Floats per vertex in fillTriangle's vertex array: x, y (framebuffer pixels, row down), z, r, g, b. */
export const TRIANGLE_VERTEX_STRIDE = 6;

/**
 * Vertices snap to 1/256 pixel, as hardware rasterisers snap to a subpixel grid: the edge functions are
 * then integers, exact in a double, so the fill rule never depends on rounding.
 */
export const SUBPIXEL = 256;

/** The guard band: |x|, |y| <= 2^14 pixels keeps every edge-function value below 2^48 (exact, see below). */
export const TRIANGLE_COORD_LIMIT = 2 ** 14;

/** One triangle's planes, handed from the set-up to the row loop (see fillRows). */
const P = new Float64Array(28);

/** Cold path, kept out of fillTriangle so that the hot function stays small enough to inline. */
function badVertex(verts: ArrayLike<number>, offsets: readonly number[]): never {
  for (const o of offsets) {
    for (const [k, what] of [
      [0, 'x'],
      [1, 'y'],
    ] as const) {
      const v = verts[o + k];
      if (v === undefined || !(Math.abs(v) <= TRIANGLE_COORD_LIMIT)) {
        throw new RangeError(
          `fillTriangle: vertex ${what} must be a finite number with |${what}| <= 2^14, got ${String(v)}`,
        );
      }
    }
  }
  throw new RangeError('fillTriangle: bad vertex');
}

/** A colour channel in [0, 1] (NaN gives 0), scaled to 0..255 plus 0.5 so that `| 0` rounds. */
function channel(v: number | undefined): number {
  const c = v !== undefined && v > 0 ? (v < 1 ? v : 1) : 0;
  return c * 255 + 0.5;
}

/**
 * One triangle's set-up, shared by every triangle rasteriser (fillTriangle here, the pipeline's per-pixel
 * path, and so the shading widgets that render through the pipeline): written by setupTriangle, read right
 * after it (a Float64Array, so no heap numbers cross).
 *   TRI_X0..TRI_Y1  the candidate pixels x0..x1, y0..y1 (inclusive, clipped to the framebuffer)
 *   TRI_AREA2       twice the area, in subpixels², > 0
 *   TRI_SWAPPED     1 when b and c were swapped to make the order counter-clockwise, else 0
 *   TRI_EDGES + 4k  edge k's A, B, C and fill-rule bias: E_k(i, j) = A·i·SUBPIXEL + B·j·SUBPIXEL + C at
 *                   pixel (x0 + i, y0 + j), positive inside; edge 0 is b→c (the weight of a), edge 1 c→a
 *                   (of b), edge 2 a→b (of c), in the swapped order. E + bias >= 0 is the fill rule.
 */
export const TRI = new Float64Array(18);
export const TRI_X0 = 0;
export const TRI_Y0 = 1;
export const TRI_X1 = 2;
export const TRI_Y1 = 3;
export const TRI_AREA2 = 4;
export const TRI_SWAPPED = 5;
export const TRI_EDGES = 6;

/**
 * Snaps the screen triangle at offsets oa, ob, oc of `verts` (x, y there in framebuffer pixels, pixel centres
 * at integers, y = row) to SUBPIXEL,
 * and writes its edge functions, fill-rule biases and candidate pixels on a w×h framebuffer into TRI.
 * Returns 0 when nothing can be covered (zero or NaN area, or no candidate pixel), else 1. The caller checks
 * the coordinate limit. No loop here: it runs once per triangle before the caller's loop function.
 */
export function setupTriangle(
  verts: ArrayLike<number>,
  oa: number,
  ob: number,
  oc: number,
  w: number,
  h: number,
): number {
  // Offsets, not coordinates, as arguments: doubles passed to a call that is not inlined are boxed.
  const xa = Math.round((verts[oa] ?? NaN) * SUBPIXEL);
  const ya = Math.round((verts[oa + 1] ?? NaN) * SUBPIXEL);
  let xb = Math.round((verts[ob] ?? NaN) * SUBPIXEL);
  let yb = Math.round((verts[ob + 1] ?? NaN) * SUBPIXEL);
  let xc = Math.round((verts[oc] ?? NaN) * SUBPIXEL);
  let yc = Math.round((verts[oc + 1] ?? NaN) * SUBPIXEL);
  let area2 = (xb - xa) * (yc - ya) - (yb - ya) * (xc - xa);
  let swapped = 0;
  if (area2 < 0) {
    // Make the order counter-clockwise (in the numbers, y taken as up) so that the interior is positive.
    let t = xb;
    xb = xc;
    xc = t;
    t = yb;
    yb = yc;
    yc = t;
    area2 = -area2;
    swapped = 1;
  }
  if (!(area2 > 0)) return 0;
  // Pixel centres at integers, min-inclusive and max-exclusive: candidates are ceil(min)..ceil(max) - 1.
  const x0 = Math.max(0, Math.ceil(Math.min(xa, xb, xc) / SUBPIXEL));
  const x1 = Math.min(w - 1, Math.ceil(Math.max(xa, xb, xc) / SUBPIXEL) - 1);
  const y0 = Math.max(0, Math.ceil(Math.min(ya, yb, yc) / SUBPIXEL));
  const y1 = Math.min(h - 1, Math.ceil(Math.max(ya, yb, yc) / SUBPIXEL) - 1);
  if (x0 > x1 || y0 > y1) return 0;
  // E(P) = A·Px + B·Py + C per edge, interior positive; A, B in subpixel units, P in subpixels measured from
  // the first candidate pixel (x0, y0). The local origin keeps the numbers small: for a triangle of
  // on-screen size they stay int32, and E at (x0, y0) is just C. The "0 +" tells the JIT that a -0 from a
  // product (0 times a negative) does not matter: without it V8 deoptimises this function on the first -0.
  const ox = x0 * SUBPIXEL;
  const oy = y0 * SUBPIXEL;
  const lxa = xa - ox;
  const lya = ya - oy;
  const lxb = xb - ox;
  const lyb = yb - oy;
  const lxc = xc - ox;
  const lyc = yc - oy;
  const A0 = lyb - lyc;
  const B0 = lxc - lxb;
  const A1 = lyc - lya;
  const B1 = lxa - lxc;
  const A2 = lya - lyb;
  const B2 = lxb - lxa;
  TRI[TRI_X0] = x0;
  TRI[TRI_Y0] = y0;
  TRI[TRI_X1] = x1;
  TRI[TRI_Y1] = y1;
  TRI[TRI_AREA2] = area2;
  TRI[TRI_SWAPPED] = swapped;
  // The fill rule as a bias on integers: E + bias >= 0 means E > 0, or E == 0 on an owned edge (interior
  // towards +x, or a horizontal edge with interior towards +y).
  TRI[TRI_EDGES] = A0;
  TRI[TRI_EDGES + 1] = B0;
  TRI[TRI_EDGES + 2] = 0 + lxb * lyc - lyb * lxc;
  TRI[TRI_EDGES + 3] = A0 > 0 || (A0 === 0 && B0 > 0) ? 0 : -1;
  TRI[TRI_EDGES + 4] = A1;
  TRI[TRI_EDGES + 5] = B1;
  TRI[TRI_EDGES + 6] = 0 + lxc * lya - lyc * lxa;
  TRI[TRI_EDGES + 7] = A1 > 0 || (A1 === 0 && B1 > 0) ? 0 : -1;
  TRI[TRI_EDGES + 8] = A2;
  TRI[TRI_EDGES + 9] = B2;
  TRI[TRI_EDGES + 10] = 0 + lxa * lyb - lya * lxb;
  TRI[TRI_EDGES + 11] = A2 > 0 || (A2 === 0 && B2 > 0) ? 0 : -1;
  return 1;
}

/**
 * Rasterises the screen-space triangle of vertices ia, ib, ic of `verts` (TRIANGLE_VERTEX_STRIDE floats
 * each: x, y in framebuffer pixels with pixel centres at integers and y = row, z, and r, g, b in [0, 1])
 * into `fb`: a pixel is written where its centre is covered (the CORE_API fill rule on the snapped
 * vertices, either winding; in these y-down coordinates the Direct3D top-left rule) and z < fb.depth
 * (smaller is nearer). Colour and z are interpolated linearly in screen space (Gouraud). The covered
 * set equals rasterizeTriangle on the same (x, row) numbers, clipped to the framebuffer. Returns the
 * number of covered pixels (before the depth test). Allocates nothing.
 */
export function fillTriangle(
  fb: Framebuffer,
  verts: ArrayLike<number>,
  ia: number,
  ib: number,
  ic: number,
): number {
  const oa = ia * TRIANGLE_VERTEX_STRIDE;
  let ob = ib * TRIANGLE_VERTEX_STRIDE;
  let oc = ic * TRIANGLE_VERTEX_STRIDE;
  const fxa = verts[oa] ?? NaN;
  const fya = verts[oa + 1] ?? NaN;
  const fxb = verts[ob] ?? NaN;
  const fyb = verts[ob + 1] ?? NaN;
  const fxc = verts[oc] ?? NaN;
  const fyc = verts[oc + 1] ?? NaN;
  const L = TRIANGLE_COORD_LIMIT;
  // One test for all six (NaN fails every comparison).
  if (!(
    fxa >= -L &&
    fxa <= L &&
    fya >= -L &&
    fya <= L &&
    fxb >= -L &&
    fxb <= L &&
    fyb >= -L &&
    fyb <= L &&
    fxc >= -L &&
    fxc <= L &&
    fyc >= -L &&
    fyc <= L
  )) {
    badVertex(verts, [oa, ob, oc]);
  }
  if (setupTriangle(verts, oa, ob, oc, fb.width, fb.height) === 0) return 0;
  if (TRI[TRI_SWAPPED] === 1) {
    const t = ob;
    ob = oc;
    oc = t;
  }
  const w = fb.width;
  // Int32s for the index arithmetic in fillRows (a double index costs there).
  const x0 = (TRI[TRI_X0] as number) | 0;
  const x1 = (TRI[TRI_X1] as number) | 0;
  const y0 = (TRI[TRI_Y0] as number) | 0;
  const y1 = (TRI[TRI_Y1] as number) | 0;
  const area2 = TRI[TRI_AREA2] as number;
  const A0 = TRI[TRI_EDGES] as number;
  const B0 = TRI[TRI_EDGES + 1] as number;
  const C0 = TRI[TRI_EDGES + 2] as number;
  const bias0 = TRI[TRI_EDGES + 3] as number;
  const A1 = TRI[TRI_EDGES + 4] as number;
  const B1 = TRI[TRI_EDGES + 5] as number;
  const C1 = TRI[TRI_EDGES + 6] as number;
  const bias1 = TRI[TRI_EDGES + 7] as number;
  const A2 = TRI[TRI_EDGES + 8] as number;
  const B2 = TRI[TRI_EDGES + 9] as number;
  const C2 = TRI[TRI_EDGES + 10] as number;
  const bias2 = TRI[TRI_EDGES + 11] as number;
  const step0 = A0 * SUBPIXEL;
  const step1 = A1 * SUBPIXEL;
  const step2 = A2 * SUBPIXEL;

  // Attributes as planes over the pixel grid: q = (E0·qa + E1·qb + E2·qc) / area2.
  const inv = 1 / area2;
  const za = verts[oa + 2] ?? 0;
  const zb = verts[ob + 2] ?? 0;
  const zc = verts[oc + 2] ?? 0;
  const ra = channel(verts[oa + 3]);
  const ga = channel(verts[oa + 4]);
  const ba = channel(verts[oa + 5]);
  const rb = channel(verts[ob + 3]);
  const gb = channel(verts[ob + 4]);
  const bb = channel(verts[ob + 5]);
  const rc = channel(verts[oc + 3]);
  const gc = channel(verts[oc + 4]);
  const bc = channel(verts[oc + 5]);
  const s0 = step0 * inv;
  const s1 = step1 * inv;
  const s2 = step2 * inv;
  const dz = s0 * za + s1 * zb + s2 * zc;
  const dr = s0 * ra + s1 * rb + s2 * rc;
  const dg = s0 * ga + s1 * gb + s2 * gc;
  const db = s0 * ba + s1 * bb + s2 * bc;

  // The planes at the first candidate pixel (x0, y0), and their change per row.
  const rowStep0 = B0 * SUBPIXEL;
  const rowStep1 = B1 * SUBPIXEL;
  const rowStep2 = B2 * SUBPIXEL;
  const l0 = C0 * inv;
  const l1 = C1 * inv;
  const l2 = C2 * inv;
  const t0 = rowStep0 * inv;
  const t1 = rowStep1 * inv;
  const t2 = rowStep2 * inv;
  const z00 = l0 * za + l1 * zb + l2 * zc;
  const r00 = l0 * ra + l1 * rb + l2 * rc;
  const g00 = l0 * ga + l1 * gb + l2 * gc;
  const b00 = l0 * ba + l1 * bb + l2 * bc;
  const dzRow = t0 * za + t1 * zb + t2 * zc;
  const drRow = t0 * ra + t1 * rb + t2 * rc;
  const dgRow = t0 * ga + t1 * gb + t2 * gc;
  const dbRow = t0 * ba + t1 * bb + t2 * bc;

  // f = E + bias at the first candidate pixel: integers below 2^48, so exact.
  P[LO_COUNT] = 0;
  P[HI_COUNT] = 0;
  P[DY_MIN] = 0;
  P[DY_MAX] = y1 - y0;
  placeEdge(C0 + bias0, step0, rowStep0);
  placeEdge(C1 + bias1, step1, rowStep1);
  placeEdge(C2 + bias2, step2, rowStep2);
  // Unused slots get an edge that never binds (a triangle has one or two edges of each kind).
  if (P[LO_COUNT] === 1) {
    P[LO + 3] = 0;
    P[LO + 4] = 1;
    P[LO + 5] = 0;
  }
  if (P[HI_COUNT] === 1) {
    P[HI + 3] = 2 ** 40;
    P[HI + 4] = 1;
    P[HI + 5] = 0;
  }
  P[ATTR] = z00;
  P[ATTR + 1] = dzRow;
  P[ATTR + 2] = dz;
  P[ATTR + 3] = r00;
  P[ATTR + 4] = drRow;
  P[ATTR + 5] = dr;
  P[ATTR + 6] = g00;
  P[ATTR + 7] = dgRow;
  P[ATTR + 8] = dg;
  P[ATTR + 9] = b00;
  P[ATTR + 10] = dbRow;
  P[ATTR + 11] = db;
  return fillRows(fb.color, fb.depth, w, x0, y0, x1 - x0);
}

// The hand-over from the set-up to the row loop, in P (a Float64Array: no heap numbers):
//   LO..LO+5   two edges with step > 0 (they bound a row's span from below): f, step, rowStep each
//   HI..HI+5   two edges with step < 0 (from above): f, -step, rowStep each
//   ATTR..+11  z, r, g, b: the plane at (x0, y0), per row, per pixel
//   DY_MIN, DY_MAX: the rows (counted from y0) that a horizontal edge lets through
// Edge numbers are scaled by 2^-16: exact (a power of two), the same quotients, and rarely integers, so
// that the JIT's first impression of them is "double" and not "small integer" (which a large triangle
// later overflows, a deoptimisation).
const LO = 0;
const HI = 6;
const ATTR = 12;
const LO_COUNT = 24;
const HI_COUNT = 25;
const DY_MIN = 26;
const DY_MAX = 27;
const EDGE_SCALE = 2 ** -16;

/** Files one edge for fillRows by the sign of its step; a horizontal edge clips the rows instead. */
function placeEdge(f: number, step: number, rowStep: number): void {
  if (step > 0) {
    const o = LO + (P[LO_COUNT] === 0 ? 0 : 3);
    P[o] = f * EDGE_SCALE;
    P[o + 1] = step * EDGE_SCALE;
    P[o + 2] = rowStep * EDGE_SCALE;
    P[LO_COUNT] = (P[LO_COUNT] as number) + 1;
  } else if (step < 0) {
    const o = HI + (P[HI_COUNT] === 0 ? 0 : 3);
    P[o] = f * EDGE_SCALE;
    P[o + 1] = -step * EDGE_SCALE;
    P[o + 2] = rowStep * EDGE_SCALE;
    P[HI_COUNT] = (P[HI_COUNT] as number) + 1;
  } else if (rowStep > 0) {
    // f + dy·rowStep >= 0 from dy = ceil(-f / rowStep) on (exact: see fillRows).
    P[DY_MIN] = Math.max(P[DY_MIN] as number, Math.ceil(-f / rowStep));
  } else {
    P[DY_MAX] = Math.min(P[DY_MAX] as number, Math.floor(f / -rowStep));
  }
}

/**
 * The rows of one triangle, set up by fillTriangle in P. A function of its own, and the set-up has no loop:
 * V8 (Node 20) that deoptimised one big function whose loops had been compiled on stack replacement left
 * it in the slow tier for the rest of a run, at a third of the speed. And no rare branch here: every
 * comparison runs on every call, so none meets a case after compilation that it had not seen before.
 */
function fillRows(
  color: Uint32Array,
  depth: Float32Array,
  w: number,
  x0: number,
  y0: number,
  last: number,
): number {
  const fa = P[LO] as number;
  const sa = P[LO + 1] as number;
  const ra = P[LO + 2] as number;
  const fb = P[LO + 3] as number;
  const sb = P[LO + 4] as number;
  const rb = P[LO + 5] as number;
  const fc = P[HI] as number;
  const sc = P[HI + 1] as number;
  const rc = P[HI + 2] as number;
  const fd = P[HI + 3] as number;
  const sd = P[HI + 4] as number;
  const rd = P[HI + 5] as number;
  const z00 = P[ATTR] as number;
  const dzRow = P[ATTR + 1] as number;
  const dz = P[ATTR + 2] as number;
  const r00 = P[ATTR + 3] as number;
  const drRow = P[ATTR + 4] as number;
  const dr = P[ATTR + 5] as number;
  const g00 = P[ATTR + 6] as number;
  const dgRow = P[ATTR + 7] as number;
  const dg = P[ATTR + 8] as number;
  const b00 = P[ATTR + 9] as number;
  const dbRow = P[ATTR + 10] as number;
  const db = P[ATTR + 11] as number;
  const twoLo = P[LO_COUNT] === 2;
  const dyMin = P[DY_MIN] as number;
  const dyMax = P[DY_MAX] as number;
  if (dyMin > dyMax) return 0;
  let covered = 0;
  for (let dy = dyMin | 0; dy <= dyMax; dy++) {
    // The row's span from each edge: f + k·step >= 0, f computed afresh from dy (exact products: integers
    // below 2^53 times 2^-16). The quotient's ceil/floor is exact because a non-integer quotient lies at
    // least 1/|step| from an integer, far more than its rounding error.
    const qa = Math.ceil(-(fa + dy * ra) / sa);
    const qc = Math.floor((fc + dy * rc) / sc);
    let lo: number;
    let hi: number;
    // Two edges on one side and one on the other (or one each and a horizontal one): the third
    // division only where there is a third edge. Both cases are common, so both are compiled.
    if (twoLo) {
      lo = Math.max(0, qa, Math.ceil(-(fb + dy * rb) / sb));
      hi = Math.min(last, qc);
    } else {
      lo = Math.max(0, qa);
      hi = Math.min(last, qc, Math.floor((fd + dy * rd) / sd));
    }
    if (lo > hi) continue;
    // Now 0 <= lo <= hi <= last: int32s for the index arithmetic (| 0 also turns a -0 into 0).
    const l = lo | 0;
    const n = hi | 0;
    covered += n - l + 1;
    // Attributes at the span's first pixel from the planes (a product per row, no drift across rows).
    let z = z00 + dy * dzRow + l * dz;
    let r = r00 + dy * drRow + l * dr;
    let g = g00 + dy * dgRow + l * dg;
    let b = b00 + dy * dbRow + l * db;
    const base = (y0 + dy) * w + x0;
    const end = base + n;
    // Two copies of the pixel loop with the byte order as literals: shift amounts read from module
    // variables cost about 15% here (the bundler turns module constants into mutable vars).
    if (LITTLE_ENDIAN) {
      for (let i = base + l; i <= end; i++) {
        if (z < (depth[i] as number)) {
          depth[i] = z;
          color[i] = 0xff000000 | (r | 0) | ((g | 0) << 8) | ((b | 0) << 16);
        }
        z += dz;
        r += dr;
        g += dg;
        b += db;
      }
    } else {
      for (let i = base + l; i <= end; i++) {
        if (z < (depth[i] as number)) {
          depth[i] = z;
          color[i] = ((r | 0) << 24) | ((g | 0) << 16) | ((b | 0) << 8) | 0xff;
        }
        z += dz;
        r += dr;
        g += dg;
        b += db;
      }
    }
  }
  return covered;
}
