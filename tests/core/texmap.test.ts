// Texture parametrisation tests: the mappings' closed forms (poles, equator, seam), map ∘ inverse = id, the
// primitives' own charts, ray–shape hits against closed forms and core intersectSphere, and the stretch
// (singular values against the sphere's metric and against finite differences, → ∞ at the poles).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  chartCount,
  chartOf,
  chartPoint,
  cylindricalInverse,
  cylindricalMap,
  intersectShape,
  intersectSphere,
  MAPPINGS,
  mapPoint,
  mappingStretch,
  ownInverse,
  ownMap,
  planarInverse,
  planarMap,
  polePoints,
  seamPoints,
  SHAPES,
  singularValues2,
  sphericalInverse,
  sphericalMap,
  TORUS_R,
  TORUS_TUBE,
  unmapPoints,
  type Shape,
  type Vec3Tuple,
} from '../../src/core';

const SEED = { seed: 42 };
const dbl = (min: number, max: number) => fc.double({ min, max, noNaN: true });
const TAU = 2 * Math.PI;

function close(a: readonly number[], b: readonly number[], digits = 9): void {
  expect(a.length).toBe(b.length);
  a.forEach((x, i) => expect(x).toBeCloseTo(b[i] ?? Number.NaN, digits));
}

/** How far a point is from the shape's surface (0 on it), written out independently of the module. */
function offSurface(shape: Shape, [x, y, z]: Vec3Tuple): number {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  switch (shape) {
    case 'plane':
      return Math.abs(x) <= 1 + 1e-9 && Math.abs(y) <= 1 + 1e-9 ? Math.abs(z) : 1;
    case 'cube':
      return Math.abs(m - 1);
    case 'sphere':
      return Math.abs(Math.hypot(x, y, z) - 1);
    case 'cylinder': {
      const rho = Math.hypot(x, z);
      const side = Math.abs(y) <= 1 + 1e-9 ? Math.abs(rho - 1) : 1;
      const cap = rho <= 1 + 1e-9 ? Math.abs(Math.abs(y) - 1) : 1;
      return Math.min(side, cap);
    }
    case 'torus':
      return Math.abs(Math.hypot(Math.hypot(x, z) - TORUS_R, y) - TORUS_TUBE);
  }
}

/** The seam distance of u: points with u near 0 or 1 may map to either side. */
const uDist = (a: number, b: number): number => Math.min(Math.abs(a - b), 1 - Math.abs(a - b));

describe('closed forms', () => {
  it('spherical: the front, the sides, the back and the poles', () => {
    close(sphericalMap([0, 0, 1]), [0.5, 0.5]);
    close(sphericalMap([1, 0, 0]), [0.75, 0.5]);
    close(sphericalMap([-1, 0, 0]), [0.25, 0.5]);
    close(sphericalMap([0, 1, 0]), [0.5, 1]);
    close(sphericalMap([0, -2, 0]), [0.5, 0]);
    // 45° up at the front: v = ½ + (π/4)/π = ¾.
    close(sphericalMap([0, 1, 1]), [0.5, 0.75]);
  });
  it('the seam at the back: u jumps from 1 to 0 across x = 0, z < 0', () => {
    expect(sphericalMap([1e-9, 0, -1])[0]).toBeGreaterThan(0.999);
    expect(sphericalMap([-1e-9, 0, -1])[0]).toBeLessThan(0.001);
    expect(cylindricalMap([1e-9, 0.3, -1])[0]).toBeGreaterThan(0.999);
    expect(cylindricalMap([-1e-9, 0.3, -1])[0]).toBeLessThan(0.001);
  });
  it('cylindrical and planar', () => {
    close(cylindricalMap([0, -1, 1]), [0.5, 0]);
    close(cylindricalMap([1, 1, 0]), [0.75, 1]);
    close(planarMap([-1, -1, 5]), [0, 0]);
    close(planarMap([0.5, 0, -3]), [0.75, 0.5]);
  });
  it('the inverses at known points', () => {
    close(sphericalInverse(0.5, 0.5), [0, 0, 1]);
    close(sphericalInverse(0.75, 0.5), [1, 0, 0]);
    close(sphericalInverse(0.3, 1), [0, 1, 0]);
    close(cylindricalInverse(0, 1), [0, 1, -1]);
    close(planarInverse(0.25, 1), [-0.5, 1, 0]);
  });
  it('the origin has no spherical (u, v); NaN is rejected', () => {
    expect(() => sphericalMap([0, 0, 0])).toThrow(RangeError);
    expect(() => planarMap([Number.NaN, 0, 0])).toThrow(RangeError);
    expect(() => sphericalInverse(Number.NaN, 0)).toThrow(RangeError);
  });
});

describe('map ∘ inverse = id', () => {
  const uv = fc.tuple(dbl(0.001, 0.999), dbl(0.001, 0.999));
  it('spherical, cylindrical and planar', () => {
    fc.assert(
      fc.property(uv, ([u, v]) => {
        close(sphericalMap(sphericalInverse(u, v)), [u, v]);
        close(cylindricalMap(cylindricalInverse(u, v)), [u, v]);
        close(planarMap(planarInverse(u, v)), [u, v]);
      }),
      SEED,
    );
  });
  it('inverse ∘ map = id on the unit sphere', () => {
    fc.assert(
      fc.property(fc.tuple(dbl(-1, 1), dbl(-1, 1), dbl(-1, 1)), (q) => {
        const r = Math.hypot(...q);
        fc.pre(r > 0.1 && Math.hypot(q[0], q[2]) > 0.01 * r);
        const p = q.map((c) => c / r);
        const [u, v] = sphericalMap(p as Vec3Tuple);
        close(sphericalInverse(u, v), p);
      }),
      SEED,
    );
  });
  it('every shape: chartPoint and ownMap are inverse on each chart', () => {
    fc.assert(
      fc.property(fc.constantFrom(...SHAPES), uv, fc.nat(5), (shape, [u, v], k) => {
        const chart = k % chartCount(shape);
        const p = chartPoint(shape, chart, u, v);
        if (p === null) return;
        expect(offSurface(shape, p)).toBeLessThan(1e-9);
        // The cylinder's side and cap meet at the rim; elsewhere the chart is the point's own.
        if (shape === 'cylinder' && Math.abs(Math.abs(p[1]) - 1) < 1e-6) return;
        expect(chartOf(shape, p)).toBe(chart);
        const back = ownMap(shape, p);
        expect(uDist(back[0], u)).toBeLessThan(1e-9);
        expect(back[1]).toBeCloseTo(v, 9);
      }),
      SEED,
    );
  });
  it('texture → object → texture: every point unmapPoints finds is on the shape and maps back', () => {
    fc.assert(
      fc.property(fc.constantFrom(...SHAPES), fc.constantFrom(...MAPPINGS), uv, (shape, mapping, [u, v]) => {
        for (const p of unmapPoints(shape, mapping, u, v)) {
          expect(offSurface(shape, p)).toBeLessThan(1e-7);
          if (Math.hypot(p[0], p[2]) < 1e-6) continue; // on the axis u is undefined
          const back = mapPoint(shape, mapping, p);
          expect(uDist(back[0], u)).toBeLessThan(1e-7);
          expect(back[1]).toBeCloseTo(v, 7);
        }
      }),
      { ...SEED, numRuns: 300 },
    );
  });
});

describe('how many points one texture point has', () => {
  it('the cube’s own (u, v): one point per face', () => {
    expect(ownInverse('cube', 0.3, 0.6)).toHaveLength(6);
    expect(unmapPoints('sphere', 'own', 0.3, 0.6)).toHaveLength(1);
  });
  it('planar on the sphere: front and back inside the unit disc, none outside', () => {
    fc.assert(
      fc.property(dbl(0, 1), dbl(0, 1), (u, v) => {
        const r2 = (2 * u - 1) ** 2 + (2 * v - 1) ** 2;
        fc.pre(Math.abs(r2 - 1) > 1e-6);
        const pts = unmapPoints('sphere', 'planar', u, v);
        expect(pts).toHaveLength(r2 < 1 ? 2 : 0);
        if (r2 < 1) close(pts.map((p) => p[2]).sort(), [-Math.sqrt(1 - r2), Math.sqrt(1 - r2)]);
      }),
      SEED,
    );
  });
  it('the torus: two hits where the closed-form quadratic has two roots', () => {
    fc.assert(
      fc.property(dbl(0.01, 0.99), dbl(0.01, 0.99), (u, v) => {
        // Spherical: the ray from the centre at elevation θ meets the tube where s² − 2Rs cos θ + R² − r² = 0.
        const th = Math.PI * (v - 0.5);
        const disc = TORUS_R ** 2 * Math.cos(th) ** 2 - (TORUS_R ** 2 - TORUS_TUBE ** 2);
        fc.pre(Math.abs(disc) > 1e-3);
        const pts = unmapPoints('torus', 'spherical', u, v);
        expect(pts).toHaveLength(disc > 0 ? 2 : 0);
        if (disc > 0) {
          const s = pts.map((p) => Math.hypot(...p)).sort((a, b) => a - b);
          const c = TORUS_R * Math.cos(th);
          close(s, [c - Math.sqrt(disc), c + Math.sqrt(disc)], 8);
        }
        // Cylindrical: the horizontal ray at height h meets it at ρ = R ± √(r² − h²).
        const hgt = 2 * v - 1;
        fc.pre(Math.abs(Math.abs(hgt) - TORUS_TUBE) > 1e-3);
        const cyl = unmapPoints('torus', 'cylindrical', u, v);
        expect(cyl).toHaveLength(Math.abs(hgt) < TORUS_TUBE ? 2 : 0);
      }),
      SEED,
    );
  });
  it('the sphere’s hits equal core intersectSphere', () => {
    fc.assert(
      fc.property(
        fc.tuple(dbl(-3, 3), dbl(-3, 3), dbl(-3, 3)),
        fc.tuple(dbl(-1, 1), dbl(-1, 1), dbl(-1, 1)),
        (o, d) => {
          fc.pre(Math.hypot(...d) > 0.1);
          const ref = intersectSphere(o, d, [0, 0, 0], 1, 1e-9);
          const hits = intersectShape('sphere', o, d);
          if (ref === null) expect(hits).toHaveLength(0);
          else expect(hits[0]?.t).toBeCloseTo(ref, 9);
        },
      ),
      SEED,
    );
  });
  it('a ray through the cube’s centre meets it twice', () => {
    const hits = intersectShape('cube', [0.2, 0.1, -5], [0, 0, 1]);
    close(
      hits.map((h) => h.t),
      [4, 6],
    );
  });
});

describe('stretch', () => {
  it('sphere, spherical: σ = 1/(2π cos θ) across, 1/π along the meridian', () => {
    for (const v of [0.5, 0.6, 0.75, 0.9, 0.99]) {
      const th = Math.PI * (v - 0.5);
      const s = mappingStretch('sphere', 'spherical', sphericalInverse(0.3, v));
      const across = 1 / (TAU * Math.cos(th));
      close([s.sigmaMax, s.sigmaMin], [Math.max(across, 1 / Math.PI), Math.min(across, 1 / Math.PI)]);
      expect(s.area).toBeCloseTo(across / Math.PI, 9);
    }
  });
  it('grows without bound towards the poles and is infinite on them', () => {
    const near = [0.9, 0.99, 0.999, 0.9999].map(
      (v) => mappingStretch('sphere', 'spherical', sphericalInverse(0.2, v)).sigmaMax,
    );
    for (let k = 1; k < near.length; k++) expect(near[k] ?? 0).toBeGreaterThan((near[k - 1] ?? 0) * 5);
    expect(mappingStretch('sphere', 'spherical', [0, 1, 0]).sigmaMax).toBe(Infinity);
    expect(mappingStretch('cylinder', 'cylindrical', [0, 1, 0]).sigmaMax).toBe(Infinity);
  });
  it('the cylinder’s side under cylindrical mapping: 1/(2π) and ½ everywhere', () => {
    const s = mappingStretch('cylinder', 'cylindrical', cylindricalInverse(0.7, 0.4));
    close([s.sigmaMax, s.sigmaMin], [0.5, 1 / TAU]);
  });
  it('planar on the cube’s side face: σ₂ = 0 (one texel column smeared across the face)', () => {
    const s = mappingStretch('cube', 'planar', [1, 0.2, 0.3]);
    expect(s.sigmaMin).toBeCloseTo(0, 12);
    expect(s.sigmaMax).toBeCloseTo(0.5, 12);
  });
  it('matches finite differences of the mapping along the surface (Frobenius norm and determinant)', () => {
    const shapes: Shape[] = ['sphere', 'torus', 'cylinder', 'cube'];
    fc.assert(
      fc.property(
        fc.constantFrom(...shapes),
        fc.constantFrom(...MAPPINGS),
        dbl(0.1, 0.4),
        dbl(0.15, 0.85),
        (shape, mapping, u, v) => {
          // A point on the side, away from seams, poles, edges and rims.
          const p = chartPoint(shape, shape === 'cube' ? 1 : 0, u, v);
          if (p === null) return;
          const st = mappingStretch(shape, mapping, p);
          // Two tangent directions from the shape's own chart, orthonormalised.
          const h = 1e-6;
          const pu = chartPoint(shape, shape === 'cube' ? 1 : 0, u + h, v) as Vec3Tuple;
          const pv = chartPoint(shape, shape === 'cube' ? 1 : 0, u, v + h) as Vec3Tuple;
          const e1 = pu.map((c, k) => c - (p[k] ?? 0));
          const e2 = pv.map((c, k) => c - (p[k] ?? 0));
          // Numeric J in the (non-orthonormal) chart basis, then the metric's Gram matrix G: JᵀJ ~ G⁻¹-weighted.
          const m0 = mapPoint(shape, mapping, p);
          const mu = mapPoint(shape, mapping, pu);
          const mv = mapPoint(shape, mapping, pv);
          const J = [
            [mu[0] - m0[0], mv[0] - m0[0]],
            [mu[1] - m0[1], mv[1] - m0[1]],
          ];
          const g11 = e1.reduce((s, c) => s + c * c, 0);
          const g12 = e1.reduce((s, c, k) => s + c * (e2[k] ?? 0), 0);
          const g22 = e2.reduce((s, c) => s + c * c, 0);
          // det J_surface = det J / √det G; ‖J_surface‖² = tr(J G⁻¹ Jᵀ).
          const detG = g11 * g22 - g12 * g12;
          const detJ = (J[0]?.[0] ?? 0) * (J[1]?.[1] ?? 0) - (J[0]?.[1] ?? 0) * (J[1]?.[0] ?? 0);
          const inv = [
            [g22 / detG, -g12 / detG],
            [-g12 / detG, g11 / detG],
          ];
          let frob = 0;
          for (const row of J) {
            const a = row[0] ?? 0;
            const b = row[1] ?? 0;
            frob += a * a * (inv[0]?.[0] ?? 0) + 2 * a * b * (inv[0]?.[1] ?? 0) + b * b * (inv[1]?.[1] ?? 0);
          }
          expect(st.area).toBeCloseTo(Math.abs(detJ) / Math.sqrt(detG), 4);
          expect(st.sigmaMax ** 2 + st.sigmaMin ** 2).toBeCloseTo(frob, 3);
        },
      ),
      { ...SEED, numRuns: 200 },
    );
  });
  it('singularValues2: a rotated diagonal keeps its values', () => {
    const c = Math.cos(0.7);
    const s = Math.sin(0.7);
    // R · diag(3, 2)
    close(singularValues2(3 * c, -2 * s, 3 * s, 2 * c), [3, 2]);
    close(singularValues2(0, 0, 0, 0), [0, 0]);
  });
});

describe('seams and poles', () => {
  it('the spherical seam on the sphere is the back meridian x = 0, z < 0', () => {
    const pts = seamPoints('sphere', 'spherical', 48);
    expect(pts.length).toBeGreaterThan(40);
    for (const p of pts) {
      expect(Math.abs(p[0])).toBeLessThan(1e-12);
      expect(p[2]).toBeLessThanOrEqual(1e-12);
      expect(offSurface('sphere', p)).toBeLessThan(1e-9);
    }
  });
  it('planar mapping has no seam; the own charts’ borders are seams', () => {
    expect(seamPoints('sphere', 'planar')).toHaveLength(0);
    const cube = seamPoints('cube', 'own', 8);
    for (const p of cube)
      expect(p.filter((c) => Math.abs(Math.abs(c) - 1) < 1e-12).length).toBeGreaterThanOrEqual(2);
  });
  it('the poles: where the axis meets the shape', () => {
    close(polePoints('sphere', 'spherical').flat(), [0, 1, 0, 0, -1, 0]);
    expect(polePoints('torus', 'spherical')).toHaveLength(0);
    expect(polePoints('sphere', 'planar')).toHaveLength(0);
  });
});
