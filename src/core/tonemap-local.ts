// Local tone mapping: the separable Gaussian, the bilateral filter (brute force and Durand and Dorsey's fast
// piecewise-linear form), Reinhard's dodging and burning, the base/detail operator and a local-contrast measure.
import { requireFinite } from './errors';
import type { Encoding } from './tonemap';
import { encodeDisplay } from './tonemap';

function checkImage(src: Float32Array, w: number, h: number): void {
  if (!Number.isInteger(w) || !Number.isInteger(h) || w < 1 || h < 1) {
    throw new RangeError(`image size must be positive integers, got ${w} × ${h}`);
  }
  if (src.length !== w * h)
    throw new RangeError(`the image must hold w·h = ${w * h} values, got ${src.length}`);
}

/** The normalised Gaussian taps exp(−i²/(2σ²)) for i = −r … r, r = ⌈3σ⌉ (σ = 0: the single tap 1). */
export function gaussianKernel(sigma: number): Float32Array {
  requireFinite('sigma', sigma);
  if (sigma < 0 || sigma > 200) throw new RangeError(`sigma must lie in 0 … 200, got ${sigma}`);
  const r = Math.ceil(3 * sigma);
  const k = new Float32Array(2 * r + 1);
  if (r === 0) {
    k[0] = 1;
    return k;
  }
  let sum = 0;
  for (let i = -r; i <= r; i++) sum += k[i + r] = Math.exp(-(i * i) / (2 * sigma * sigma));
  for (let i = 0; i < k.length; i++) k[i] = k[i]! / sum;
  return k;
}

/** One pass of a 1D kernel along rows (`rows`) or columns, the edge pixel repeated outside the image. */
function convolvePass(
  out: Float32Array,
  src: Float32Array,
  w: number,
  h: number,
  k: Float32Array,
  rows: boolean,
): void {
  if (rows) convolveRows(out, src, w, h, k);
  else convolveCols(out, src, w, h, k);
}

function convolveRows(out: Float32Array, src: Float32Array, w: number, h: number, k: Float32Array): void {
  const r = (k.length - 1) >> 1;
  for (let y = 0; y < h; y++) {
    const row = y * w;
    for (let x = 0; x < w; x++) {
      let s = 0;
      if (x >= r && x + r < w) {
        // Inside: no edge test per tap.
        const b = row + x - r;
        for (let i = 0; i < k.length; i++) s += k[i]! * src[b + i]!;
      } else {
        for (let i = -r; i <= r; i++) {
          const xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
          s += k[i + r]! * src[row + xx]!;
        }
      }
      out[row + x] = s;
    }
  }
}

function convolveCols(out: Float32Array, src: Float32Array, w: number, h: number, k: Float32Array): void {
  const r = (k.length - 1) >> 1;
  // Row by row (the inner loop runs along x, so the memory is read in order).
  for (let y = 0; y < h; y++) {
    const row = y * w;
    for (let x = 0; x < w; x++) out[row + x] = 0;
    for (let i = -r; i <= r; i++) {
      const yy = y + i < 0 ? 0 : y + i >= h ? h - 1 : y + i;
      const wt = k[i + r]!;
      const from = yy * w;
      for (let x = 0; x < w; x++) out[row + x] = out[row + x]! + wt * src[from + x]!;
    }
  }
}

/** Gaussian blur of one channel (separable: rows, then columns); `out` may be `src`. */
export function gaussianBlur(
  out: Float32Array,
  src: Float32Array,
  w: number,
  h: number,
  sigma: number,
): Float32Array {
  checkImage(src, w, h);
  if (out.length !== src.length) throw new RangeError('out must be as long as src');
  const k = gaussianKernel(sigma);
  const tmp = new Float32Array(src.length);
  convolvePass(tmp, src, w, h, k, true);
  convolvePass(out, tmp, w, h, k, false);
  return out;
}

/**
 * The bilateral filter by its definition: each pixel the mean of its (2r+1)² window (r = ⌈3σs⌉, edges repeated)
 * weighted by exp(−d²/(2σs²)) in space and exp(−ΔI²/(2σr²)) in value. O(pixels · r²): the reference.
 */
export function bilateralBrute(
  out: Float32Array,
  src: Float32Array,
  w: number,
  h: number,
  sigmaS: number,
  sigmaR: number,
): Float32Array {
  checkImage(src, w, h);
  checkSigmas(sigmaS, sigmaR);
  const r = Math.ceil(3 * sigmaS);
  const ks = gaussianKernel(sigmaS);
  const inv2r = 1 / (2 * sigmaR * sigmaR);
  const res = out === src ? new Float32Array(src.length) : out;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const c = src[y * w + x]!;
      let s = 0;
      let wsum = 0;
      for (let j = -r; j <= r; j++) {
        const yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
        const wy = ks[j + r]!;
        for (let i = -r; i <= r; i++) {
          const xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
          const v = src[yy * w + xx]!;
          const d = v - c;
          const wt = wy * ks[i + r]! * Math.exp(-d * d * inv2r);
          s += wt * v;
          wsum += wt;
        }
      }
      res[y * w + x] = s / wsum;
    }
  }
  if (res !== out) out.set(res);
  return out;
}

function checkSigmas(sigmaS: number, sigmaR: number): void {
  requireFinite('sigmaS', sigmaS);
  requireFinite('sigmaR', sigmaR);
  if (sigmaS <= 0 || sigmaS > 64) throw new RangeError(`sigmaS must lie in (0, 64], got ${sigmaS}`);
  if (sigmaR <= 0) throw new RangeError(`sigmaR must be positive, got ${sigmaR}`);
}

/**
 * Durand and Dorsey's fast bilateral filter (2002, "piecewise-linear"): for value levels i_j spaced at most σr
 * apart, J_j = G_s ⊗ (g_r(I − i_j)·I) / G_s ⊗ g_r(I − i_j) with the separable Gaussian G_s; each pixel then
 * interpolates linearly between the two levels around its value. Exact where I(x) is a level.
 */
export function bilateralFast(
  out: Float32Array,
  src: Float32Array,
  w: number,
  h: number,
  sigmaS: number,
  sigmaR: number,
): Float32Array {
  checkImage(src, w, h);
  checkSigmas(sigmaS, sigmaR);
  const n = src.length;
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < n; i++) {
    const v = src[i]!;
    if (!Number.isFinite(v)) throw new RangeError(`pixel ${i} is ${v}: the filter needs finite values`);
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  const levels = Math.max(2, Math.ceil((hi - lo) / sigmaR) + 1);
  if (levels > 256)
    throw new RangeError(`the value range needs ${levels} levels (at most 256): raise sigmaR`);
  const step = hi > lo ? (hi - lo) / (levels - 1) : 1;
  const k = gaussianKernel(sigmaS);
  const G = new Float32Array(n);
  const H = new Float32Array(n);
  const tmp = new Float32Array(n);
  const prev = new Float32Array(n);
  const res = out === src ? new Float32Array(n) : out;
  const inv2r = 1 / (2 * sigmaR * sigmaR);
  for (let j = 0; j < levels; j++) {
    const level = lo + j * step;
    for (let i = 0; i < n; i++) {
      const d = src[i]! - level;
      const g = Math.exp(-d * d * inv2r);
      G[i] = g;
      H[i] = g * src[i]!;
    }
    convolvePass(tmp, G, w, h, k, true);
    convolvePass(G, tmp, w, h, k, false);
    convolvePass(tmp, H, w, h, k, true);
    convolvePass(H, tmp, w, h, k, false);
    // J_j = H / G; pixels whose value lies in [level − step, level] blend J_{j−1} (in prev) and J_j.
    for (let i = 0; i < n; i++) {
      const J = G[i]! > 1e-30 ? H[i]! / G[i]! : src[i]!;
      const t = (src[i]! - lo) / step - (j - 1);
      if (j === 0) {
        if (src[i]! <= lo) res[i] = J;
      } else if (t > 0 && (t <= 1 || j === levels - 1)) res[i] = prev[i]! * (1 - t) + J * t;
      prev[i] = J;
    }
  }
  if (hi === lo) res.fill(lo);
  if (res !== out) out.set(res);
  return out;
}

/** log10(δ + L) per pixel of a linear RGB image (δ keeps black pixels finite). */
export function logLuminance(rgb: Float32Array, delta = 1e-4): Float32Array {
  const n = rgb.length / 3;
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const L = 0.2126 * rgb[3 * i]! + 0.7152 * rgb[3 * i + 1]! + 0.0722 * rgb[3 * i + 2]!;
    if (!(L >= 0) || !Number.isFinite(L)) throw new RangeError(`pixel ${i} has luminance ${L}`);
    out[i] = Math.log10(delta + L);
  }
  return out;
}

type BaseFilter = 'bilateral' | 'bilateralBrute' | 'gaussian';

export interface BaseDetail {
  /** log10 L, its base layer (filtered) and detail layer (log L − base), and the display luminance. */
  logL: Float32Array;
  base: Float32Array;
  detail: Float32Array;
  /** The base's compression factor c = log10(contrast) / (max base − min base). */
  factor: number;
  baseMin: number;
  baseMax: number;
  Ld: Float32Array;
}

/**
 * Durand and Dorsey's operator: log L split into a base (bilateral or, to show the halos, Gaussian) and a
 * detail layer; the base's range compressed to log10(contrast), the detail kept: log10 Ld = c·(B − max B) + D.
 */
export function baseDetail(
  rgb: Float32Array,
  w: number,
  h: number,
  o: { sigmaS: number; sigmaR: number; contrast: number; filter: BaseFilter },
): BaseDetail {
  requireFinite('contrast', o.contrast);
  if (o.contrast <= 1) throw new RangeError(`contrast must be above 1, got ${o.contrast}`);
  const logL = logLuminance(rgb);
  checkImage(logL, w, h);
  const base = new Float32Array(logL.length);
  if (o.filter === 'gaussian') gaussianBlur(base, logL, w, h, o.sigmaS);
  else if (o.filter === 'bilateralBrute') bilateralBrute(base, logL, w, h, o.sigmaS, o.sigmaR);
  else bilateralFast(base, logL, w, h, o.sigmaS, o.sigmaR);
  let bmin = Infinity;
  let bmax = -Infinity;
  for (let i = 0; i < base.length; i++) {
    if (base[i]! < bmin) bmin = base[i]!;
    if (base[i]! > bmax) bmax = base[i]!;
  }
  const factor = bmax > bmin ? Math.min(1, Math.log10(o.contrast) / (bmax - bmin)) : 1;
  const detail = new Float32Array(logL.length);
  const Ld = new Float32Array(logL.length);
  for (let i = 0; i < logL.length; i++) {
    detail[i] = logL[i]! - base[i]!;
    Ld[i] = Math.pow(10, factor * (base[i]! - bmax) + detail[i]!);
  }
  return { logL, base, detail, factor, baseMin: bmin, baseMax: bmax, Ld };
}

export interface DodgeBurn {
  /** The chosen scale's index per pixel (0 … scales − 1) and the display luminance Lm / (1 + V1(s_m)). */
  scale: Uint8Array;
  Ld: Float32Array;
  /** The scales s_i = 1.6^i in pixels. */
  scales: number[];
}

/**
 * Reinhard et al.'s dodging and burning (2002): Lm = a·L / L̄; V1(s) the Gaussian of Lm with σ = α1·s/√2
 * (α1 = 0.35) at s_i = 1.6^i, V2(s) = V1(1.6·s); V = (V1 − V2) / (2^φ·a/s² + V1); per pixel the largest s_m with
 * |V| < ε at every scale up to it; Ld = Lm / (1 + V1(s_m)).
 */
export function dodgeBurn(
  rgb: Float32Array,
  w: number,
  h: number,
  o: { key: number; logAverage: number; phi: number; eps: number; scales: number },
): DodgeBurn {
  for (const [name, v] of [
    ['key', o.key],
    ['logAverage', o.logAverage],
    ['eps', o.eps],
  ] as const) {
    requireFinite(name, v);
    if (v <= 0) throw new RangeError(`${name} must be positive, got ${v}`);
  }
  requireFinite('phi', o.phi);
  if (!Number.isInteger(o.scales) || o.scales < 1 || o.scales > 10) {
    throw new RangeError(`scales must be 1 … 10, got ${o.scales}`);
  }
  const n = w * h;
  if (rgb.length !== 3 * n) throw new RangeError(`rgb must hold 3·w·h = ${3 * n} floats, got ${rgb.length}`);
  const Lm = new Float32Array(n);
  const ratio = o.key / o.logAverage;
  for (let i = 0; i < n; i++) {
    Lm[i] = ratio * (0.2126 * rgb[3 * i]! + 0.7152 * rgb[3 * i + 1]! + 0.0722 * rgb[3 * i + 2]!);
  }
  const scales: number[] = [];
  for (let i = 0; i < o.scales; i++) scales.push(Math.pow(1.6, i));
  const alpha1 = 0.35;
  const V1: Float32Array[] = [];
  for (let i = 0; i <= o.scales; i++) {
    V1.push(gaussianBlur(new Float32Array(n), Lm, w, h, (alpha1 * Math.pow(1.6, i)) / Math.SQRT2));
  }
  const scale = new Uint8Array(n);
  const Ld = new Float32Array(n);
  const num = Math.pow(2, o.phi) * o.key;
  for (let p = 0; p < n; p++) {
    let m = 0;
    for (let i = 0; i < o.scales; i++) {
      const s = scales[i]!;
      const v1 = V1[i]![p]!;
      const V = (v1 - V1[i + 1]![p]!) / (num / (s * s) + v1);
      if (Math.abs(V) >= o.eps) break;
      m = i;
    }
    scale[p] = m;
    Ld[p] = Lm[p]! / (1 + V1[m]![p]!);
  }
  return { scale, Ld, scales };
}

/**
 * Mean absolute difference of log10(δ + L) to its (2r+1)² box mean (edges repeated): how much contrast between a
 * pixel and its neighbourhood an image has. `logL` as logLuminance gives it.
 */
export function localContrast(logL: Float32Array, w: number, h: number, r: number): number {
  checkImage(logL, w, h);
  if (!Number.isInteger(r) || r < 1 || r > 32) throw new RangeError(`r must be 1 … 32, got ${r}`);
  let total = 0;
  const inv = 1 / ((2 * r + 1) * (2 * r + 1));
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      let s = 0;
      for (let j = -r; j <= r; j++) {
        const yy = y + j < 0 ? 0 : y + j >= h ? h - 1 : y + j;
        for (let i = -r; i <= r; i++) {
          const xx = x + i < 0 ? 0 : x + i >= w ? w - 1 : x + i;
          s += logL[yy * w + xx]!;
        }
      }
      total += Math.abs(logL[y * w + x]! - s * inv);
    }
  }
  return total / (w * h);
}

/**
 * A display luminance per pixel applied to a linear RGB image: each channel scaled by Ld / L, clipped at 1,
 * encoded (sRGB or γ) into RGBA bytes; also returns the linear display luminance of what was written.
 */
export function applyLuminance(
  out: Uint8ClampedArray,
  rgb: Float32Array,
  Ld: Float32Array,
  enc: { encoding: Encoding; gamma: number },
  shown?: Float32Array,
): void {
  const n = Ld.length;
  if (rgb.length !== 3 * n || out.length < 4 * n) throw new RangeError('rgb, Ld and out sizes do not match');
  for (let i = 0; i < n; i++) {
    const r = rgb[3 * i]!;
    const g = rgb[3 * i + 1]!;
    const b = rgb[3 * i + 2]!;
    const L = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const s = L > 0 ? Ld[i]! / L : 0;
    const cr = Math.min(1, r * s);
    const cg = Math.min(1, g * s);
    const cb = Math.min(1, b * s);
    out[4 * i] = Math.round(255 * encodeDisplay(cr, enc));
    out[4 * i + 1] = Math.round(255 * encodeDisplay(cg, enc));
    out[4 * i + 2] = Math.round(255 * encodeDisplay(cb, enc));
    out[4 * i + 3] = 255;
    if (shown !== undefined) shown[i] = 0.2126 * cr + 0.7152 * cg + 0.0722 * cb;
  }
}
