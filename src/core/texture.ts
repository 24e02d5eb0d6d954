// Texture maths: perspective-correct interpolation, nearest and bilinear sampling, box-filtered mip chains, trilinear sampling.
import { requireFinite, requireInt } from './errors';

type Triple = [number, number, number];

/** The lecture's four steps of perspective-correct interpolation, for the widget to show. */
export interface PerspectiveSteps {
  /** Step 1: each vertex's attributes divided by its z, followed by 1/z: A' = (a/z, 1/z). */
  homogenised: [number[], number[], number[]];
  /** Step 3: the barycentric sum of the homogenised vertices (the last entry is the interpolated 1/z). */
  sum: number[];
  /** Step 4: the attributes of the sum divided by its last entry. */
  result: number[];
}

function readTriple(name: string, t: readonly number[]): Triple {
  if (t.length !== 3) throw new RangeError(`${name} must hold exactly 3 numbers`);
  return [
    requireFinite(`${name}[0]`, t[0] ?? NaN),
    requireFinite(`${name}[1]`, t[1] ?? NaN),
    requireFinite(`${name}[2]`, t[2] ?? NaN),
  ];
}

function readAttrs(attrs: readonly (readonly number[])[]): number[][] {
  if (attrs.length !== 3) throw new RangeError('attrs must hold one attribute list per vertex (3)');
  const len = attrs[0]?.length ?? 0;
  return attrs.map((a, i) => {
    if (a.length !== len)
      throw new RangeError(`attrs[${i}] has ${a.length} entries, attrs[0] has ${len}: they must match`);
    return a.map((x, k) => requireFinite(`attrs[${i}][${k}]`, x));
  });
}

/**
 * Perspective-correct interpolation, step by step: divide each vertex's attributes by its z and append 1/z,
 * interpolate these with the barycentric weights (linear in screen space), divide by the interpolated 1/z.
 * z is the depth of each vertex (its distance in front of the camera), non-zero; an interpolated 1/z of 0
 * throws a RangeError.
 */
export function perspectiveCorrectSteps(
  bary: [number, number, number],
  attrs: [number[], number[], number[]],
  z: [number, number, number],
): PerspectiveSteps {
  const w = readTriple('bary', bary);
  const zs = readTriple('z', z);
  const as = readAttrs(attrs);
  zs.forEach((zi, i) => {
    if (zi === 0) throw new RangeError(`z[${i}] must be non-zero (it divides the attributes)`);
  });
  const homogenised = as.map((a, i) => {
    const zi = zs[i] ?? 1;
    return [...a.map((x) => x / zi), 1 / zi];
  }) as [number[], number[], number[]];
  const len = (homogenised[0] ?? []).length;
  const sum: number[] = [];
  for (let k = 0; k < len; k++) {
    sum.push(
      w[0] * (homogenised[0][k] ?? 0) + w[1] * (homogenised[1][k] ?? 0) + w[2] * (homogenised[2][k] ?? 0),
    );
  }
  const invZ = sum[len - 1] ?? 0;
  if (invZ === 0)
    throw new RangeError('the interpolated 1/z is 0: the weights put the point at infinite depth');
  return { homogenised, sum, result: sum.slice(0, len - 1).map((x) => x / invZ) };
}

/** The contract's perspective-correct interpolation; the lecture's example gives (0.25, 0.25). */
export function perspectiveCorrect(
  bary: [number, number, number],
  attrs: [number[], number[], number[]],
  z: [number, number, number],
): number[] {
  return perspectiveCorrectSteps(bary, attrs, z).result;
}

/** Plain (affine, screen-space) interpolation with the same weights: what goes wrong without the z division. */
export function affineInterpolate(
  bary: [number, number, number],
  attrs: [number[], number[], number[]],
): number[] {
  const w = readTriple('bary', bary);
  const as = readAttrs(attrs);
  const len = as[0]?.length ?? 0;
  const out: number[] = [];
  for (let k = 0; k < len; k++)
    out.push(w[0] * (as[0]?.[k] ?? 0) + w[1] * (as[1]?.[k] ?? 0) + w[2] * (as[2]?.[k] ?? 0));
  return out;
}

// ---------------------------------------------------------------------------------------------------------
// Textures on plain arrays

/**
 * A small float texture: texel (i, j) (column i, row j) has its `channels` values at
 * data[(j * width + i) * channels + k]. Texel (i, j) covers u in [i/width, (i+1)/width] and v in
 * [j/height, (j+1)/height], its centre at ((i + 0.5)/width, (j + 0.5)/height); row 0 is at v = 0 (OpenGL's order).
 */
export interface Texture {
  readonly width: number;
  readonly height: number;
  readonly channels: number;
  readonly data: Float32Array;
}

/**
 * How coordinates outside [0, 1] find a texel: clamp to the edge, repeat the texture, or mirror it every other
 * repetition (OpenGL's MIRRORED_REPEAT: texel indices …, 1, 0 | 0, 1, …, n−1 | n−1, …).
 */
export type Wrap = 'clamp' | 'repeat' | 'mirror';

export const WRAPS: readonly Wrap[] = ['clamp', 'repeat', 'mirror'];

function positiveInt(name: string, v: number): number {
  requireInt(name, v);
  if (v <= 0) throw new RangeError(`${name} must be a positive integer, got ${v}`);
  return v;
}

/** Makes a texture, checking the sizes; `data` defaults to zeros and must hold width*height*channels finite values. */
export function createTexture(
  width: number,
  height: number,
  channels: number,
  data?: ArrayLike<number>,
): Texture {
  positiveInt('width', width);
  positiveInt('height', height);
  positiveInt('channels', channels);
  const n = width * height * channels;
  const out = new Float32Array(n);
  if (data !== undefined) {
    if (data.length !== n)
      throw new RangeError(`data must hold width*height*channels = ${n} values, got ${data.length}`);
    for (let i = 0; i < n; i++) out[i] = requireFinite(`data[${i}]`, data[i] ?? NaN);
  }
  return { width, height, channels, data: out };
}

/** The texel index that index `i` (any integer) reads under `wrap`. */
export function wrapIndex(i: number, size: number, wrap: Wrap): number {
  if (wrap === 'repeat') return ((i % size) + size) % size;
  if (wrap === 'mirror') {
    const m = ((i % (2 * size)) + 2 * size) % (2 * size);
    return m < size ? m : 2 * size - 1 - m;
  }
  return i < 0 ? 0 : i >= size ? size - 1 : i;
}

function checkWrap(wrap: Wrap): void {
  if (wrap !== 'clamp' && wrap !== 'repeat' && wrap !== 'mirror')
    throw new RangeError(`wrap must be 'clamp', 'repeat' or 'mirror', got ${String(wrap)}`);
}

/** The values of texel (i, j) after wrapping the indices. */
export function texel(tex: Texture, i: number, j: number, wrap: Wrap = 'clamp'): number[] {
  requireInt('i', i);
  requireInt('j', j);
  checkWrap(wrap);
  const ii = wrapIndex(i, tex.width, wrap);
  const jj = wrapIndex(j, tex.height, wrap);
  const base = (jj * tex.width + ii) * tex.channels;
  return Array.from(tex.data.subarray(base, base + tex.channels));
}

/** Nearest-neighbour sampling: the texel whose cell contains (u, v). */
export function sampleNearest(tex: Texture, u: number, v: number, wrap: Wrap = 'clamp'): number[] {
  requireFinite('u', u);
  requireFinite('v', v);
  return texel(tex, Math.floor(u * tex.width), Math.floor(v * tex.height), wrap);
}

/** The four texels and weights of a bilinear lookup, for the widget to show. */
export interface BilinearWeights {
  /** Column and row of the lower-left texel of the 2x2 block (before wrapping). */
  i0: number;
  j0: number;
  /** Fractions towards the next column and row, in [0, 1). */
  fx: number;
  fy: number;
  /** [texel, weight] for (i0, j0), (i0+1, j0), (i0, j0+1), (i0+1, j0+1); the weights sum to 1. */
  taps: Array<{ i: number; j: number; weight: number }>;
}

/** Where a bilinear lookup at (u, v) reads: the 2x2 texel centres around the point and their weights. */
export function bilinearWeights(width: number, height: number, u: number, v: number): BilinearWeights {
  positiveInt('width', width);
  positiveInt('height', height);
  requireFinite('u', u);
  requireFinite('v', v);
  // Texel centres sit at half-integers in texel units: shifting by 0.5 puts them on the integers.
  const x = u * width - 0.5;
  const y = v * height - 0.5;
  const i0 = Math.floor(x);
  const j0 = Math.floor(y);
  const fx = x - i0;
  const fy = y - j0;
  return {
    i0,
    j0,
    fx,
    fy,
    taps: [
      { i: i0, j: j0, weight: (1 - fx) * (1 - fy) },
      { i: i0 + 1, j: j0, weight: fx * (1 - fy) },
      { i: i0, j: j0 + 1, weight: (1 - fx) * fy },
      { i: i0 + 1, j: j0 + 1, weight: fx * fy },
    ],
  };
}

/** Bilinear sampling: the weighted mean of the four texel centres around (u, v). */
export function sampleBilinear(tex: Texture, u: number, v: number, wrap: Wrap = 'clamp'): number[] {
  checkWrap(wrap);
  const out = new Array<number>(tex.channels).fill(0);
  for (const tap of bilinearWeights(tex.width, tex.height, u, v).taps) {
    const t = texel(tex, tap.i, tap.j, wrap);
    for (let k = 0; k < tex.channels; k++) out[k] = (out[k] ?? 0) + tap.weight * (t[k] ?? 0);
  }
  return out;
}

function isPowerOfTwo(n: number): boolean {
  return n > 0 && (n & (n - 1)) === 0;
}

/**
 * The mip chain by box filtering: level 0 is the texture, each next level averages 2x2 blocks (the lecture's
 * p0 = 1/4 Σ p_i) down to 1x1. Once one side is 1 the other keeps halving, averaging pairs.
 * Width and height must be powers of two, so every block is whole.
 */
export function buildMipChain(tex: Texture): Texture[] {
  if (!isPowerOfTwo(tex.width) || !isPowerOfTwo(tex.height)) {
    throw new RangeError(`mip-mapping needs power-of-two sizes, got ${tex.width} x ${tex.height}`);
  }
  const chain: Texture[] = [tex];
  let cur = tex;
  while (cur.width > 1 || cur.height > 1) {
    const w = Math.max(1, cur.width >> 1);
    const h = Math.max(1, cur.height >> 1);
    const sx = cur.width / w;
    const sy = cur.height / h;
    const data = new Float32Array(w * h * cur.channels);
    for (let j = 0; j < h; j++) {
      for (let i = 0; i < w; i++) {
        for (let k = 0; k < cur.channels; k++) {
          let s = 0;
          for (let dj = 0; dj < sy; dj++) {
            for (let di = 0; di < sx; di++)
              s += cur.data[((j * sy + dj) * cur.width + i * sx + di) * cur.channels + k] ?? 0;
          }
          data[(j * w + i) * cur.channels + k] = s / (sx * sy);
        }
      }
    }
    cur = { width: w, height: h, channels: cur.channels, data };
    chain.push(cur);
  }
  return chain;
}

/**
 * The level of detail from the screen-space derivatives of (u, v): log2 of the longer side of the pixel
 * footprint measured in level-0 texels (OpenGL's ρ). 0 means one texel per pixel; it may be negative (magnified).
 */
export function mipLevel(
  dudx: number,
  dvdx: number,
  dudy: number,
  dvdy: number,
  width: number,
  height: number,
): number {
  for (const [name, v] of [
    ['dudx', dudx],
    ['dvdx', dvdx],
    ['dudy', dudy],
    ['dvdy', dvdy],
  ] as const)
    requireFinite(name, v);
  positiveInt('width', width);
  positiveInt('height', height);
  // sqrt of the sum of squares rather than Math.hypot: the textured pipeline computes λ per 2×2 quad the
  // same way (hypot is not inlined by V8 and boxes its arguments), so both agree to the last bit.
  const ax = dudx * width;
  const ay = dvdx * height;
  const bx = dudy * width;
  const by = dvdy * height;
  const rho = Math.max(Math.sqrt(ax * ax + ay * ay), Math.sqrt(bx * bx + by * by));
  return rho > 0 ? Math.log2(rho) : -Infinity;
}

/**
 * Trilinear sampling: bilinear in the two levels around `lod`, then linear between them. lod is clamped to
 * [0, number of levels - 1] (below 0 the texture is magnified and level 0 is used).
 */
export function sampleTrilinear(
  chain: readonly Texture[],
  u: number,
  v: number,
  lod: number,
  wrap: Wrap = 'clamp',
): number[] {
  if (chain.length === 0) throw new RangeError('the mip chain must hold at least one level');
  if (Number.isNaN(lod)) throw new RangeError('lod must be a number, got NaN');
  const l = Math.max(0, Math.min(chain.length - 1, lod));
  const l0 = Math.floor(l);
  const f = l - l0;
  const t0 = chain[l0];
  if (t0 === undefined) throw new RangeError(`mip level ${l0} is missing`);
  const a = sampleBilinear(t0, u, v, wrap);
  const t1 = chain[l0 + 1];
  if (f === 0 || t1 === undefined) return a;
  const b = sampleBilinear(t1, u, v, wrap);
  return a.map((x, k) => x + f * ((b[k] ?? 0) - x));
}

/**
 * The texture resampled to w × h by the box filter: each new texel is the mean of the old texels whose centres
 * fall in its cell (the area average when shrinking); a cell that holds no old centre (when enlarging) takes
 * the old texel under its own centre.
 */
export function resampleTexture(tex: Texture, w: number, h: number): Texture {
  positiveInt('w', w);
  positiveInt('h', h);
  const c = tex.channels;
  const sum = new Float64Array(w * h * c);
  const count = new Uint32Array(w * h);
  for (let j = 0; j < tex.height; j++) {
    const tj = Math.floor(((j + 0.5) * h) / tex.height);
    for (let i = 0; i < tex.width; i++) {
      const ti = Math.floor(((i + 0.5) * w) / tex.width);
      const t = tj * w + ti;
      count[t] = (count[t] ?? 0) + 1;
      for (let k = 0; k < c; k++)
        sum[t * c + k] = (sum[t * c + k] ?? 0) + (tex.data[(j * tex.width + i) * c + k] ?? 0);
    }
  }
  const data = new Float32Array(w * h * c);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const t = j * w + i;
      const n = count[t] ?? 0;
      if (n > 0) {
        for (let k = 0; k < c; k++) data[t * c + k] = (sum[t * c + k] ?? 0) / n;
      } else {
        const si = Math.min(tex.width - 1, Math.floor(((i + 0.5) * tex.width) / w));
        const sj = Math.min(tex.height - 1, Math.floor(((j + 0.5) * tex.height) / h));
        for (let k = 0; k < c; k++) data[t * c + k] = tex.data[(sj * tex.width + si) * c + k] ?? 0;
      }
    }
  }
  return { width: w, height: h, channels: c, data };
}
