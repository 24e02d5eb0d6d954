// The software framebuffer: packed RGBA8 colour and float depth, in ImageData's row order (row 0 at the top).

/** True where a Uint32 over RGBA bytes reads r in the low byte (every browser platform in practice). */
export const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/** Packs 8-bit channels into the Uint32 that the colour buffer stores (byte order r, g, b, a in memory). */
export function packRGBA(r: number, g: number, b: number, a = 255): number {
  return LITTLE_ENDIAN
    ? ((a & 255) << 24) | ((b & 255) << 16) | ((g & 255) << 8) | (r & 255)
    : ((r & 255) << 24) | ((g & 255) << 16) | ((b & 255) << 8) | (a & 255);
}

/** Packs a float colour in [0, 1] (clamped; NaN becomes 0) into the colour buffer's Uint32. */
export function packColor(r: number, g: number, b: number, a = 1): number {
  return packRGBA(to8(r), to8(g), to8(b), to8(a));
}

function to8(v: number): number {
  // NaN fails both comparisons and lands on 0: no NaN pixel is ever stored.
  return v > 0 ? (v < 1 ? Math.round(v * 255) : 255) : 0;
}

/** Unpacks the colour buffer's Uint32 into [r, g, b, a] bytes. */
export function unpackRGBA(p: number): [number, number, number, number] {
  return LITTLE_ENDIAN
    ? [p & 255, (p >>> 8) & 255, (p >>> 16) & 255, p >>> 24]
    : [p >>> 24, (p >>> 16) & 255, (p >>> 8) & 255, p & 255];
}

export class Framebuffer {
  readonly width: number;
  readonly height: number;
  /** One packed RGBA8 pixel per element, row-major, row 0 at the top. */
  readonly color: Uint32Array;
  /** The same memory as bytes, ready for `new ImageData(bytes, width, height)`. */
  readonly bytes: Uint8ClampedArray<ArrayBuffer>;
  /** One depth value per pixel; cleared to +Infinity (smaller is nearer). */
  readonly depth: Float32Array;

  constructor(width: number, height: number) {
    if (
      !Number.isInteger(width) ||
      !Number.isInteger(height) ||
      width < 1 ||
      height < 1 ||
      width * height > 1 << 26
    ) {
      throw new RangeError(
        `framebuffer size must be positive integers up to 2^26 pixels, got ${width}×${height}`,
      );
    }
    this.width = width;
    this.height = height;
    const buffer = new ArrayBuffer(width * height * 4);
    this.color = new Uint32Array(buffer);
    this.bytes = new Uint8ClampedArray(buffer);
    this.depth = new Float32Array(width * height);
    this.depth.fill(Infinity);
  }

  /** Index into `color`/`depth` of pixel (x, row); the byte offset in ImageData is 4 times this. */
  index(x: number, row: number): number {
    return row * this.width + x;
  }

  inside(x: number, row: number): boolean {
    return (
      x >= 0 &&
      row >= 0 &&
      x < this.width &&
      row < this.height &&
      Number.isInteger(x) &&
      Number.isInteger(row)
    );
  }

  clear(rgba = 0, depth = Infinity): void {
    this.color.fill(rgba);
    this.depth.fill(depth);
  }

  /** Sets pixel (x, row) to a packed colour; outside the buffer it does nothing. */
  set(x: number, row: number, rgba: number): void {
    if (this.inside(x, row)) this.color[row * this.width + x] = rgba;
  }

  /** The packed colour of pixel (x, row), or 0 outside. */
  get(x: number, row: number): number {
    return this.inside(x, row) ? (this.color[row * this.width + x] ?? 0) : 0;
  }

  /** "Over" blending of a float colour with opacity `a` onto pixel (x, row): c = a·src + (1 − a)·dst. */
  blend(x: number, row: number, r: number, g: number, b: number, a: number): void {
    if (!this.inside(x, row)) return;
    const i = row * this.width + x;
    const p = this.color[i] ?? 0;
    // Read the bytes in place: no array per blended pixel.
    const dr = LITTLE_ENDIAN ? p & 255 : p >>> 24;
    const dg = LITTLE_ENDIAN ? (p >>> 8) & 255 : (p >>> 16) & 255;
    const db = LITTLE_ENDIAN ? (p >>> 16) & 255 : (p >>> 8) & 255;
    const da = LITTLE_ENDIAN ? p >>> 24 : p & 255;
    const t = a > 0 ? (a < 1 ? a : 1) : 0;
    const s = 1 - t;
    this.color[i] = packRGBA(
      Math.round(to8(r) * t + dr * s),
      Math.round(to8(g) * t + dg * s),
      Math.round(to8(b) * t + db * s),
      Math.round(255 * t + da * s),
    );
  }
}
