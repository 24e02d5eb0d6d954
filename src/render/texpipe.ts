// The textured path of the 3D pipeline: (u, v) interpolated perspective-correctly (or affinely, to show the
// warp) and sampled per pixel with nearest, bilinear, mip-mapped or trilinear filtering, λ per 2×2 pixel quad.
//
// API (beside pipeline.ts's `render`, with the same cameras, clipping and set-up):
//
//   interface TexMesh { positions: Float32Array; uvs: Float32Array; colors?: Float32Array; indices: Uint32Array }
//       3 floats per vertex (positions, colours), 2 per vertex (uvs); the colour (interpolated
//       perspective-correctly) multiplies the sample; without colours the pixel is the sample itself.
//   renderTextured(fb, mesh, model, camera, options) → TexStats
//       options.chain: the mip chain (core buildMipChain; one level is enough for nearest and bilinear)
//       options.filter: 'nearest' | 'bilinear' | 'mipmap' | 'trilinear'
//         nearest, bilinear: level 0 (core sampleNearest, sampleBilinear)
//         mipmap: bilinear in the nearest level, round(λ) clamped to the chain (OpenGL's LINEAR_MIPMAP_NEAREST)
//         trilinear: core sampleTrilinear at λ (LINEAR_MIPMAP_LINEAR)
//       options.wrap (default 'repeat'), options.cull (default 'back'),
//       options.interpolation: 'perspective' (u/w, v/w and 1/w linear in screen space, then divided; the
//         default) or 'affine' (u and v linear in screen space: what goes wrong without the division).
//   λ = log2 ρ, ρ = max(|(∂u/∂x W, ∂v/∂x H)|, |(∂u/∂y W, ∂v/∂y H)|) (core mipLevel), with the derivatives as
//   differences of (u, v) across the 2×2 pixel quad the pixel belongs to (the quad starting at even x and
//   y; its pixels are evaluated on the triangle's plane even where they are not covered, as a GPU's helper
//   pixels are). Every pixel of a quad has the same λ.
//
// Coverage is the pipeline's: the same clipping (near, far and the guard band in homogeneous clip space),
// the same viewport mapping and setupTriangle (snapped edge functions, the fill rule). Depth is linear in
// screen space, smaller is nearer. Allocation-free per frame: scratch lives at module scope.
import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import { clipPolygonPlane, NEAR_PLANE, wrapIndex, type Texture, type Wrap } from '../core';
import { LITTLE_ENDIAN, type Framebuffer } from './framebuffer';
import type { Camera } from './pipeline';
import {
  setupTriangle,
  SUBPIXEL,
  TRI,
  TRI_AREA2,
  TRI_EDGES,
  TRI_SWAPPED,
  TRI_X0,
  TRI_X1,
  TRI_Y0,
  TRI_Y1,
  TRIANGLE_COORD_LIMIT,
} from './triangles';

export interface TexMesh {
  positions: Float32Array;
  uvs: Float32Array;
  colors?: Float32Array;
  indices: Uint32Array;
}

export const TEX_FILTERS = ['nearest', 'bilinear', 'mipmap', 'trilinear'] as const;
export type TexFilter = (typeof TEX_FILTERS)[number];

export interface TexOptions {
  chain: readonly Texture[];
  filter: TexFilter;
  wrap?: Wrap;
  cull?: 'none' | 'back' | 'front';
  interpolation?: 'perspective' | 'affine';
}

/** What one call did (one object reused by every call: copy what you keep). */
export interface TexStats {
  triangles: number;
  culled: number;
  rejected: number;
  clipped: number;
  rasterized: number;
  /** Pixels covered (before the depth test). */
  pixels: number;
}

const stats: TexStats = { triangles: 0, culled: 0, rejected: 0, clipped: 0, rasterized: 0, pixels: 0 };
const MVP = new Float64Array(16);

/** Per vertex: clip x, y, z, w. */
let vClip = new Float64Array(0);
/** Per vertex: u, v, r, g, b. */
const ATTR = 5;
let vAttr = new Float64Array(0);
let vCode = new Uint8Array(0);

function grow(n: number): void {
  if (vCode.length >= n) return;
  const m = Math.max(n, vCode.length * 2);
  vClip = new Float64Array(m * 4);
  vAttr = new Float64Array(m * ATTR);
  vCode = new Uint8Array(m);
}

// Clip polygons: x, y, z, w, then u, v, r, g, b; a triangle cut by 6 planes has at most 9 vertices.
const CSTRIDE = 4 + ATTR;
const polyA = new Float64Array(16 * CSTRIDE);
const polyB = new Float64Array(16 * CSTRIDE);
/**
 * Screen vertices for the rasteriser: x, y (pixels, y down), depth, q, u·q, v·q, r·q, g·q, b·q, with q = 1/w
 * (perspective-correct) or q = 1 (affine). Per pixel, u = Σ l_k (u·q)_k / Σ l_k q_k.
 */
const VSTRIDE = 9;
const screen = new Float64Array(16 * VSTRIDE);

type Plane = [number, number, number, number];
const guardL: Plane = [1, 0, 0, 1];
const guardR: Plane = [-1, 0, 0, 1];
const guardB: Plane = [0, 1, 0, 1];
const guardT: Plane = [0, -1, 0, 1];
const planes: readonly Plane[] = [[0, 0, 1, 1], [0, 0, -1, 1], guardL, guardR, guardB, guardT];

/** Outcode bits as in pipeline.ts: near, far, then the four guard-band planes. */
function code(x: number, y: number, z: number, w: number, g: number): number {
  let c = 0;
  if (z + w < 0) c |= 1;
  if (w - z < 0) c |= 2;
  const gw = g * w;
  if (x < -gw) c |= 4;
  if (x > gw) c |= 8;
  if (y < -gw) c |= 16;
  if (y > gw) c |= 32;
  return c;
}

function checkInput(mesh: TexMesh, model: ReadonlyMat4, camera: Camera, o: TexOptions): number {
  const n = mesh.positions.length / 3;
  if (!Number.isInteger(n)) throw new RangeError('mesh.positions must hold 3 floats per vertex');
  if (mesh.uvs.length !== n * 2) throw new RangeError('mesh.uvs must hold 2 floats per vertex');
  if (mesh.colors !== undefined && mesh.colors.length !== n * 3)
    throw new RangeError('mesh.colors must hold 3 floats per vertex');
  if (mesh.indices.length % 3 !== 0) throw new RangeError('mesh.indices must hold 3 indices per triangle');
  for (const [name, m] of [
    ['model', model],
    ['view', camera.view],
    ['projection', camera.projection],
  ] as const) {
    if (m.length !== 16) throw new RangeError(`${name} must be a 4×4 matrix (16 numbers)`);
    for (let k = 0; k < 16; k++)
      if (!Number.isFinite(m[k])) throw new RangeError(`${name} must hold finite numbers`);
  }
  if (o.chain.length === 0) throw new RangeError('the texture chain must hold at least one level');
  for (const t of o.chain) {
    if (t.channels !== 1 && t.channels < 3)
      throw new RangeError('a texture for the pipeline has 1 (grey) or at least 3 channels (RGB)');
  }
  if (!(TEX_FILTERS as readonly string[]).includes(o.filter))
    throw new RangeError(`filter must be one of ${TEX_FILTERS.join(', ')}`);
  return n;
}

/**
 * Renders the textured mesh into `fb` (colour and depth; clear depth to +Infinity per frame). Returns the
 * shared statistics. Throws a RangeError for a malformed mesh or options, an index out of range or a
 * non-finite matrix; a vertex whose transformed position is not finite is dropped with its triangles.
 */
export function renderTextured(
  fb: Framebuffer,
  mesh: TexMesh,
  model: ReadonlyMat4,
  camera: Camera,
  options: TexOptions,
): TexStats {
  const nv = checkInput(mesh, model, camera, options);
  grow(nv);
  stats.triangles = mesh.indices.length / 3;
  stats.culled = stats.rejected = stats.clipped = stats.rasterized = stats.pixels = 0;
  const W = fb.width;
  const H = fb.height;
  const G = Math.max(1, Math.min(64, (TRIANGLE_COORD_LIMIT / Math.max(W, H)) * 0.9 - 1));
  guardL[3] = guardR[3] = guardB[3] = guardT[3] = G;
  mat4.multiply(MVP, camera.projection, camera.view);
  mat4.multiply(MVP, MVP, model);
  transformVertices(mesh, nv, G);
  sampler.chain = options.chain;
  sampler.wrap = options.wrap ?? 'repeat';
  sampler.filter = FILTER_CODE[options.filter];
  // Without vertex colours the pixel is the sample itself (no product with an interpolated 1 that is 1 − ε).
  sampler.modulate = mesh.colors !== undefined;
  sampler.mask = sampler.wrap === 'repeat' && options.chain.every((t) => pow2(t.width) && pow2(t.height));
  const affine = options.interpolation === 'affine';
  const cull = options.cull ?? 'back';
  const I = mesh.indices;
  const nt = I.length / 3;
  for (let t = 0; t < nt; t++) {
    const ia = I[t * 3] ?? 0;
    const ib = I[t * 3 + 1] ?? 0;
    const ic = I[t * 3 + 2] ?? 0;
    if (ia >= nv || ib >= nv || ic >= nv)
      throw new RangeError(`mesh.indices: triangle ${t} names a vertex beyond ${nv - 1}`);
    const ca = vCode[ia] ?? 63;
    const cb = vCode[ib] ?? 63;
    const cc = vCode[ic] ?? 63;
    if ((ca & cb & cc) !== 0) {
      stats.rejected++;
      continue;
    }
    loadClipVertex(polyA, 0, ia);
    loadClipVertex(polyA, 1, ib);
    loadClipVertex(polyA, 2, ic);
    let n = 3;
    let src = polyA;
    let dst = polyB;
    const mask = ca | cb | cc;
    if (mask !== 0) {
      stats.clipped++;
      for (let k = 0; k < 6 && n > 0; k++) {
        if ((mask & (1 << k)) === 0) continue;
        n = clipPolygonPlane(src, n, CSTRIDE, planes[k] ?? NEAR_PLANE, dst);
        const tmp = src;
        src = dst;
        dst = tmp;
      }
      if (n < 3) continue;
    }
    for (let k = 0; k < n; k++) toScreen(src, k, W, H, affine);
    if (cull !== 'none') {
      const area = polygonArea(n);
      // Counter-clockwise in NDC (y up) is clockwise, negative area, in these y-down pixels.
      if (cull === 'back' ? area >= 0 : area <= 0) {
        stats.culled++;
        continue;
      }
    }
    for (let k = 1; k + 1 < n; k++) {
      stats.rasterized++;
      stats.pixels += fillTextured(fb, 0, k, k + 1);
    }
  }
  return stats;
}

/** Model → clip with P·V·M for every vertex, with its outcode. */
function transformVertices(mesh: TexMesh, nv: number, G: number): void {
  const P = mesh.positions;
  const UV = mesh.uvs;
  const C = mesh.colors;
  for (let i = 0; i < nv; i++) {
    const x = P[i * 3] ?? 0;
    const y = P[i * 3 + 1] ?? 0;
    const z = P[i * 3 + 2] ?? 0;
    const cx = (MVP[0] ?? 0) * x + (MVP[4] ?? 0) * y + (MVP[8] ?? 0) * z + (MVP[12] ?? 0);
    const cy = (MVP[1] ?? 0) * x + (MVP[5] ?? 0) * y + (MVP[9] ?? 0) * z + (MVP[13] ?? 0);
    const cz = (MVP[2] ?? 0) * x + (MVP[6] ?? 0) * y + (MVP[10] ?? 0) * z + (MVP[14] ?? 0);
    const cw = (MVP[3] ?? 0) * x + (MVP[7] ?? 0) * y + (MVP[11] ?? 0) * z + (MVP[15] ?? 0);
    vClip[i * 4] = cx;
    vClip[i * 4 + 1] = cy;
    vClip[i * 4 + 2] = cz;
    vClip[i * 4 + 3] = cw;
    const a = i * ATTR;
    vAttr[a] = UV[i * 2] ?? 0;
    vAttr[a + 1] = UV[i * 2 + 1] ?? 0;
    vAttr[a + 2] = C !== undefined ? (C[i * 3] ?? 0) : 1;
    vAttr[a + 3] = C !== undefined ? (C[i * 3 + 1] ?? 0) : 1;
    vAttr[a + 4] = C !== undefined ? (C[i * 3 + 2] ?? 0) : 1;
    const finite = Number.isFinite(cx + cy + cz + cw + (vAttr[a] ?? 0) + (vAttr[a + 1] ?? 0));
    vCode[i] = finite ? code(cx, cy, cz, cw, G) : 63;
  }
}

function loadClipVertex(dst: Float64Array, slot: number, i: number): void {
  const o = slot * CSTRIDE;
  for (let k = 0; k < 4; k++) dst[o + k] = vClip[i * 4 + k] ?? 0;
  for (let k = 0; k < ATTR; k++) dst[o + 4 + k] = vAttr[i * ATTR + k] ?? 0;
}

/** Divide and viewport (core ndcToViewport's mapping) for clip vertex k of `src` into screen slot k. */
function toScreen(src: Float64Array, k: number, W: number, H: number, affine: boolean): void {
  const o = k * CSTRIDE;
  const iw = 1 / (src[o + 3] ?? 1);
  const s = k * VSTRIDE;
  screen[s] = ((src[o] ?? 0) * iw + 1) * (W / 2) - 0.5;
  screen[s + 1] = (1 - (src[o + 1] ?? 0) * iw) * (H / 2) - 0.5;
  screen[s + 2] = ((src[o + 2] ?? 0) * iw + 1) * 0.5;
  const q = affine ? 1 : iw;
  screen[s + 3] = q;
  for (let a = 0; a < ATTR; a++) screen[s + 4 + a] = (src[o + 4 + a] ?? 0) * q;
}

/** Twice the signed area of the screen polygon's fan (y down: front faces are negative). */
function polygonArea(n: number): number {
  const x0 = screen[0] ?? 0;
  const y0 = screen[1] ?? 0;
  let area = 0;
  for (let k = 1; k + 1 < n; k++) {
    const s1 = k * VSTRIDE;
    const s2 = (k + 1) * VSTRIDE;
    area +=
      ((screen[s1] ?? 0) - x0) * ((screen[s2 + 1] ?? 0) - y0) -
      ((screen[s1 + 1] ?? 0) - y0) * ((screen[s2] ?? 0) - x0);
  }
  return area;
}

// ---------------------------------------------------------------------------------------------------------
// Sampling (the core's samplers, written into module scratch)

const NEAREST = 0;
const BILINEAR = 1;
const MIPMAP = 2;
const TRILINEAR = 3;
const FILTER_CODE: Readonly<Record<TexFilter, number>> = {
  nearest: NEAREST,
  bilinear: BILINEAR,
  mipmap: MIPMAP,
  trilinear: TRILINEAR,
};

const sampler: {
  chain: readonly Texture[];
  wrap: Wrap;
  filter: number;
  modulate: boolean;
  /** Repeat on power-of-two sides: the wrapped index is a mask (wrapIndex's result without its divisions). */
  mask: boolean;
} = { chain: [], wrap: 'repeat', filter: NEAREST, modulate: false, mask: false };

const pow2 = (n: number): boolean => (n & (n - 1)) === 0;

/** The sample: r, g, b at 0..2; the second level's at 3..5 for trilinear. */
const S = new Float64Array(6);

/**
 * The lookup's (u, v) and λ: doubles handed to a call that is not inlined are boxed (a heap number per
 * pixel), so they travel in this array.
 */
const UVL = new Float64Array(3);

/** core sampleNearest at UVL's (u, v) into S[o..o+2] (a grey texture fills all three). */
function nearestInto(o: number, tex: Texture, wrap: Wrap): void {
  const u = UVL[0] as number;
  const v = UVL[1] as number;
  // | 0: an int32 index, so wrapIndex's remainders are integer operations (u·W stays far inside int32
  // for any drawable texture coordinate: |u| < 2^31 / W).
  // 0 +: Math.floor(−0) is −0, which V8's int32 guess would deoptimise on.
  const x = Math.floor(0 + u * tex.width) | 0;
  const y = Math.floor(0 + v * tex.height) | 0;
  const mask = sampler.mask;
  const i = mask ? x & (tex.width - 1) : wrapIndex(x, tex.width, wrap);
  const j = mask ? y & (tex.height - 1) : wrapIndex(y, tex.height, wrap);
  const c = tex.channels;
  const g = c >= 3 ? 1 : 0;
  const b = c >= 3 ? 2 : 0;
  const base = (j * tex.width + i) * c;
  const d = tex.data;
  S[o] = d[base] ?? 0;
  S[o + 1] = d[base + g] ?? 0;
  S[o + 2] = d[base + b] ?? 0;
}

/** core sampleBilinear at UVL's (u, v) into S[o..o+2]: the same weights, the same order of the products. */
function bilinearInto(o: number, tex: Texture, wrap: Wrap): void {
  const u = UVL[0] as number;
  const v = UVL[1] as number;
  const w = tex.width;
  const h = tex.height;
  const c = tex.channels;
  const x = u * w - 0.5;
  const y = v * h - 0.5;
  const x0 = Math.floor(x) | 0;
  const y0 = Math.floor(y) | 0;
  const fx = x - x0;
  const fy = y - y0;
  const mask = sampler.mask;
  const i0 = mask ? x0 & (w - 1) : wrapIndex(x0, w, wrap);
  const i1 = mask ? (x0 + 1) & (w - 1) : wrapIndex(x0 + 1, w, wrap);
  const j0 = mask ? y0 & (h - 1) : wrapIndex(y0, h, wrap);
  const j1 = mask ? (y0 + 1) & (h - 1) : wrapIndex(y0 + 1, h, wrap);
  const a = (j0 * w + i0) * c;
  const bb = (j0 * w + i1) * c;
  const dd = (j1 * w + i0) * c;
  const e = (j1 * w + i1) * c;
  const w00 = (1 - fx) * (1 - fy);
  const w10 = fx * (1 - fy);
  const w01 = (1 - fx) * fy;
  const w11 = fx * fy;
  const t = tex.data;
  const g = c >= 3 ? 1 : 0;
  const b = c >= 3 ? 2 : 0;
  S[o] = w00 * (t[a] ?? 0) + w10 * (t[bb] ?? 0) + w01 * (t[dd] ?? 0) + w11 * (t[e] ?? 0);
  S[o + 1] = w00 * (t[a + g] ?? 0) + w10 * (t[bb + g] ?? 0) + w01 * (t[dd + g] ?? 0) + w11 * (t[e + g] ?? 0);
  S[o + 2] = w00 * (t[a + b] ?? 0) + w10 * (t[bb + b] ?? 0) + w01 * (t[dd + b] ?? 0) + w11 * (t[e + b] ?? 0);
}

/** The sample at UVL's (u, v) with level of detail λ by the current filter, into S[0..2]. */
function sampleInto(): void {
  const lambda = UVL[2] as number;
  const chain = sampler.chain;
  const wrap = sampler.wrap;
  const f = sampler.filter;
  const base = chain[0] as Texture;
  if (f === NEAREST) return nearestInto(0, base, wrap);
  if (f === BILINEAR) return bilinearInto(0, base, wrap);
  const top = chain.length - 1;
  // NaN (a degenerate quad) and −∞ (no footprint) take level 0, as core's clamp does for λ below 0.
  const l = lambda > 0 ? (lambda < top ? lambda : top) : 0;
  if (f === MIPMAP) return bilinearInto(0, chain[Math.round(l)] as Texture, wrap);
  const l0 = Math.floor(l);
  const fr = l - l0;
  bilinearInto(0, chain[l0] as Texture, wrap);
  if (fr === 0 || l0 + 1 > top) return;
  bilinearInto(3, chain[l0 + 1] as Texture, wrap);
  S[0] = (S[0] as number) + fr * ((S[3] as number) - (S[0] as number));
  S[1] = (S[1] as number) + fr * ((S[4] as number) - (S[1] as number));
  S[2] = (S[2] as number) + fr * ((S[5] as number) - (S[2] as number));
}

// ---------------------------------------------------------------------------------------------------------
// The rasteriser

/**
 * The triangle's numbers for its pixel loop: 0..11 the edges (A, B, C, bias each, as setupTriangle wrote
 * them), 12..15 the candidate pixels x0, y0, x1, y1, then the planes of depth, q, u·q, v·q, r·q, g·q, b·q:
 * value(i, j) = a·i + b·j + c at pixel (x0 + i, y0 + j), three numbers each from PLANES on. The planes are
 * the barycentric sums written out (l_k = E_k / (2·area)), so a value anywhere on the triangle's plane is
 * one multiply-add per coordinate.
 */
const T = new Float64Array(40);
const PLANES = 16;
const UVQ = new Float64Array(3);

/** Screen slots ia, ib, ic (a fan triangle of `screen`) through setupTriangle, then the pixel loop. */
function fillTextured(fb: Framebuffer, ia: number, ib: number, ic: number): number {
  const oa = ia * VSTRIDE;
  let ob = ib * VSTRIDE;
  let oc = ic * VSTRIDE;
  if (setupTriangle(screen, oa, ob, oc, fb.width, fb.height) === 0) return 0;
  if (TRI[TRI_SWAPPED] === 1) {
    const t = ob;
    ob = oc;
    oc = t;
  }
  for (let k = 0; k < 12; k++) T[k] = TRI[TRI_EDGES + k] as number;
  T[12] = TRI[TRI_X0] as number;
  T[13] = TRI[TRI_Y0] as number;
  T[14] = TRI[TRI_X1] as number;
  T[15] = TRI[TRI_Y1] as number;
  const inv = 1 / (TRI[TRI_AREA2] as number);
  for (let k = 0; k < 7; k++) {
    const pa = screen[oa + 2 + k] ?? 0;
    const pb = screen[ob + 2 + k] ?? 0;
    const pc = screen[oc + 2 + k] ?? 0;
    const o = PLANES + k * 3;
    T[o] = ((T[0] as number) * pa + (T[4] as number) * pb + (T[8] as number) * pc) * SUBPIXEL * inv;
    T[o + 1] = ((T[1] as number) * pa + (T[5] as number) * pb + (T[9] as number) * pc) * SUBPIXEL * inv;
    T[o + 2] = ((T[2] as number) * pa + (T[6] as number) * pb + (T[10] as number) * pc) * inv;
  }
  return texturedPixels(fb);
}

/** (u, v) of the triangle in T at pixel (px, py), anywhere on its plane, into UVQ[0], UVQ[1]. */
function uvAt(px: number, py: number): void {
  const i = px - (T[12] as number);
  const j = py - (T[13] as number);
  const q = (T[PLANES + 3] as number) * i + (T[PLANES + 4] as number) * j + (T[PLANES + 5] as number);
  const uq = (T[PLANES + 6] as number) * i + (T[PLANES + 7] as number) * j + (T[PLANES + 8] as number);
  const vq = (T[PLANES + 9] as number) * i + (T[PLANES + 10] as number) * j + (T[PLANES + 11] as number);
  UVQ[0] = uq / q;
  UVQ[1] = vq / q;
}

/** λ of the 2×2 quad whose first pixel is (qx, qy) into UVL[2]: core mipLevel of the differences across it. */
function quadLambda(qx: number, qy: number, W: number, H: number): void {
  uvAt(qx, qy);
  const u00 = UVQ[0] as number;
  const v00 = UVQ[1] as number;
  uvAt(qx + 1, qy);
  const dux = ((UVQ[0] as number) - u00) * W;
  const dvx = ((UVQ[1] as number) - v00) * H;
  uvAt(qx, qy + 1);
  const duy = ((UVQ[0] as number) - u00) * W;
  const dvy = ((UVQ[1] as number) - v00) * H;
  // The lengths as core mipLevel computes them, so λ (and the blend between levels) is the same to the bit.
  const rx = Math.sqrt(dux * dux + dvx * dvx);
  const ry = Math.sqrt(duy * duy + dvy * dvy);
  UVL[2] = Math.log2(rx > ry ? rx : ry);
}

/** The candidate columns [SPAN[0], SPAN[1]] of one row. */
const SPAN = new Float64Array(2);

/** Narrows SPAN to the columns i where a·i + c >= 0 might hold (a, c: one edge's step and value at i = 0). */
function clipSpan(a: number, c: number): void {
  if (a > 0) {
    const lo = Math.ceil(-c / a) - 1;
    if (lo > (SPAN[0] as number)) SPAN[0] = lo;
  } else if (a < 0) {
    const hi = Math.floor(-c / a) + 1;
    if (hi < (SPAN[1] as number)) SPAN[1] = hi;
  } else if (c < 0) SPAN[1] = -1;
}

function to8(v: number): number {
  return v > 0 ? (v < 1 ? (v * 255 + 0.5) | 0 : 255) : 0;
}

/** The pixel loop: coverage by the fill rule, the depth test, (u, v), λ per quad (mip filters), the sample. */
function texturedPixels(fb: Framebuffer): number {
  const x0 = (T[12] as number) | 0;
  const y0 = (T[13] as number) | 0;
  const nx = ((T[14] as number) | 0) - x0;
  const ny = ((T[15] as number) | 0) - y0;
  const A0 = (T[0] as number) * SUBPIXEL,
    B0 = (T[1] as number) * SUBPIXEL,
    C0 = T[2] as number,
    bias0 = T[3] as number;
  const A1 = (T[4] as number) * SUBPIXEL,
    B1 = (T[5] as number) * SUBPIXEL,
    C1 = T[6] as number,
    bias1 = T[7] as number;
  const A2 = (T[8] as number) * SUBPIXEL,
    B2 = (T[9] as number) * SUBPIXEL,
    C2 = T[10] as number,
    bias2 = T[11] as number;
  const P = PLANES;
  const zA = T[P] as number,
    zB = T[P + 1] as number,
    zC = T[P + 2] as number;
  const qA = T[P + 3] as number,
    qB = T[P + 4] as number,
    qC = T[P + 5] as number;
  const uA = T[P + 6] as number,
    uB = T[P + 7] as number,
    uC = T[P + 8] as number;
  const vA = T[P + 9] as number,
    vB = T[P + 10] as number,
    vC = T[P + 11] as number;
  const rA = T[P + 12] as number,
    rB = T[P + 13] as number,
    rC = T[P + 14] as number;
  const gA = T[P + 15] as number,
    gB = T[P + 16] as number,
    gC = T[P + 17] as number;
  const bA = T[P + 18] as number,
    bB = T[P + 19] as number,
    bC = T[P + 20] as number;
  const mip = sampler.filter >= MIPMAP;
  const modulate = sampler.modulate;
  const base = sampler.chain[0] as Texture;
  const TW = base.width;
  const TH = base.height;
  const W = fb.width;
  const color = fb.color;
  const depth = fb.depth;
  let covered = 0;
  let lastQx = -1;
  let lastQy = -1;
  for (let j = 0; j <= ny; j++) {
    // The row's span from the three edges (the triangle is convex); the exact test below still decides, so
    // a rounded bound only costs a test, never a pixel.
    const c0 = B0 * j + C0 + bias0;
    const c1 = B1 * j + C1 + bias1;
    const c2 = B2 * j + C2 + bias2;
    SPAN[0] = 0;
    SPAN[1] = nx;
    clipSpan(A0, c0);
    clipSpan(A1, c1);
    clipSpan(A2, c2);
    const i0 = SPAN[0] | 0;
    const i1 = SPAN[1] | 0;
    const zRow = zB * j + zC;
    const qRow = qB * j + qC;
    const uRow = uB * j + uC;
    const vRow = vB * j + vC;
    const row = (y0 + j) * W + x0;
    for (let i = i0; i <= i1; i++) {
      const e0 = 0 + A0 * i + B0 * j + C0;
      const e1 = 0 + A1 * i + B1 * j + C1;
      const e2 = 0 + A2 * i + B2 * j + C2;
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      covered++;
      const z = zA * i + zRow;
      const p = row + i;
      if (!(z < (depth[p] ?? 0))) continue;
      const r = 1 / (qA * i + qRow);
      UVL[0] = (uA * i + uRow) * r;
      UVL[1] = (vA * i + vRow) * r;
      if (mip) {
        const qx = (x0 + i) & ~1;
        const qy = (y0 + j) & ~1;
        if (qx !== lastQx || qy !== lastQy) {
          quadLambda(qx, qy, TW, TH);
          lastQx = qx;
          lastQy = qy;
        }
      }
      sampleInto();
      depth[p] = z;
      let R = S[0] as number,
        G = S[1] as number,
        B = S[2] as number;
      if (modulate) {
        R *= (rA * i + rB * j + rC) * r;
        G *= (gA * i + gB * j + gC) * r;
        B *= (bA * i + bB * j + bC) * r;
      }
      const r8 = to8(R),
        g8 = to8(G),
        b8 = to8(B);
      color[p] = LITTLE_ENDIAN
        ? 0xff000000 | r8 | (g8 << 8) | (b8 << 16)
        : (r8 << 24) | (g8 << 16) | (b8 << 8) | 0xff;
    }
  }
  return covered;
}
