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
