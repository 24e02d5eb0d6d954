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
const P = new Float64Array(21);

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
  const xa = Math.round(fxa * SUBPIXEL);
  const ya = Math.round(fya * SUBPIXEL);
  let xb = Math.round(fxb * SUBPIXEL);
  let yb = Math.round(fyb * SUBPIXEL);
  let xc = Math.round(fxc * SUBPIXEL);
  let yc = Math.round(fyc * SUBPIXEL);
  let area2 = (xb - xa) * (yc - ya) - (yb - ya) * (xc - xa);
  if (area2 === 0) return 0;
  if (area2 < 0) {
    // Make the order counter-clockwise (in the numbers, y taken as up) so that the interior is positive.
    let t = xb;
    xb = xc;
    xc = t;
    t = yb;
    yb = yc;
    yc = t;
    t = ob;
    ob = oc;
    oc = t;
    area2 = -area2;
  }
  const w = fb.width;
  const h = fb.height;
  // Pixel centres at integers, min-inclusive and max-exclusive: candidates are ceil(min)..ceil(max) - 1.
  const x0 = Math.max(0, Math.ceil(Math.min(xa, xb, xc) / SUBPIXEL));
  const x1 = Math.min(w - 1, Math.ceil(Math.max(xa, xb, xc) / SUBPIXEL) - 1);
  const y0 = Math.max(0, Math.ceil(Math.min(ya, yb, yc) / SUBPIXEL));
  const y1 = Math.min(h - 1, Math.ceil(Math.max(ya, yb, yc) / SUBPIXEL) - 1);
  if (x0 > x1 || y0 > y1) return 0;

  // E(P) = A·Px + B·Py + C per edge, interior positive; A, B in subpixel units, P in subpixels measured from
  // the first candidate pixel (x0, y0). The local origin keeps the numbers small: for a triangle of
  // on-screen size they stay int32, and E at (x0, y0) is just C. The "0 +" tells the JIT that a -0 from a
  // product (0 times a negative) does not matter: without it V8 deoptimises on the first -0 and, with the
  // loops already compiled on stack replacement, ran this function unoptimised at a third of the speed.
  const ox = x0 * SUBPIXEL;
  const oy = y0 * SUBPIXEL;
  const lxa = xa - ox;
  const lya = ya - oy;
  const lxb = xb - ox;
  const lyb = yb - oy;
  const lxc = xc - ox;
  const lyc = yc - oy;
  const A0 = lyb - lyc; // edge b→c (weight of a)
  const B0 = lxc - lxb;
  const C0 = 0 + lxb * lyc - lyb * lxc;
  const A1 = lyc - lya; // edge c→a (weight of b)
  const B1 = lxa - lxc;
  const C1 = 0 + lxc * lya - lyc * lxa;
  const A2 = lya - lyb; // edge a→b (weight of c)
  const B2 = lxb - lxa;
  const C2 = 0 + lxa * lyb - lya * lxb;
  // The fill rule as a bias on integers: E + bias >= 0 means E > 0, or E == 0 on an owned edge (interior
  // towards +x, or a horizontal edge with interior towards +y).
  const bias0 = A0 > 0 || (A0 === 0 && B0 > 0) ? 0 : -1;
  const bias1 = A1 > 0 || (A1 === 0 && B1 > 0) ? 0 : -1;
  const bias2 = A2 > 0 || (A2 === 0 && B2 > 0) ? 0 : -1;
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
  P[0] = C0 + bias0;
  P[1] = C1 + bias1;
  P[2] = C2 + bias2;
  P[3] = step0;
  P[4] = step1;
  P[5] = step2;
  P[6] = rowStep0;
  P[7] = rowStep1;
  P[8] = rowStep2;
  P[9] = z00;
  P[10] = dzRow;
  P[11] = dz;
  P[12] = r00;
  P[13] = drRow;
  P[14] = dr;
  P[15] = g00;
  P[16] = dgRow;
  P[17] = dg;
  P[18] = b00;
  P[19] = dbRow;
  P[20] = db;
  return fillRows(fb.color, fb.depth, w, x0, y0, y1, x1 - x0);
}

/**
 * The rows of one triangle, set up by fillTriangle in P. A function of its own, with no loop in the set-up:
 * when the JIT deoptimises the set-up (a -0 or an overflow it had not seen yet) it soon recompiles it,
 * whereas one big function whose loops had been compiled on stack replacement once stayed in the slow
 * tier for the rest of a run (a third of the speed). The numbers pass through P: no heap numbers.
 */
function fillRows(
  color: Uint32Array,
  depth: Float32Array,
  w: number,
  x0: number,
  y0: number,
  y1: number,
  last: number,
): number {
  const f00 = P[0] as number;
  const f10 = P[1] as number;
  const f20 = P[2] as number;
  const step0 = P[3] as number;
  const step1 = P[4] as number;
  const step2 = P[5] as number;
  const rowStep0 = P[6] as number;
  const rowStep1 = P[7] as number;
  const rowStep2 = P[8] as number;
  const z00 = P[9] as number;
  const dzRow = P[10] as number;
  const dz = P[11] as number;
  const r00 = P[12] as number;
  const drRow = P[13] as number;
  const dr = P[14] as number;
  const g00 = P[15] as number;
  const dgRow = P[16] as number;
  const dg = P[17] as number;
  const b00 = P[18] as number;
  const dbRow = P[19] as number;
  const db = P[20] as number;
  let covered = 0;
  // Each row computes f afresh from y: exact products, and no loop-carried state across the `continue`s.
  for (let y = y0; y <= y1; y++) {
    const dy = y - y0;
    const f0 = f00 + dy * rowStep0;
    const f1 = f10 + dy * rowStep1;
    const f2 = f20 + dy * rowStep2;
    // The row's span from each edge: f + k·step >= 0. The quotient's ceil/floor is exact because a
    // non-integer quotient lies at least 1/|step| from an integer, far more than its rounding error.
    // Every assignment keeps lo and hi small int32s (never a double, never -0: a -0 or a double phi here
    // once made V8 box the pixel loop's accumulators, a heap number per pixel, at a third of the speed).
    let lo = 0;
    let hi = last;
    if (step0 > 0) {
      const q = Math.ceil(-f0 / step0);
      if (q > lo) {
        if (q > last) continue;
        lo = q | 0;
      }
    } else if (step0 < 0) {
      const q = Math.floor(f0 / -step0);
      if (q < hi) {
        if (q < 0) continue;
        hi = q | 0;
      }
    } else if (f0 < 0) continue;
    if (step1 > 0) {
      const q = Math.ceil(-f1 / step1);
      if (q > lo) {
        if (q > last) continue;
        lo = q | 0;
      }
    } else if (step1 < 0) {
      const q = Math.floor(f1 / -step1);
      if (q < hi) {
        if (q < 0) continue;
        hi = q | 0;
      }
    } else if (f1 < 0) continue;
    if (step2 > 0) {
      const q = Math.ceil(-f2 / step2);
      if (q > lo) {
        if (q > last) continue;
        lo = q | 0;
      }
    } else if (step2 < 0) {
      const q = Math.floor(f2 / -step2);
      if (q < hi) {
        if (q < 0) continue;
        hi = q | 0;
      }
    } else if (f2 < 0) continue;
    if (lo > hi) continue;
    covered += hi - lo + 1;
    // Attributes at the span's first pixel from the planes (a product per row, no drift across rows).
    let z = z00 + dy * dzRow + lo * dz;
    let r = r00 + dy * drRow + lo * dr;
    let g = g00 + dy * dgRow + lo * dg;
    let b = b00 + dy * dbRow + lo * db;
    const base = y * w + x0;
    const end = base + hi;
    // Two copies of the pixel loop with the byte order as literals: shift amounts read from module
    // variables cost about 15% here (the bundler turns module constants into mutable vars).
    if (LITTLE_ENDIAN) {
      for (let i = base + lo; i <= end; i++) {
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
      for (let i = base + lo; i <= end; i++) {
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
