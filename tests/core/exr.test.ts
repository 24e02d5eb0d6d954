// The OpenEXR reader against files the test writes itself (tests/exr-writer.ts): half floats against hand-worked
// bit patterns, every compression it reads with exact values, and broken or unsupported files refused by name.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { halfToFloat, readEXR } from '../../src/core';
import { COMPRESSION, FLOAT, HALF, writeEXR } from '../exr-writer';

describe('halfToFloat', () => {
  it('decodes hand-worked bit patterns', () => {
    expect(halfToFloat(0x3c00)).toBe(1); // e = 15, m = 0: 2^0
    expect(halfToFloat(0xc000)).toBe(-2); // sign, e = 16: −2^1
    expect(halfToFloat(0x7bff)).toBe(65504); // e = 30, m = 1023: (1 + 1023/1024) · 2^15, the largest half
    expect(halfToFloat(0x3555)).toBe(0.333251953125); // e = 13, m = 341: (1 + 341/1024) / 4
    expect(halfToFloat(0x0400)).toBe(2 ** -14); // the smallest normal
    expect(halfToFloat(0x0001)).toBe(2 ** -24); // the smallest subnormal: 1/1024 · 2^−14
    expect(halfToFloat(0x0200)).toBe(2 ** -15); // subnormal, m = 512
    expect(halfToFloat(0x03ff)).toBe(1023 * 2 ** -24); // the largest subnormal
    expect(Object.is(halfToFloat(0x8000), -0)).toBe(true);
    expect(halfToFloat(0x7c00)).toBe(Infinity);
    expect(halfToFloat(0xfc00)).toBe(-Infinity);
    expect(halfToFloat(0x7e00)).toBeNaN();
  });

  it('is odd in the sign bit and strictly increasing over the finite positive patterns', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0x7bfe }), (h) => {
        expect(halfToFloat(h | 0x8000)).toBe(-halfToFloat(h));
        expect(halfToFloat(h + 1)).toBeGreaterThan(halfToFloat(h));
      }),
    );
  });

  it('steps by 2^(max(e, 1) − 25) to the next pattern, and each value is a float32', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0x7bfe }), (h) => {
        const e = Math.max(1, h >> 10);
        expect(halfToFloat(h + 1) - halfToFloat(h)).toBe(2 ** (e - 25));
        expect(Math.fround(halfToFloat(h))).toBe(halfToFloat(h));
      }),
    );
  });
});

const W = 5;
const H = 20; // more than one ZIP chunk (16 lines)
const fill = (f: (x: number, y: number) => number): number[] =>
  Array.from({ length: W * H }, (_, i) => f(i % W, Math.floor(i / W)));

/** The expected pixel (x, y) of `data` top row first. */
const px = (data: Float32Array, x: number, y: number): number[] =>
  Array.from(data.subarray(3 * (y * W + x), 3 * (y * W + x) + 3));

const halfChannels = {
  R: fill(() => 0x3c00), // 1
  G: fill((_x, y) => (y === 0 ? 0xc000 : 0x0001)), // −2 on the top row, 2^−24 below
  B: fill((x, y) => (x === W - 1 && y === H - 1 ? 0x7bff : 0x3555)), // 65504 bottom right, 0.3332… elsewhere
};
const floatChannels = {
  R: fill((x, y) => x + 10 * y),
  G: fill((_x, y) => -0.5 * y),
  B: fill((x) => 1e30 * x),
};

describe('readEXR', () => {
  for (const [cname, compression] of Object.entries({
    NONE: COMPRESSION.NONE,
    RLE: COMPRESSION.RLE,
    ZIPS: COMPRESSION.ZIPS,
    ZIP: COMPRESSION.ZIP,
  })) {
    it(`reads HALF channels, ${cname}, exactly and top row first`, async () => {
      const img = await readEXR(
        writeEXR({ width: W, height: H, channels: halfChannels, type: HALF, compression }),
      );
      expect([img.width, img.height]).toEqual([W, H]);
      expect(px(img.data, 0, 0)).toEqual([1, -2, 0.333251953125]);
      expect(px(img.data, 2, 7)).toEqual([1, 2 ** -24, 0.333251953125]);
      expect(px(img.data, W - 1, H - 1)).toEqual([1, 2 ** -24, 65504]);
    });

    it(`reads FLOAT channels, ${cname}, exactly`, async () => {
      const img = await readEXR(
        writeEXR({ width: W, height: H, channels: floatChannels, type: FLOAT, compression }),
      );
      for (let y = 0; y < H; y++) {
        for (let x = 0; x < W; x++)
          expect(px(img.data, x, y)).toEqual([x + 10 * y, -0.5 * y, Math.fround(1e30 * x)]);
      }
    });
  }

  it('skips other channels (A, Z), reads a Y-only file as grey and a data window away from the origin', async () => {
    const rgba = writeEXR({
      width: W,
      height: H,
      channels: { ...floatChannels, A: fill(() => 0.25), Z: fill(() => 7) },
      type: FLOAT,
      compression: COMPRESSION.ZIP,
      origin: [-3, 40],
    });
    const a = await readEXR(rgba);
    expect(px(a.data, 3, 17)).toEqual([173, -8.5, Math.fround(3e30)]);
    const grey = await readEXR(
      writeEXR({ width: W, height: H, channels: { Y: fill((x) => x / 4) }, type: FLOAT }),
    );
    expect(px(grey.data, 3, 0)).toEqual([0.75, 0.75, 0.75]);
    // Y beside an incomplete R, G, B (here R alone): grey from Y, R left out.
    const yr = await readEXR(
      writeEXR({ width: W, height: H, channels: { R: fill(() => 9), Y: fill((x) => x / 4) }, type: FLOAT }),
    );
    expect(px(yr.data, 3, 0)).toEqual([0.75, 0.75, 0.75]);
  });

  it('reads a ZIP chunk stored uncompressed (noise that zlib cannot shrink)', async () => {
    let seed = 7;
    const noise = () => fill(() => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 16) & 0x7bff);
    const ch = { R: noise(), G: noise(), B: noise() };
    const img = await readEXR(
      writeEXR({ width: W, height: H, channels: ch, type: HALF, compression: COMPRESSION.ZIP }),
    );
    expect(img.data[3 * 17]).toBe(halfToFloat(ch.R[17] ?? 0));
  });

  it('rejects every truncated prefix of a file with a RangeError (never hangs, never resolves)', async () => {
    for (const compression of [COMPRESSION.NONE, COMPRESSION.ZIP]) {
      const file = writeEXR({ width: W, height: H, channels: halfChannels, type: HALF, compression });
      for (let n = 0; n < file.length; n++)
        await expect(readEXR(file.subarray(0, n))).rejects.toThrow(RangeError);
    }
  });

  it('says what is wrong or unsupported', async () => {
    const base = { width: W, height: H, channels: halfChannels, type: HALF };
    await expect(readEXR(new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8, 9]))).rejects.toThrow(/not an OpenEXR file/);
    await expect(readEXR(writeEXR({ ...base, flags: 0x02 }))).rejects.toThrow(
      /tiled OpenEXR files are not supported/,
    );
    await expect(readEXR(writeEXR({ ...base, flags: 0x10 }))).rejects.toThrow(/multi-part/);
    for (const c of ['PIZ', 'PXR24', 'B44', 'DWAA'] as const) {
      await expect(readEXR(writeEXR({ ...base, compression: COMPRESSION[c] }))).rejects.toThrow(
        new RegExp(`^${c} compression is not supported`),
      );
    }
    await expect(readEXR(writeEXR({ ...base, type: 0 }))).rejects.toThrow(/UINT/);
    await expect(
      readEXR(writeEXR({ ...base, channels: { U: fill(() => 0), V: fill(() => 0) } })),
    ).rejects.toThrow(/no R, G, B or Y channel \(the file has U, V\)/);
    const zip = writeEXR({ ...base, compression: COMPRESSION.ZIP });
    const bad = zip.slice();
    bad[bad.length - 6] = (bad[bad.length - 6] ?? 0) ^ 0x55; // inside the last chunk's zlib stream
    await expect(readEXR(bad)).rejects.toThrow(/the ZIP data of the chunk at y = 16 is broken/);
  });
});
