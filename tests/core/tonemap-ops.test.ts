// The global operators against hand-computed values, the image loop against the scalar curves, the statistics on
// images with known answers, and the local operators: the fast bilateral against the brute force, halos, scales.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  acesFilmic,
  baseDetail,
  bilateralBrute,
  bilateralFast,
  clipShares,
  displayCurve,
  displayRange,
  dodgeBurn,
  downscaleHdr,
  dragoLog,
  encodeDisplay,
  exposureClamp,
  gammaEncode,
  gaussianBlur,
  gaussianKernel,
  hdrStats,
  localContrast,
  luminanceHistogram,
  operatorCurve,
  reinhardGlobal,
  srgbEncode,
  tonemapGlobal,
  type GlobalParams,
} from '../../src/core';

const base: GlobalParams = {
  op: 'reinhard',
  k: 1,
  key: 0.18,
  logAverage: 0.5,
  Lmax: 100,
  white: 2,
  bias: 0.85,
  encoding: 'srgb',
  gamma: 2.2,
};

describe('the global curves by hand', () => {
  it('exposure and clamp, gamma, ACES and Drago at known points', () => {
    expect(exposureClamp(0.25, 2)).toBe(0.5);
    expect(exposureClamp(0.75, 2)).toBe(1);
    expect(gammaEncode(0.25, 2)).toBeCloseTo(0.5, 12);
    // ACES fit at x = 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
    expect(acesFilmic(1)).toBeCloseTo(2.54 / 3.16, 12);
    expect(acesFilmic(0)).toBe(0);
    expect(acesFilmic(1e6)).toBe(1);
    // Drago maps L_max to 1 (log(Lmax + 1) / (log10(Lmax + 1) · ln 10)).
    expect(dragoLog(100, 100, 0.85)).toBeCloseTo(1, 12);
    // b = 0.5: the exponent ln b / ln ½ is 1, so at L = 1, Lmax = 99: ln 2 / (log10 100 · ln(2 + 8/99)).
    expect(dragoLog(1, 99, 0.5)).toBeCloseTo(Math.log(2) / (2 * Math.log(2 + 8 / 99)), 12);
  });

  it('Reinhard through the operator switch: L = L̄ maps to a / (1 + a), L_white to 1', () => {
    expect(operatorCurve(0.5, base)).toBeCloseTo(0.18 / 1.18, 12);
    const ext = { ...base, op: 'reinhardWhite' as const };
    expect(operatorCurve((2 * 0.5) / 0.18, ext)).toBeCloseTo(1, 12);
    expect(operatorCurve(1e3, ext)).toBe(1);
    expect(displayCurve(0.5, base)).toBeCloseTo(srgbEncode(0.18 / 1.18), 12);
  });

  it('every curve is monotone, starts at 0 and stays in [0, 1]', () => {
    for (const op of ['clamp', 'drago', 'reinhard', 'reinhardWhite', 'aces'] as const) {
      const p = { ...base, op };
      let prev = operatorCurve(0, p);
      expect(prev).toBe(0);
      for (let e = -6; e <= 4; e += 0.05) {
        const d = operatorCurve(Math.pow(10, e), p);
        expect(d).toBeGreaterThanOrEqual(prev - 1e-12);
        expect(d).toBeLessThanOrEqual(1);
        prev = d;
      }
    }
  });
});

describe('tonemapGlobal (the image loop)', () => {
  it('gives the bytes of the scalar curves, on luminance and per channel, within one step of the table', () => {
    const pixel = fc.tuple(
      fc.double({ min: 0, max: 1e4, noNaN: true }),
      fc.double({ min: 0, max: 1e4, noNaN: true }),
      fc.double({ min: 0, max: 1e4, noNaN: true }),
    );
    const ops = fc.constantFrom('clamp', 'drago', 'reinhard', 'reinhardWhite', 'aces' as const);
    const encs = fc.constantFrom('srgb', 'gamma', 'linear' as const);
    fc.assert(
      fc.property(fc.array(pixel, { minLength: 1, maxLength: 20 }), ops, encs, (px, op, encoding) => {
        const rgb = Float32Array.from(px.flat());
        const p = { ...base, op, encoding, k: 0.7 };
        const lum = new Uint8ClampedArray((rgb.length / 3) * 4);
        const chan = new Uint8ClampedArray(lum.length);
        tonemapGlobal(lum, rgb, p, 'luminance');
        tonemapGlobal(chan, rgb, p, 'channel');
        for (let i = 0; i < rgb.length / 3; i++) {
          const c = [rgb[3 * i]!, rgb[3 * i + 1]!, rgb[3 * i + 2]!];
          const L = 0.2126 * c[0]! + 0.7152 * c[1]! + 0.0722 * c[2]!;
          const s = L > 0 ? operatorCurve(L, p) / L : 0;
          for (let k = 0; k < 3; k++) {
            const wantLum = Math.round(255 * encodeDisplay(Math.min(1, c[k]! * s), p));
            const wantChan = Math.round(255 * encodeDisplay(operatorCurve(c[k]!, p), p));
            expect(Math.abs(lum[4 * i + k]! - wantLum)).toBeLessThanOrEqual(1);
            expect(Math.abs(chan[4 * i + k]! - wantChan)).toBeLessThanOrEqual(1);
          }
          expect(lum[4 * i + 3]).toBe(255);
        }
      }),
      { seed: 16, numRuns: 200 },
    );
  });

  it('keeps the hue on luminance and shifts it per channel (an orange highlight turns yellower)', () => {
    const rgb = Float32Array.from([40, 18, 4.8]);
    const lum = new Uint8ClampedArray(4);
    const chan = new Uint8ClampedArray(4);
    const p = { ...base, logAverage: 1, key: 0.05, encoding: 'linear' as const };
    tonemapGlobal(lum, rgb, p, 'luminance');
    tonemapGlobal(chan, rgb, p, 'channel');
    // Luminance: R : G stays 40 : 18 (up to rounding); per channel G/R rises towards 1.
    expect(lum[1]! / lum[0]!).toBeCloseTo(18 / 40, 1);
    expect(chan[1]! / chan[0]!).toBeGreaterThan(0.6);
  });

  it('refuses bad parameters with a RangeError', () => {
    const out = new Uint8ClampedArray(4);
    const rgb = Float32Array.from([1, 1, 1]);
    expect(() => tonemapGlobal(out, rgb, { ...base, key: 0 }, 'luminance')).toThrow(RangeError);
    expect(() => tonemapGlobal(out, rgb, { ...base, k: Number.NaN }, 'luminance')).toThrow(RangeError);
    expect(() => tonemapGlobal(out, rgb, { ...base, bias: 1 }, 'luminance')).toThrow(RangeError);
    expect(() => tonemapGlobal(new Uint8ClampedArray(2), rgb, base, 'luminance')).toThrow(RangeError);
  });
});

describe('what a display shows of an HDR image', () => {
  it('the display range at k: from ½ step above black (decoded) to 1, divided by k', () => {
    const r = displayRange(1, { encoding: 'srgb', gamma: 2.2 });
    expect(r.lo).toBeCloseTo(0.5 / 255 / 12.92, 12);
    expect(r.hi).toBe(1);
    const r4 = displayRange(4, { encoding: 'gamma', gamma: 2 });
    expect(r4.lo).toBeCloseTo(Math.pow(0.5 / 255, 2) / 4, 12);
    expect(r4.hi).toBe(0.25);
  });

  it('counts clipped and crushed pixels of a known image', () => {
    const rgb = Float32Array.from([0.5, 0.5, 0.5, 2, 2, 2, 1e-5, 1e-5, 1e-5, 0, 0, 0]);
    const srgb = { encoding: 'srgb', gamma: 2.2 } as const;
    expect(clipShares(rgb, 1, srgb)).toEqual({ clipped: 0.25, crushed: 0.5 });
    expect(clipShares(rgb, 4, srgb)).toEqual({ clipped: 0.5, crushed: 0.5 });
    expect(clipShares(rgb, 1 / 8, srgb)).toEqual({ clipped: 0, crushed: 0.5 });
  });

  it('bins log10 L and keeps what is outside apart', () => {
    const rgb = Float32Array.from([1, 1, 1, 10, 10, 10, 15, 15, 15, 0, 0, 0, 1e5, 1e5, 1e5]);
    const hst = luminanceHistogram(rgb, 4, -1, 3);
    expect(hst.counts).toEqual([0, 1, 2, 0]);
    expect(hst.below).toBe(1);
    expect(hst.above).toBe(1);
    const st = hdrStats(rgb);
    expect(st.minPositive).toBeCloseTo(1, 5);
    expect(st.max).toBeCloseTo(1e5, 0);
    expect(st.zeros).toBe(1);
  });

  it('scales a large image down by box means (the mean radiance kept)', () => {
    const w = 6;
    const h = 4;
    const data = new Float32Array(w * h * 3).map((_, i) => (i % 7) + 1);
    const small = downscaleHdr({ width: w, height: h, data }, 3);
    expect([small.width, small.height]).toEqual([3, 2]);
    // The top-left output pixel is the mean of the 2 × 2 block of input pixels 0, 1, 6, 7 (red channel).
    const red = [0, 1, 6, 7].map((p) => data[3 * p]!);
    expect(small.data[0]).toBeCloseTo(red.reduce((a, b) => a + b, 0) / 4, 5);
    const mean = (a: Float32Array): number => a.reduce((s, v) => s + v, 0) / a.length;
    expect(mean(small.data)).toBeCloseTo(mean(data), 4);
    expect(downscaleHdr(small, 8)).toBe(small);
  });
});

describe('Gaussian and bilateral filters', () => {
  it('the kernel sums to 1; a blurred impulse is the outer product of the kernel', () => {
    const k = gaussianKernel(1.5);
    expect(k.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 6);
    const n = 21;
    const src = new Float32Array(n * n);
    src[10 * n + 10] = 1;
    const out = gaussianBlur(new Float32Array(n * n), src, n, n, 1.5);
    const r = (k.length - 1) / 2;
    expect(out[(10 + 2) * n + 10 - 3]).toBeCloseTo(k[r + 2]! * k[r - 3]!, 6);
    expect(out[10 * n + 10]).toBeCloseTo(k[r]! * k[r]!, 6);
  });

  it('with a huge σr the brute-force bilateral is the Gaussian blur', () => {
    const w = 13;
    const h = 9;
    const src = new Float32Array(w * h).map((_, i) => Math.sin(i * 0.7) * 2);
    const g = gaussianBlur(new Float32Array(w * h), src, w, h, 1.2);
    const b = bilateralBrute(new Float32Array(w * h), src, w, h, 1.2, 1e6);
    for (let i = 0; i < g.length; i++) expect(b[i]).toBeCloseTo(g[i]!, 4);
  });

  it('the fast (piecewise-linear) bilateral stays close to the brute force on random images', () => {
    const img = fc.record({
      w: fc.integer({ min: 3, max: 14 }),
      h: fc.integer({ min: 3, max: 14 }),
      seed: fc.integer({ min: 1, max: 1e6 }),
      sigmaS: fc.double({ min: 0.6, max: 3, noNaN: true }),
      sigmaR: fc.double({ min: 0.2, max: 1, noNaN: true }),
    });
    fc.assert(
      fc.property(img, ({ w, h, seed, sigmaS, sigmaR }) => {
        let x = seed;
        const src = new Float32Array(w * h).map(() => {
          x = (x * 16807) % 2147483647;
          return ((x / 2147483647) * 6 - 3) * (x % 3 === 0 ? 1 : 0.3);
        });
        const fast = bilateralFast(new Float32Array(w * h), src, w, h, sigmaS, sigmaR);
        const slow = bilateralBrute(new Float32Array(w * h), src, w, h, sigmaS, sigmaR);
        for (let i = 0; i < fast.length; i++)
          expect(Math.abs(fast[i]! - slow[i]!)).toBeLessThan(0.25 * sigmaR);
      }),
      { seed: 22, numRuns: 60 },
    );
  });

  it('keeps a step edge: the bilateral base has almost no detail at the edge, the Gaussian base a halo', () => {
    const w = 40;
    const h = 8;
    const rgb = new Float32Array(w * h * 3);
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) rgb.fill(x < w / 2 ? 0.01 : 100, (y * w + x) * 3, (y * w + x) * 3 + 3);
    const o = { sigmaS: 3, sigmaR: 0.4, contrast: 10 };
    const bil = baseDetail(rgb, w, h, { ...o, filter: 'bilateral' });
    const gau = baseDetail(rgb, w, h, { ...o, filter: 'gaussian' });
    const at = (x: number): number => 4 * w + x;
    // Beside the edge (x = 19, 20) the Gaussian base mixes both sides: detail ≈ ±1.5 decades, i.e. a halo.
    expect(Math.abs(gau.detail[at(19)]!)).toBeGreaterThan(1);
    expect(Math.abs(bil.detail[at(19)]!)).toBeLessThan(0.05);
    // The compressed base spans log10(contrast) = 1 decade.
    expect(bil.factor * (bil.baseMax - bil.baseMin)).toBeCloseTo(1, 5);
    for (let i = 0; i < bil.logL.length; i++)
      expect(bil.base[i]! + bil.detail[i]!).toBeCloseTo(bil.logL[i]!, 5);
  });
});

describe("Reinhard's dodging and burning", () => {
  it('on a uniform image every pixel takes the largest scale and the global value', () => {
    const w = 12;
    const h = 10;
    const rgb = new Float32Array(w * h * 3).fill(3);
    const r = dodgeBurn(rgb, w, h, { key: 0.18, logAverage: 3, phi: 8, eps: 0.05, scales: 6 });
    expect(r.scales[5]).toBeCloseTo(Math.pow(1.6, 5), 12);
    for (let i = 0; i < w * h; i++) {
      expect(r.scale[i]).toBe(5);
      expect(r.Ld[i]).toBeCloseTo(reinhardGlobal(3, 0.18, 3), 5);
    }
  });

  it('near a bright edge it stops at a small scale', () => {
    const w = 48;
    const h = 8;
    const rgb = new Float32Array(w * h * 3);
    for (let y = 0; y < h; y++)
      for (let x = 0; x < w; x++) rgb.fill(x < 24 ? 0.05 : 50, (y * w + x) * 3, (y * w + x) * 3 + 3);
    const r = dodgeBurn(rgb, w, h, { key: 0.18, logAverage: 1.6, phi: 8, eps: 0.05, scales: 8 });
    expect(r.scale[4 * w + 23]).toBeLessThan(r.scale[4 * w + 2]!);
  });
});

describe('local contrast', () => {
  it('is 0 for a flat image and 4/9 inside a checkerboard of 0 and 1 (r = 1)', () => {
    const n = 60;
    expect(localContrast(new Float32Array(n * n).fill(2), n, n, 1)).toBe(0);
    const check = new Float32Array(n * n).map((_, i) => ((i % n) + Math.floor(i / n)) % 2);
    // Edge pixels see repeated neighbours; the interior (94 % of the pixels) has exactly 4/9.
    expect(localContrast(check, n, n, 1)).toBeCloseTo(4 / 9, 1);
  });

  it('scales with the log contrast', () => {
    const n = 20;
    const a = new Float32Array(n * n).map((_, i) => Math.sin(i));
    const b = a.map((v) => 3 * v);
    expect(localContrast(b, n, n, 2)).toBeCloseTo(3 * localContrast(a, n, n, 2), 4);
  });
});
