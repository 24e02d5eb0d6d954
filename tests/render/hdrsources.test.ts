// The tone-mapping chapter's HDR sources: the ray tracer's float output against its byte output, the ramp against
// its closed form, and the room's dynamic range growing with the sun.
import { describe, expect, it } from 'vitest';
import { hdrStats } from '../../src/core';
import { greyCardImage, rampImage, roomImage, roomScene } from '../../src/render/hdrsources';
import { DEFAULT_OPTIONS, RayTracer, toByte } from '../../src/render/raytracer';
import { classicScene } from '../../src/render/rtscenes';

describe('RayTracer.renderRadiance', () => {
  it('gives the colours renderRows turns into bytes (the same rays), unclamped', () => {
    const w = 24;
    const h = 16;
    for (const scene of [classicScene(60, false), roomScene(2)]) {
      const t = new RayTracer(scene, DEFAULT_OPTIONS);
      const rgba = new Uint8ClampedArray(w * h * 4);
      t.renderRows(w, h, 0, h, rgba);
      const rad = t.renderRadiance(w, h, new Float32Array(w * h * 3));
      for (let i = 0; i < w * h; i++) {
        for (let k = 0; k < 3; k++) expect(toByte(rad[3 * i + k]!)).toBe(rgba[4 * i + k]);
      }
    }
  });

  it('keeps radiance above 1 (the room at sun 2 has pixels above 10)', () => {
    const t = new RayTracer(roomScene(2), DEFAULT_OPTIONS);
    const rad = t.renderRadiance(32, 20, new Float32Array(32 * 20 * 3));
    expect(Math.max(...rad)).toBeGreaterThan(10);
    expect(rad.every((v) => Number.isFinite(v) && v >= 0)).toBe(true);
  });
});

describe('the HDR sources', () => {
  it('the ramp spans six decades: column x has L = 10^(−3 + 6 (x + ½) / W)', () => {
    const img = rampImage(60, 4);
    for (const x of [0, 17, 59]) {
      for (const y of [0, 3]) {
        const i = (y * 60 + x) * 3;
        const L = 0.2126 * img.data[i]! + 0.7152 * img.data[i + 1]! + 0.0722 * img.data[i + 2]!;
        expect(L / Math.pow(10, -3 + (6 * (x + 0.5)) / 60)).toBeCloseTo(1, 5);
      }
    }
  });

  it('the grey card beside its lamp spans almost five decades', () => {
    const st = hdrStats(greyCardImage().data);
    expect(st.max).toBeGreaterThan(1000);
    expect(st.max / st.minPositive).toBeGreaterThan(5e4);
  });

  it('the room spans at least 10⁴ : 1 from sun = 1 on, and more with a stronger sun', () => {
    const r1 = hdrStats(roomImage(1, 64, 40).data);
    const r3 = hdrStats(roomImage(3, 64, 40).data);
    expect(r1.max / r1.minPositive).toBeGreaterThan(1e4);
    expect(r3.max / r3.minPositive).toBeGreaterThan(r1.max / r1.minPositive);
  });
});
