// OpenEXR (.exr) scanline files, the subset renderers and photo tools write most: one part, scanlines (not
// tiles), no, RLE, ZIPS or ZIP compression, HALF or FLOAT channels R, G, B (or Y alone, shown as grey). Anything
// else is refused with a RangeError that names the feature. ZIP data is inflated with DecompressionStream
// ('deflate' is zlib's format), which browsers and Node ≥ 18 have; that makes the reader asynchronous.
import type { HdrImage } from './tonemap';

const MAGIC = 20000630; // 76 2f 31 01, little-endian
const MAX_SIDE = 32768;
/** The most pixels a file may have (8192²: 768 MiB of floats); a larger data window is refused before allocating. */
const MAX_PIXELS = 1 << 26;

const COMPRESSIONS = ['NONE', 'RLE', 'ZIPS', 'ZIP', 'PIZ', 'PXR24', 'B44', 'B44A', 'DWAA', 'DWAB'] as const;
/** Scanlines per chunk for each compression this reader reads. */
const LINES_PER_CHUNK: Readonly<Record<string, number>> = { NONE: 1, RLE: 1, ZIPS: 1, ZIP: 16 };

/** One channel of the header's channel list: name, pixel type (0 UINT, 1 HALF, 2 FLOAT), sampling. */
interface ExrChannel {
  name: string;
  type: 0 | 1 | 2;
  xSampling: number;
  ySampling: number;
}

/** What the reader takes from an EXR header, and where the chunks are. */
interface ExrLayout {
  width: number;
  height: number;
  yMin: number;
  channels: ExrChannel[];
  compression: (typeof COMPRESSIONS)[number];
  linesPerChunk: number;
  /** Byte offsets of the chunks, in the order of the offset table. */
  chunkOffsets: number[];
}

/** The value of an IEEE 754 half float (binary16) given as its 16 bits. */
export function halfToFloat(bits: number): number {
  const sign = bits & 0x8000 ? -1 : 1;
  const e = (bits >> 10) & 0x1f;
  const m = bits & 0x3ff;
  if (e === 0) return sign * m * 2 ** -24; // zero and subnormals: m · 2^−14 / 1024
  if (e === 31) return m === 0 ? sign * Infinity : NaN;
  return sign * (1 + m / 1024) * 2 ** (e - 15);
}

/** A bounds-checked little-endian cursor over the file's header. */
class Cursor {
  at = 0;
  private readonly view: DataView;
  constructor(private readonly bytes: Uint8Array) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  need(n: number, what: string): void {
    if (this.at + n > this.bytes.length)
      throw new RangeError(`the file ends early (in ${what}): it is truncated`);
  }
  u8(what: string): number {
    this.need(1, what);
    return this.bytes[this.at++] ?? 0;
  }
  i32(what: string): number {
    this.need(4, what);
    const v = this.view.getInt32(this.at, true);
    this.at += 4;
    return v;
  }
  f32(what: string): number {
    this.need(4, what);
    const v = this.view.getFloat32(this.at, true);
    this.at += 4;
    return v;
  }
  u64(what: string): number {
    this.need(8, what);
    const lo = this.view.getUint32(this.at, true);
    const hi = this.view.getUint32(this.at + 4, true);
    this.at += 8;
    return hi * 2 ** 32 + lo;
  }
  /** A NUL-terminated string of at most 255 bytes (EXR's long-name limit). */
  str(what: string): string {
    let s = '';
    for (let n = 0; ; n++) {
      const c = this.u8(what);
      if (c === 0) return s;
      if (n >= 255) throw new RangeError(`${what} is longer than 255 bytes: the header is broken`);
      s += String.fromCharCode(c);
    }
  }
}

function readChannels(c: Cursor, end: number): ExrChannel[] {
  const list: ExrChannel[] = [];
  for (;;) {
    const name = c.str('the channel list');
    if (name === '') break;
    const type = c.i32('the channel list');
    c.at += 4; // pLinear and three reserved bytes
    const xSampling = c.i32('the channel list');
    const ySampling = c.i32('the channel list');
    if (type !== 0 && type !== 1 && type !== 2)
      throw new RangeError(`channel ${name} has pixel type ${type}`);
    list.push({ name, type, xSampling, ySampling });
  }
  if (c.at !== end)
    throw new RangeError('the channel list does not fill its attribute: the header is broken');
  return list;
}

/** The header's attributes this reader needs, read up to the header's end (the cursor left there). */
function readAttributes(c: Cursor): {
  channels: ExrChannel[] | null;
  compression: number;
  window: [number, number, number, number] | null;
} {
  let channels: ExrChannel[] | null = null;
  let compression = -1;
  let window: [number, number, number, number] | null = null;
  for (;;) {
    const name = c.str('an attribute name');
    if (name === '') break;
    const type = c.str(`the type of attribute ${name}`);
    const size = c.i32(`attribute ${name}`);
    if (size < 0) throw new RangeError(`attribute ${name} has size ${size}: the header is broken`);
    c.need(size, `attribute ${name}`);
    const end = c.at + size;
    if (name === 'channels' && type === 'chlist') channels = readChannels(c, end);
    else if (name === 'compression' && type === 'compression' && size === 1) compression = c.u8(name);
    else if (name === 'dataWindow' && type === 'box2i' && size === 16) {
      window = [c.i32(name), c.i32(name), c.i32(name), c.i32(name)];
    }
    c.at = end;
  }
  return { channels, compression, window };
}

/** Reads and checks the header and the offset table; RangeError for anything this reader does not read. */
function readExrLayout(bytes: Uint8Array): ExrLayout {
  const c = new Cursor(bytes);
  if (bytes.length < 8 || c.i32('the magic number') !== MAGIC) {
    throw new RangeError('not an OpenEXR file: it must start with the bytes 76 2f 31 01');
  }
  const version = c.u8('the version');
  const flags = c.u8('the version');
  c.at += 2;
  if (version !== 2) throw new RangeError(`OpenEXR version ${version} is not read (only version 2)`);
  if (flags & 0x02) throw new RangeError('tiled OpenEXR files are not supported (only scanline files)');
  if (flags & 0x08) throw new RangeError('deep OpenEXR data is not supported');
  if (flags & 0x10) throw new RangeError('multi-part OpenEXR files are not supported');
  const { channels, compression, window } = readAttributes(c);
  if (channels === null || channels.length === 0) throw new RangeError('the header has no channel list');
  if (window === null) throw new RangeError('the header has no data window');
  const name = COMPRESSIONS[compression];
  if (name === undefined) throw new RangeError(`unknown compression ${compression}`);
  const linesPerChunk = LINES_PER_CHUNK[name];
  if (linesPerChunk === undefined) {
    throw new RangeError(`${name} compression is not supported (only none, RLE, ZIPS and ZIP)`);
  }
  const [xMin, yMin, xMax, yMax] = window;
  const width = xMax - xMin + 1;
  const height = yMax - yMin + 1;
  if (!(
    width >= 1 &&
    height >= 1 &&
    width <= MAX_SIDE &&
    height <= MAX_SIDE &&
    width * height <= MAX_PIXELS
  )) {
    throw new RangeError(`image size ${width} × ${height} is outside 1 … ${MAX_SIDE} (at most 8192² pixels)`);
  }
  const sub = channels.find((ch) => ch.xSampling !== 1 || ch.ySampling !== 1);
  if (sub !== undefined) throw new RangeError(`subsampled channels (${sub.name}) are not supported`);
  const has = (n: string): boolean => channels.some((ch) => ch.name === n);
  if (!(has('R') && has('G') && has('B')) && !has('Y')) {
    throw new RangeError(
      `no R, G, B or Y channel (the file has ${channels.map((ch) => ch.name).join(', ')})`,
    );
  }
  const uint = channels.find((ch) => ch.type === 0 && ['R', 'G', 'B', 'Y'].includes(ch.name));
  if (uint !== undefined)
    throw new RangeError(`channel ${uint.name} holds UINT values (only HALF and FLOAT)`);
  const chunkOffsets: number[] = [];
  const chunks = Math.ceil(height / linesPerChunk);
  for (let i = 0; i < chunks; i++) chunkOffsets.push(c.u64('the offset table'));
  return { width, height, yMin, channels, compression: name, linesPerChunk, chunkOffsets };
}

/** zlib data inflated to exactly `size` bytes (DecompressionStream checks the Adler-32 sum); null when broken. */
async function inflate(data: Uint8Array, size: number): Promise<Uint8Array | null> {
  const ds = new DecompressionStream('deflate');
  const writer = ds.writable.getWriter();
  // The writer's promises reject as well when the stream fails; the reader reports that.
  writer.write(data as Uint8Array<ArrayBuffer>).catch(() => undefined);
  writer.close().catch(() => undefined);
  const reader = ds.readable.getReader();
  const out = new Uint8Array(size);
  let n = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      if (n + value.length > size) {
        await reader.cancel().catch(() => undefined);
        return null;
      }
      out.set(value, n);
      n += value.length;
    }
  } catch {
    return null;
  }
  return n === size ? out : null;
}

/** EXR's run-length code: a count byte c < 0 copies −c literal bytes, c ≥ 0 repeats the next byte c + 1 times. */
function unRle(data: Uint8Array, size: number): Uint8Array | null {
  const out = new Uint8Array(size);
  let p = 0;
  let n = 0;
  while (p < data.length) {
    const c = ((data[p++] ?? 0) << 24) >> 24;
    if (c < 0) {
      if (n - c > size || p - c > data.length) return null;
      out.set(data.subarray(p, p - c), n);
      p -= c;
      n -= c;
    } else {
      if (n + c + 1 > size || p >= data.length) return null;
      out.fill(data[p++] ?? 0, n, n + c + 1);
      n += c + 1;
    }
  }
  return n === size ? out : null;
}

/** Undoes the predictor (differences + 128) and the split into even and odd bytes that RLE and ZIP apply. */
function unpredict(t: Uint8Array): Uint8Array {
  for (let i = 1; i < t.length; i++) t[i] = ((t[i - 1] ?? 0) + (t[i] ?? 0) - 128) & 0xff;
  const out = new Uint8Array(t.length);
  const half = (t.length + 1) >> 1;
  for (let i = 0; i < t.length; i++) out[i] = (i & 1 ? t[half + (i >> 1)] : t[i >> 1]) ?? 0;
  return out;
}

/** The chunk's raw scanline bytes: stored as they are when compression would not have made them smaller. */
async function chunkBytes(layout: ExrLayout, data: Uint8Array, size: number, y: number): Promise<Uint8Array> {
  if (data.length === size || layout.compression === 'NONE') {
    if (data.length !== size)
      throw new RangeError(`the chunk at y = ${y} has ${data.length} bytes, not ${size}`);
    return data;
  }
  if (data.length > size) throw new RangeError(`the chunk at y = ${y} is larger than its pixels`);
  const t = layout.compression === 'RLE' ? unRle(data, size) : await inflate(data, size);
  if (t === null) throw new RangeError(`the ${layout.compression} data of the chunk at y = ${y} is broken`);
  return unpredict(t);
}

const BYTES = [4, 2, 4] as const;

/** Every half's value by its 16 bits (built on first use: 256 KiB; each half is exact in a float32). */
let halfTable: Float32Array | null = null;
function halves(): Float32Array {
  if (halfTable === null) {
    halfTable = new Float32Array(65536);
    for (let h = 0; h < 65536; h++) halfTable[h] = halfToFloat(h);
  }
  return halfTable;
}

/** `width` values of one channel from `raw` at byte `p` into every third float of `out` from `o` (grey: all three). */
function copyRun(
  raw: DataView,
  p: number,
  type: 1 | 2,
  width: number,
  out: Float32Array,
  o: number,
  grey: boolean,
): void {
  const table = halves();
  for (let x = 0; x < width; x++) {
    const v = type === 1 ? (table[raw.getUint16(p + 2 * x, true)] ?? 0) : raw.getFloat32(p + 4 * x, true);
    const q = o + 3 * x;
    out[q] = v;
    if (grey) out[q + 1] = out[q + 2] = v;
  }
}

/** Copies one chunk's scanlines (per line: each channel's run of values in header order) into the image. */
function copyChunk(layout: ExrLayout, raw: Uint8Array, row0: number, lines: number, out: Float32Array): void {
  const { width, channels } = layout;
  const view = new DataView(raw.buffer, raw.byteOffset, raw.byteLength);
  const grey = !['R', 'G', 'B'].every((n) => channels.some((ch) => ch.name === n));
  const slots = channels.map((ch) => (grey ? (ch.name === 'Y' ? 0 : -1) : ['R', 'G', 'B'].indexOf(ch.name)));
  let p = 0;
  for (let l = 0; l < lines; l++) {
    const row = (row0 + l) * width * 3;
    for (let j = 0; j < channels.length; j++) {
      const ch = channels[j] as ExrChannel;
      const k = slots[j] ?? -1;
      if (k >= 0 && ch.type !== 0) copyRun(view, p, ch.type, width, out, row + k, grey);
      p += BYTES[ch.type] * width;
    }
  }
}

interface Chunk {
  row0: number;
  lines: number;
  y: number;
  data: Uint8Array;
}

/** The chunks the offset table points at, each checked to lie in the file and to start at its own scanline. */
function locateChunks(bytes: Uint8Array, layout: ExrLayout): Chunk[] {
  const { height, yMin, linesPerChunk } = layout;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  return layout.chunkOffsets.map((at, i) => {
    const row0 = i * linesPerChunk;
    if (at < 8 || at + 8 > bytes.length)
      throw new RangeError(`the file ends before chunk ${i}: it is truncated`);
    const y = view.getInt32(at, true);
    const length = view.getInt32(at + 4, true);
    if (y !== yMin + row0) throw new RangeError(`chunk ${i} says y = ${y}, expected ${yMin + row0}`);
    if (length < 0 || at + 8 + length > bytes.length) {
      throw new RangeError(`the chunk at y = ${y} ends past the file's end: it is truncated`);
    }
    return {
      row0,
      lines: Math.min(linesPerChunk, height - row0),
      y,
      data: bytes.subarray(at + 8, at + 8 + length),
    };
  });
}

/** Chunks decompressed at once (DecompressionStream works off the main loop; one at a time waits on each). */
const BATCH = 64;

/**
 * Reads an OpenEXR scanline file into 3 linear floats per pixel, top row first (the data window's yMin row).
 * A Y-only file gives grey (R = G = B = Y). Rejects with a RangeError that says what is wrong or unsupported.
 */
export async function readEXR(bytes: Uint8Array): Promise<HdrImage> {
  const layout = readExrLayout(bytes);
  const chunks = locateChunks(bytes, layout);
  const lineBytes = layout.width * layout.channels.reduce((n, ch) => n + BYTES[ch.type], 0);
  const data = new Float32Array(layout.width * layout.height * 3);
  for (let b = 0; b < chunks.length; b += BATCH) {
    const batch = chunks.slice(b, b + BATCH);
    const raws = await Promise.all(batch.map((c) => chunkBytes(layout, c.data, c.lines * lineBytes, c.y)));
    batch.forEach((c, i) => copyChunk(layout, raws[i] as Uint8Array, c.row0, c.lines, data));
  }
  return { width: layout.width, height: layout.height, data };
}
