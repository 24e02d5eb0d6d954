// The textured pipeline's view of a texture (texpipe.ts): its sides and wrap masks, and for nearest sampling
// without vertex colours its texels as packed RGBA8 (each channel as the framebuffer rounds it), prepared
// once per texture object and kept while the texture lives (a WeakMap keyed by the texture).
//
// A texture's data is read when it is first drawn: to change a texture, make a new one (as every caller
// does: core buildMipChain and createTexture return fresh objects).
import type { Texture } from '../core';
import { LITTLE_ENDIAN } from './framebuffer';

export interface TexLevel {
  readonly width: number;
  readonly height: number;
  /** width − 1 and height − 1 when they are powers of two (repeat is then a mask), else −1. */
  readonly wmask: number;
  readonly hmask: number;
  /** The texture's own data, `channels` floats a texel; red, green, blue at +0, +green, +blue (0 for grey). */
  readonly data: Float32Array;
  readonly channels: number;
  readonly green: number;
  readonly blue: number;
  /** The texels as the framebuffer's packed colour (to8 of red, green, blue; opaque); made on first use. */
  packed: Uint32Array | null;
  /** Per texel (i, j): 1 where the 2×2 block from it (repeat) is uniform and safely rounded (uniformBlocks). */
  uniform: Uint8Array | null;
  /** Every red, green and blue value lies in [0, 1] (then a bilinear sum needs no clamp before its byte). */
  readonly unit: boolean;
  /** Per texel, the bilinear polynomial of its 2×2 block (blockTable); made on first use, null until then. */
  blocks: Float64Array | null;
}

const levels = new WeakMap<Texture, TexLevel>();

const pow2Mask = (n: number): number => ((n & (n - 1)) === 0 ? n - 1 : -1);

/** The prepared level of a texture (1 channel: grey; 3 or more: RGB, the rest unused). */
export function texLevel(tex: Texture): TexLevel {
  let l = levels.get(tex);
  if (l === undefined) {
    const rgb = tex.channels >= 3;
    l = {
      width: tex.width,
      height: tex.height,
      wmask: pow2Mask(tex.width),
      hmask: pow2Mask(tex.height),
      data: tex.data,
      channels: tex.channels,
      green: rgb ? 1 : 0,
      blue: rgb ? 2 : 0,
      packed: null,
      uniform: null,
      unit: inUnitRange(tex.data, tex.channels, rgb),
      blocks: null,
    };
    levels.set(tex, l);
  }
  return l;
}

function inUnitRange(d: Float32Array, c: number, rgb: boolean): boolean {
  for (let o = 0; o < d.length; o += c) {
    for (let k = 0; k < (rgb ? 3 : 1); k++) {
      const v = d[o + k] as number;
      if (!(v >= 0 && v <= 1)) return false;
    }
  }
  return true;
}

/** A channel in [0, 1] as the framebuffer's byte, rounded (NaN and below 0 give 0, 1 and above 255). */
export function to8(v: number): number {
  return v > 0 ? (v < 1 ? (v * 255 + 0.5) | 0 : 255) : 0;
}

/**
 * The framebuffer's packed opaque colour of three bytes. One function per byte order, chosen once: the hot
 * loops inline it without testing the order per pixel.
 */
export const pack8: (r: number, g: number, b: number) => number = LITTLE_ENDIAN
  ? (r, g, b) => 0xff000000 | r | (g << 8) | (b << 16)
  : (r, g, b) => (r << 24) | (g << 16) | (b << 8) | 0xff;

/** The level's texels packed (to8 of each channel), made once. */
export function packedTexels(l: TexLevel): Uint32Array {
  if (l.packed !== null) return l.packed;
  const n = l.width * l.height;
  const out = new Uint32Array(n);
  const d = l.data;
  for (let t = 0; t < n; t++) {
    const o = t * l.channels;
    out[t] = pack8(to8(d[o] ?? 0), to8(d[o + l.green] ?? 0), to8(d[o + l.blue] ?? 0));
  }
  l.packed = out;
  return out;
}

/**
 * Whether the channel value values[k] is rounded by to8 to the same byte as any value within 4·10^-12 of it:
 * v·255 + ½ is not within 10^-9 of a rounding boundary (an integer from 1 to 255; outside them the clamp
 * decides). The value is read from the array, not passed: a double handed to a call that is not inlined is
 * boxed (the trilinear blend calls this per pixel).
 */
export function safelyRounded(values: ArrayLike<number>, k: number): boolean {
  const s = (values[k] ?? 0) * 255 + 0.5;
  return !(s > 0.5 && s < 255.5 && Math.abs(s - Math.round(s)) <= 1e-9);
}

/**
 * Per texel (i, j) of a power-of-two level: 1 when the texels (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)
 * (repeat) are equal in red, green and blue and each channel is safelyRounded. A bilinear lookup there is
 * that texel: the exact weighted sum differs from it by a few ulps (the four weights sum to 1 up to
 * rounding), far less than the margin, so to8 gives the same byte. Made once per level.
 */
export function uniformBlocks(l: TexLevel): Uint8Array {
  if (l.uniform !== null) return l.uniform;
  const { width: w, height: h, data: d, channels: c } = l;
  const out = new Uint8Array(w * h);
  const same = (a: number, b: number): boolean =>
    d[a] === d[b] && d[a + l.green] === d[b + l.green] && d[a + l.blue] === d[b + l.blue];
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const a = (j * w + i) * c;
      const i1 = (i + 1) & (w - 1);
      const j1 = (j + 1) & (h - 1);
      const uniform =
        same(a, (j * w + i1) * c) &&
        same(a, (j1 * w + i) * c) &&
        same(a, (j1 * w + i1) * c) &&
        safelyRounded(d, a) &&
        safelyRounded(d, a + l.green) &&
        safelyRounded(d, a + l.blue);
      out[j * w + i] = uniform ? 1 : 0;
    }
  }
  l.uniform = out;
  return out;
}

/**
 * The packed colour of a level whose texels are all one colour, every channel safelyRounded (so every block
 * is uniform and each bilinear lookup there gives that byte), else −1. Made once per level (uniformBlocks).
 */
export function oneColour(l: TexLevel): number {
  const u = uniformBlocks(l);
  const d = l.data;
  const c = l.channels;
  for (let t = 0; t < u.length; t++) {
    if (u[t] !== 1) return -1;
    const o = t * c;
    if (d[o] !== d[0] || d[o + l.green] !== d[l.green] || d[o + l.blue] !== d[l.blue]) return -1;
  }
  return pack8(to8(d[0] ?? 0), to8(d[l.green] ?? 0), to8(d[l.blue] ?? 0)) >>> 0;
}

/** The largest level (in texels) that gets a block table: 256 × 256, 6.3 MB of doubles. */
export const BLOCK_TABLE_TEXELS = 256 * 256;

/**
 * Per texel (i, j) of a power-of-two level of at most BLOCK_TABLE_TEXELS texels, its 2×2 block's bilinear sum
 * (repeat) as a polynomial in the fractions fx, fy, for red, green and blue, each scaled to bytes:
 *   255 · Σ w·t + ½ = c0 + fx·cx + fy·cy + fx·fy·cxy,
 *   c0 = 255·t00 + ½, cx = 255·(t10 − t00), cy = 255·(t01 − t00), cxy = 255·((t11 − t01) − (t10 − t00)),
 * twelve doubles from (j·width + i)·12. The byte of the sum is then the polynomial's integer part (clamped
 * to 0…255). Null for a level that is larger or not a power of two. Made once per level.
 */
export function blockTable(l: TexLevel): Float64Array | null {
  if (l.blocks !== null) return l.blocks;
  const { width: w, height: h, data: d, channels: c } = l;
  if (l.wmask < 0 || l.hmask < 0 || w * h > BLOCK_TABLE_TEXELS) return null;
  const out = new Float64Array(w * h * 12);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const a = (j * w + i) * c;
      const b = (j * w + ((i + 1) & (w - 1))) * c;
      const j1 = ((j + 1) & (h - 1)) * w;
      const e = (j1 + i) * c;
      const f = (j1 + ((i + 1) & (w - 1))) * c;
      for (let k = 0; k < 3; k++) {
        const ch = k === 0 ? 0 : k === 1 ? l.green : l.blue;
        const t00 = d[a + ch] as number;
        const t10 = d[b + ch] as number;
        const t01 = d[e + ch] as number;
        const t11 = d[f + ch] as number;
        const o = (j * w + i) * 12 + 4 * k;
        out[o] = t00 * 255 + 0.5;
        out[o + 1] = (t10 - t00) * 255;
        out[o + 2] = (t01 - t00) * 255;
        out[o + 3] = (t11 - t01 - (t10 - t00)) * 255;
      }
    }
  }
  l.blocks = out;
  return out;
}
