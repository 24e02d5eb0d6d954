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

/** One triangle's attribute planes, handed from the set-up to the row loop (see fillRows; attributePlane). */
const P = new Float64Array(12);
/** The same planes for other row loops (render/fragments): attributePlane writes value, per row, per pixel. */
export const TRI_PLANES = P;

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
 * path, the textured pipeline, and so the widgets that render through them): written by setupTriangle, read
 * right after it (a Float64Array, so no heap numbers cross).
 *   TRI_X0..TRI_Y1  the candidate pixels x0..x1, y0..y1 (inclusive, clipped to the framebuffer)
 *   TRI_AREA2       twice the area, in subpixels², > 0
 *   TRI_SWAPPED     1 when b and c were swapped to make the order counter-clockwise, else 0
 *   TRI_EDGES + 4k  edge k's A, B, C and fill-rule bias: E_k(i, j) = A·i·SUBPIXEL + B·j·SUBPIXEL + C at
 *                   pixel (x0 + i, y0 + j), positive inside; edge 0 is b→c (the weight of a), edge 1 c→a
 *                   (of b), edge 2 a→b (of c), in the swapped order. E + bias >= 0 is the fill rule.
 *   TRI_ROW0, TRI_ROW1  the rows dy (counted from y0) that can hold a covered pixel; rowSpan(dy) gives the
 *                   covered columns of one of them (the edges filed for it from TRI_SPANS on).
 */
export const TRI = new Float64Array(34);
export const TRI_X0 = 0;
export const TRI_Y0 = 1;
export const TRI_X1 = 2;
export const TRI_Y1 = 3;
export const TRI_AREA2 = 4;
export const TRI_SWAPPED = 5;
export const TRI_EDGES = 6;
export const TRI_ROW0 = 18;
/** The offsets of b and c as setupTriangle took them: swapped when TRI_SWAPPED is 1 (the order of the edges). */
export const TRI_BC = new Int32Array(2);
export const TRI_ROW1 = 19;
// The edges filed by the sign of their step (fileEdge): LO two edges with step > 0 (they bound a row's span
// from below), HI two with step < 0 (from above), f, |step| and rowStep each; then how many of each.
const LO = 20;
const HI = 26;
const LO_COUNT = 32;
const HI_COUNT = 33;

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
  TRI_BC[0] = ob;
  TRI_BC[1] = oc;
  if (area2 < 0) {
    TRI_BC[0] = oc;
    TRI_BC[1] = ob;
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
  const C0 = 0 + lxb * lyc - lyb * lxc;
  const C1 = 0 + lxc * lya - lyc * lxa;
  const C2 = 0 + lxa * lyb - lya * lxb;
  const bias0 = A0 > 0 || (A0 === 0 && B0 > 0) ? 0 : -1;
  const bias1 = A1 > 0 || (A1 === 0 && B1 > 0) ? 0 : -1;
  const bias2 = A2 > 0 || (A2 === 0 && B2 > 0) ? 0 : -1;
  TRI[TRI_EDGES] = A0;
  TRI[TRI_EDGES + 1] = B0;
  TRI[TRI_EDGES + 2] = C0;
  TRI[TRI_EDGES + 3] = bias0;
  TRI[TRI_EDGES + 4] = A1;
  TRI[TRI_EDGES + 5] = B1;
  TRI[TRI_EDGES + 6] = C1;
  TRI[TRI_EDGES + 7] = bias1;
  TRI[TRI_EDGES + 8] = A2;
  TRI[TRI_EDGES + 9] = B2;
  TRI[TRI_EDGES + 10] = C2;
  TRI[TRI_EDGES + 11] = bias2;
  // The edges for rowSpan: f = E + bias at the first candidate pixel (integers below 2^48, so exact).
  TRI[LO_COUNT] = 0;
  TRI[HI_COUNT] = 0;
  TRI[TRI_ROW0] = 0;
  TRI[TRI_ROW1] = y1 - y0;
  fileEdge(C0 + bias0, A0 * SUBPIXEL, B0 * SUBPIXEL);
  fileEdge(C1 + bias1, A1 * SUBPIXEL, B1 * SUBPIXEL);
  fileEdge(C2 + bias2, A2 * SUBPIXEL, B2 * SUBPIXEL);
  // Unused slots get an edge that never binds (a triangle has one or two edges of each kind).
  if (TRI[LO_COUNT] === 1) {
    TRI[LO + 3] = 0;
    TRI[LO + 4] = 1;
    TRI[LO + 5] = 0;
  }
  if (TRI[HI_COUNT] === 1) {
    TRI[HI + 3] = 2 ** 40;
    TRI[HI + 4] = 1;
    TRI[HI + 5] = 0;
  }
  return 1;
}

// Edge numbers are scaled by 2^-16: exact (a power of two), the same quotients, and rarely integers, so
// that the JIT's first impression of them is "double" and not "small integer" (which a large triangle
// later overflows, a deoptimisation).
const EDGE_SCALE = 2 ** -16;

/** Files one edge for rowSpan by the sign of its step; a horizontal edge clips the rows instead. */
function fileEdge(f: number, step: number, rowStep: number): void {
  if (step > 0) {
    const o = LO + (TRI[LO_COUNT] === 0 ? 0 : 3);
    TRI[o] = f * EDGE_SCALE;
    TRI[o + 1] = step * EDGE_SCALE;
    TRI[o + 2] = rowStep * EDGE_SCALE;
    TRI[LO_COUNT] = (TRI[LO_COUNT] as number) + 1;
  } else if (step < 0) {
    const o = HI + (TRI[HI_COUNT] === 0 ? 0 : 3);
    TRI[o] = f * EDGE_SCALE;
    TRI[o + 1] = -step * EDGE_SCALE;
    TRI[o + 2] = rowStep * EDGE_SCALE;
    TRI[HI_COUNT] = (TRI[HI_COUNT] as number) + 1;
  } else if (rowStep > 0) {
    // f + dy·rowStep >= 0 from dy = ceil(-f / rowStep) on (exact: see rowSpan).
    TRI[TRI_ROW0] = Math.max(TRI[TRI_ROW0] as number, Math.ceil(-f / rowStep));
  } else {
    TRI[TRI_ROW1] = Math.min(TRI[TRI_ROW1] as number, Math.floor(f / -rowStep));
  }
}

/** The covered columns of one row, written by rowSpan: SPAN[0]..SPAN[1], counted from x0. */
export const SPAN = new Int32Array(2);

/**
 * The covered pixels of row dy (counted from y0, TRI_ROW0 <= dy <= TRI_ROW1) of the triangle set up in TRI:
 * the columns SPAN[0]..SPAN[1] (counted from x0, within the candidates), exactly those where every edge
 * passes the fill rule. Returns 0 (SPAN untouched) when the row covers nothing, else 1.
 */
export function rowSpan(dy: number): number {
  // The row's span from each edge: f + k·step >= 0, f computed afresh from dy (exact products: integers
  // below 2^53 times 2^-16). The quotient's ceil/floor is exact because a non-integer quotient lies at
  // least 1/|step| from an integer, far more than its rounding error.
  const T = TRI;
  const qa = Math.ceil(-((T[LO] as number) + dy * (T[LO + 2] as number)) / (T[LO + 1] as number));
  const qc = Math.floor(((T[HI] as number) + dy * (T[HI + 2] as number)) / (T[HI + 1] as number));
  const last = (T[TRI_X1] as number) - (T[TRI_X0] as number);
  let lo: number;
  let hi: number;
  // Two edges on one side and one on the other (or one each and a horizontal one): the third division only
  // where there is a third edge. Both cases are common, so both are compiled.
  if (T[LO_COUNT] === 2) {
    lo = Math.max(
      0,
      qa,
      Math.ceil(-((T[LO + 3] as number) + dy * (T[LO + 5] as number)) / (T[LO + 4] as number)),
    );
    hi = Math.min(last, qc);
  } else {
    lo = Math.max(0, qa);
    hi = Math.min(
      last,
      qc,
      Math.floor(((T[HI + 3] as number) + dy * (T[HI + 5] as number)) / (T[HI + 4] as number)),
    );
  }
  if (lo > hi) return 0;
  SPAN[0] = lo;
  SPAN[1] = hi;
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
  ob = TRI_BC[0] as number;
  oc = TRI_BC[1] as number;
  barycentricPlanes();
  attributePlane(Z, verts, oa + 2, ob + 2, oc + 2, false);
  attributePlane(R, verts, oa + 3, ob + 3, oc + 3, true);
  attributePlane(G, verts, oa + 4, ob + 4, oc + 4, true);
  attributePlane(B, verts, oa + 5, ob + 5, oc + 5, true);
  // Int32s for the index arithmetic in fillRows (a double index costs there).
  return fillRows(fb.color, fb.depth, fb.width, (TRI[TRI_X0] as number) | 0, (TRI[TRI_Y0] as number) | 0);
}

/**
 * The barycentric weights l_k = E_k / (2·area) of the triangle in TRI as planes over the pixel grid: BW[3k],
 * BW[3k + 1], BW[3k + 2] are l_k at (x0, y0), its change per row and per pixel.
 */
const BW = new Float64Array(9);

export function barycentricPlanes(): void {
  const inv = 1 / (TRI[TRI_AREA2] as number);
  for (let k = 0; k < 3; k++) {
    const e = TRI_EDGES + 4 * k;
    BW[3 * k] = (TRI[e + 2] as number) * inv;
    BW[3 * k + 1] = (TRI[e + 1] as number) * SUBPIXEL * inv;
    BW[3 * k + 2] = (TRI[e] as number) * SUBPIXEL * inv;
  }
}

/**
 * One attribute of fillTriangle's vertices (at verts[ka], [kb], [kc]; a colour channel scaled by `channel`)
 * as a plane into P at o: its value at (x0, y0), per row, per pixel.
 */
export function attributePlane(
  o: number,
  verts: ArrayLike<number>,
  ka: number,
  kb: number,
  kc: number,
  colour: boolean,
): void {
  const a = colour ? channel(verts[ka]) : (verts[ka] ?? 0);
  const b = colour ? channel(verts[kb]) : (verts[kb] ?? 0);
  const c = colour ? channel(verts[kc]) : (verts[kc] ?? 0);
  P[o] = (BW[0] as number) * a + (BW[3] as number) * b + (BW[6] as number) * c;
  P[o + 1] = (BW[1] as number) * a + (BW[4] as number) * b + (BW[7] as number) * c;
  P[o + 2] = (BW[2] as number) * a + (BW[5] as number) * b + (BW[8] as number) * c;
}

// The hand-over from the set-up to the row loop, in P (a Float64Array: no heap numbers): z, r, g, b as
// planes, each its value at (x0, y0), its change per row and per pixel.
const Z = 0;
const R = 3;
const G = 6;
const B = 9;

/**
 * The rows of one triangle, set up by fillTriangle in TRI (the spans) and P (the attributes). A function of
 * its own, and the set-up has no loop: V8 (Node 20) that deoptimised one big function whose loops had been
 * compiled on stack replacement left it in the slow tier for the rest of a run, at a third of the speed.
 * And no rare branch here: every comparison runs on every call, so none meets a case after compilation that
 * it had not seen before.
 */
function fillRows(color: Uint32Array, depth: Float32Array, w: number, x0: number, y0: number): number {
  const dz = P[Z + 2] as number;
  const dr = P[R + 2] as number;
  const dg = P[G + 2] as number;
  const db = P[B + 2] as number;
  const dyMax = TRI[TRI_ROW1] as number;
  let covered = 0;
  for (let dy = (TRI[TRI_ROW0] as number) | 0; dy <= dyMax; dy++) {
    if (rowSpan(dy) === 0) continue;
    // 0 <= l <= n <= x1 - x0: int32s for the index arithmetic.
    const l = SPAN[0] as number;
    const n = SPAN[1] as number;
    covered += n - l + 1;
    // Attributes at the span's first pixel from the planes (a product per row, no drift across rows).
    let z = (P[Z] as number) + dy * (P[Z + 1] as number) + l * dz;
    let r = (P[R] as number) + dy * (P[R + 1] as number) + l * dr;
    let g = (P[G] as number) + dy * (P[G + 1] as number) + l * dg;
    let b = (P[B] as number) + dy * (P[B + 1] as number) + l * db;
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
