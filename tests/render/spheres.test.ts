// Analytic sphere shading: the inlined per-pixel Phong and Cook-Torrance equal the core; the terms add up; the highlight sits where geometry says.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cookTorrance, diffuseFactor, f0FromIor, phongTerms, type RGB } from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import {
  PHONG_PIXEL,
  cookTorranceRadiance,
  matchedPhongKs,
  matchedShininess,
  phongAtSpherePoint,
  renderMicrofacetSphere,
  renderNormaliseSphere,
  renderPhongSphere,
  spherePoint,
  type PhongMaterial,
} from '../../src/render/spheres';

const SEED = { seed: 7 };
const grey = (x: number): RGB => ({ r: x, g: x, b: x });
const MAT: PhongMaterial = {
  ka: { r: 0.2, g: 0.3, b: 0.4 },
  kd: { r: 0.7, g: 0.5, b: 0.3 },
  ks: grey(0.8),
  shininess: 20,
  ia: 0.3,
  il: 1,
};

const unit = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => x * x + y * y + z * z > 0.01)
  .map(([x, y, z]) => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l] as const;
  });

describe('phongAtSpherePoint', () => {
  it('equals the core phongTerms with v = (0, 0, 1) for any normal and directional light', () => {
    fc.assert(
      fc.property(unit, unit, fc.integer({ min: 1, max: 200 }), (n, l, ns) => {
        const m = { ...MAT, shininess: ns };
        phongAtSpherePoint({ kind: 'directional', x: l[0], y: l[1], z: l[2] }, m, n[0], n[1], n[2]);
        const t = phongTerms({
          normal: [...n],
          toLight: [...l],
          toViewer: [0, 0, 1],
          ka: m.ka,
          kd: m.kd,
          ks: m.ks,
          shininess: ns,
          ambient: grey(m.ia),
          light: grey(m.il),
        });
        const want = [t.ambient, t.diffuse, t.specular].flatMap((c) => [c.r, c.g, c.b]);
        want.forEach((w, i) => expect(PHONG_PIXEL[i]).toBeCloseTo(w, 9));
      }),
      SEED,
    );
  });

  it('a point light gives l = normalize(light − p)', () => {
    const n = [0.6, 0, 0.8] as const;
    phongAtSpherePoint({ kind: 'point', x: 0.6, y: 0, z: 3.8 }, MAT, n[0], n[1], n[2]);
    // l = (0, 0, 3)/3 = (0, 0, 1): n·l = 0.8.
    expect(PHONG_PIXEL[3]).toBeCloseTo(0.7 * 0.8, 12);
  });
});

describe('renderPhongSphere', () => {
  const fb = new Framebuffer(64, 64);
  const light = { kind: 'directional' as const, x: 1, y: 1, z: 1.5 };

  it('the sum is ambient + diffuse + specular in every pixel (to rounding)', () => {
    const parts = (['ambient', 'diffuse', 'specular', 'sum'] as const).map((t) => {
      renderPhongSphere(fb, { extent: 1.1 }, light, { ...MAT, ks: grey(0.3) }, t);
      return Array.from(fb.color, unpackRGBA);
    });
    let checked = 0;
    for (let i = 0; i < fb.color.length; i++) {
      for (let c = 0; c < 3; c++) {
        const s = parts[3]?.[i]?.[c] ?? 0;
        const add = (parts[0]?.[i]?.[c] ?? 0) + (parts[1]?.[i]?.[c] ?? 0) + (parts[2]?.[i]?.[c] ?? 0);
        if (add < 250) {
          expect(Math.abs(s - add)).toBeLessThanOrEqual(2);
          checked++;
        }
      }
    }
    expect(checked).toBeGreaterThan(1000);
  });

  it('pixels outside the disc get the background, inside none does', () => {
    const n = renderPhongSphere(fb, { extent: 1.25 }, light, MAT, 'ambient', 123);
    const out = new Float64Array(3);
    let inside = 0;
    for (let row = 0; row < 64; row++) {
      for (let col = 0; col < 64; col++) {
        const isIn = spherePoint(fb, { extent: 1.25 }, col, row, out);
        if (isIn) inside++;
        expect(fb.color[row * 64 + col] === 123).toBe(!isIn);
      }
    }
    expect(n).toBe(inside);
    // The disc's area is π (32/1.25)² pixels.
    expect(Math.abs(inside - Math.PI * (32 / 1.25) ** 2) / inside).toBeLessThan(0.02);
  });

  it('the brightest diffuse pixel is where the normal points at the light', () => {
    renderPhongSphere(
      fb,
      { extent: 1 },
      { kind: 'directional', x: -0.5, y: 0.5, z: Math.SQRT1_2 },
      { ...MAT, ka: grey(0) },
      'diffuse',
    );
    let best = -1;
    let at = 0;
    fb.color.forEach((p, i) => {
      const [r] = unpackRGBA(p);
      if (r > best) {
        best = r;
        at = i;
      }
    });
    const out = new Float64Array(3);
    spherePoint(fb, { extent: 1 }, at % 64, Math.floor(at / 64), out);
    expect(out[0]).toBeLessThan(-0.3);
    expect(out[1]).toBeGreaterThan(0.3);
  });

  it('a light from behind leaves only the ambient term', () => {
    renderPhongSphere(fb, { extent: 1 }, { kind: 'directional', x: 0, y: 0, z: -1 }, MAT, 'sum');
    const amb = fb.color[32 * 64 + 32];
    renderPhongSphere(fb, { extent: 1 }, { kind: 'directional', x: 0, y: 0, z: -1 }, MAT, 'ambient');
    expect(fb.color[32 * 64 + 32]).toBe(amb);
  });

  it('bad input throws a RangeError before any pixel is written', () => {
    fb.clear(5);
    expect(() =>
      renderPhongSphere(fb, { extent: 1 }, { kind: 'point', x: NaN, y: 0, z: 1 }, MAT, 'sum'),
    ).toThrow(RangeError);
    expect(() =>
      renderPhongSphere(fb, { extent: 1 }, { kind: 'directional', x: 0, y: 0, z: 0 }, MAT, 'sum'),
    ).toThrow(RangeError);
    expect(() => renderPhongSphere(fb, { extent: 1 }, light, { ...MAT, shininess: 0 }, 'sum')).toThrow(
      RangeError,
    );
    expect(() => renderPhongSphere(fb, { extent: 0.5 }, light, MAT, 'sum')).toThrow(RangeError);
    expect(fb.color.every((p) => p === 5)).toBe(true);
  });
});

describe('Cook-Torrance on the sphere', () => {
  it('cookTorranceRadiance is π times the core radiance (exact dielectric Fresnel)', () => {
    fc.assert(
      fc.property(
        unit,
        unit,
        fc.double({ min: 0.05, max: 1, noNaN: true }),
        fc.double({ min: 1.05, max: 3, noNaN: true }),
        (n, l, m, ior) => {
          fc.pre(Math.hypot(l[0], l[1], l[2] + 1) > 1e-3);
          // Keep clear of subnormal dot products, where the core's DFG/(4 n·l n·v)·n·l is 0/0.
          const nl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
          fc.pre(Math.abs(nl) > 1e-9 && Math.abs(n[2]) > 1e-9);
          const core = cookTorrance({
            normal: [...n],
            toLight: [...l],
            toViewer: [0, 0, 1],
            roughness: m,
            f0: f0FromIor(ior),
            fresnel: 'dielectric',
          });
          const mine = cookTorranceRadiance(n[0], n[1], n[2], l[0], l[1], l[2], 0, 0, 1, m, ior);
          expect(mine).toBeCloseTo(Math.PI * core.radiance, 6);
        },
      ),
      SEED,
    );
  });

  it('the matched Phong lobe has the same peak at normal incidence', () => {
    for (const [m, ior] of [
      [0.2, 1.5],
      [0.5, 2.4],
    ] as const) {
      const ct = cookTorranceRadiance(0, 0, 1, 0, 0, 1, 0, 0, 1, m, ior);
      expect(matchedPhongKs(m, ior)).toBeCloseTo(ct, 12);
      // ((1.5 − 1)/(1.5 + 1))² / (4 · 0.04) = 0.04 / 0.16 = 0.25.
      if (m === 0.2) expect(ct).toBeCloseTo(0.25, 12);
    }
    expect(matchedShininess(0.2)).toBeCloseTo(12, 12);
    expect(matchedShininess(2)).toBe(1);
  });

  it('renders without NaN pixels and reports the specular peak', () => {
    const fb = new Framebuffer(48, 48);
    const mat = { kd: grey(0.5), ks: grey(1), ka: grey(0.1), ia: 0.2, il: 1, roughness: 0.3, ior: 1.5 };
    const peakCT = renderMicrofacetSphere(
      fb,
      { extent: 1.05 },
      { kind: 'directional', x: 0, y: 0, z: 1 },
      mat,
      'cook-torrance',
      true,
    );
    const peakP = renderMicrofacetSphere(
      fb,
      { extent: 1.05 },
      { kind: 'directional', x: 0, y: 0, z: 1 },
      mat,
      'phong',
      true,
    );
    expect(peakCT).toBeGreaterThan(0);
    expect(Math.abs(peakCT - peakP) / peakP).toBeLessThan(0.05);
    expect(() =>
      renderMicrofacetSphere(
        fb,
        { extent: 1 },
        { kind: 'directional', x: 0, y: 0, z: 1 },
        { ...mat, roughness: 0 },
        'phong',
      ),
    ).toThrow(RangeError);
  });
});

describe('renderNormaliseSphere (the summary’s "normalise first")', () => {
  const albedo = { r: 1, g: 1, b: 1 };
  it('normalised, nothing exceeds 1; raw with r = 2 and the light 5 away, a large part does', () => {
    const fb = new Framebuffer(64, 64);
    expect(renderNormaliseSphere(fb, 2, [0, 0, 5], true, albedo)).toBe(0);
    expect(renderNormaliseSphere(fb, 2, [0, 0, 5], false, albedo)).toBeGreaterThan(0.5);
    // A tiny radius makes the raw factor small: nothing is clipped, everything is darker than it should be.
    expect(renderNormaliseSphere(fb, 0.25, [0, 0, 2], false, albedo)).toBe(0);
  });

  it('the pixel facing the viewer shows the core’s diffuse factor, normalised and raw', () => {
    const fb = new Framebuffer(65, 65);
    const light: [number, number, number] = [-1, 1.2, 3];
    const r = 0.8;
    // The centre pixel's point is (0, 0, r) up to half a pixel: n = p, l = L − p.
    const n: [number, number, number] = [0, 0, r];
    const l: [number, number, number] = [light[0], light[1], light[2] - r];
    for (const normalise of [true, false]) {
      renderNormaliseSphere(fb, r, light, normalise, albedo);
      const [red] = unpackRGBA(fb.color[32 * 65 + 32] ?? 0);
      const f = Math.min(1, diffuseFactor(n, l, normalise));
      expect(Math.abs((red ?? 0) / 255 - f)).toBeLessThan(0.02);
    }
  });

  it('refuses a non-positive radius and a non-finite light', () => {
    const fb = new Framebuffer(8, 8);
    expect(() => renderNormaliseSphere(fb, 0, [0, 0, 5], true, albedo)).toThrow(RangeError);
    expect(() => renderNormaliseSphere(fb, 1, [0, Number.NaN, 5], true, albedo)).toThrow(RangeError);
  });
});
