// Tone mapping: luminance, the log-average, Reinhard's global operator, the sRGB transfer function, and the
// Radiance RGBE (.hdr) file format that HDR images travel in.
import type { RGB } from './colour';
import { requireFinite } from './errors';

/** Relative luminance of a linear colour with the sRGB (Rec. 709) primaries. */
export function luminance(c: RGB): number {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

/** exp(mean of ln(delta + L)) over the pixels of a linear RGB image (3 floats per pixel): Reinhard's key. */
export function logAverageLuminance(rgb: Float32Array, delta = 1e-4): number {
  requireFinite('delta', delta);
  if (delta <= 0) throw new RangeError(`delta must be positive, got ${delta}`);
  if (rgb.length === 0 || rgb.length % 3 !== 0) {
    throw new RangeError(`rgb must hold 3 floats per pixel and at least one pixel, got ${rgb.length} values`);
  }
  let sum = 0;
  for (let i = 0; i < rgb.length; i += 3) {
    const L = 0.2126 * (rgb[i] ?? 0) + 0.7152 * (rgb[i + 1] ?? 0) + 0.0722 * (rgb[i + 2] ?? 0);
    if (!Number.isFinite(L) || L < 0) {
      throw new RangeError(`pixel ${i / 3} has luminance ${L}: radiance must be finite and not negative`);
    }
    sum += Math.log(delta + L);
  }
  return Math.exp(sum / (rgb.length / 3));
}

/**
 * Reinhard et al.'s global operator for one luminance: Lm = key·L / logAverage, then Lm / (1 + Lm); with a
 * white point, Lm·(1 + Lm / white²) / (1 + Lm), which maps L = white·logAverage/key to exactly 1.
 */
export function reinhardGlobal(L: number, key: number, logAverage: number, white?: number): number {
  requireFinite('L', L);
  requireFinite('key', key);
  requireFinite('logAverage', logAverage);
  if (L < 0) throw new RangeError(`L must not be negative, got ${L}`);
  if (key <= 0) throw new RangeError(`key must be positive, got ${key}`);
  if (logAverage <= 0) throw new RangeError(`logAverage must be positive, got ${logAverage}`);
  const Lm = (key * L) / logAverage;
  if (white === undefined) return Lm / (1 + Lm);
  requireFinite('white', white);
  if (white <= 0) throw new RangeError(`white must be positive, got ${white}`);
  return (Lm * (1 + Lm / (white * white))) / (1 + Lm);
}

/** The sRGB transfer function (linear → display value), clamped to [0, 1]. */
export function srgbEncode(x: number): number {
  requireFinite('x', x);
  const c = x <= 0 ? 0 : x >= 1 ? 1 : x;
  return c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
}

/** The inverse of srgbEncode on [0, 1] (display value → linear); inputs are clamped to [0, 1]. */
export function srgbDecode(y: number): number {
  requireFinite('y', y);
  const c = y <= 0 ? 0 : y >= 1 ? 1 : y;
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

/** An HDR image: 3 linear floats per pixel, top row first. */
export interface HdrImage {
  width: number;
  height: number;
  data: Float32Array;
}

const MAX_SIDE = 32768;

/** Reads one header line (bytes up to '\n'); null at the end of the data. */
function readLine(bytes: Uint8Array, at: number): { text: string; next: number } | null {
  let end = at;
  while (end < bytes.length && bytes[end] !== 0x0a) {
    end++;
    if (end - at > 4096) throw new RangeError('header line longer than 4096 bytes: not a Radiance .hdr file');
  }
  if (end >= bytes.length) return null;
  let text = '';
  for (let i = at; i < end; i++) text += String.fromCharCode(bytes[i] ?? 0);
  return { text, next: end + 1 };
}

/** Converts one RGBE pixel to floats as Radiance does: (m + 0.5)·2^(e − 136); e = 0 is black. */
function rgbeToFloat(out: Float32Array, o: number, r: number, g: number, b: number, e: number): void {
  if (e === 0) {
    out[o] = out[o + 1] = out[o + 2] = 0;
    return;
  }
  const f = Math.pow(2, e - 136);
  out[o] = (r + 0.5) * f;
  out[o + 1] = (g + 0.5) * f;
  out[o + 2] = (b + 0.5) * f;
}

/** Decodes one new-style run-length scanline (four channels one after another) into `line` (w·4 bytes). */
function readRleScanline(bytes: Uint8Array, at: number, w: number, line: Uint8Array, y: number): number {
  let p = at + 4;
  for (let ch = 0; ch < 4; ch++) {
    let x = 0;
    while (x < w) {
      if (p >= bytes.length) throw new RangeError(`scanline ${y} ends early: the file is truncated`);
      let count = bytes[p++] ?? 0;
      if (count > 128) {
        count -= 128;
        if (x + count > w) throw new RangeError(`scanline ${y}: a run goes past the width ${w}`);
        if (p >= bytes.length) throw new RangeError(`scanline ${y} ends early: the file is truncated`);
        const v = bytes[p++] ?? 0;
        for (let k = 0; k < count; k++) line[x++ * 4 + ch] = v;
      } else {
        if (count === 0) throw new RangeError(`scanline ${y}: a run of length 0 (corrupt data)`);
        if (x + count > w) throw new RangeError(`scanline ${y}: a run goes past the width ${w}`);
        if (p + count > bytes.length) throw new RangeError(`scanline ${y} ends early: the file is truncated`);
        for (let k = 0; k < count; k++) line[x++ * 4 + ch] = bytes[p++] ?? 0;
      }
    }
  }
  return p;
}

/** Reads a Radiance .hdr file (RGBE, flat or new-style run-length scanlines, "-Y h +X w"). */
export function readRGBE(bytes: Uint8Array): HdrImage {
  let line = readLine(bytes, 0);
  if (line === null || (line.text !== '#?RADIANCE' && line.text !== '#?RGBE')) {
    throw new RangeError('not a Radiance .hdr file: it must start with "#?RADIANCE" or "#?RGBE"');
  }
  let format = '';
  for (;;) {
    line = readLine(bytes, line.next);
    if (line === null) throw new RangeError('the header has no end (a blank line before the resolution)');
    if (line.text === '') break;
    if (line.text.startsWith('FORMAT=')) format = line.text.slice(7).trim();
  }
  if (format !== '32-bit_rle_rgbe') {
    throw new RangeError(
      `unsupported FORMAT ${format === '' ? '(none)' : `"${format}"`}: only 32-bit_rle_rgbe is read`,
    );
  }
  line = readLine(bytes, line.next);
  const res = line === null ? null : /^-Y (\d{1,5}) \+X (\d{1,5})$/.exec(line.text.trim());
  if (line === null || res === null) {
    throw new RangeError('unsupported resolution line: only "-Y height +X width" (top row first) is read');
  }
  const height = Number(res[1]);
  const width = Number(res[2]);
  if (width < 1 || height < 1 || width > MAX_SIDE || height > MAX_SIDE) {
    throw new RangeError(`image size ${width} × ${height} is outside 1 … ${MAX_SIDE}`);
  }
  const data = new Float32Array(width * height * 3);
  const scan = new Uint8Array(width * 4);
  let p = line.next;
  for (let y = 0; y < height; y++) {
    const rle =
      width >= 8 &&
      width < MAX_SIDE &&
      bytes[p] === 2 &&
      bytes[p + 1] === 2 &&
      ((bytes[p + 2] ?? 0) & 0x80) === 0;
    if (rle) {
      const w = ((bytes[p + 2] ?? 0) << 8) | (bytes[p + 3] ?? 0);
      if (w !== width) throw new RangeError(`scanline ${y} says width ${w}, the header ${width}`);
      p = readRleScanline(bytes, p, width, scan, y);
    } else {
      if (p + width * 4 > bytes.length)
        throw new RangeError(`scanline ${y} ends early: the file is truncated`);
      scan.set(bytes.subarray(p, p + width * 4));
      p += width * 4;
    }
    for (let x = 0; x < width; x++) {
      const s = x * 4;
      rgbeToFloat(
        data,
        (y * width + x) * 3,
        scan[s] ?? 0,
        scan[s + 1] ?? 0,
        scan[s + 2] ?? 0,
        scan[s + 3] ?? 0,
      );
    }
  }
  return { width, height, data };
}

/** One float pixel as RGBE bytes (Radiance's setcolr: the largest channel's exponent, 8-bit mantissas). */
function floatToRgbe(out: Uint8Array, o: number, r: number, g: number, b: number): void {
  const d = Math.max(r, g, b);
  if (!(d > 1e-32)) {
    out[o] = out[o + 1] = out[o + 2] = out[o + 3] = 0;
    return;
  }
  // d = m · 2^e with m in [0.5, 1)
  let e = Math.ceil(Math.log2(d));
  if (d / Math.pow(2, e) >= 1) e += 1;
  if (d / Math.pow(2, e) < 0.5) e -= 1;
  const scale = 256 / Math.pow(2, e);
  out[o] = Math.min(255, Math.floor(r * scale));
  out[o + 1] = Math.min(255, Math.floor(g * scale));
  out[o + 2] = Math.min(255, Math.floor(b * scale));
  out[o + 3] = Math.max(0, Math.min(255, e + 128));
}

/** Run-length codes one channel of a scanline (runs of 4 or more identical bytes, literals otherwise). */
function writeChannel(out: number[], scan: Uint8Array, ch: number, w: number): void {
  let x = 0;
  while (x < w) {
    let run = 1;
    while (x + run < w && run < 127 && scan[(x + run) * 4 + ch] === scan[x * 4 + ch]) run++;
    if (run >= 4) {
      out.push(128 + run, scan[x * 4 + ch] ?? 0);
      x += run;
      continue;
    }
    // Literals up to the next run of 4 (or 128 bytes).
    let n = 0;
    while (x + n < w && n < 128) {
      let r = 1;
      while (x + n + r < w && r < 4 && scan[(x + n + r) * 4 + ch] === scan[(x + n) * 4 + ch]) r++;
      if (r >= 4) break;
      n++;
    }
    out.push(n);
    for (let k = 0; k < n; k++) out.push(scan[(x + k) * 4 + ch] ?? 0);
    x += n;
  }
}

/** Writes a Radiance .hdr file that readRGBE reads back (run-length scanlines for widths 8 … 32767). */
export function writeRGBE(image: HdrImage): Uint8Array {
  const { width, height, data } = image;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) {
    throw new RangeError(`image size must be positive integers, got ${String(width)} × ${String(height)}`);
  }
  if (width > MAX_SIDE || height > MAX_SIDE) throw new RangeError(`image sides must be at most ${MAX_SIDE}`);
  if (data.length !== width * height * 3) {
    throw new RangeError(`data must hold width·height·3 = ${width * height * 3} floats, got ${data.length}`);
  }
  const out: number[] = [];
  for (const ch of `#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${height} +X ${width}\n`)
    out.push(ch.charCodeAt(0));
  const scan = new Uint8Array(width * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 3;
      const r = data[i] ?? 0;
      const g = data[i + 1] ?? 0;
      const b = data[i + 2] ?? 0;
      if (!Number.isFinite(r) || !Number.isFinite(g) || !Number.isFinite(b) || r < 0 || g < 0 || b < 0) {
        throw new RangeError(`pixel (${x}, ${y}) is not finite and non-negative`);
      }
      floatToRgbe(scan, x * 4, r, g, b);
    }
    if (width >= 8 && width < MAX_SIDE) {
      out.push(2, 2, width >> 8, width & 255);
      for (let ch = 0; ch < 4; ch++) writeChannel(out, scan, ch, width);
    } else {
      for (let k = 0; k < scan.length; k++) out.push(scan[k] ?? 0);
    }
  }
  return Uint8Array.from(out);
}

// ---------------------------------------------------------------------------------------------------------------
// Global operators: each a scalar curve (for the plots and the probe) and one image loop that uses the same curve.

/** Exposure and clamp: L·k cut at 1 (k = 2^EV, the linear scaling a camera does). */
export function exposureClamp(L: number, k: number): number {
  const x = L * k;
  return x >= 1 ? 1 : x > 0 ? x : 0;
}

/** The plain gamma display encoding x^(1/γ) on [0, 1] (γ = 2.2 is the CRT convention sRGB approximates). */
export function gammaEncode(x: number, gamma: number): number {
  const c = x <= 0 ? 0 : x >= 1 ? 1 : x;
  return Math.pow(c, 1 / gamma);
}

/**
 * Drago et al.'s logarithmic operator (2003) with the display's maximum L_dmax = 100 cd/m²:
 * Ld = log(L + 1) / (log10(Lmax + 1) · log(2 + 8 (L / Lmax)^(log b / log ½))); Lmax maps to 1.
 */
export function dragoLog(L: number, Lmax: number, bias: number): number {
  if (!(L > 0)) return 0;
  const t = Math.pow(L / Lmax, Math.log(bias) / Math.log(0.5));
  const d = Math.log(L + 1) / (Math.log10(Lmax + 1) * Math.log(2 + 8 * t));
  return d >= 1 ? 1 : d;
}

/** Narkowicz's fit of the ACES filmic curve: x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14), clamped to [0, 1]. */
export function acesFilmic(x: number): number {
  if (!(x > 0)) return 0;
  const y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
  return y >= 1 ? 1 : y;
}

export const GLOBAL_OPERATORS = ['clamp', 'drago', 'reinhard', 'reinhardWhite', 'aces'] as const;
export type GlobalOperator = (typeof GLOBAL_OPERATORS)[number];
export const ENCODINGS = ['srgb', 'gamma', 'linear'] as const;
export type Encoding = (typeof ENCODINGS)[number];

/** The settings of a global operator; `k` (= 2^EV) scales the input of every operator but Reinhard's. */
export interface GlobalParams {
  op: GlobalOperator;
  /** Exposure as a factor, k = 2^EV. */
  k: number;
  /** Reinhard's key a (0.18 is "middle grey"). */
  key: number;
  /** The image's log-average luminance (Reinhard) and its largest luminance (Drago). */
  logAverage: number;
  Lmax: number;
  /** Reinhard's extended form: the (scaled) luminance that maps to white. */
  white: number;
  /** Drago's bias b (0.85 in the paper). */
  bias: number;
  encoding: Encoding;
  gamma: number;
}

/** Checks a parameter set once (the image loops trust it). */
function checkGlobalParams(p: GlobalParams): void {
  if (!(GLOBAL_OPERATORS as readonly string[]).includes(p.op))
    throw new RangeError(`unknown operator ${p.op}`);
  if (!(ENCODINGS as readonly string[]).includes(p.encoding))
    throw new RangeError(`unknown encoding ${p.encoding}`);
  for (const [name, v] of [
    ['k', p.k],
    ['key', p.key],
    ['logAverage', p.logAverage],
    ['Lmax', p.Lmax],
    ['white', p.white],
    ['gamma', p.gamma],
  ] as const) {
    requireFinite(name, v);
    if (v <= 0) throw new RangeError(`${name} must be positive, got ${v}`);
  }
  requireFinite('bias', p.bias);
  if (p.bias <= 0 || p.bias >= 1) throw new RangeError(`bias must lie in (0, 1), got ${p.bias}`);
}

/** The operator's curve: world luminance (or one channel) in, linear display value in [0, 1] out. */
export function operatorCurve(L: number, p: GlobalParams): number {
  switch (p.op) {
    case 'clamp':
      return exposureClamp(L, p.k);
    case 'drago':
      return dragoLog(L * p.k, p.Lmax * p.k, p.bias);
    case 'reinhard':
      return reinhardGlobal(L > 0 ? L : 0, p.key, p.logAverage);
    case 'reinhardWhite': {
      const d = reinhardGlobal(L > 0 ? L : 0, p.key, p.logAverage, p.white);
      return d >= 1 ? 1 : d;
    }
    case 'aces':
      return acesFilmic(L * p.k);
  }
}

/** The display encoding of a linear display value (sRGB, x^(1/γ) or none), in [0, 1]. */
export function encodeDisplay(x: number, p: Pick<GlobalParams, 'encoding' | 'gamma'>): number {
  if (p.encoding === 'srgb') return srgbEncode(x);
  if (p.encoding === 'gamma') return gammaEncode(x, p.gamma);
  return x <= 0 ? 0 : x >= 1 ? 1 : x;
}

/** The whole curve the plots draw: operator, then display encoding. */
export function displayCurve(L: number, p: GlobalParams): number {
  return encodeDisplay(operatorCurve(L, p), p);
}

// The encoding as byte tables over linear [0, 1]: 16384 steps, and as many again over [0, 1/256) where sRGB and
// above all x^(1/γ) rise steeply, keep every byte within one of the exact rounding.
const ENC_N = 16384;
const LOW = 256;
const encLut = new Uint8Array(ENC_N + 1);
const encLow = new Uint8Array(ENC_N);
let encKey = '';

function encodingLut(p: Pick<GlobalParams, 'encoding' | 'gamma'>): void {
  const key = `${p.encoding}/${p.gamma}`;
  if (key === encKey) return;
  for (let i = 0; i <= ENC_N; i++) encLut[i] = Math.round(255 * encodeDisplay((i + 0.5) / ENC_N, p));
  for (let i = 0; i < ENC_N; i++) encLow[i] = Math.round(255 * encodeDisplay((i + 0.5) / (ENC_N * LOW), p));
  encLow[0] = Math.round(255 * encodeDisplay(0, p));
  encKey = key;
}

/** One linear display value to its byte through the tables (0 for NaN). */
function encByte(x: number): number {
  if (!(x > 0)) return encLow[0]!;
  if (x < 1 / LOW) return encLow[(x * (ENC_N * LOW)) | 0]!;
  return x >= 1 ? encLut[ENC_N]! : encLut[(x * ENC_N) | 0]!;
}

/** How a curve is applied: to luminance with RGB rescaled (hue kept), or to each channel on its own. */
type ApplyMode = 'luminance' | 'channel';

const OP_CODE: Record<GlobalOperator, number> = {
  clamp: 0,
  drago: 1,
  reinhard: 2,
  reinhardWhite: 3,
  aces: 4,
};
// The operator's numbers for the loop, so that it reads a typed array instead of an object.
const opNum = new Float64Array(8);

/** The operator inline (the image loop's copy of operatorCurve, tested against it). */
function curveFast(code: number, L: number): number {
  if (!(L > 0)) return 0;
  if (code === 2 || code === 3) {
    const Lm = opNum[1]! * L;
    const d = code === 2 ? Lm / (1 + Lm) : (Lm * (1 + Lm * opNum[2]!)) / (1 + Lm);
    return d >= 1 ? 1 : d;
  }
  const x = L * opNum[0]!;
  if (code === 0) return x >= 1 ? 1 : x;
  if (code === 4) {
    const y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    return y >= 1 ? 1 : y;
  }
  const t = Math.pow(x / opNum[3]!, opNum[4]!);
  const d = Math.log(x + 1) / (opNum[5]! * Math.log(2 + 8 * t));
  return d >= 1 ? 1 : d;
}

function mapLuminance(out: Uint8ClampedArray, rgb: Float32Array, n: number, code: number): void {
  for (let i = 0, o = 0; i < n; i++, o += 4) {
    const r = rgb[3 * i]!;
    const g = rgb[3 * i + 1]!;
    const b = rgb[3 * i + 2]!;
    const L = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const s = L > 0 ? curveFast(code, L) / L : 0;
    out[o] = encByte(r * s);
    out[o + 1] = encByte(g * s);
    out[o + 2] = encByte(b * s);
    out[o + 3] = 255;
  }
}

function mapChannels(out: Uint8ClampedArray, rgb: Float32Array, n: number, code: number): void {
  for (let i = 0, o = 0; i < n; i++, o += 4) {
    out[o] = encByte(curveFast(code, rgb[3 * i]!));
    out[o + 1] = encByte(curveFast(code, rgb[3 * i + 1]!));
    out[o + 2] = encByte(curveFast(code, rgb[3 * i + 2]!));
    out[o + 3] = 255;
  }
}

/**
 * A global operator over a whole image into RGBA bytes (4 per pixel, `out` at least 4·n long): the curve on the
 * luminance with R, G, B scaled by Ld / L (a channel above 1 is clipped), or on each channel. Allocation-free.
 */
export function tonemapGlobal(
  out: Uint8ClampedArray,
  rgb: Float32Array,
  p: GlobalParams,
  mode: ApplyMode,
): void {
  checkGlobalParams(p);
  const n = Math.floor(rgb.length / 3);
  if (out.length < 4 * n) throw new RangeError(`out must hold ${4 * n} bytes, got ${out.length}`);
  opNum[0] = p.k;
  opNum[1] = p.key / p.logAverage;
  opNum[2] = 1 / (p.white * p.white);
  opNum[3] = p.Lmax * p.k;
  opNum[4] = Math.log(p.bias) / Math.log(0.5);
  opNum[5] = Math.log10(p.Lmax * p.k + 1);
  encodingLut(p);
  if (mode === 'luminance') mapLuminance(out, rgb, n, OP_CODE[p.op]);
  else mapChannels(out, rgb, n, OP_CODE[p.op]);
}

// ---------------------------------------------------------------------------------------------------------------
// What an HDR image holds: its luminance range, histogram and what a display range clips or crushes.

/** Smallest positive, largest and log-average luminance, and the count of black (L = 0) pixels. */
export interface HdrStats {
  minPositive: number;
  max: number;
  logAverage: number;
  zeros: number;
  pixels: number;
}

export function hdrStats(rgb: Float32Array): HdrStats {
  const n = rgb.length / 3;
  let minPositive = Infinity;
  let max = 0;
  let zeros = 0;
  for (let i = 0; i < n; i++) {
    const L = 0.2126 * rgb[3 * i]! + 0.7152 * rgb[3 * i + 1]! + 0.0722 * rgb[3 * i + 2]!;
    if (L > 0) {
      if (L < minPositive) minPositive = L;
      if (L > max) max = L;
    } else zeros++;
  }
  return {
    minPositive: minPositive === Infinity ? 0 : minPositive,
    max,
    logAverage: logAverageLuminance(rgb),
    zeros,
    pixels: n,
  };
}

/** Counts of pixels per bin of log10 L over [lo, hi); pixels below lo (and L = 0) or at/above hi apart. */
interface Histogram {
  lo: number;
  hi: number;
  counts: number[];
  below: number;
  above: number;
}

export function luminanceHistogram(rgb: Float32Array, bins: number, lo: number, hi: number): Histogram {
  if (!Number.isInteger(bins) || bins < 1 || bins > 4096)
    throw new RangeError(`bins must be 1 … 4096, got ${bins}`);
  requireFinite('lo', lo);
  requireFinite('hi', hi);
  if (!(hi > lo)) throw new RangeError(`the histogram needs lo < hi, got ${lo} and ${hi}`);
  const counts = new Array<number>(bins).fill(0);
  let below = 0;
  let above = 0;
  const scale = bins / (hi - lo);
  const n = rgb.length / 3;
  for (let i = 0; i < n; i++) {
    const L = 0.2126 * rgb[3 * i]! + 0.7152 * rgb[3 * i + 1]! + 0.0722 * rgb[3 * i + 2]!;
    const e = L > 0 ? Math.log10(L) : -Infinity;
    if (e < lo) below++;
    else if (e >= hi) above++;
    else {
      const b = Math.min(bins - 1, Math.floor((e - lo) * scale));
      counts[b] = (counts[b] ?? 0) + 1;
    }
  }
  return { lo, hi, counts, below, above };
}

/**
 * The luminance range linear scaling by k shows on an 8-bit display: from the luminance whose encoded value
 * rounds to the first step above black, (½ / 255 decoded) / k, to 1 / k where it clips.
 */
export function displayRange(
  k: number,
  p: Pick<GlobalParams, 'encoding' | 'gamma'>,
): { lo: number; hi: number } {
  requireFinite('k', k);
  if (k <= 0) throw new RangeError(`k must be positive, got ${k}`);
  const y = 0.5 / 255;
  const lin = p.encoding === 'srgb' ? srgbDecode(y) : p.encoding === 'gamma' ? Math.pow(y, p.gamma) : y;
  return { lo: lin / k, hi: 1 / k };
}

/** The shares of pixels whose luminance clips (k·L ≥ 1) and whose display byte is 0 (crushed to black). */
export function clipShares(
  rgb: Float32Array,
  k: number,
  p: Pick<GlobalParams, 'encoding' | 'gamma'>,
): { clipped: number; crushed: number } {
  const { lo, hi } = displayRange(k, p);
  const n = rgb.length / 3;
  if (n === 0) return { clipped: 0, crushed: 0 };
  let clipped = 0;
  let crushed = 0;
  for (let i = 0; i < n; i++) {
    const L = 0.2126 * rgb[3 * i]! + 0.7152 * rgb[3 * i + 1]! + 0.0722 * rgb[3 * i + 2]!;
    if (L >= hi) clipped++;
    else if (!(L >= lo)) crushed++;
  }
  return { clipped: clipped / n, crushed: crushed / n };
}

/** An HDR image scaled down by a box filter so that neither side exceeds `maxSide` (the image itself if it fits). */
export function downscaleHdr(img: HdrImage, maxSide: number): HdrImage {
  const { width: w, height: h, data } = img;
  if (w <= maxSide && h <= maxSide) return img;
  const f = Math.max(w, h) / maxSide;
  const W = Math.max(1, Math.round(w / f));
  const H = Math.max(1, Math.round(h / f));
  const out = new Float32Array(W * H * 3);
  for (let Y = 0; Y < H; Y++) {
    const y0 = Math.floor((Y * h) / H);
    const y1 = Math.max(y0 + 1, Math.floor(((Y + 1) * h) / H));
    for (let X = 0; X < W; X++) {
      const x0 = Math.floor((X * w) / W);
      const x1 = Math.max(x0 + 1, Math.floor(((X + 1) * w) / W));
      let r = 0;
      let g = 0;
      let b = 0;
      for (let y = y0; y < y1; y++) {
        for (let x = x0; x < x1; x++) {
          const i = (y * w + x) * 3;
          r += data[i]!;
          g += data[i + 1]!;
          b += data[i + 2]!;
        }
      }
      const inv = 1 / ((y1 - y0) * (x1 - x0));
      const o = (Y * W + X) * 3;
      out[o] = r * inv;
      out[o + 1] = g * inv;
      out[o + 2] = b * inv;
    }
  }
  return { width: W, height: H, data: out };
}
