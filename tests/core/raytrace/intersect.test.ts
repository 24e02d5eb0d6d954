// Ray-object intersections against closed forms, worked examples and independent references (geometric sphere test, plane-then-inside triangle test).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  discDetail,
  intersectDisc,
  intersectPlane,
  intersectPolygon,
  intersectSphere,
  intersectTriangle,
  planeDetail,
  polygonDetail,
  sphereDetail,
  triangleDetail,
} from '../../../src/core';

type V = [number, number, number];
const SEED = 20261214;
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const len = (a: V): number => Math.hypot(...a);
const at = (o: V, d: V, t: number): V => [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];

// Coordinates on a fine grid in [-10, 10]: fc.double's favourite edge values (0, -0, 5e-324) would make
// most random triangles degenerate.
const coord = fc.integer({ min: -1_000_000, max: 1_000_000 }).map((i) => i / 100_000);
const vec = fc.tuple(coord, coord, coord);
const dir = vec.filter((v) => len(v) > 1e-3);

describe('sphere', () => {
  it('the lecture example: a unit sphere 5 in front of the eye is hit at t = 4, a = 1 for unit d', () => {
    const r = sphereDetail([0, 0, -5], [0, 0, 1], [0, 0, 0], 1);
    expect(r.a).toBe(1);
    expect(r.b).toBe(-10); // 2 d·(e - c)
    expect(r.c).toBe(24); // |e - c|² - r²
    expect(r.discriminant).toBe(4);
    expect(r.roots).toEqual([4, 6]);
    expect(r.t).toBe(4);
    expect(r.which).toBe('near');
    expect(r.point).toEqual([0, 0, -1]);
  });

  it('counts the far root when the origin is inside, the touching root when tangent, nothing behind', () => {
    expect(sphereDetail([0, 0, 0], [0, 0, 1], [0, 0, 0], 2)).toMatchObject({ t: 2, which: 'far' });
    expect(sphereDetail([1, 0, -5], [0, 0, 1], [0, 0, 0], 1)).toMatchObject({
      t: 5,
      which: 'tangent',
      roots: [5],
    });
    expect(intersectSphere([0, 0, 5], [0, 0, 1], [0, 0, 0], 1)).toBeNull();
    expect(intersectSphere([0, 3, -5], [0, 0, 1], [0, 0, 0], 1)).toBeNull();
    expect(sphereDetail([0, 3, -5], [0, 0, 1], [0, 0, 0], 1).roots).toEqual([]);
  });

  it('works with a direction that is not unit length (t scales inversely)', () => {
    expect(intersectSphere([0, 0, -5], [0, 0, 2], [0, 0, 0], 1)).toBe(2);
    expect(sphereDetail([0, 0, -5], [0, 0, 2], [0, 0, 0], 1).a).toBe(4);
  });

  it('respects tMin: roots at or before tMin do not count', () => {
    expect(intersectSphere([0, 0, -5], [0, 0, 1], [0, 0, 0], 1, 4)).toBe(6);
    expect(intersectSphere([0, 0, -5], [0, 0, 1], [0, 0, 0], 1, 6)).toBeNull();
  });

  it('equals the geometric reference (project the centre onto the ray) on random rays', () => {
    fc.assert(
      fc.property(vec, dir, vec, fc.double({ min: 0.1, max: 8, noNaN: true }), (o, d, c, r) => {
        const t = intersectSphere(o, d, c, r);
        // Reference: closest approach tc, half chord th, both in units of |d|.
        const dd = dot(d, d);
        const tc = dot(sub(c, o), d) / dd;
        const h2 = r * r - dot(sub(at(o, d, tc), c), sub(at(o, d, tc), c));
        if (h2 < -1e-9 * r * r) {
          expect(t).toBeNull();
          return;
        }
        if (h2 < 1e-9 * r * r) return; // grazing: either answer is within rounding
        const th = Math.sqrt(h2 / dd);
        const ref = tc - th > 1e-9 ? tc - th : tc + th > 1e-9 ? tc + th : null;
        if (ref === null) {
          expect(t).toBeNull();
          return;
        }
        expect(t).not.toBeNull();
        const tt = t as number;
        expect(Math.abs(tt - ref)).toBeLessThanOrEqual(1e-7 * (1 + Math.abs(ref)));
        // The point recomputed from t lies on the sphere.
        expect(Math.abs(len(sub(at(o, d, tt), c)) - r)).toBeLessThanOrEqual(1e-7 * (1 + len(o) + len(c)));
      }),
      { seed: SEED, numRuns: 500 },
    );
  });

  it('rejects bad input with a RangeError that says what is wrong', () => {
    expect(() => intersectSphere([0, 0, NaN], [0, 0, 1], [0, 0, 0], 1)).toThrow(RangeError);
    expect(() => intersectSphere([0, 0, 0], [0, 0, 0], [0, 0, 0], 1)).toThrow(/zero vector/);
    expect(() => intersectSphere([0, 0, 0], [0, 0, 1], [0, 0, 0], -1)).toThrow(/radius must be >= 0/);
    expect(() => intersectSphere([0, 0, 0], [0, 0, 1], [0, 0, 0], Infinity)).toThrow(RangeError);
    expect(() => intersectSphere([0, 0, 0], [0, 0, 1], [0, 0], 1)).toThrow(/3-vector/);
  });
});

describe('triangle (Cramer)', { timeout: 30_000 }, () => {
  const A: V = [0, 0, 0];
  const B: V = [4, 0, 0];
  const C: V = [0, 4, 0];

  it('a worked example: the matrix [d, A-B, A-C], its determinants and t, beta, gamma', () => {
    const r = triangleDetail([1, 1, 5], [0, 0, -1], A, B, C);
    expect(r.matrix).toEqual([
      [0, -4, 0],
      [0, 0, -4],
      [-1, 0, 0],
    ]);
    expect(r.rhs).toEqual([-1, -1, -5]);
    expect(r.det).toBe(-16);
    expect(r.t).toBe(5);
    expect(r.beta).toBe(0.25);
    expect(r.gamma).toBe(0.25);
    expect(r.alpha).toBe(0.5);
    expect(r.detT / r.det).toBe(5);
    expect(r.detBeta / r.det).toBe(0.25);
    expect(r.detGamma / r.det).toBe(0.25);
    expect(r.tests).toEqual({
      betaNonNegative: true,
      gammaNonNegative: true,
      sumAtMostOne: true,
      tAfterTMin: true,
    });
    expect(r.point).toEqual([1, 1, 0]);
    expect(intersectTriangle([1, 1, 5], [0, 0, -1], A, B, C)).toEqual({ t: 5, beta: 0.25, gamma: 0.25 });
  });

  it('shows which inside test fails', () => {
    expect(triangleDetail([3, 3, 5], [0, 0, -1], A, B, C).tests.sumAtMostOne).toBe(false);
    expect(triangleDetail([-1, 1, 5], [0, 0, -1], A, B, C).tests.betaNonNegative).toBe(false);
    expect(triangleDetail([1, -1, 5], [0, 0, -1], A, B, C).tests.gammaNonNegative).toBe(false);
    expect(triangleDetail([1, 1, 5], [0, 0, 1], A, B, C).tests.tAfterTMin).toBe(false);
    expect(intersectTriangle([1, 1, 5], [0, 0, 1], A, B, C)).toBeNull();
  });

  it('hits both windings and treats a parallel ray or a degenerate triangle as no hit', () => {
    expect(intersectTriangle([1, 1, 5], [0, 0, -1], A, C, B)).toMatchObject({ t: 5 });
    const par = triangleDetail([1, 1, 5], [1, 0, 0], A, B, C);
    expect(par.parallel).toBe(true);
    expect(par.hit).toBe(false);
    expect(intersectTriangle([1, 1, 5], [0, 0, -1], A, B, [8, 0, 0])).toBeNull();
  });

  it('hits the point A + beta (B - A) + gamma (C - A) aimed at, with that beta and gamma', () => {
    const bary = fc
      .tuple(
        fc.double({ min: 0.01, max: 0.98, noNaN: true }),
        fc.double({ min: 0.01, max: 0.98, noNaN: true }),
      )
      .filter(([b, g]) => b + g < 0.99);
    fc.assert(
      fc.property(vec, vec, vec, vec, bary, (a, b, c, o, [beta, gamma]) => {
        const n = cross(sub(b, a), sub(c, a));
        fc.pre(len(n) > 1e-2 * len(sub(b, a)) * len(sub(c, a)) && len(n) > 1e-3);
        const p: V = [0, 1, 2].map((k) => a[k]! + beta * (b[k]! - a[k]!) + gamma * (c[k]! - a[k]!)) as V;
        const d = sub(p, o);
        // Keep the ray clearly off the triangle's plane so the system is well conditioned.
        fc.pre(Math.abs(dot(d, n)) > 1e-2 * len(d) * len(n));
        const r = intersectTriangle(o, d, a, b, c);
        expect(r).not.toBeNull();
        const h = r as { t: number; beta: number; gamma: number };
        expect(h.t).toBeCloseTo(1, 6);
        expect(h.beta).toBeCloseTo(beta, 6);
        expect(h.gamma).toBeCloseTo(gamma, 6);
        const q = at(o, d, h.t);
        for (let k = 0; k < 3; k++) expect(q[k]!).toBeCloseTo(p[k]!, 5);
      }),
      { seed: SEED, numRuns: 400 },
    );
  });

  it('agrees with the reference: plane hit, then the point inside all three edges', () => {
    fc.assert(
      fc.property(vec, vec, vec, vec, dir, (a, b, c, o, d) => {
        const n = cross(sub(b, a), sub(c, a));
        fc.pre(len(n) > 1e-2 * len(sub(b, a)) * len(sub(c, a)) && len(n) > 1e-3);
        fc.pre(Math.abs(dot(d, n)) > 1e-3 * len(d) * len(n));
        const r = intersectTriangle(o, d, a, b, c);
        const t = intersectPlane(o, d, a, n);
        if (t === null) {
          expect(r).toBeNull();
          return;
        }
        const p = at(o, d, t);
        // Signed distances to the three edge lines, in the plane, scaled to the triangle.
        const s = [
          dot(cross(sub(b, a), sub(p, a)), n),
          dot(cross(sub(c, b), sub(p, b)), n),
          dot(cross(sub(a, c), sub(p, c)), n),
        ];
        const margin = 1e-6 * dot(n, n);
        if (s.some((x) => Math.abs(x) < margin)) return; // on an edge: within rounding, either answer
        const inside = s.every((x) => x > 0);
        expect(r !== null).toBe(inside);
        if (r !== null) expect(r.t).toBeCloseTo(t, 6);
      }),
      { seed: SEED, numRuns: 600 },
    );
  });

  it('rejects bad input', () => {
    expect(() => intersectTriangle([0, 0, 0], [0, 0, 0], A, B, C)).toThrow(/zero vector/);
    expect(() => intersectTriangle([0, 0, 0], [0, 0, 1], [NaN, 0, 0], B, C)).toThrow(RangeError);
    expect(() => intersectTriangle([0, 0, 0], [0, 0, 1], A, B, C, NaN)).toThrow(/tMin/);
  });
});

describe('plane, disc and polygon', () => {
  it('the lecture formula t = (p1 - e)·n / (d·n)', () => {
    const r = planeDetail([0, 0, 5], [0, 0, -2], [7, 3, 1], [0, 0, 3]);
    expect(r.numerator).toBe(-12);
    expect(r.denominator).toBe(-6);
    expect(r.t).toBe(2);
    expect(r.point).toEqual([0, 0, 1]);
    expect(intersectPlane([0, 0, 5], [0, 0, -2], [7, 3, 1], [0, 0, 3])).toBe(2);
    expect(intersectPlane([0, 0, 5], [1, 0, 0], [7, 3, 1], [0, 0, 3])).toBeNull();
    expect(intersectPlane([0, 0, 5], [0, 0, 1], [7, 3, 1], [0, 0, 3])).toBeNull();
    expect(() => intersectPlane([0, 0, 5], [0, 0, 1], [7, 3, 1], [0, 0, 0])).toThrow(/normal/);
  });

  it('a random ray meets the plane in a point of the plane', () => {
    fc.assert(
      fc.property(vec, dir, vec, dir, (o, d, p1, n) => {
        const t = intersectPlane(o, d, p1, n);
        if (t === null) return;
        expect(t).toBeGreaterThan(0);
        const q = at(o, d, t);
        expect(Math.abs(dot(sub(q, p1), n)) / len(n)).toBeLessThanOrEqual(
          1e-6 * (1 + len(o) + len(p1) + t * len(d)),
        );
      }),
      { seed: SEED, numRuns: 300 },
    );
  });

  it('disc: inside when |p - center| <= r', () => {
    const hit = discDetail([0.5, 0, 3], [0, 0, -1], [0, 0, 0], [0, 0, 1], 1);
    expect(hit).toMatchObject({ distance: 0.5, inside: true, hit: true, t: 3 });
    const edge = discDetail([1, 0, 3], [0, 0, -1], [0, 0, 0], [0, 0, 1], 1);
    expect(edge.inside).toBe(true);
    const miss = discDetail([1.5, 0, 3], [0, 0, -1], [0, 0, 0], [0, 0, 1], 1);
    expect(miss).toMatchObject({ distance: 1.5, inside: false, hit: false, t: null });
    expect(intersectDisc([0.5, 0, 3], [0, 0, -1], [0, 0, 0], [0, 0, 1], 1)).toBe(3);
    expect(() => discDetail([0, 0, 3], [0, 0, -1], [0, 0, 0], [0, 0, 1], -1)).toThrow(/radius/);
  });

  it('polygon: an L-shaped (concave) hexagon, plane hit then the even-odd test', () => {
    const L: V[] = [
      [0, 0, 0],
      [2, 0, 0],
      [2, 1, 0],
      [1, 1, 0],
      [1, 2, 0],
      [0, 2, 0],
    ];
    expect(polygonDetail([0.5, 1.5, 1], [0, 0, -1], L)).toMatchObject({ inside: true, t: 1, droppedAxis: 2 });
    expect(polygonDetail([1.5, 0.5, 1], [0, 0, -1], L).inside).toBe(true);
    expect(polygonDetail([1.5, 1.5, 1], [0, 0, -1], L)).toMatchObject({
      inside: false,
      t: null,
      crossings: 0,
    });
    expect(intersectPolygon([0.5, 0.5, -2], [0, 0, 1], L)).toBe(2);
    expect(polygonDetail([0.5, 0.5, 1], [0, 0, -1], L).normal).toEqual([0, 0, 1]);
    expect(() => polygonDetail([0, 0, 1], [0, 0, -1], L.slice(0, 2))).toThrow(/at least 3/);
    expect(() =>
      polygonDetail(
        [0, 0, 1],
        [0, 0, -1],
        [
          [0, 0, 0],
          [1, 1, 1],
          [2, 2, 2],
        ],
      ),
    ).toThrow(/degenerate/);
  });

  it('polygon of three vertices agrees with the triangle test (away from edges)', () => {
    fc.assert(
      fc.property(vec, vec, vec, vec, dir, (a, b, c, o, d) => {
        const n = cross(sub(b, a), sub(c, a));
        fc.pre(len(n) > 1e-2 * len(sub(b, a)) * len(sub(c, a)) && len(n) > 1e-2);
        fc.pre(Math.abs(dot(d, n)) > 1e-3 * len(d) * len(n));
        fc.pre(Math.abs(dot(sub(o, a), n)) > 1e-3 * len(n)); // the origin off the plane: t clearly > 0
        const tri = intersectTriangle(o, d, a, b, c);
        const poly = polygonDetail(o, d, [a, b, c]);
        if (tri !== null && (tri.beta < 1e-6 || tri.gamma < 1e-6 || tri.beta + tri.gamma > 1 - 1e-6)) return;
        expect(poly.hit).toBe(tri !== null);
        if (tri !== null) expect(poly.t as number).toBeCloseTo(tri.t, 6);
      }),
      { seed: SEED, numRuns: 400 },
    );
  });
});
