// Lighting tests: Phong hand cases and angle properties, Fresnel against the Cook-Torrance paper's form, G bounds, Beckmann normalisation by numerical integration.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import {
  beckmannD,
  cookTorrance,
  diffuseFactor,
  matterShares,
  f0FromIor,
  fresnelDielectric,
  geometricAttenuation,
  iorFromF0,
  phong,
  phongTerms,
  schlickFresnel,
  type PhongInput,
  type RGB,
} from '../../src/core';

const SEED = { seed: 42 };
const grey = (x: number): RGB => ({ r: x, g: x, b: x });
const DEG = Math.PI / 180;

function input(over: Partial<PhongInput>): PhongInput {
  return {
    normal: [0, 0, 1],
    toLight: [0, 0, 1],
    toViewer: [0, 0, 1],
    ka: grey(0.1),
    kd: { r: 0.6, g: 0.4, b: 0.2 },
    ks: grey(0.5),
    shininess: 10,
    ambient: grey(1),
    light: grey(1),
    ...over,
  };
}

function expectRgb(actual: RGB, expected: RGB, digits = 12): void {
  expect(actual.r).toBeCloseTo(expected.r, digits);
  expect(actual.g).toBeCloseTo(expected.g, digits);
  expect(actual.b).toBeCloseTo(expected.b, digits);
}

const unitVec = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]): [number, number, number] => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l];
  });

describe('Phong', () => {
  it('gives ka*Ia + kd*I + ks*I at normal incidence with the viewer on the normal', () => {
    const res = phong(input({}));
    expectRgb(res.ambient, grey(0.1));
    expectRgb(res.diffuse, { r: 0.6, g: 0.4, b: 0.2 });
    expectRgb(res.specular, grey(0.5));
    expectRgb(res.color, { r: 1.2, g: 1.0, b: 0.8 });
  });

  it('halves the diffuse term for light at 60° and puts the highlight in the mirror direction', () => {
    const l: [number, number, number] = [Math.sin(60 * DEG), 0, Math.cos(60 * DEG)];
    const mirror: [number, number, number] = [-Math.sin(60 * DEG), 0, Math.cos(60 * DEG)];
    const t = phongTerms(input({ toLight: l, toViewer: mirror }));
    expect(t.nDotL).toBeCloseTo(0.5, 15);
    expectRgb(t.diffuse, { r: 0.3, g: 0.2, b: 0.1 });
    expect(vec3.distance(t.r, mirror)).toBeLessThan(1e-15);
    expect(t.rDotV).toBeCloseTo(1, 15);
    expectRgb(t.specular, grey(0.5));
    // seen from the normal instead, r.v = cos 60° = 0.5
    const fromTop = phongTerms(input({ toLight: l }));
    expect(fromTop.specularFactor).toBeCloseTo(0.5 ** 10, 15);
  });

  it('gives no diffuse and no specular light from behind, even when the viewer sits on r', () => {
    const l: [number, number, number] = [0.6, 0, -0.8];
    const t = phongTerms(input({ toLight: l, toViewer: [-0.6, 0, -0.8] }));
    expect(t.nDotL).toBeLessThan(0);
    expect(t.rDotV).toBeCloseTo(1, 12);
    expectRgb(t.diffuse, grey(0));
    expectRgb(t.specular, grey(0));
    expectRgb(t.color, t.ambient);
  });

  it('normalises its vectors first: lengths do not matter', () => {
    const a = phong(input({ normal: [0, 0, 7], toLight: [3, 0, 3], toViewer: [0, -2, 9] }));
    const b = phong(input({ normal: [0, 0, 1], toLight: [1, 0, 1], toViewer: [0, -2 / 9, 1] }));
    expectRgb(a.color, b.color, 14);
  });

  it('makes diffuse kd*I*cos(angle between n and l), by gl-matrix angles, on random directions', () => {
    fc.assert(
      fc.property(unitVec, unitVec, unitVec, (n, l, v) => {
        const t = phongTerms(input({ normal: n, toLight: l, toViewer: v }));
        const cos = Math.cos(vec3.angle(n, l));
        expect(t.diffuse.r).toBeCloseTo(0.6 * Math.max(0, cos), 9);
        // r is l mirrored about n: same angle to n, unit length, l + r along n
        expect(vec3.length(t.r)).toBeCloseTo(1, 12);
        expect(vec3.dot(t.r, n)).toBeCloseTo(vec3.dot(l, n), 12);
        const sum = vec3.add(new Float64Array(3), t.r, l);
        expect(vec3.length(vec3.cross(new Float64Array(3), sum, n))).toBeLessThan(1e-12);
        if (t.nDotL > 0)
          expect(t.specularFactor).toBeCloseTo(Math.max(0, Math.cos(vec3.angle(t.r, v))) ** 10, 9);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('does not clamp: a bright light gives colours above 1', () => {
    expect(phong(input({ light: grey(3) })).color.r).toBeCloseTo(0.1 + 1.8 + 1.5, 12);
  });

  it('rejects a zero normal, a NaN coefficient and a non-positive shininess with a RangeError', () => {
    expect(() => phong(input({ normal: [0, 0, 0] }))).toThrow(/normal must be a non-zero vector/);
    expect(() => phong(input({ kd: { r: Number.NaN, g: 0, b: 0 } }))).toThrow(/kd\.r/);
    expect(() => phong(input({ shininess: 0 }))).toThrow(/shininess must be > 0/);
    expect(() => phong(input({ light: grey(-1) }))).toThrow(/light\.r must be >= 0/);
  });
});

/** The Fresnel term as Cook and Torrance (1982) print it: c = cos θ, g² = η² + c² - 1. */
function cookTorranceFresnel(c: number, eta: number): number {
  const g = Math.sqrt(eta * eta + c * c - 1);
  const a = (g - c) / (g + c);
  const b = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * a * a * (1 + b * b);
}

describe('Fresnel', () => {
  it('gives Schlick F(0°) = f0 and F(90°) = 1, rising in between', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (f0, c) => {
          expect(schlickFresnel(1, f0)).toBeCloseTo(f0, 15);
          expect(schlickFresnel(0, f0)).toBe(1);
          return schlickFresnel(c, f0) >= f0 - 1e-15 && schlickFresnel(c, f0) <= 1;
        },
      ),
      SEED,
    );
  });

  it('computes f0 = ((n - 1)/(n + 1))²: 0.04 for glass (n = 1.5), and inverts it', () => {
    expect(f0FromIor(1.5)).toBeCloseTo(0.04, 15);
    expect(f0FromIor(1)).toBe(0);
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 5, noNaN: true }),
        (n) => Math.abs(iorFromF0(f0FromIor(n)) - n) < 1e-9,
      ),
      SEED,
    );
  });

  it("agrees with Cook and Torrance's form of the exact dielectric Fresnel term", () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 1, noNaN: true }),
        fc.double({ min: 1.01, max: 4, noNaN: true }),
        (c, eta) => {
          return Math.abs(fresnelDielectric(c, eta) - cookTorranceFresnel(c, eta)) < 1e-12;
        },
      ),
      { seed: 42, numRuns: 500 },
    );
  });

  it('meets f0 at normal incidence, 1 at grazing, and total internal reflection past the critical angle', () => {
    expect(fresnelDielectric(1, 1.5)).toBeCloseTo(f0FromIor(1.5), 15);
    expect(fresnelDielectric(0, 1.5)).toBeCloseTo(1, 15);
    // glass to air: eta = 1/1.5, critical angle asin(1/1.5) ≈ 41.8°
    expect(fresnelDielectric(Math.cos(45 * DEG), 1 / 1.5)).toBe(1);
    expect(fresnelDielectric(Math.cos(30 * DEG), 1 / 1.5)).toBeLessThan(1);
  });

  it("stays within 0.04 of the exact term for glass with Schlick's approximation (worst, 0.036, near 85°)", () => {
    for (let deg = 0; deg <= 90; deg++) {
      const c = Math.cos(deg * DEG);
      expect(Math.abs(schlickFresnel(c, 0.04) - fresnelDielectric(c, 1.5))).toBeLessThan(0.04);
    }
  });

  it('rejects f0 outside [0, 1] and a non-positive eta', () => {
    expect(() => schlickFresnel(0.5, 1.2)).toThrow(/f0 must lie in \[0, 1\]/);
    expect(() => fresnelDielectric(0.5, 0)).toThrow(/eta/);
    expect(() => f0FromIor(-1)).toThrow(RangeError);
  });
});

describe('geometric attenuation G', () => {
  it('is 1 at normal incidence and stays in [0, 1] for random light and view directions', () => {
    expect(geometricAttenuation(1, 1, 1, 1)).toBe(1);
    fc.assert(
      fc.property(unitVec, unitVec, (l, v) => {
        const n: [number, number, number] = [0, 0, 1];
        const hs = vec3.add(new Float64Array(3), l, v);
        fc.pre(vec3.length(hs) > 1e-6);
        const h = vec3.normalize(new Float64Array(3), hs);
        const G = geometricAttenuation(vec3.dot(n, h), vec3.dot(n, v), vec3.dot(n, l), vec3.dot(v, h));
        return G >= 0 && G <= 1;
      }),
      SEED,
    );
  });

  it('shadows at grazing light: G = 2(n.h)(n.l)/(v.h) when that is the smallest', () => {
    const l = [Math.sin(85 * DEG), 0, Math.cos(85 * DEG)] as const;
    const v = [0, 0, 1] as const;
    const h = vec3.normalize(new Float64Array(3), vec3.add(new Float64Array(3), l, v));
    const expected = (2 * (h[2] ?? 0) * l[2]) / vec3.dot(v, h);
    expect(geometricAttenuation(h[2] ?? 0, 1, l[2], vec3.dot(v, h))).toBeCloseTo(expected, 14);
    expect(expected).toBeLessThan(1);
  });

  it('rejects v.h <= 0', () => {
    expect(() => geometricAttenuation(1, 1, 1, 0)).toThrow(/vh must be > 0/);
  });
});

/** Simpson's rule on [a, b] with an even number of steps. */
function simpson(f: (x: number) => number, a: number, b: number, steps: number): number {
  const h = (b - a) / steps;
  let s = f(a) + f(b);
  for (let i = 1; i < steps; i++) s += (i % 2 === 1 ? 4 : 2) * f(a + i * h);
  return (s * h) / 3;
}

describe('Beckmann distribution D', () => {
  it('integrates to 1 over the projected hemisphere: ∫ D(h) (n.h) dω = 1', () => {
    for (const m of [0.05, 0.1, 0.3, 0.5, 1, 2]) {
      // dω = sin θ dθ dφ; the φ integral gives 2π
      const integral =
        2 *
        Math.PI *
        simpson((th) => beckmannD(Math.cos(th), m) * Math.cos(th) * Math.sin(th), 0, Math.PI / 2, 20000);
      expect(integral).toBeCloseTo(1, 6);
    }
  });

  it('equals exp(-(tan θ / m)²) / (π m² cos⁴ θ), peaking at 1/(π m²) for h = n', () => {
    expect(beckmannD(1, 0.5)).toBeCloseTo(1 / (Math.PI * 0.25), 14);
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1.5, noNaN: true }),
        fc.double({ min: 0.05, max: 2, noNaN: true }),
        (th, m) => {
          const ref = Math.exp(-((Math.tan(th) / m) ** 2)) / (Math.PI * m * m * Math.cos(th) ** 4);
          return Math.abs(beckmannD(Math.cos(th), m) - ref) <= 1e-9 * Math.max(1, ref);
        },
      ),
      SEED,
    );
  });

  it('is 0 for facets facing away and rejects a roughness <= 0', () => {
    expect(beckmannD(-0.2, 0.3)).toBe(0);
    expect(beckmannD(0, 0.3)).toBe(0);
    expect(() => beckmannD(0.5, 0)).toThrow(/roughness must be > 0/);
  });
});

describe('Cook-Torrance', () => {
  it('gives f0 / (4π m²) at normal incidence, where D = 1/(π m²), F = f0, G = 1', () => {
    const t = cookTorrance({
      normal: [0, 0, 1],
      toLight: [0, 0, 2],
      toViewer: [0, 0, 1],
      roughness: 0.3,
      f0: 0.04,
    });
    expect(t.D).toBeCloseTo(1 / (Math.PI * 0.09), 12);
    expect(t.F).toBeCloseTo(0.04, 15);
    expect(t.G).toBe(1);
    expect(t.specular).toBeCloseTo(0.04 / (4 * Math.PI * 0.09), 12);
    expect(t.radiance).toBeCloseTo(t.specular, 15);
  });

  it('combines its factors as D F G / (4 (n.l)(n.v)) with h the half vector of l and v', () => {
    fc.assert(
      fc.property(unitVec, unitVec, fc.double({ min: 0.05, max: 1, noNaN: true }), (l, v, m) => {
        fc.pre(l[2] > 0.05 && v[2] > 0.05);
        const t = cookTorrance({ normal: [0, 0, 1], toLight: l, toViewer: v, roughness: m, f0: 0.5 });
        const h = vec3.normalize(new Float64Array(3), vec3.add(new Float64Array(3), l, v));
        expect(Math.abs(vec3.dot(t.h, h) - 1)).toBeLessThan(1e-12);
        expect(t.D).toBeCloseTo(beckmannD(h[2] ?? 0, m), 9);
        expect(t.F).toBeCloseTo(schlickFresnel(vec3.dot(v, h), 0.5), 12);
        return Math.abs(t.specular - (t.D * t.F * t.G) / (4 * l[2] * v[2])) <= 1e-9 * Math.max(1, t.specular);
      }),
      SEED,
    );
  });

  it('is dark for light from behind, and uses the exact Fresnel term on request', () => {
    expect(
      cookTorrance({
        normal: [0, 0, 1],
        toLight: [0.6, 0, -0.8],
        toViewer: [0, 0, 1],
        roughness: 0.3,
        f0: 0.04,
      }).specular,
    ).toBe(0);
    const exact = cookTorrance({
      normal: [0, 0, 1],
      toLight: [1, 0, 1],
      toViewer: [-1, 0, 1],
      roughness: 0.3,
      f0: 0.04,
      fresnel: 'dielectric',
    });
    expect(exact.F).toBeCloseTo(fresnelDielectric(Math.cos(45 * DEG), 1.5), 12);
  });

  it('rejects light exactly opposite the viewer (no half vector)', () => {
    expect(() =>
      cookTorrance({ normal: [0, 0, 1], toLight: [1, 0, 0], toViewer: [-1, 0, 0], roughness: 0.3, f0: 0.04 }),
    ).toThrow(RangeError);
  });
});

describe('light meeting matter', () => {
  it('the shares: absorbed is what is left; more than all of the light is refused', () => {
    const m = matterShares(0.1, 0.6, 0);
    expect(m).toMatchObject({ reflected: 0.1, scattered: 0.6, transmitted: 0 });
    expect(m.absorbed).toBeCloseTo(0.3, 12);
    expect(matterShares(0.04, 0, 0.96).absorbed).toBeCloseTo(0, 12);
    expect(() => matterShares(0.5, 0.4, 0.2)).toThrow(/at most 1/);
    expect(() => matterShares(-0.1, 0, 0)).toThrow(RangeError);
    expect(() => matterShares(Number.NaN, 0, 0)).toThrow(RangeError);
  });

  it('property: the four shares always add up to 1', () => {
    const share = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(share, share, share, (a, b, c) => {
        const k = Math.max(1, a + b + c);
        const m = matterShares(a / k, b / k, c / k);
        expect(m.reflected + m.scattered + m.transmitted + m.absorbed).toBeCloseTo(1, 12);
      }),
    );
  });

  it('normalise first: n = (0, 2, 0), l = (3, 3, 0) meet at 45°, cos 45° ≈ 0.7071; the raw dot product is 6', () => {
    expect(diffuseFactor([0, 2, 0], [3, 3, 0], true)).toBeCloseTo(Math.SQRT1_2, 12);
    expect(diffuseFactor([0, 2, 0], [3, 3, 0], false)).toBe(6);
    expect(diffuseFactor([0, 1, 0], [0, -1, 0], true)).toBe(0);
    expect(diffuseFactor([0, 0, 0], [1, 0, 0], true)).toBe(0);
  });

  it('property: normalised, the factor ignores the lengths; raw, it grows with them', () => {
    const c = fc.double({ min: -5, max: 5, noNaN: true });
    const k = fc.double({ min: 0.1, max: 10, noNaN: true });
    fc.assert(
      fc.property(c, c, c, c, c, c, k, (a, b, d, e, f, g, s) => {
        fc.pre(Math.hypot(a, b, d) > 1e-3 && Math.hypot(e, f, g) > 1e-3);
        const n: [number, number, number] = [a, b, d];
        const l: [number, number, number] = [e, f, g];
        const scaled: [number, number, number] = [s * e, s * f, s * g];
        expect(diffuseFactor(n, scaled, true)).toBeCloseTo(diffuseFactor(n, l, true), 9);
        expect(diffuseFactor(n, scaled, false)).toBeCloseTo(s * diffuseFactor(n, l, false), 6);
        const cos = (a * e + b * f + d * g) / (Math.hypot(a, b, d) * Math.hypot(e, f, g));
        expect(diffuseFactor(n, l, true)).toBeCloseTo(Math.max(0, cos), 9);
      }),
    );
  });
});
