// A tiny OpenEXR scanline writer for the tests (Vitest and Playwright): one part, channels as given, HALF (the
// values are the 16 bits) or FLOAT, compression NONE, RLE, ZIPS or ZIP (zlib from node:zlib, not the reader's
// DecompressionStream). Written from the OpenEXR file layout document, independent of src/core/exr.ts.
import { deflateSync } from 'node:zlib';

export const HALF = 1;
export const FLOAT = 2;
export const COMPRESSION = { NONE: 0, RLE: 1, ZIPS: 2, ZIP: 3, PIZ: 4, PXR24: 5, B44: 6, DWAA: 8 } as const;

export interface ExrSpec {
  width: number;
  height: number;
  /** Per channel name, its values, top row first (HALF: the 16 bits, FLOAT: the number). */
  channels: Record<string, ArrayLike<number>>;
  /** 1 HALF, 2 FLOAT, 0 UINT (written as 32-bit integers). */
  type: number;
  compression?: number;
  /** The data window's top left corner (default 0, 0). */
  origin?: [number, number];
  /** The version field's flag byte (0x02 would say "tiled"). */
  flags?: number;
}

class Bytes {
  parts: number[] = [];
  u8(...v: number[]): void {
    this.parts.push(...v);
  }
  i32(v: number): void {
    const b = new Uint8Array(4);
    new DataView(b.buffer).setInt32(0, v, true);
    this.parts.push(...b);
  }
  f32(v: number): void {
    const b = new Uint8Array(4);
    new DataView(b.buffer).setFloat32(0, v, true);
    this.parts.push(...b);
  }
  str(s: string): void {
    this.parts.push(...Buffer.from(s, 'latin1'), 0);
  }
  attr(name: string, type: string, body: (b: Bytes) => void): void {
    const inner = new Bytes();
    body(inner);
    this.str(name);
    this.str(type);
    this.i32(inner.parts.length);
    this.parts.push(...inner.parts);
  }
}

/** OpenEXR's reordering (even bytes first, then odd) and predictor (differences + 128), as the library does. */
function predict(raw: Uint8Array): Uint8Array {
  const t = new Uint8Array(raw.length);
  const half = (raw.length + 1) >> 1;
  for (let i = 0; i < raw.length; i++) t[i % 2 === 0 ? i / 2 : half + (i - 1) / 2] = raw[i] ?? 0;
  for (let i = t.length - 1; i > 0; i--) t[i] = ((t[i] ?? 0) - (t[i - 1] ?? 0) + 128 + 256) & 0xff;
  return t;
}

/** Runs of 3 … 128 equal bytes as (n − 1, byte), the rest as literals (−n, n bytes, n ≤ 127). */
function rle(t: Uint8Array): Uint8Array {
  const out: number[] = [];
  let i = 0;
  while (i < t.length) {
    let run = 1;
    while (i + run < t.length && run < 128 && t[i + run] === t[i]) run++;
    if (run >= 3) {
      out.push(run - 1, t[i] ?? 0);
      i += run;
      continue;
    }
    let lit = 0;
    while (i + lit < t.length && lit < 127) {
      const a = t[i + lit];
      if (i + lit + 2 < t.length && a === t[i + lit + 1] && a === t[i + lit + 2]) break;
      lit++;
    }
    out.push(256 - lit, ...t.subarray(i, i + lit));
    i += lit;
  }
  return Uint8Array.from(out);
}

function compress(raw: Uint8Array, compression: number): Uint8Array {
  if (compression === COMPRESSION.NONE) return raw;
  const t = predict(raw);
  const packed = compression === COMPRESSION.RLE ? rle(t) : new Uint8Array(deflateSync(t));
  return packed.length < raw.length ? packed : raw; // stored as it is when packing does not help
}

/** An OpenEXR file with the given channels (written in sorted order, as the format wants). */
export function writeEXR(spec: ExrSpec): Uint8Array {
  const { width, height, type } = spec;
  const compression = spec.compression ?? COMPRESSION.NONE;
  const [x0, y0] = spec.origin ?? [0, 0];
  const names = Object.keys(spec.channels).sort();
  const h = new Bytes();
  h.u8(0x76, 0x2f, 0x31, 0x01, 2, spec.flags ?? 0, 0, 0);
  h.attr('channels', 'chlist', (b) => {
    for (const n of names) {
      b.str(n);
      b.i32(type);
      b.u8(0, 0, 0, 0);
      b.i32(1);
      b.i32(1);
    }
    b.u8(0);
  });
  h.attr('compression', 'compression', (b) => b.u8(compression));
  for (const w of ['dataWindow', 'displayWindow']) {
    h.attr(w, 'box2i', (b) => [x0, y0, x0 + width - 1, y0 + height - 1].forEach((v) => b.i32(v)));
  }
  h.attr('lineOrder', 'lineOrder', (b) => b.u8(0));
  h.attr('pixelAspectRatio', 'float', (b) => b.f32(1));
  h.attr('screenWindowCenter', 'v2f', (b) => (b.f32(0), b.f32(0)));
  h.attr('screenWindowWidth', 'float', (b) => b.f32(1));
  h.u8(0);
  const lines = compression === COMPRESSION.ZIP ? 16 : 1;
  const size = type === HALF ? 2 : 4;
  const chunks: Uint8Array[] = [];
  for (let r = 0; r < height; r += lines) {
    const n = Math.min(lines, height - r);
    const raw = new Uint8Array(n * width * names.length * size);
    const dv = new DataView(raw.buffer);
    let o = 0;
    for (let y = r; y < r + n; y++) {
      for (const name of names) {
        const v = spec.channels[name] as ArrayLike<number>;
        for (let x = 0; x < width; x++, o += size) {
          const value = v[y * width + x] ?? 0;
          if (type === HALF) dv.setUint16(o, value, true);
          else if (type === FLOAT) dv.setFloat32(o, value, true);
          else dv.setUint32(o, value, true);
        }
      }
    }
    const data = compress(raw, compression);
    const chunk = new Uint8Array(8 + data.length);
    new DataView(chunk.buffer).setInt32(0, y0 + r, true);
    new DataView(chunk.buffer).setInt32(4, data.length, true);
    chunk.set(data, 8);
    chunks.push(chunk);
  }
  const header = Uint8Array.from(h.parts);
  const table = new Uint8Array(8 * chunks.length);
  let at = header.length + table.length;
  chunks.forEach((c, i) => {
    new DataView(table.buffer).setBigUint64(8 * i, BigInt(at), true);
    at += c.length;
  });
  const out = new Uint8Array(at);
  out.set(header, 0);
  out.set(table, header.length);
  let p = header.length + table.length;
  for (const c of chunks) {
    out.set(c, p);
    p += c.length;
  }
  return out;
}
