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
// Coverage is the pipeline's: the same clip stage (clipstage.ts: near, far and the guard band in homogeneous
// clip space), the same viewport mapping, setupTriangle (snapped edge functions, the fill rule) and its exact
// row spans (rowSpan), so no pixel tests an edge. Depth is linear in screen space, smaller is nearer.
//
// Speed without changing a byte: the planes are evaluated per pixel as a·i + (b·j + c), as before (stepping
// them along the span changes their last bits, and V8 then boxed the stepped doubles around the sampler call);
// λ is computed once per quad and kept for the quad's second row, Math.log2 only where it decides the level;
// nearest with repeat on power-of-two sides and no vertex colours reads the texel's packed colour (texlevels.ts);
// a bilinear lookup in a uniform block of safely rounded texels takes the texel (texlevels.ts uniformBlocks;
// trilinear checks its blend and falls back to the exact sums where a byte could depend on the last bits).
// Repeat on power-of-two sides without vertex colours has one loop per filter family (spanNearest,
// spanFiltered: the same operations in the same order, written out so that V8 neither calls nor boxes per
// pixel; a magnified pixel reuses its 2×2 block's texels); a mip chain whose levels k…top are one colour (a
// checkerboard of single texels from level 1 on) draws every quad with ρ >= 2^k as that colour (TAIL).
// What is left per magnified pixel is the exact bilinear sum itself, about 5× the Gouraud fill's work.
// Allocation-free per frame: scratch lives at module scope; prepared levels are kept per texture object.
import { mat4, vec4, type ReadonlyMat4 } from 'gl-matrix';
import { wrapIndex, type Texture, type Wrap } from '../core';
import {
  clipPolygon,
  CORNERS,
  fanCulled,
  outcode,
  OUTSIDE,
  setGuardBand,
  triangleCodes,
  type Cull,
} from './clipstage';
import type { Framebuffer } from './framebuffer';
import type { Camera, RenderStats } from './pipeline';
import {
  oneColour,
  pack8,
  packedTexels,
  safelyRounded,
  texLevel,
  to8,
  uniformBlocks,
  type TexLevel,
} from './texlevels';
import {
  rowSpan,
  setupTriangle,
  SPAN,
  SUBPIXEL,
  TRI,
  TRI_AREA2,
  TRI_EDGES,
  TRI_ROW0,
  TRI_ROW1,
  TRI_BC,
  TRI_X0,
  TRI_Y0,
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
  cull?: Cull;
  interpolation?: 'perspective' | 'affine';
}

/** What one call did, as pipeline.ts counts it (one object reused by every call: copy what you keep). */
export type TexStats = RenderStats;

const stats: TexStats = { triangles: 0, culled: 0, rejected: 0, clipped: 0, rasterized: 0, pixels: 0 };
const MVP = new Float64Array(16);
const VIN = new Float64Array(4);
const VOUT = new Float64Array(4);

/** Attributes per vertex: u, v, r, g, b. */
const ATTR = 5;
/** Floats per vertex, as the clip polygons hold them: clip x, y, z, w, then the attributes. */
const CSTRIDE = 4 + ATTR;
/** Per vertex, in CSTRIDE floats each (grown for a larger mesh), and its outcode. */
let verts = new Float64Array(0);
let vCode = new Uint8Array(0);

function grow(n: number): void {
  if (vCode.length >= n) return;
  const m = Math.max(n, vCode.length * 2);
  verts = new Float64Array(m * CSTRIDE);
  vCode = new Uint8Array(m);
}

// Clip polygons: a triangle cut by 6 planes has at most 9 vertices.
const polyA = new Float64Array(16 * CSTRIDE);
const polyB = new Float64Array(16 * CSTRIDE);
/**
 * Screen vertices for the rasteriser: x, y (pixels, y down), depth, q, u·q, v·q, r·q, g·q, b·q, with q = 1/w
 * (perspective-correct) or q = 1 (affine). Per pixel, u = Σ l_k (u·q)_k / Σ l_k q_k.
 */
const VSTRIDE = 9;
const screen = new Float64Array(16 * VSTRIDE);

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
  const G = setGuardBand(fb.width, fb.height);
  mat4.multiply(MVP, camera.projection, camera.view);
  mat4.multiply(MVP, MVP, model);
  transformVertices(mesh, nv, G);
  prepareSampler(options, mesh.colors !== undefined, fb.width);
  const affine = options.interpolation === 'affine';
  const cull = options.cull ?? 'back';
  const I = mesh.indices;
  const nt = I.length / 3;
  for (let t = 0; t < nt; t++) {
    const mask = triangleCodes(I, t, nv, vCode);
    if (mask < 0) {
      stats.rejected++;
      continue;
    }
    for (let k = 0; k < 3; k++) {
      const o = (CORNERS[k] as number) * CSTRIDE;
      for (let f = 0; f < CSTRIDE; f++) polyA[k * CSTRIDE + f] = verts[o + f] as number;
    }
    let n = 3;
    if (mask !== 0) {
      stats.clipped++;
      n = clipPolygon(polyA, polyB, 3, CSTRIDE, mask);
      if (n < 3) continue;
    }
    for (let k = 0; k < n; k++) toScreen(polyA, k, fb.width, fb.height, affine);
    if (fanCulled(screen, n, VSTRIDE, cull)) {
      stats.culled++;
      continue;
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
  VIN[3] = 1;
  for (let i = 0; i < nv; i++) {
    VIN[0] = P[i * 3] ?? 0;
    VIN[1] = P[i * 3 + 1] ?? 0;
    VIN[2] = P[i * 3 + 2] ?? 0;
    vec4.transformMat4(VOUT, VIN, MVP);
    const o = i * CSTRIDE;
    verts.set(VOUT, o);
    const u = UV[i * 2] ?? 0;
    const v = UV[i * 2 + 1] ?? 0;
    verts[o + 4] = u;
    verts[o + 5] = v;
    for (let k = 0; k < 3; k++) verts[o + 6 + k] = C !== undefined ? (C[i * 3 + k] ?? 0) : 1;
    const cx = VOUT[0] as number;
    const cy = VOUT[1] as number;
    const cz = VOUT[2] as number;
    const cw = VOUT[3] as number;
    const finite = Number.isFinite(cx + cy + cz + cw + u + v);
    vCode[i] = finite ? outcode(cx, cy, cz, cw, G) : OUTSIDE;
  }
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

// ---------------------------------------------------------------------------------------------------------
// Sampling: the core's samplers on the prepared levels (texlevels.ts), the sample written into module scratch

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

/** The chain's prepared levels for this render (the array reused: no allocation per frame). */
const levels: TexLevel[] = [];

const sampler: {
  wrap: Wrap;
  filter: number;
  /** Vertex colours multiply the sample; without them the pixel is the sample itself. */
  modulate: boolean;
  /** Repeat on power-of-two sides: the wrapped index is a mask (wrapIndex's result without its divisions). */
  mask: boolean;
  /** Nearest, mask, no vertex colours: the pixel is the packed texel. */
  packed: Uint32Array | null;
  /**
   * Bilinear lookups in a uniform block take its texel (mip filters, mask, no vertex colours; see
   * uniformBlocks). Not for plain bilinear: level 0 of a magnified texture rarely has uniform blocks, and
   * the test cost more than it saved in the texture benchmark.
   */
  uniform: boolean;
  /** Bilinear, mipmap or trilinear, mask, no vertex colours: spanFiltered's loop. */
  masked: boolean;
} = {
  wrap: 'repeat',
  filter: NEAREST,
  modulate: false,
  mask: false,
  packed: null,
  uniform: false,
  masked: false,
};

function prepareSampler(o: TexOptions, modulate: boolean, W: number): void {
  levels.length = o.chain.length;
  o.chain.forEach((t, k) => (levels[k] = texLevel(t)));
  const wrap = o.wrap ?? 'repeat';
  sampler.wrap = wrap;
  sampler.filter = FILTER_CODE[o.filter];
  // Without vertex colours the pixel is the sample itself (no product with an interpolated 1 that is 1 − ε).
  sampler.modulate = modulate;
  sampler.mask = wrap === 'repeat' && levels.every((l) => l.wmask >= 0 && l.hmask >= 0);
  const base = levels[0] as TexLevel;
  sampler.packed = sampler.filter === NEAREST && sampler.mask && !modulate ? packedTexels(base) : null;
  sampler.uniform = sampler.filter >= MIPMAP && sampler.mask && !modulate;
  sampler.masked = sampler.filter !== NEAREST && sampler.mask && !modulate;
  if (sampler.uniform) levels.forEach(uniformBlocks);
  growQuads(W);
  TOP_RHO[0] = 2 ** (levels.length - 1);
  solidTail();
}

/** The sample: r, g, b at 0..2; the second level's at 3..5 for trilinear. */
const S = new Float64Array(6);

/**
 * The lookup's (u, v), the quad's level of detail and the pixel's 1/q: doubles handed to a call that is not
 * inlined are boxed (a heap number per pixel), so they travel in this array.
 */
const UVL = new Float64Array(4);

/** The texel index that index `i` reads on a side of `size` texels (`mask` = size − 1 under sampler.mask). */
function wrapped(i: number, size: number, mask: number): number {
  return sampler.mask ? i & mask : wrapIndex(i, size, sampler.wrap);
}

/** core sampleNearest at UVL's (u, v) into S[0..2] (a grey texture fills all three). */
function nearestInto(L: TexLevel): void {
  // | 0: an int32 index, so wrapIndex's remainders are integer operations (u·W stays far inside int32
  // for any drawable texture coordinate: |u| < 2^31 / W).
  // 0 +: Math.floor(−0) is −0, which V8's int32 guess would deoptimise on.
  const x = Math.floor(0 + (UVL[0] as number) * L.width) | 0;
  const y = Math.floor(0 + (UVL[1] as number) * L.height) | 0;
  const base = (wrapped(y, L.height, L.hmask) * L.width + wrapped(x, L.width, L.wmask)) * L.channels;
  const d = L.data;
  S[0] = d[base] as number;
  S[1] = d[base + L.green] as number;
  S[2] = d[base + L.blue] as number;
}

/** The packed texel of nearest sampling at UVL's (u, v): level 0, repeat by the masks, no vertex colours. */
function nearestPacked(packed: Uint32Array, L: TexLevel): number {
  const x = Math.floor(0 + (UVL[0] as number) * L.width) | 0;
  const y = Math.floor(0 + (UVL[1] as number) * L.height) | 0;
  return packed[(y & L.hmask) * L.width + (x & L.wmask)] as number;
}

/**
 * core sampleBilinear at UVL's (u, v) into S[o..o+2]: the same weights, the same order of the products.
 * With `shortcut`, a uniform block (sampler.uniform) gives its texel instead; returns 1 when it did.
 */
function bilinearInto(o: number, L: TexLevel, shortcut: boolean): number {
  const w = L.width;
  const h = L.height;
  const x = (UVL[0] as number) * w - 0.5;
  const y = (UVL[1] as number) * h - 0.5;
  const x0 = Math.floor(x) | 0;
  const y0 = Math.floor(y) | 0;
  const c = L.channels;
  const t = L.data;
  const i0 = wrapped(x0, w, L.wmask);
  const j0 = wrapped(y0, h, L.hmask) * w;
  const a = (j0 + i0) * c;
  if (shortcut && (L.uniform as Uint8Array)[j0 + i0] === 1) {
    S[o] = t[a] as number;
    S[o + 1] = t[a + L.green] as number;
    S[o + 2] = t[a + L.blue] as number;
    return 1;
  }
  const fx = x - x0;
  const fy = y - y0;
  const i1 = wrapped(x0 + 1, w, L.wmask);
  const j1 = wrapped(y0 + 1, h, L.hmask) * w;
  const bb = (j0 + i1) * c;
  const d = (j1 + i0) * c;
  const e = (j1 + i1) * c;
  const w00 = (1 - fx) * (1 - fy);
  const w10 = fx * (1 - fy);
  const w01 = (1 - fx) * fy;
  const w11 = fx * fy;
  const g = L.green;
  const bl = L.blue;
  S[o] = w00 * (t[a] as number) + w10 * (t[bb] as number) + w01 * (t[d] as number) + w11 * (t[e] as number);
  S[o + 1] =
    w00 * (t[a + g] as number) +
    w10 * (t[bb + g] as number) +
    w01 * (t[d + g] as number) +
    w11 * (t[e + g] as number);
  S[o + 2] =
    w00 * (t[a + bl] as number) +
    w10 * (t[bb + bl] as number) +
    w01 * (t[d + bl] as number) +
    w11 * (t[e + bl] as number);
  return 0;
}

/** The sample at UVL's (u, v) with the quad's level UVL[2] (clamped λ) by the current filter, into S[0..2]. */
function sampleInto(): void {
  const f = sampler.filter;
  const shortcut = sampler.uniform;
  if (f === NEAREST) return nearestInto(levels[0] as TexLevel);
  if (f === BILINEAR) {
    bilinearInto(0, levels[0] as TexLevel, shortcut);
    return;
  }
  const l = UVL[2] as number;
  if (f === MIPMAP) {
    bilinearInto(0, levels[Math.round(l)] as TexLevel, shortcut);
    return;
  }
  const l0 = Math.floor(l);
  const fr = l - l0;
  if (fr === 0 || l0 + 1 >= levels.length) {
    bilinearInto(0, levels[l0] as TexLevel, shortcut);
    return;
  }
  const took =
    bilinearInto(0, levels[l0] as TexLevel, shortcut) | bilinearInto(3, levels[l0 + 1] as TexLevel, shortcut);
  blendLevels();
  // A uniform block's texel differs from the exact sum by a few ulps, and so does the blend: where that
  // could change a byte, the exact sums decide.
  if (took === 1 && !(safelyRounded(S, 0) && safelyRounded(S, 1) && safelyRounded(S, 2))) {
    bilinearInto(0, levels[l0] as TexLevel, false);
    bilinearInto(3, levels[l0 + 1] as TexLevel, false);
    blendLevels();
  }
}

/** Trilinear's linear step between the two levels' samples (S[0..2], S[3..5]) by UVL[2]'s fraction, into S[0..2]. */
function blendLevels(): void {
  const l = UVL[2] as number;
  const fr = l - Math.floor(l);
  for (let k = 0; k < 3; k++) S[k] = (S[k] as number) + fr * ((S[k + 3] as number) - (S[k] as number));
}

// ---------------------------------------------------------------------------------------------------------
// The rasteriser

/**
 * The triangle's planes for its pixel loop (after setupTriangle): depth, q, u·q, v·q, r·q, g·q, b·q, each
 * value(i, j) = a·i + b·j + c at pixel (x0 + i, y0 + j), three numbers each. The planes are the barycentric
 * sums written out (l_k = E_k / (2·area)), so a value anywhere on the triangle's plane is one multiply-add
 * per coordinate.
 */
const T = new Float64Array(21);
const PZ = 0;
const PQ = 3;
const PU = 6;
const PV = 9;
const PC = 12;

/** Screen slots ia, ib, ic (a fan triangle of `screen`) through setupTriangle, then the pixel loop. */
function fillTextured(fb: Framebuffer, ia: number, ib: number, ic: number): number {
  const oa = ia * VSTRIDE;
  let ob = ib * VSTRIDE;
  let oc = ic * VSTRIDE;
  if (setupTriangle(screen, oa, ob, oc, fb.width, fb.height) === 0) return 0;
  ob = TRI_BC[0] as number;
  oc = TRI_BC[1] as number;
  const inv = 1 / (TRI[TRI_AREA2] as number);
  const E = TRI_EDGES;
  for (let k = 0; k < 7; k++) {
    const pa = screen[oa + 2 + k] ?? 0;
    const pb = screen[ob + 2 + k] ?? 0;
    const pc = screen[oc + 2 + k] ?? 0;
    for (let m = 0; m < 3; m++) {
      const edges =
        (TRI[E + m] as number) * pa + (TRI[E + 4 + m] as number) * pb + (TRI[E + 8 + m] as number) * pc;
      T[k * 3 + m] = m < 2 ? edges * SUBPIXEL * inv : edges * inv;
    }
  }
  return texturedRows(fb);
}

// λ once per 2×2 quad, kept for the quad's second row: QUAD_LEVEL[qx >> 1] is valid where QUAD_STAMP holds
// the current stamp (one per triangle and quad row).
let QUAD_LEVEL = new Float64Array(0);
/** 2^top, the footprint from which on the top level is read (set per render). */
const TOP_RHO = new Float64Array(1);
/**
 * The solid tail of the chain (set per render for spanFiltered): levels k…top all one and the same colour
 * (oneColour, equal floats). TAIL[0] = 4^k (+∞ without such a tail), TAIL[1] the packed colour. A quad with
 * ρ² >= 4^k has λ >= k (log2 is monotone and exact at 2^k), so it reads only tail levels: each lookup is a
 * uniform block's texel a (the shortcut), the blend a + f·(a − a) is a, and the pixel is the colour.
 */
const TAIL = new Float64Array(2);

function solidTail(): void {
  TAIL[0] = Infinity;
  if (!sampler.masked || !sampler.uniform) return;
  const top = levels.length - 1;
  const last = levels[top] as TexLevel;
  const colour = oneColour(last);
  if (colour < 0) return;
  const d = last.data;
  let k = top;
  for (; k > 0; k--) {
    const L = levels[k - 1] as TexLevel;
    if (oneColour(L) !== colour) break;
    const e = L.data;
    if (e[0] !== d[0] || e[L.green] !== d[last.green] || e[L.blue] !== d[last.blue]) break;
  }
  TAIL[0] = 4 ** k;
  TAIL[1] = colour;
}
let QUAD_STAMP = new Int32Array(0);
let stamp = 0;

function growQuads(W: number): void {
  const n = (W >> 1) + 1;
  if (QUAD_LEVEL.length >= n) return;
  QUAD_LEVEL = new Float64Array(n);
  QUAD_STAMP = new Int32Array(n).fill(-1);
}

function nextStamp(): void {
  stamp = (stamp + 1) | 0;
  if (stamp === 0x7fffffff) {
    QUAD_STAMP.fill(-1);
    stamp = 0;
  }
}

/**
 * The clamped λ of the 2×2 quad whose first pixel is (qx, qy) into QUAD_LEVEL[qx >> 1]: core mipLevel of the
 * differences across it, clamped to the chain (NaN, a degenerate quad, and −∞, no footprint, take level 0, as
 * core's clamp does for λ below 0).
 */
function quadLevel(qx: number, qy: number): void {
  // uvAt at (qx, qy), (qx + 1, qy) and (qx, qy + 1), written out (as a call, V8 kept it apart and boxed).
  const i = qx - (TRI[TRI_X0] as number);
  const j = qy - (TRI[TRI_Y0] as number);
  const aq = T[PQ] as number;
  const bq = T[PQ + 1] as number;
  const cq = T[PQ + 2] as number;
  const au = T[PU] as number;
  const bu = T[PU + 1] as number;
  const cu = T[PU + 2] as number;
  const av = T[PV] as number;
  const bv = T[PV + 1] as number;
  const cv = T[PV + 2] as number;
  const q00 = aq * i + bq * j + cq;
  const u00 = (au * i + bu * j + cu) / q00;
  const v00 = (av * i + bv * j + cv) / q00;
  const q10 = aq * (i + 1) + bq * j + cq;
  const w0 = (levels[0] as TexLevel).width;
  const h0 = (levels[0] as TexLevel).height;
  const dux = ((au * (i + 1) + bu * j + cu) / q10 - u00) * w0;
  const dvx = ((av * (i + 1) + bv * j + cv) / q10 - v00) * h0;
  const q01 = aq * i + bq * (j + 1) + cq;
  const duy = ((au * i + bu * (j + 1) + cu) / q01 - u00) * w0;
  const dvy = ((av * i + bv * (j + 1) + cv) / q01 - v00) * h0;
  // The lengths as core mipLevel computes them, so λ (and the blend between levels) is the same to the bit.
  // log2 (a call into the C library) only where it decides: ρ² <= 1 is λ <= 0 (level 0), ρ >= 2^top is the
  // top level (log2 is exact at powers of two).
  const ax = dux * dux + dvx * dvx;
  const ay = duy * duy + dvy * dvy;
  const top = levels.length - 1;
  let level = 0;
  // −1: the solid tail (TAIL; spanFiltered only, as TAIL is finite only for its renders).
  if (ax >= (TAIL[0] as number) || ay >= (TAIL[0] as number)) level = -1;
  else if (ax > 1 || ay > 1) {
    const rx = Math.sqrt(ax);
    const ry = Math.sqrt(ay);
    const rho = rx > ry ? rx : ry;
    if (rho >= (TOP_RHO[0] as number)) level = top;
    else {
      const lambda = Math.log2(rho);
      level = lambda > 0 ? (lambda < top ? lambda : top) : 0;
    }
  }
  QUAD_LEVEL[qx >> 1] = level;
  QUAD_STAMP[qx >> 1] = stamp;
}

/** The rows of the triangle set up in TRI and T: each row's covered span (rowSpan), then its pixels. */
function texturedRows(fb: Framebuffer): number {
  const x0 = (TRI[TRI_X0] as number) | 0;
  const y0 = (TRI[TRI_Y0] as number) | 0;
  const last = TRI[TRI_ROW1] as number;
  let covered = 0;
  let quadRow = -1;
  for (let j = (TRI[TRI_ROW0] as number) | 0; j <= last; j++) {
    if (rowSpan(j) === 0) continue;
    const l = SPAN[0] as number;
    const n = SPAN[1] as number;
    covered += n - l + 1;
    if ((y0 + j) >> 1 !== quadRow) {
      quadRow = (y0 + j) >> 1;
      nextStamp();
    }
    const p0 = (y0 + j) * fb.width + x0;
    if (sampler.packed !== null) spanNearest(fb.color, fb.depth, sampler.packed, p0, l, n, j);
    else if (sampler.masked) spanFiltered(fb.color, fb.depth, p0, l, n, j);
    else spanPixels(fb.color, fb.depth, p0, l, n, j);
  }
  return covered;
}

/**
 * Nearest with the packed texels (sampler.packed): the covered pixels l..n of row j as spanPixels draws them,
 * (u, v) and the texel index by the same operations in the same order, written out in one loop.
 */
function spanNearest(
  color: Uint32Array,
  depth: Float32Array,
  packed: Uint32Array,
  p0: number,
  l: number,
  n: number,
  j: number,
): void {
  const dz = T[PZ] as number;
  const dq = T[PQ] as number;
  const du = T[PU] as number;
  const dv = T[PV] as number;
  const z0 = (T[PZ + 1] as number) * j + (T[PZ + 2] as number);
  const q0 = (T[PQ + 1] as number) * j + (T[PQ + 2] as number);
  const uq0 = (T[PU + 1] as number) * j + (T[PU + 2] as number);
  const vq0 = (T[PV + 1] as number) * j + (T[PV + 2] as number);
  const L = levels[0] as TexLevel;
  const w = L.width;
  const h = L.height;
  const wm = L.wmask;
  const hm = L.hmask;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (z < (depth[p] as number)) {
      depth[p] = z;
      const r = 1 / (dq * i + q0);
      // nearestPacked's index: Math.floor(0 + u·W) | 0 (0 +: Math.floor(−0) is −0, see nearestInto).
      const x = Math.floor(0 + (du * i + uq0) * r * w) | 0;
      const y = Math.floor(0 + (dv * i + vq0) * r * h) | 0;
      color[p] = packed[(y & hm) * w + (x & wm)] as number;
    }
  }
}

/**
 * Bilinear, mip-mapped and trilinear under sampler.masked: the covered pixels l..n of row j as spanPixels
 * draws them (the same (u, v), the same quad levels, the same sums in the same order), in one loop. The quad's
 * levels are looked up when the quad changes. A pixel that reads one level computes bilinearInto's sums here,
 * with the 2×2 block's twelve texel values kept while consecutive pixels read the same block (magnified, they
 * do for several pixels); a pixel between two levels takes bilinearMasked twice and the blend.
 */
function spanFiltered(
  color: Uint32Array,
  depth: Float32Array,
  p0: number,
  l: number,
  n: number,
  j: number,
): void {
  const dz = T[PZ] as number;
  const dq = T[PQ] as number;
  const du = T[PU] as number;
  const dv = T[PV] as number;
  const z0 = (T[PZ + 1] as number) * j + (T[PZ + 2] as number);
  const q0 = (T[PQ + 1] as number) * j + (T[PQ + 2] as number);
  const uq0 = (T[PU + 1] as number) * j + (T[PU + 2] as number);
  const vq0 = (T[PV + 1] as number) * j + (T[PV + 2] as number);
  const filter = sampler.filter;
  const shortcut = sampler.uniform;
  const x0 = (TRI[TRI_X0] as number) | 0;
  const qy = (((TRI[TRI_Y0] as number) | 0) + j) & ~1;
  const top = levels.length - 1;
  const tail = (TAIL[1] as number) | 0;
  let solid = false;
  let quad = -1;
  let A = levels[0] as TexLevel;
  let B = A;
  // The blend between A and B by UVL[2] (trilinear across two levels), else A alone.
  let two = false;
  // A's sides and masks, and the cached block: its first texel's index `key` in A (−1: none), whether it is
  // uniform (then the pixel is flatColour, the shortcut's texel), the red, green, blue of its texels (i0, j0),
  // (i1, j0), (i0, j1), (i1, j1).
  let w = 0;
  let h = 0;
  let wm = 0;
  let hm = 0;
  let key = -1;
  let flat = false;
  let flatColour = 0;
  let r0 = 0, r1 = 0, r2 = 0, r3 = 0, g0 = 0, g1 = 0, g2 = 0, g3 = 0, b0 = 0, b1 = 0, b2 = 0, b3 = 0; // prettier-ignore
  let level: TexLevel | null = null;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (!(z < (depth[p] as number))) continue;
    depth[p] = z;
    if (filter !== BILINEAR) {
      const qx = (x0 + i) & ~1;
      if (qx !== quad) {
        quad = qx;
        if (QUAD_STAMP[qx >> 1] !== stamp) quadLevel(qx, qy);
        const lev = QUAD_LEVEL[qx >> 1] as number;
        solid = lev < 0;
        if (solid) two = false;
        else {
          // | 0: an int32 index (a double key would make the lookup generic, a heap number per quad).
          const l0 = Math.floor(lev) | 0;
          const fr = lev - l0;
          if (filter === MIPMAP) {
            // Math.round(lev), ties up: lev − l0 is exact.
            A = levels[fr >= 0.5 ? l0 + 1 : l0] as TexLevel;
          } else {
            two = fr !== 0 && l0 + 1 <= top;
            UVL[2] = fr;
            A = levels[l0] as TexLevel;
            B = levels[two ? l0 + 1 : l0] as TexLevel;
          }
        }
      }
    }
    if (solid) {
      color[p] = tail;
      continue;
    }
    const r = 1 / (dq * i + q0);
    const u = (du * i + uq0) * r;
    const v = (dv * i + vq0) * r;
    if (two) {
      UVL[0] = u;
      UVL[1] = v;
      color[p] = trilinearPixel(A, B, shortcut);
      continue;
    }
    if (A !== level) {
      level = A;
      w = A.width;
      h = A.height;
      wm = A.wmask;
      hm = A.hmask;
      key = -1;
    }
    // bilinearInto's arithmetic, in its order.
    const x = u * w - 0.5;
    const y = v * h - 0.5;
    const xi = Math.floor(x) | 0;
    const yi = Math.floor(y) | 0;
    const i0 = xi & wm;
    const j0 = (yi & hm) * w;
    if (j0 + i0 !== key) {
      key = j0 + i0;
      const c = A.channels;
      const t = A.data;
      const a = key * c;
      const bb = (j0 + ((xi + 1) & wm)) * c;
      const j1 = ((yi + 1) & hm) * w;
      const d = (j1 + i0) * c;
      const e = (j1 + ((xi + 1) & wm)) * c;
      const gr = A.green;
      const bl = A.blue;
      flat = shortcut && (A.uniform as Uint8Array)[key] === 1;
      r0 = t[a] as number;
      r1 = t[bb] as number;
      r2 = t[d] as number;
      r3 = t[e] as number;
      g0 = t[a + gr] as number;
      g1 = t[bb + gr] as number;
      g2 = t[d + gr] as number;
      g3 = t[e + gr] as number;
      b0 = t[a + bl] as number;
      b1 = t[bb + bl] as number;
      b2 = t[d + bl] as number;
      b3 = t[e + bl] as number;
      if (flat) {
        S[0] = r0;
        S[1] = g0;
        S[2] = b0;
        flatColour = packS();
      }
    }
    if (flat) {
      color[p] = flatColour;
      continue;
    }
    const fx = x - xi;
    const fy = y - yi;
    const w00 = (1 - fx) * (1 - fy);
    const w10 = fx * (1 - fy);
    const w01 = (1 - fx) * fy;
    const w11 = fx * fy;
    // The sums, then to8 of each (packS written out: a call per pixel that V8 left apart).
    const sr = w00 * r0 + w10 * r1 + w01 * r2 + w11 * r3;
    const sg = w00 * g0 + w10 * g1 + w01 * g2 + w11 * g3;
    const sb = w00 * b0 + w10 * b1 + w01 * b2 + w11 * b3;
    color[p] = pack8(
      sr > 0 ? (sr < 1 ? (sr * 255 + 0.5) | 0 : 255) : 0,
      sg > 0 ? (sg < 1 ? (sg * 255 + 0.5) | 0 : 255) : 0,
      sb > 0 ? (sb < 1 ? (sb * 255 + 0.5) | 0 : 255) : 0,
    );
  }
}

/**
 * sampleInto's trilinear branch at UVL's (u, v) between levels A and B by the fraction UVL[2], packed: the uniform-block
 * shortcut's blend only where no byte can depend on it, else the exact sums.
 */
function trilinearPixel(A: TexLevel, B: TexLevel, shortcut: boolean): number {
  const fr = UVL[2] as number;
  const took = bilinearMasked(0, A, shortcut) | bilinearMasked(3, B, shortcut);
  for (let k = 0; k < 3; k++) S[k] = (S[k] as number) + fr * ((S[k + 3] as number) - (S[k] as number));
  if (took === 1 && !(safeByte(0) && safeByte(1) && safeByte(2))) {
    bilinearMasked(0, A, false);
    bilinearMasked(3, B, false);
    for (let k = 0; k < 3; k++) S[k] = (S[k] as number) + fr * ((S[k + 3] as number) - (S[k] as number));
  }
  return packS();
}

/**
 * The framebuffer colour of the sample S[0..2]: pack8 of each channel's to8, written out (to8 of a double,
 * where V8 does not inline it, boxes the double: a heap number per call).
 */
function packS(): number {
  const r = S[0] as number;
  const g = S[1] as number;
  const b = S[2] as number;
  return pack8(
    r > 0 ? (r < 1 ? (r * 255 + 0.5) | 0 : 255) : 0,
    g > 0 ? (g < 1 ? (g * 255 + 0.5) | 0 : 255) : 0,
    b > 0 ? (b < 1 ? (b * 255 + 0.5) | 0 : 255) : 0,
  );
}

/** texlevels safelyRounded for S[k] (a copy that only ever sees S, so V8 keeps it monomorphic). */
function safeByte(k: number): boolean {
  const s = (S[k] as number) * 255 + 0.5;
  return !(s > 0.5 && s < 255.5 && Math.abs(s - Math.round(s)) <= 1e-9);
}

/** bilinearInto under sampler.masked (repeat by the masks): the same weights, the same sums, into S[o..o+2]. */
function bilinearMasked(o: number, L: TexLevel, shortcut: boolean): number {
  const w = L.width;
  const x = (UVL[0] as number) * w - 0.5;
  const y = (UVL[1] as number) * L.height - 0.5;
  const x0 = Math.floor(x) | 0;
  const y0 = Math.floor(y) | 0;
  const wm = L.wmask;
  const hm = L.hmask;
  const c = L.channels;
  const t = L.data;
  const i0 = x0 & wm;
  const j0 = (y0 & hm) * w;
  const a = (j0 + i0) * c;
  const g = L.green;
  const bl = L.blue;
  if (shortcut && (L.uniform as Uint8Array)[j0 + i0] === 1) {
    S[o] = t[a] as number;
    S[o + 1] = t[a + g] as number;
    S[o + 2] = t[a + bl] as number;
    return 1;
  }
  const fx = x - x0;
  const fy = y - y0;
  const i1 = (x0 + 1) & wm;
  const j1 = ((y0 + 1) & hm) * w;
  const bb = (j0 + i1) * c;
  const d = (j1 + i0) * c;
  const e = (j1 + i1) * c;
  const w00 = (1 - fx) * (1 - fy);
  const w10 = fx * (1 - fy);
  const w01 = (1 - fx) * fy;
  const w11 = fx * fy;
  S[o] = w00 * (t[a] as number) + w10 * (t[bb] as number) + w01 * (t[d] as number) + w11 * (t[e] as number);
  S[o + 1] =
    w00 * (t[a + g] as number) +
    w10 * (t[bb + g] as number) +
    w01 * (t[d + g] as number) +
    w11 * (t[e + g] as number);
  S[o + 2] =
    w00 * (t[a + bl] as number) +
    w10 * (t[bb + bl] as number) +
    w01 * (t[d + bl] as number) +
    w11 * (t[e + bl] as number);
  return 0;
}

/**
 * The covered pixels l..n of row j (counted from the triangle's x0, y0; p0 the framebuffer index of column
 * 0): the depth test, then (u, v) from u·q, v·q and q stepped along the span, and the sample.
 */
function spanPixels(
  color: Uint32Array,
  depth: Float32Array,
  p0: number,
  l: number,
  n: number,
  j: number,
): void {
  const dz = T[PZ] as number;
  const dq = T[PQ] as number;
  const du = T[PU] as number;
  const dv = T[PV] as number;
  // The planes' values at column 0 of the row; a pixel's is then a·i + (b·j + c).
  const z0 = (T[PZ + 1] as number) * j + (T[PZ + 2] as number);
  const q0 = (T[PQ + 1] as number) * j + (T[PQ + 2] as number);
  const uq0 = (T[PU + 1] as number) * j + (T[PU + 2] as number);
  const vq0 = (T[PV + 1] as number) * j + (T[PV + 2] as number);
  const packed = sampler.packed;
  const base = levels[0] as TexLevel;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (z < (depth[p] as number)) {
      depth[p] = z;
      const r = 1 / (dq * i + q0);
      UVL[0] = (du * i + uq0) * r;
      UVL[1] = (dv * i + vq0) * r;
      if (packed !== null) color[p] = nearestPacked(packed, base);
      else {
        UVL[3] = r;
        color[p] = shade(i, j);
      }
    }
  }
}

/** Pixel (x0 + i, y0 + j) at UVL's (u, v): the level of its quad (mip filters), the sample, the colour. */
function shade(i: number, j: number): number {
  if (sampler.filter >= MIPMAP) {
    const qx = ((TRI[TRI_X0] as number) + i) & ~1;
    if (QUAD_STAMP[qx >> 1] !== stamp) quadLevel(qx, ((TRI[TRI_Y0] as number) + j) & ~1);
    UVL[2] = QUAD_LEVEL[qx >> 1] as number;
  }
  sampleInto();
  if (sampler.modulate) modulate(i, j);
  return pack8(to8(S[0] as number), to8(S[1] as number), to8(S[2] as number));
}

/** The sample in S times the vertex colour at pixel (x0 + i, y0 + j) (its planes over q, UVL[3] = 1/q). */
function modulate(i: number, j: number): void {
  const r = UVL[3] as number;
  for (let k = 0; k < 3; k++) {
    const o = PC + 3 * k;
    S[k] = (S[k] as number) * (((T[o] as number) * i + (T[o + 1] as number) * j + (T[o + 2] as number)) * r);
  }
}
