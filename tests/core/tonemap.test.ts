// Tone-mapping core against hand-computed values, and the RGBE reader against files the test writes itself.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  logAverageLuminance,
  luminance,
  readRGBE,
  reinhardGlobal,
  srgbDecode,
  srgbEncode,
  writeRGBE,
} from '../../src/core';

const bytes = (s: string): number[] => Array.from(s, (c) => c.charCodeAt(0));

describe('luminance and the log-average', () => {
  it('weights the sRGB primaries', () => {
    expect(luminance({ r: 1, g: 1, b: 1 })).toBeCloseTo(1, 12);
    expect(luminance({ r: 0, g: 1, b: 0 })).toBe(0.7152);
  });

  it('is the geometric mean of (δ + L) for a known image', () => {
    // Two grey pixels of luminance 1 and 100: exp((ln(1 + δ) + ln(100 + δ)) / 2) ≈ 10.
    const img = Float32Array.from([1, 1, 1, 100, 100, 100]);
    expect(logAverageLuminance(img, 1e-4)).toBeCloseTo(Math.sqrt((1 + 1e-4) * (100 + 1e-4)), 3);
    expect(() => logAverageLuminance(new Float32Array(0))).toThrow(RangeError);
    expect(() => logAverageLuminance(Float32Array.from([1, Number.NaN, 1]))).toThrow(/pixel 0/);
  });
});

describe('reinhardGlobal', () => {
  it('maps L = logAverage at key a to a / (1 + a)', () => {
    expect(reinhardGlobal(0.5, 0.18, 0.5)).toBeCloseTo(0.18 / 1.18, 14);
    // L equal to the log-average divided by the key: Lm = 1, so ½.
    expect(reinhardGlobal(2, 0.25, 0.5)).toBeCloseTo(0.5, 14);
  });

  it('with a white point, L_white maps to exactly 1; without, nothing reaches 1', () => {
    const key = 0.18;
    const avg = 0.4;
    const white = 3;
    const Lwhite = (white * avg) / key;
    expect(reinhardGlobal(Lwhite, key, avg, white)).toBeCloseTo(1, 12);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1e6, noNaN: true }), (L) => {
        expect(reinhardGlobal(L, key, avg)).toBeLessThan(1);
      }),
      { seed: 3 },
    );
    expect(() => reinhardGlobal(1, 0, 1)).toThrow(RangeError);
  });
});

describe('sRGB transfer', () => {
  it('meets itself at the break point and at the ends', () => {
    expect(srgbEncode(0.0031308)).toBeCloseTo(12.92 * 0.0031308, 12);
    expect(1.055 * Math.pow(0.0031308, 1 / 2.4) - 0.055).toBeCloseTo(12.92 * 0.0031308, 6);
    expect(srgbEncode(0)).toBe(0);
    expect(srgbEncode(1)).toBeCloseTo(1, 12);
    expect(srgbEncode(5)).toBeCloseTo(1, 12);
    expect(srgbEncode(0.18)).toBeCloseTo(0.4613561295, 8); // mid grey
  });

  it('decode inverts encode on [0, 1]', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (x) => {
        expect(srgbDecode(srgbEncode(x))).toBeCloseTo(x, 9);
      }),
      { seed: 4 },
    );
  });
});

describe('RGBE (.hdr)', () => {
  it('reads a flat file written by hand: (m + ½)·2^(e − 136)', () => {
    const head = bytes('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n');
    const file = Uint8Array.from([...head, 128, 64, 0, 129, 255, 255, 255, 0]);
    const img = readRGBE(file);
    expect([img.width, img.height]).toEqual([2, 1]);
    // e = 129: 2^(129 − 136) = 1/128; (128.5)/128, (64.5)/128, (0.5)/128; e = 0 is black.
    expect(Array.from(img.data)).toEqual([128.5 / 128, 64.5 / 128, 0.5 / 128, 0, 0, 0]);
  });

  it('round-trips through the run-length writer within the format precision', () => {
    const w = 37;
    const h = 5;
    const data = new Float32Array(w * h * 3);
    for (let i = 0; i < data.length; i++) data[i] = i % 7 === 0 ? 0 : Math.pow(10, ((i * 37) % 13) - 6);
    // A flat stretch so the writer emits runs.
    for (let x = 0; x < 20; x++) data.set([0.5, 0.5, 0.5], x * 3);
    const file = writeRGBE({ width: w, height: h, data });
    const back = readRGBE(file);
    expect([back.width, back.height]).toEqual([w, h]);
    for (let p = 0; p < w * h; p++) {
      const max = Math.max(data[p * 3] ?? 0, data[p * 3 + 1] ?? 0, data[p * 3 + 2] ?? 0);
      for (let k = 0; k < 3; k++) {
        // 8-bit mantissas relative to the pixel's largest channel.
        expect(Math.abs((back.data[p * 3 + k] ?? 0) - (data[p * 3 + k] ?? 0))).toBeLessThanOrEqual(max / 128);
      }
    }
    // The run of equal pixels was compressed: the file is smaller than flat.
    expect(file.length).toBeLessThan(40 + w * h * 4);
  });

  it('refuses what it cannot read, saying what was wrong', () => {
    expect(() => readRGBE(Uint8Array.from(bytes('P6\n1 1\n255\n')))).toThrow(/#\?RADIANCE/);
    expect(() =>
      readRGBE(Uint8Array.from(bytes('#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n'))),
    ).toThrow(/FORMAT/);
    expect(() =>
      readRGBE(Uint8Array.from(bytes('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 +X 1\n'))),
    ).toThrow(/resolution/);
    const ok = writeRGBE({ width: 16, height: 2, data: new Float32Array(16 * 2 * 3).fill(0.25) });
    expect(() => readRGBE(ok.subarray(0, ok.length - 3))).toThrow(/truncated/);
    expect(() => readRGBE(Uint8Array.from(bytes('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n')))).toThrow(/header/);
  });
});
