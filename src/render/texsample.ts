// Texture sampling for the renderers: nearest and bilinear lookups written into a caller's array (no
// allocation per pixel), and a texture drawn enlarged into a framebuffer. Tested equal to core's samplers.
import { wrapIndex, type Texture, type Wrap } from '../core';
import { packColor, type Framebuffer } from './framebuffer';

export type Filter = 'nearest' | 'bilinear';

/** Nearest lookup into `out` (its first `tex.channels` entries); `out` is returned. */
export function sampleNearestInto(
  out: Float64Array,
  tex: Texture,
  u: number,
  v: number,
  wrap: Wrap,
): Float64Array {
  const i = wrapIndex(Math.floor(u * tex.width), tex.width, wrap);
  const j = wrapIndex(Math.floor(v * tex.height), tex.height, wrap);
  const c = tex.channels;
  const base = (j * tex.width + i) * c;
  for (let k = 0; k < c; k++) out[k] = tex.data[base + k] ?? 0;
  return out;
}

/** Bilinear lookup into `out`: the four texel centres around (u·W − ½, v·H − ½) weighted by the fractions. */
export function sampleBilinearInto(
  out: Float64Array,
  tex: Texture,
  u: number,
  v: number,
  wrap: Wrap,
): Float64Array {
  const w = tex.width;
  const hgt = tex.height;
  const c = tex.channels;
  const x = u * w - 0.5;
  const y = v * hgt - 0.5;
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = x - x0;
  const fy = y - y0;
  const i0 = wrapIndex(x0, w, wrap);
  const i1 = wrapIndex(x0 + 1, w, wrap);
  const j0 = wrapIndex(y0, hgt, wrap);
  const j1 = wrapIndex(y0 + 1, hgt, wrap);
  const a = (j0 * w + i0) * c;
  const b = (j0 * w + i1) * c;
  const d = (j1 * w + i0) * c;
  const e = (j1 * w + i1) * c;
  const w00 = (1 - fx) * (1 - fy);
  const w10 = fx * (1 - fy);
  const w01 = (1 - fx) * fy;
  const w11 = fx * fy;
  const t = tex.data;
  for (let k = 0; k < c; k++) {
    out[k] = w00 * (t[a + k] ?? 0) + w10 * (t[b + k] ?? 0) + w01 * (t[d + k] ?? 0) + w11 * (t[e + k] ?? 0);
  }
  return out;
}

const sample = new Float64Array(4);

/**
 * Draws the texture over the window [u0, u1] × [v0, v1] into the whole framebuffer, v up (row 0 of the
 * framebuffer is v1), sampling each pixel's centre with `filter`. One and three channels are grey and RGB.
 */
export function drawTexture(
  fb: Framebuffer,
  tex: Texture,
  win: { u0: number; u1: number; v0: number; v1: number },
  filter: Filter,
  wrap: Wrap,
): void {
  const du = (win.u1 - win.u0) / fb.width;
  const dv = (win.v1 - win.v0) / fb.height;
  const grey = tex.channels < 3;
  for (let row = 0; row < fb.height; row++) {
    const v = win.v1 - (row + 0.5) * dv;
    for (let col = 0; col < fb.width; col++) {
      const u = win.u0 + (col + 0.5) * du;
      if (filter === 'nearest') sampleNearestInto(sample, tex, u, v, wrap);
      else sampleBilinearInto(sample, tex, u, v, wrap);
      const r = sample[0] ?? 0;
      fb.color[row * fb.width + col] = grey
        ? packColor(r, r, r)
        : packColor(r, sample[1] ?? 0, sample[2] ?? 0);
    }
  }
}
