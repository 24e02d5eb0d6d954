// Tone-mapping benchmarks: a global operator on a 1920×1080 float image against a plain float→byte loop, and the
// fast (piecewise-linear) bilateral filter against the brute-force bilateral on a crop, in the same run.
import { availableParallelism, loadavg } from 'node:os';
import { rate, report, timeInterleaved } from './harness';
import {
  bilateralBrute,
  bilateralFast,
  logAverageLuminance,
  tonemapGlobal,
  type GlobalParams,
} from '../src/core';

const W = 1920;
const H = 1080;

/** A float image with about six decades: a horizontal log ramp times a vertical stripe pattern. */
function hdrImage(w: number, h: number): Float32Array {
  const rgb = new Float32Array(w * h * 3);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const L = Math.pow(10, -3 + (6 * x) / w) * (1 + 0.5 * Math.sin(y * 0.05));
      const o = (y * w + x) * 3;
      rgb[o] = L;
      rgb[o + 1] = 0.8 * L;
      rgb[o + 2] = 0.5 * L;
    }
  }
  return rgb;
}

/** The reference: clamp each float to [0, 1] and store round(255 x), nothing else. */
function plainBytes(out: Uint8ClampedArray, rgb: Float32Array, n: number): void {
  for (let i = 0, o = 0; i < n; i++, o += 4) {
    out[o] = rgb[3 * i]! * 255 + 0.5;
    out[o + 1] = rgb[3 * i + 1]! * 255 + 0.5;
    out[o + 2] = rgb[3 * i + 2]! * 255 + 0.5;
    out[o + 3] = 255;
  }
}

export function runTonemap(): void {
  process.stdout.write(
    `tonemap (load average ${(loadavg()[0] ?? NaN).toFixed(1)} on ${availableParallelism()} cores)\n`,
  );
  const rgb = hdrImage(W, H);
  const n = W * H;
  const out = new Uint8ClampedArray(4 * n);
  const p: GlobalParams = {
    op: 'reinhard',
    k: 1,
    key: 0.18,
    logAverage: logAverageLuminance(rgb),
    Lmax: 1000,
    white: 2,
    bias: 0.85,
    encoding: 'srgb',
    gamma: 2.2,
  };
  const [plain, lum, chan, aces] = timeInterleaved(
    [
      () => plainBytes(out, rgb, n),
      () => tonemapGlobal(out, rgb, p, 'luminance'),
      () => tonemapGlobal(out, rgb, p, 'channel'),
      () => tonemapGlobal(out, rgb, { ...p, op: 'aces' }, 'luminance'),
    ],
    9,
  );
  const ms = (t: { medianMs: number }): string => `${t.medianMs.toFixed(1)} ms`;
  report('plain float→byte loop 1920×1080', `${ms(plain!)}  ${rate(n, plain!.medianMs, 'px')}`);
  report(
    'Reinhard global + sRGB, on luminance',
    `${ms(lum!)}  ${rate(n, lum!.medianMs, 'px')}  ×${(lum!.medianMs / plain!.medianMs).toFixed(2)} the plain loop`,
    { ok: lum!.medianMs < 25, text: '< 25 ms' },
  );
  report(
    'Reinhard global + sRGB, per channel',
    `${ms(chan!)}  ×${(chan!.medianMs / plain!.medianMs).toFixed(2)} the plain loop`,
  );
  report(
    'ACES filmic + sRGB, on luminance',
    `${ms(aces!)}  ×${(aces!.medianMs / plain!.medianMs).toFixed(2)} the plain loop`,
  );
  // The bilateral on log10 L of a 160 × 120 crop (brute force is O(pixels · (6σ)²)).
  const cw = 160;
  const ch = 120;
  const crop = new Float32Array(cw * ch);
  for (let y = 0; y < ch; y++)
    for (let x = 0; x < cw; x++) {
      const i = (y * W + x * 12) * 3;
      crop[y * cw + x] = Math.log10(1e-4 + 0.2126 * rgb[i]! + 0.7152 * rgb[i + 1]! + 0.0722 * rgb[i + 2]!);
    }
  const a = new Float32Array(cw * ch);
  const b = new Float32Array(cw * ch);
  const [fast, brute] = timeInterleaved(
    [() => bilateralFast(a, crop, cw, ch, 4, 0.4), () => bilateralBrute(b, crop, cw, ch, 4, 0.4)],
    3,
  );
  let err = 0;
  for (let i = 0; i < a.length; i++) err = Math.max(err, Math.abs(a[i]! - b[i]!));
  report('bilateral brute force 160×120, σs 4, σr 0.4', ms(brute!));
  report(
    'bilateral fast (Durand-Dorsey levels)',
    `${ms(fast!)}  brute/fast ×${(brute!.medianMs / fast!.medianMs).toFixed(1)}  max |Δ| ${err.toFixed(4)} (log10)`,
  );
}
