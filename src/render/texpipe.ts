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
// Speed. The general loop (spanPixels) evaluates the planes per pixel as a·i + (b·j + c); the fast loops
// below keep depth so and step q, u·q and v·q along the span (each step rounds: over a span of n pixels
// u·W drifts by at most n ulps, about n·10⁻¹⁶ of its value, so a texel index can change only where u·W lies
// that close to an integer). Nearest with repeat on power-of-two sides and no vertex colours reads the
// texel's packed colour (texlevels.ts). The filtered filters under the same conditions (sampler.masked) take
// spanFiltered:
// - λ per quad in closed form (quadPlanes: the quad's differences of (u, v) as a numerator over
//   Q·(Q + a_q), so level 0 (ρ² <= 1) and the solid tail are decided without a division, log2 only in
//   between), computed for a quad row once and reused by its second pixel row;
// - the span as runs of quads that read the same level(s): the solid tail (a chain whose levels k…top are
//   one colour, as a checkerboard of single texels is from level 1 on, draws every quad with ρ >= 2^k as
//   that colour: TAIL), one level (bilinearRun) or a blend (blendRun; blendTailRun where the second level is
//   in the tail: one lookup); a quad's class and the end of its run are found together (QUAD_RUN);
// - a bilinear lookup as its block's polynomial in the fractions, scaled to bytes (texlevels blockTable,
//   per texel of a level up to 256 × 256 whose texels lie in [0, 1]): twelve loads and nine products and
//   sums, and the byte is the integer part, no branch on the data.
//   This rearranges core sampleBilinear's sum (a few ulps of the byte-scaled value) at the stepped (u, v):
//   the value differs from the core's by far less than 10⁻⁶ of a byte step (2048 ulps of a u·W below 4096,
//   times 255), so a byte can differ only where the exact value lies that close to a rounding boundary
//   (the tests compare every pixel with the core's samplers at independently computed (u, v)).
// - the run loops software-pipelined: pixel i's lookup and sum, i + 1's integer parts and fractions and
//   i + 2's division in one iteration (each pixel's arithmetic unchanged). One pixel's chain is long and V8's
//   loop body too long for the processor to overlap successive pixels by itself.
// What is left per magnified pixel is the division, the two floors and that sum: about 3× the Gouraud
// fill's time per pixel (bench: texture).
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
import { oneColour, pack8, packedTexels, texLevel, to8, blockTable, type TexLevel } from './texlevels';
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
  /** Bilinear, mipmap or trilinear, mask, no vertex colours: spanFiltered's runs. */
  masked: boolean;
} = {
  wrap: 'repeat',
  filter: NEAREST,
  modulate: false,
  mask: false,
  packed: null,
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
  // At most 31 levels (QUAD_RUN's six bits of class), which any texture that fits in memory has.
  sampler.masked = sampler.filter !== NEAREST && sampler.mask && !modulate && levels.length <= 31;
  // Block tables for the levels the filter reads (plain bilinear: level 0 only).
  if (sampler.masked) {
    const n = sampler.filter === BILINEAR ? 1 : levels.length;
    for (let k = 0; k < n; k++) blockTable(levels[k] as TexLevel);
  }
  growQuads(W);
  TOP_RHO[0] = 2 ** (levels.length - 1);
  TOP_RHO2[0] = 4 ** (levels.length - 1);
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

/** core sampleBilinear at UVL's (u, v) into S[o..o+2]: the same weights, the same order of the products. */
function bilinearInto(o: number, L: TexLevel): void {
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
}

/** The sample at UVL's (u, v) with the quad's level UVL[2] (clamped λ) by the current filter, into S[0..2]. */
function sampleInto(): void {
  const f = sampler.filter;
  if (f === NEAREST) return nearestInto(levels[0] as TexLevel);
  if (f === BILINEAR) return bilinearInto(0, levels[0] as TexLevel);
  const l = UVL[2] as number;
  if (f === MIPMAP) return bilinearInto(0, levels[Math.round(l)] as TexLevel);
  const l0 = Math.floor(l);
  const fr = l - l0;
  if (fr === 0 || l0 + 1 >= levels.length) return bilinearInto(0, levels[l0] as TexLevel);
  bilinearInto(0, levels[l0] as TexLevel);
  bilinearInto(3, levels[l0 + 1] as TexLevel);
  blendLevels();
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
  if (sampler.masked && sampler.filter >= MIPMAP) quadPlanes();
  return texturedRows(fb);
}

// λ once per 2×2 quad, kept for the quad's second row: QUAD_LEVEL[qx >> 1] is valid where QUAD_STAMP holds
// the current stamp (one per triangle and quad row).
let QUAD_LEVEL = new Float64Array(0);
/**
 * The masked path's class of each quad and the end of its run (quadLevels), as end · 64 + class + 1. The
 * class: −1 the solid tail, 2·l one level l (λ = l, or the top), 2·l + 1 a blend of levels l and l + 1
 * (l < λ < l + 1); at most 2·30 (prepareSampler: at most 31 levels, top <= 30). The end: the last quad
 * of q's class that the same quadLevels call found after q (the run may go on beyond that call's quads:
 * it is then drawn in two parts). A span is drawn as runs of one class.
 */
let QUAD_RUN = new Int32Array(0);
/** 2^top, the footprint from which on the top level is read (set per render). */
const TOP_RHO = new Float64Array(1);
/**
 * The solid tail of the chain (set per render for spanFiltered): levels k…top all one and the same colour
 * (oneColour: equal floats, each channel safely rounded). TAIL[0] = 4^k (+∞ without such a tail), TAIL[1]
 * the packed colour, TAIL[2] = k. A quad with ρ² >= 4^k has λ >= k (log2 is monotone and exact at 2^k), so it
 * reads only tail levels: each lookup there is the texel a (four equal texels), the blend a + f·(a − a) is a,
 * and the pixel is the colour.
 */
const TAIL = new Float64Array(3);
/** The tail's texel in the byte scale (255·t + ½ for red, green, blue): a blend's second level in the tail. */
const TAILV = new Float64Array(3);

function solidTail(): void {
  TAIL[0] = Infinity;
  TAIL[2] = Infinity;
  if (!sampler.masked || sampler.filter < MIPMAP) return;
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
  TAIL[2] = k;
  TAILV[0] = (d[0] as number) * 255 + 0.5;
  TAILV[1] = (d[last.green] as number) * 255 + 0.5;
  TAILV[2] = (d[last.blue] as number) * 255 + 0.5;
}
let QUAD_STAMP = new Int32Array(0);
let stamp = 0;

function growQuads(W: number): void {
  const n = (W >> 1) + 1;
  if (QUAD_LEVEL.length >= n) return;
  QUAD_LEVEL = new Float64Array(n);
  QUAD_RUN = new Int32Array(n);
  QUAD_STAMP = new Int32Array(n).fill(-1);
}

function nextStamp(): void {
  QRANGE[0] = 1;
  QRANGE[1] = 0;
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
    // Int32s: a double handed to the span loops makes their pixel index a double.
    const l = (SPAN[0] as number) | 0;
    const n = (SPAN[1] as number) | 0;
    covered += n - l + 1;
    if ((y0 + j) >> 1 !== quadRow) {
      quadRow = (y0 + j) >> 1;
      nextStamp();
    }
    const p0 = (y0 + j) * fb.width + x0;
    if (sampler.packed !== null) spanNearest(fb, sampler.packed, p0, l, n, j);
    else if (sampler.masked) spanFiltered(fb, p0, l, n, j);
    else spanPixels(fb, p0, l, n, j);
  }
  return covered;
}

/**
 * Nearest with the packed texels (sampler.packed): the covered pixels l..n of row j as spanPixels draws them,
 * (u, v) and the texel index by the same operations in the same order, written out in one loop.
 */
function spanNearest(
  fb: Framebuffer,
  packed: Uint32Array,
  p0: number,
  l: number,
  n: number,
  j: number,
): void {
  const color = fb.color;
  const depth = fb.depth;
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
  // The texel index by shift and or (w = 2^ws): no overflow checks.
  const ws = 31 - Math.clz32(w);
  // q, u·q and v·q (scaled to texels) stepped along the span from the planes at pixel l: their last bits
  // drift by a few ulps over a span, far below a texel index's rounding; depth stays a·i + (b·j + c).
  let q = dq * l + q0;
  let uq = (du * l + uq0) * w;
  let vq = (dv * l + vq0) * h;
  const duw = du * w;
  const dvh = dv * h;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (z < (depth[p] as number)) {
      depth[p] = z;
      const r = 1 / q;
      // nearestPacked's index: Math.floor(0 + u·W) | 0 (0 +: Math.floor(−0) is −0, see nearestInto).
      const x = Math.floor(0 + uq * r) | 0;
      const y = Math.floor(0 + vq * r) | 0;
      color[p] = packed[((y & hm) << ws) | (x & wm)] as number;
    }
    q += dq;
    uq += duw;
    vq += dvh;
  }
}

/**
 * Per triangle, for the masked path's λ: the differences of (u, v) across a 2×2 quad in closed form. With
 * Q = q and U = u·q at the quad's first pixel (i, j) (the planes of T), u(i + 1, j) − u(i, j) =
 * (a_u·Q − a_q·U) / (Q·(Q + a_q)), whose numerator is X_u − K_u·j (the i terms cancel), and u(i, j + 1) −
 * u(i, j) = (b_u·Q − b_q·U) / (Q·(Q + b_q)), numerator K_u·i + Y_u (the j terms cancel); the same for v.
 * QK holds K_u, X_u, Y_u, K_v, X_v, Y_v. These are the differences core mipLevel takes (the reference's
 * u1 − u0), without a division per quad pixel and without subtracting two nearby quotients.
 */
const QK = new Float64Array(6);

function quadPlanes(): void {
  const aq = T[PQ] as number;
  const bq = T[PQ + 1] as number;
  const cq = T[PQ + 2] as number;
  for (let k = 0; k < 2; k++) {
    const o = k === 0 ? PU : PV;
    const a = T[o] as number;
    const b = T[o + 1] as number;
    const c = T[o + 2] as number;
    QK[3 * k] = b * aq - bq * a;
    QK[3 * k + 1] = a * cq - aq * c;
    QK[3 * k + 2] = b * cq - bq * c;
  }
}

/**
 * The quads of the current quad row whose levels QUAD_LEVEL holds (QRANGE[0] > QRANGE[1]: none yet; reset by
 * nextStamp): the masked path fills it for each span's quads and the row's second pixel row reuses them.
 */
const QRANGE = new Int32Array(2);

/** Fills QUAD_LEVEL for the quads qa…qb of row j's quad row that it does not hold yet. */
function quadPass(qa: number, qb: number, j: number): void {
  const lo = QRANGE[0] as number;
  const hi = QRANGE[1] as number;
  if (lo > hi) {
    quadLevels(qa, qb, j);
    QRANGE[0] = qa;
    QRANGE[1] = qb;
    return;
  }
  if (qa < lo) {
    quadLevels(qa, lo - 1, j);
    QRANGE[0] = qa;
  }
  if (qb > hi) {
    quadLevels(hi + 1, qb, j);
    QRANGE[1] = qb;
  }
}

/**
 * QUAD_LEVEL[q] for the quads qa…qb (first pixel (2q, the quad row's first row)): the clamped λ from the
 * quad's ρ² along x and y (quadPlanes: a numerator over a denominator, compared without dividing), for
 * mipmap rounded to the level it reads, −1 for the solid tail. Level 0 (ρ² <= 1) and the tail need no
 * division; a λ in between takes blendLevel's two and its log2.
 */
function quadLevels(qa: number, qb: number, j: number): void {
  const x0 = (TRI[TRI_X0] as number) | 0;
  const y0 = (TRI[TRI_Y0] as number) | 0;
  const jq = ((y0 + j) & ~1) - y0;
  const aq = T[PQ] as number;
  const bq = T[PQ + 1] as number;
  const qRow = bq * jq + (T[PQ + 2] as number);
  const W0 = (levels[0] as TexLevel).width;
  const H0 = (levels[0] as TexLevel).height;
  // The x-differences' numerators are the same along the row.
  const nxu = ((QK[1] as number) - (QK[0] as number) * jq) * W0;
  const nxv = ((QK[4] as number) - (QK[3] as number) * jq) * H0;
  const NX = nxu * nxu + nxv * nxv;
  const ku = (QK[0] as number) * W0;
  const yu = (QK[2] as number) * W0;
  const kv = (QK[3] as number) * H0;
  const yv = (QK[5] as number) * H0;
  const tail = TAIL[0] as number;
  const top = levels.length - 1;
  // From qb down: each quad's class, and the end of its run (QUAD_RUN).
  let end = qb;
  let last = -2;
  // Q and the y-differences' numerators at quad qb, then stepped by a quad (two pixels) leftwards.
  const ib = 2 * qb - x0;
  let Q = aq * ib + qRow;
  let nyu = ku * ib + yu;
  let nyv = kv * ib + yv;
  const dQ = 2 * aq;
  const dU = 2 * ku;
  const dV = 2 * kv;
  for (let q = qb; q >= qa; q--, Q -= dQ, nyu -= dU, nyv -= dV) {
    const ex = Q * (Q + aq);
    const ey = Q * (Q + bq);
    const DX = ex * ex;
    const DY = ey * ey;
    const NY = nyu * nyu + nyv * nyv;
    // ρ² below 1 both ways is level 0 (and outside the tail, as tail >= 1): tested first, as most quads of a
    // magnified texture are. NaN (a degenerate quad) fails every other test too: level 0, as core's clamp
    // takes it. QUAD_LEVEL only where a blend reads it.
    let c = 0;
    if (!(NX < DX && NY < DY)) {
      if (NX >= tail * DX || NY >= tail * DY) c = -1;
      else if (NX > DX || NY > DY) {
        QL[0] = NX / DX;
        QL[1] = NY / DY;
        blendLevel();
        const lev = QL[0];
        const l0 = Math.floor(lev) | 0;
        QUAD_LEVEL[q] = lev;
        c = l0 === lev || l0 >= top ? 2 * l0 : 2 * l0 + 1;
      }
    }
    if (c !== last) end = q;
    last = c;
    QUAD_RUN[q] = (end << 6) | (c + 1);
  }
}

/** In: ρ² along x and y at QL[0], QL[1] (the larger > 1); out: QL[0] = the quad's clamped λ (rounded for mipmap). */
const QL = new Float64Array(2);

function blendLevel(): void {
  const ax = QL[0] as number;
  const ay = QL[1] as number;
  const m = ax > ay ? ax : ay;
  const top = levels.length - 1;
  // λ = log2 ρ = ½·log2 ρ², log2 only where it decides: at or beyond the top level's ρ² the top.
  let lev = top;
  if (m < (TOP_RHO2[0] as number)) {
    const lambda = 0.5 * Math.log2(m);
    lev = lambda > 0 ? (lambda < top ? lambda : top) : 0;
  }
  // Math.round, ties up (lev − floor(lev) is exact).
  if (sampler.filter === MIPMAP) lev = lev - Math.floor(lev) >= 0.5 ? Math.floor(lev) + 1 : Math.floor(lev);
  QL[0] = lev;
}

/** 4^top: the ρ² from which on the top level is read. */
const TOP_RHO2 = new Float64Array(1);

/** The current row's planes at column 0 and their steps per pixel: z, dz, q, dq, u·q, du, v·q, dv. */
const ROW = new Float64Array(8);

/**
 * Bilinear, mip-mapped and trilinear under sampler.masked: the covered pixels l..n of row j, as runs of
 * pixels whose quads read the same level(s) (quadPass): the solid tail, one level (bilinearRun), or two
 * levels and their blend (blendRun: each quad by its own fraction).
 */
function spanFiltered(fb: Framebuffer, p0: number, l: number, n: number, j: number): void {
  ROW[0] = (T[PZ + 1] as number) * j + (T[PZ + 2] as number);
  ROW[1] = T[PZ] as number;
  ROW[2] = (T[PQ + 1] as number) * j + (T[PQ + 2] as number);
  ROW[3] = T[PQ] as number;
  ROW[4] = (T[PU + 1] as number) * j + (T[PU + 2] as number);
  ROW[5] = T[PU] as number;
  ROW[6] = (T[PV + 1] as number) * j + (T[PV + 2] as number);
  ROW[7] = T[PV] as number;
  if (sampler.filter === BILINEAR) {
    bilinearRun(fb, p0, l, n, levels[0] as TexLevel);
    return;
  }
  const x0 = (TRI[TRI_X0] as number) | 0;
  const qb = (x0 + n) >> 1;
  quadPass((x0 + l) >> 1, qb, j);
  for (let i = l; i <= n;) {
    const q = (x0 + i) >> 1;
    const run = QUAD_RUN[q] as number;
    const c = (run & 63) - 1;
    const r = run >> 6;
    const e = r < qb ? r : qb;
    const b = Math.min(n, 2 * e + 1 - x0);
    if (c < 0) solidRun(fb, p0, i, b);
    else if ((c & 1) === 0) bilinearRun(fb, p0, i, b, levels[c >> 1] as TexLevel);
    else blendRun(fb, p0, i, b, c >> 1);
    i = b + 1;
  }
}

/** The solid tail's colour (TAIL[1]) at the pixels l..n of the row that pass the depth test. */
function solidRun(fb: Framebuffer, p0: number, l: number, n: number): void {
  const color = fb.color;
  const depth = fb.depth;
  const z0 = ROW[0] as number;
  const dz = ROW[1] as number;
  const tail = (TAIL[1] as number) | 0;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (z < (depth[p] as number)) {
      depth[p] = z;
      color[p] = tail;
    }
  }
}

/**
 * Level L, bilinear, at the pixels l..n of the row that pass the depth test. With L's block table
 * (texlevels blockTable: the block's polynomial in the fractions, scaled to bytes), a pixel is twelve loads,
 * nine products and sums and the integer parts, with no branch on the data; without one (a larger level,
 * or texels outside [0, 1]), the four texels and their weights from the level's own data, clamped.
 *
 * Either way this is core sampleBilinear's sum rearranged, at the stepped (u, v) with the table: the value
 * differs from the core's by far less than 10⁻⁶ of a byte step (see the head of this file), so a byte can
 * differ only where the exact value lies that close to a rounding boundary.
 */
function bilinearRun(fb: Framebuffer, p0: number, l: number, n: number, L: TexLevel): void {
  const color = fb.color;
  const depth = fb.depth;
  const z0 = ROW[0] as number;
  const dz = ROW[1] as number;
  const q0 = ROW[2] as number;
  const dq = ROW[3] as number;
  const uq0 = ROW[4] as number;
  const du = ROW[5] as number;
  const vq0 = ROW[6] as number;
  const dv = ROW[7] as number;
  const w = L.width;
  const h = L.height;
  const wm = L.wmask;
  const hm = L.hmask;
  // The table where every texel lies in [0, 1]: a sum is then in [½, 255.5] up to rounding, and its
  // integer part is the byte (no clamp per pixel).
  const tb = L.unit ? blockTable(L) : null;
  const ws = 31 - Math.clz32(w);
  if (tb !== null) {
    // q, u·q and v·q (scaled to texels) stepped along the run, as in spanNearest: the drift of their last
    // bits moves the sample continuously (across a texel edge too), by far less than 10⁻⁶ of a byte step.
    //
    // Software-pipelined in three stages, each pixel's arithmetic unchanged: while pixel i's block is read
    // and summed, pixel i + 1's integer parts and fractions and pixel i + 2's division are computed. One
    // pixel's chain (division, floors, index, loads, sums) is far longer than its instructions take to
    // issue, and V8's loop body is too long for the processor to overlap successive pixels by itself: the
    // overlap written out makes the run about a quarter faster (bench/texture.ts). The stages run two
    // pixels past n; their results are unused (a masked index stays in the table, a division by a q near 0
    // gives a harmless infinity).
    const duw = du * w;
    const dvh = dv * h;
    let q = dq * l + q0;
    let uq = (du * l + uq0) * w;
    let vq = (dv * l + vq0) * h;
    // Pixel l's index and fractions, pixel l + 1's texel coordinates.
    let r = 1 / q;
    let x = uq * r - 0.5;
    let y = vq * r - 0.5;
    let xi = Math.floor(x) | 0;
    let yi = Math.floor(y) | 0;
    let o = ((((yi & hm) << ws) | (xi & wm)) & 0xffff) * 12;
    let fx = x - xi;
    let fy = y - yi;
    q += dq;
    uq += duw;
    vq += dvh;
    r = 1 / q;
    x = uq * r - 0.5;
    y = vq * r - 0.5;
    for (let i = l; i <= n; i++) {
      const oc = o;
      const fxc = fx;
      const fyc = fy;
      // The texel index by shift and mask (w = 2^ws), and & 0xffff (at most BLOCK_TABLE_TEXELS entries):
      // its range known to the JIT, so neither o nor o + k needs an overflow check.
      xi = Math.floor(x) | 0;
      yi = Math.floor(y) | 0;
      o = ((((yi & hm) << ws) | (xi & wm)) & 0xffff) * 12;
      fx = x - xi;
      fy = y - yi;
      q += dq;
      uq += duw;
      vq += dvh;
      r = 1 / q;
      x = uq * r - 0.5;
      y = vq * r - 0.5;
      const p = p0 + i;
      const z = dz * i + z0;
      if (!(z < (depth[p] as number))) continue;
      depth[p] = z;
      const fxy = fxc * fyc;
      const sr = poly(tb, oc, fxc, fyc, fxy);
      const sg = poly(tb, oc + 4, fxc, fyc, fxy);
      const sb = poly(tb, oc + 8, fxc, fyc, fxy);
      color[p] = pack8(sr | 0, sg | 0, sb | 0);
    }
    return;
  }
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (!(z < (depth[p] as number))) continue;
    depth[p] = z;
    const r = 1 / (dq * i + q0);
    UVL[0] = (du * i + uq0) * r;
    UVL[1] = (dv * i + vq0) * r;
    bilinearScaled(L, 0);
    color[p] = pack8(byteOf(S[0] as number), byteOf(S[1] as number), byteOf(S[2] as number));
  }
}

/**
 * Trilinear between levels l0 and l0 + 1, each quad by its own fraction (its λ − l0, QUAD_LEVEL), at the
 * pixels l..n of the row that pass the depth test. Both levels' samples in the byte scale (both carry the
 * rounding's ½, and so does their blend). A second level in the solid tail goes to blendTailRun. With block
 * tables of levels in [0, 1] (texlevels blockTable) the lookups are written out here, as in bilinearRun;
 * else blendPixels takes them by bilinearScaled.
 */
function blendRun(fb: Framebuffer, p0: number, l: number, n: number, l0: number): void {
  const color = fb.color;
  const depth = fb.depth;
  const z0 = ROW[0] as number;
  const dz = ROW[1] as number;
  const q0 = ROW[2] as number;
  const dq = ROW[3] as number;
  const uq0 = ROW[4] as number;
  const du = ROW[5] as number;
  const vq0 = ROW[6] as number;
  const dv = ROW[7] as number;
  const x0 = (TRI[TRI_X0] as number) | 0;
  const A = levels[l0] as TexLevel;
  const B = levels[l0 + 1] as TexLevel;
  const ta = A.blocks;
  const tb = B.blocks;
  // As in bilinearRun, the tables only where the texels lie in [0, 1] (then so does the tail's texel).
  if (ta === null || tb === null || !A.unit || !B.unit) {
    blendPixels(fb, p0, l, n, A, B, l0);
    return;
  }
  // A second level in the solid tail is its one texel: one lookup a pixel.
  if (l0 + 1 >= (TAIL[2] as number)) {
    blendTailRun(fb, p0, l, n, A, l0);
    return;
  }
  const wa = A.width;
  const ha = A.height;
  const wb = B.width;
  const hb = B.height;
  // The texel indices by shift and mask, as in bilinearRun.
  const sa = 31 - Math.clz32(wa);
  const sb2 = 31 - Math.clz32(wb);
  const ma = A.wmask;
  const na = A.hmask;
  const mb = B.wmask;
  const nb = B.hmask;
  // q, u·q and v·q stepped along the run and software-pipelined, as in bilinearRun: pixel i + 2's (u, v),
  // pixel i + 1's indices and fractions at both levels, pixel i's lookups and blend.
  let q = dq * l + q0;
  let uq = du * l + uq0;
  let vq = dv * l + vq0;
  let r = 1 / q;
  let u = uq * r;
  let v = vq * r;
  let x = u * wa - 0.5;
  let y = v * ha - 0.5;
  let xi = Math.floor(x) | 0;
  let yi = Math.floor(y) | 0;
  let o = ((((yi & na) << sa) | (xi & ma)) & 0xffff) * 12;
  let fx = x - xi;
  let fy = y - yi;
  let xb = u * wb - 0.5;
  let yb = v * hb - 0.5;
  let xbi = Math.floor(xb) | 0;
  let ybi = Math.floor(yb) | 0;
  let ob = ((((ybi & nb) << sb2) | (xbi & mb)) & 0xffff) * 12;
  let gx = xb - xbi;
  let gy = yb - ybi;
  q += dq;
  uq += du;
  vq += dv;
  r = 1 / q;
  u = uq * r;
  v = vq * r;
  for (let i = l; i <= n; i++) {
    const oc = o;
    const fxc = fx;
    const fyc = fy;
    const obc = ob;
    const gxc = gx;
    const gyc = gy;
    x = u * wa - 0.5;
    y = v * ha - 0.5;
    xi = Math.floor(x) | 0;
    yi = Math.floor(y) | 0;
    o = ((((yi & na) << sa) | (xi & ma)) & 0xffff) * 12;
    fx = x - xi;
    fy = y - yi;
    xb = u * wb - 0.5;
    yb = v * hb - 0.5;
    xbi = Math.floor(xb) | 0;
    ybi = Math.floor(yb) | 0;
    ob = ((((ybi & nb) << sb2) | (xbi & mb)) & 0xffff) * 12;
    gx = xb - xbi;
    gy = yb - ybi;
    q += dq;
    uq += du;
    vq += dv;
    r = 1 / q;
    u = uq * r;
    v = vq * r;
    const p = p0 + i;
    const z = dz * i + z0;
    if (!(z < (depth[p] as number))) continue;
    depth[p] = z;
    const fxy = fxc * fyc;
    const ar = poly(ta, oc, fxc, fyc, fxy);
    const ag = poly(ta, oc + 4, fxc, fyc, fxy);
    const ab = poly(ta, oc + 8, fxc, fyc, fxy);
    const gxy = gxc * gyc;
    const br = poly(tb, obc, gxc, gyc, gxy);
    const bg = poly(tb, obc + 4, gxc, gyc, gxy);
    const bb = poly(tb, obc + 8, gxc, gyc, gxy);
    const fr = (QUAD_LEVEL[(x0 + i) >> 1] as number) - l0;
    // Between two values in [½, 255.5]: the integer part is the byte.
    color[p] = pack8((ar + fr * (br - ar)) | 0, (ag + fr * (bg - ag)) | 0, (ab + fr * (bb - ab)) | 0);
  }
}

/**
 * blendRun where the second level lies in the solid tail: level A (its block table, texels in [0, 1]) at the
 * pixels l..n, each blended towards the tail's texel (TAILV) by its quad's fraction. bilinearRun's loop with
 * the blend: one loop with a branch between the two made the bench floor's bilinear frame 8% slower.
 */
function blendTailRun(fb: Framebuffer, p0: number, l: number, n: number, A: TexLevel, l0: number): void {
  const color = fb.color;
  const depth = fb.depth;
  const z0 = ROW[0] as number;
  const dz = ROW[1] as number;
  const q0 = ROW[2] as number;
  const dq = ROW[3] as number;
  const uq0 = ROW[4] as number;
  const du = ROW[5] as number;
  const vq0 = ROW[6] as number;
  const dv = ROW[7] as number;
  const x0 = (TRI[TRI_X0] as number) | 0;
  const ta = A.blocks as Float64Array;
  const tr = TAILV[0] as number;
  const tg = TAILV[1] as number;
  const tbl = TAILV[2] as number;
  const w = A.width;
  const h = A.height;
  const wm = A.wmask;
  const hm = A.hmask;
  const ws = 31 - Math.clz32(w);
  const duw = du * w;
  const dvh = dv * h;
  let q = dq * l + q0;
  let uq = (du * l + uq0) * w;
  let vq = (dv * l + vq0) * h;
  let r = 1 / q;
  let x = uq * r - 0.5;
  let y = vq * r - 0.5;
  let xi = Math.floor(x) | 0;
  let yi = Math.floor(y) | 0;
  let o = ((((yi & hm) << ws) | (xi & wm)) & 0xffff) * 12;
  let fx = x - xi;
  let fy = y - yi;
  q += dq;
  uq += duw;
  vq += dvh;
  r = 1 / q;
  x = uq * r - 0.5;
  y = vq * r - 0.5;
  for (let i = l; i <= n; i++) {
    const oc = o;
    const fxc = fx;
    const fyc = fy;
    xi = Math.floor(x) | 0;
    yi = Math.floor(y) | 0;
    o = ((((yi & hm) << ws) | (xi & wm)) & 0xffff) * 12;
    fx = x - xi;
    fy = y - yi;
    q += dq;
    uq += duw;
    vq += dvh;
    r = 1 / q;
    x = uq * r - 0.5;
    y = vq * r - 0.5;
    const p = p0 + i;
    const z = dz * i + z0;
    if (!(z < (depth[p] as number))) continue;
    depth[p] = z;
    const fxy = fxc * fyc;
    const ar = poly(ta, oc, fxc, fyc, fxy);
    const ag = poly(ta, oc + 4, fxc, fyc, fxy);
    const ab = poly(ta, oc + 8, fxc, fyc, fxy);
    const fr = (QUAD_LEVEL[(x0 + i) >> 1] as number) - l0;
    color[p] = pack8((ar + fr * (tr - ar)) | 0, (ag + fr * (tg - ag)) | 0, (ab + fr * (tbl - ab)) | 0);
  }
}

/** blendRun's pixels for levels without block tables: each lookup by bilinearScaled. */
function blendPixels(
  fb: Framebuffer,
  p0: number,
  l: number,
  n: number,
  A: TexLevel,
  B: TexLevel,
  l0: number,
): void {
  const color = fb.color;
  const depth = fb.depth;
  const x0 = (TRI[TRI_X0] as number) | 0;
  const z0 = ROW[0] as number;
  const dz = ROW[1] as number;
  const q0 = ROW[2] as number;
  const dq = ROW[3] as number;
  const uq0 = ROW[4] as number;
  const du = ROW[5] as number;
  const vq0 = ROW[6] as number;
  const dv = ROW[7] as number;
  for (let i = l; i <= n; i++) {
    const p = p0 + i;
    const z = dz * i + z0;
    if (!(z < (depth[p] as number))) continue;
    depth[p] = z;
    const r = 1 / (dq * i + q0);
    UVL[0] = (du * i + uq0) * r;
    UVL[1] = (dv * i + vq0) * r;
    bilinearScaled(A, 0);
    bilinearScaled(B, 3);
    const fr = (QUAD_LEVEL[(x0 + i) >> 1] as number) - l0;
    const sr = S[0] as number;
    const sg = S[1] as number;
    const sb = S[2] as number;
    color[p] = pack8(
      byteOf(sr + fr * ((S[3] as number) - sr)),
      byteOf(sg + fr * ((S[4] as number) - sg)),
      byteOf(sb + fr * ((S[5] as number) - sb)),
    );
  }
}

/**
 * Level L's bilinear sample at UVL's (u, v) (repeat by the masks) in the byte scale, 255·Σ w·t + ½, into
 * S[o..o+2]: from L's block table where it has one, else from its four texels.
 */
function bilinearScaled(L: TexLevel, o: number): void {
  const w = L.width;
  const x = (UVL[0] as number) * w - 0.5;
  const y = (UVL[1] as number) * L.height - 0.5;
  const xi = Math.floor(x) | 0;
  const yi = Math.floor(y) | 0;
  const fx = x - xi;
  const fy = y - yi;
  const i0 = xi & L.wmask;
  const j0 = (yi & L.hmask) * w;
  const tb = L.blocks;
  if (tb !== null) {
    const fxy = fx * fy;
    const b = (j0 + i0) * 12;
    for (let k = 0; k < 3; k++) {
      const c = b + 4 * k;
      S[o + k] =
        (tb[c] as number) +
        fx * (tb[c + 1] as number) +
        fy * (tb[c + 2] as number) +
        fxy * (tb[c + 3] as number);
    }
    return;
  }
  const c = L.channels;
  const t = L.data;
  const i1 = (xi + 1) & L.wmask;
  const j1 = ((yi + 1) & L.hmask) * w;
  const a = (j0 + i0) * c;
  const bb = (j0 + i1) * c;
  const d = (j1 + i0) * c;
  const e = (j1 + i1) * c;
  const w00 = (1 - fx) * (1 - fy);
  const w10 = fx * (1 - fy);
  const w01 = (1 - fx) * fy;
  const w11 = fx * fy;
  for (let k = 0; k < 3; k++) {
    const ch = k === 0 ? 0 : k === 1 ? L.green : L.blue;
    const s =
      w00 * (t[a + ch] as number) +
      w10 * (t[bb + ch] as number) +
      w01 * (t[d + ch] as number) +
      w11 * (t[e + ch] as number);
    S[o + k] = s * 255 + 0.5;
  }
}

/**
 * A block table's polynomial at offset o (texlevels blockTable) for the fractions fx, fy (fxy = fx·fy): the
 * bilinear sum in the byte scale. Small enough for V8 to inline into the run loops.
 */
function poly(t: Float64Array, o: number, fx: number, fy: number, fxy: number): number {
  return (
    (t[o] as number) + fx * (t[o + 1] as number) + fy * (t[o + 2] as number) + fxy * (t[o + 3] as number)
  );
}

/** to8 of a channel given in the byte scale, value·255 + ½ (NaN and below ½ give 0, 255.5 and above 255). */
function byteOf(s: number): number {
  return s > 0.5 ? (s < 255.5 ? s | 0 : 255) : 0;
}

/**
 * The covered pixels l..n of row j (counted from the triangle's x0, y0; p0 the framebuffer index of column
 * 0): the depth test, then (u, v) from u·q, v·q and q stepped along the span, and the sample.
 */
function spanPixels(fb: Framebuffer, p0: number, l: number, n: number, j: number): void {
  const color = fb.color;
  const depth = fb.depth;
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
