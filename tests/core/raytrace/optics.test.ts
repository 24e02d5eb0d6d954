// Reflection, refraction (Snell's law, total internal reflection), Fresnel (Schlick against the exact equations) and the supersampling patterns.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  fresnelAmplitudes,
  fresnelExact,
  jitteredSamples,
  mulberry32,
  poissonDefaultDistance,
  poissonDisc,
  randomSamples,
  reflect,
  refract,
  regularGrid,
  rotatedGrid,
  samplePattern,
  schlick,
  type SamplePatternKind,
} from '../../../src/core';

type V = [number, number, number];
const SEED = 77;
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: V): number => Math.hypot(...a);
const unit = (a: V): V => [a[0] / len(a), a[1] / len(a), a[2] / len(a)];
const cross = (a: V, b: V): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

const coord = fc.integer({ min: -100_000, max: 100_000 }).map((i) => i / 10_000);
const dir = fc.tuple(coord, coord, coord).filter((v) => len(v) > 0.05);

describe('reflect', () => {
  it('mirrors about the normal: 45° in, 45° out', () => {
    const r = reflect([1, -1, 0], [0, 1, 0]);
    expect(r).toEqual([1, 1, 0]);
    expect(reflect([1, -1, 0], [0, 5, 0])).toEqual([1, 1, 0]); // the normal is normalised first
  });

  it('keeps the length and the tangential part, flips the normal part', () => {
    fc.assert(
      fc.property(dir, dir, (d, n) => {
        const r = reflect(d, n);
        const nn = unit(n);
        expect(len(r)).toBeCloseTo(len(d), 9);
        expect(dot(r, nn)).toBeCloseTo(-dot(d, nn), 9);
        const tr = cross(r, nn);
        const td = cross(d, nn);
        for (let k = 0; k < 3; k++) expect(tr[k]!).toBeCloseTo(td[k]!, 9);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
});

describe('refract', () => {
  it("obeys Snell's law n1 sin θ1 = n2 sin θ2, stays in the plane of incidence and crosses the surface", () => {
    const index = fc.integer({ min: 100, max: 250 }).map((i) => i / 100);
    fc.assert(
      fc.property(dir, dir, index, index, (d, n, n1, n2) => {
        const dd = unit(d);
        let nn = unit(n);
        fc.pre(Math.abs(dot(dd, nn)) > 1e-3);
        if (dot(dd, nn) > 0) nn = [-nn[0], -nn[1], -nn[2]]; // the normal facing the incoming ray
        const cos1 = -dot(dd, nn);
        const sin1 = Math.sqrt(Math.max(0, 1 - cos1 * cos1));
        const t = refract(d, n, n1 / n2);
        if ((n1 / n2) * sin1 > 1 + 1e-9) {
          expect(t).toBeNull();
          return;
        }
        if ((n1 / n2) * sin1 > 1 - 1e-9) return; // at the critical angle: either answer
        expect(t).not.toBeNull();
        const tt = t as V;
        expect(len(tt)).toBeCloseTo(1, 9);
        expect(dot(tt, nn)).toBeLessThan(0); // on the far side
        const cos2 = -dot(tt, nn);
        const sin2 = Math.sqrt(Math.max(0, 1 - cos2 * cos2));
        expect(n1 * sin1).toBeCloseTo(n2 * sin2, 7);
        expect(dot(tt, cross(dd, nn))).toBeCloseTo(0, 9); // coplanar with d and n
      }),
      { seed: SEED, numRuns: 500 },
    );
  });

  it('passes straight through when eta = 1 or along the normal', () => {
    const t = refract([1, -2, 0], [0, 1, 0], 1) as V;
    const u = unit([1, -2, 0]);
    for (let k = 0; k < 3; k++) expect(t[k]!).toBeCloseTo(u[k]!, 12);
    expect(refract([0, -1, 0], [0, 1, 0], 1.5)).toEqual([0, -1, 0]);
  });

  it('total internal reflection from glass into air beyond the critical angle asin(1/1.5) ≈ 41.8°', () => {
    const ray = (deg: number): V => [Math.sin((deg * Math.PI) / 180), -Math.cos((deg * Math.PI) / 180), 0];
    expect(refract(ray(41), [0, 1, 0], 1.5)).not.toBeNull();
    expect(refract(ray(42), [0, 1, 0], 1.5)).toBeNull();
    expect(refract(ray(89), [0, 1, 0], 1 / 1.5)).not.toBeNull(); // air into glass: never
    expect(() => refract([0, -1, 0], [0, 1, 0], 0)).toThrow(/eta/);
  });
});

describe('Fresnel', () => {
  it('at normal incidence Schlick and the exact equations both give R0 = ((n1 - n2)/(n1 + n2))²', () => {
    expect(fresnelExact(1, 1, 1.5)).toBeCloseTo(0.04, 12);
    expect(schlick(1, 1, 1.5)).toBeCloseTo(0.04, 12);
    fc.assert(
      fc.property(fc.integer({ min: 100, max: 300 }), fc.integer({ min: 100, max: 300 }), (a, b) => {
        const n1 = a / 100;
        const n2 = b / 100;
        expect(schlick(1, n1, n2)).toBeCloseTo(fresnelExact(1, n1, n2), 12);
      }),
      { seed: SEED },
    );
  });

  it('at grazing incidence both go to 1; beyond the critical angle both are 1', () => {
    expect(schlick(0, 1, 1.5)).toBe(1);
    expect(fresnelExact(0, 1, 1.5)).toBe(1);
    expect(fresnelExact(1e-6, 1, 1.33)).toBeGreaterThan(0.999);
    expect(schlick(1e-6, 1, 1.33)).toBeGreaterThan(0.999);
    const cos60 = Math.cos(Math.PI / 3); // 60° > 41.8°, the critical angle of glass into air
    expect(fresnelExact(cos60, 1.5, 1)).toBe(1);
    expect(schlick(cos60, 1.5, 1)).toBe(1);
  });

  it('stays in [0, 1] and Schlick stays close to the exact value (within 0.06 for air, water, glass)', () => {
    for (let i = 0; i <= 100; i++) {
      const c = i / 100;
      for (const [n1, n2] of [
        [1, 1.5],
        [1.5, 1],
        [1, 1.33],
      ] as const) {
        const e = fresnelExact(c, n1, n2);
        const s = schlick(c, n1, n2);
        expect(e).toBeGreaterThanOrEqual(0);
        expect(e).toBeLessThanOrEqual(1);
        expect(s).toBeGreaterThanOrEqual(0);
        expect(s).toBeLessThanOrEqual(1);
        expect(Math.abs(s - e)).toBeLessThan(0.06);
      }
    }
  });

  it("at Brewster's angle (tan θ = n2/n1) the p-polarised part vanishes: R = rs²/2", () => {
    const th = Math.atan(1.5);
    const cosT = Math.cos(Math.asin(Math.sin(th) / 1.5));
    const rs = (Math.cos(th) - 1.5 * cosT) / (Math.cos(th) + 1.5 * cosT);
    expect(fresnelExact(Math.cos(th), 1, 1.5)).toBeCloseTo((rs * rs) / 2, 12);
  });

  it('rejects a cosine outside [0, 1] and non-positive indices', () => {
    expect(() => schlick(1.5, 1, 1.5)).toThrow(/cosTheta/);
    expect(() => fresnelExact(-0.1, 1, 1.5)).toThrow(/cosTheta/);
    expect(() => fresnelExact(0.5, 0, 1.5)).toThrow(/refractive/);
    expect(() => schlick(NaN, 1, 1.5)).toThrow(RangeError);
  });
});

describe('sampling patterns', () => {
  const inUnit = (ps: Array<[number, number]>): boolean =>
    ps.every(([x, y]) => x >= 0 && x < 1 && y >= 0 && y < 1);

  it('mulberry32 is reproducible and stays in [0, 1)', () => {
    const a = mulberry32(5);
    const b = mulberry32(5);
    const xs = Array.from({ length: 1000 }, () => a());
    expect(xs).toEqual(Array.from({ length: 1000 }, () => b()));
    expect(xs.every((x) => x >= 0 && x < 1)).toBe(true);
    expect(mulberry32(6)()).not.toBe(mulberry32(5)());
    expect(Math.abs(xs.reduce((s, x) => s + x, 0) / 1000 - 0.5)).toBeLessThan(0.05);
    expect(() => mulberry32(0.5)).toThrow(RangeError);
  });

  it('regular grid: the n × n cell centres', () => {
    expect(regularGrid(2)).toEqual([
      [0.25, 0.25],
      [0.75, 0.25],
      [0.25, 0.75],
      [0.75, 0.75],
    ]);
    expect(regularGrid(1)).toEqual([[0.5, 0.5]]);
  });

  it('jittered: exactly one sample in each of the n × n cells', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 12 }), fc.integer(), (n, seed) => {
        const ps = jitteredSamples(n, seed);
        expect(ps).toHaveLength(n * n);
        expect(inUnit(ps)).toBe(true);
        const cells = new Set(ps.map(([x, y]) => Math.floor(y * n) * n + Math.floor(x * n)));
        expect(cells.size).toBe(n * n);
      }),
      { seed: SEED, numRuns: 100 },
    );
  });

  it('rotated grid: RGSS for n = 2, and one sample in each of the n² columns and rows', () => {
    expect(rotatedGrid(2)).toEqual([
      [0.125, 0.625],
      [0.625, 0.875],
      [0.375, 0.125],
      [0.875, 0.375],
    ]);
    for (let n = 1; n <= 8; n++) {
      const ps = rotatedGrid(n);
      expect(ps).toHaveLength(n * n);
      expect(inUnit(ps)).toBe(true);
      expect(new Set(ps.map(([x]) => Math.floor(x * n * n))).size).toBe(n * n);
      expect(new Set(ps.map(([, y]) => Math.floor(y * n * n))).size).toBe(n * n);
    }
  });

  it('random: the count asked for, in [0, 1)², reproducible from the seed', () => {
    const ps = randomSamples(500, 3);
    expect(ps).toHaveLength(500);
    expect(inUnit(ps)).toBe(true);
    expect(randomSamples(500, 3)).toEqual(ps);
    expect(randomSamples(500, 4)).not.toEqual(ps);
  });

  it('Poisson disc: no two samples closer than the minimum distance, and the count reached', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 64 }), fc.integer(), (count, seed) => {
        const ps = poissonDisc(count, seed);
        expect(ps).toHaveLength(count);
        expect(inUnit(ps)).toBe(true);
        const r = poissonDefaultDistance(count);
        for (let i = 0; i < ps.length; i++) {
          for (let j = 0; j < i; j++) {
            const [ax, ay] = ps[i]!;
            const [bx, by] = ps[j]!;
            expect(Math.hypot(ax - bx, ay - by)).toBeGreaterThanOrEqual(r);
          }
        }
      }),
      { seed: SEED, numRuns: 60 },
    );
    // Too large a distance for the count: it returns what fits (at most 4 samples 0.7 apart fit).
    expect(poissonDisc(50, 1, 0.7).length).toBeLessThanOrEqual(4);
  });

  it('samplePattern dispatches by kind and asks grid kinds for a square count', () => {
    const kinds: SamplePatternKind[] = ['regular', 'random', 'jittered', 'rotated', 'poisson'];
    for (const kind of kinds) {
      const ps = samplePattern(kind, 16, 9);
      expect(ps).toHaveLength(16);
      expect(inUnit(ps)).toBe(true);
      expect(samplePattern(kind, 16, 9)).toEqual(ps);
    }
    expect(samplePattern('rotated', 4, 0)).toEqual(rotatedGrid(2));
    expect(() => samplePattern('jittered', 5, 1)).toThrow(/square sample count/);
    expect(samplePattern('random', 5, 1)).toHaveLength(5);
    expect(() => samplePattern('random', 0, 1)).toThrow(RangeError);
  });
});

describe('fresnelAmplitudes', () => {
  it('normal incidence: r_s = (n1 − n2)/(n1 + n2) = −r_p; Brewster: r_p = 0; the mean of the squares is F', () => {
    const a = fresnelAmplitudes(1, 1, 1.5);
    expect(a?.rs).toBeCloseTo(-0.2, 12);
    expect(a?.rp).toBeCloseTo(0.2, 12);
    // Brewster's angle tan θ_B = n2 / n1: the p-polarised light is not reflected at all.
    const thetaB = Math.atan(1.5);
    const b = fresnelAmplitudes(Math.cos(thetaB), 1, 1.5);
    expect(b?.rp).toBeCloseTo(0, 12);
    // Snell from the returned cos θt.
    expect(Math.sin(thetaB)).toBeCloseTo(1.5 * Math.sqrt(1 - (b?.cosT ?? 0) ** 2), 12);
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 1, max: 2.5, noNaN: true }),
        (c, n) => {
          const r = fresnelAmplitudes(c, 1, n);
          if (r === null) return;
          expect((r.rs ** 2 + r.rp ** 2) / 2).toBeCloseTo(fresnelExact(c, 1, n), 12);
        },
      ),
      { seed: 18 },
    );
    // Beyond the critical angle going out of glass: total internal reflection.
    expect(fresnelAmplitudes(Math.cos((60 * Math.PI) / 180), 1.5, 1)).toBeNull();
  });
});
