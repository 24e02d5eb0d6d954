// Clipping: Cohen-Sutherland against a parametric reference, Sutherland-Hodgman by area and vertices, the near-plane clipper.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  clipPolygonNear,
  clipPolygonPlane,
  cohenSutherland,
  cohenSutherlandSteps,
  nearClipSteps,
  outcode,
  outcodeBits,
  sutherlandHodgman,
  sutherlandHodgmanSteps,
  type ClipRect,
} from '../../src/core';

const R: ClipRect = { xmin: -2, xmax: 3, ymin: -1, ymax: 2 };
const coord = fc.double({ min: -8, max: 8, noNaN: true });
const pt = fc.tuple(coord, coord);

/** The visible parameter range of a + t(b - a), t in [0, 1], from the four half planes (Liang-Barsky style). */
function paramRange(a: [number, number], b: [number, number], r: ClipRect): [number, number] | null {
  let lo = 0;
  let hi = 1;
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  for (const [p, q] of [
    [-dx, a[0] - r.xmin],
    [dx, r.xmax - a[0]],
    [-dy, a[1] - r.ymin],
    [dy, r.ymax - a[1]],
  ] as const) {
    if (p === 0) {
      if (q < 0) return null;
    } else if (p < 0) lo = Math.max(lo, q / p);
    else hi = Math.min(hi, q / p);
  }
  return lo <= hi ? [lo, hi] : null;
}

function area(poly: readonly (readonly [number, number])[]): number {
  let s = 0;
  for (let i = 0; i < poly.length; i++) {
    const p = poly[i] ?? [0, 0];
    const q = poly[(i + 1) % poly.length] ?? [0, 0];
    s += p[0] * q[1] - q[0] * p[1];
  }
  return s / 2;
}

/** Convex hull (monotone chain), counter-clockwise. */
function hull(points: [number, number][]): [number, number][] {
  const ps = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o: number[], a: number[], b: number[]) =>
    ((a[0] ?? 0) - (o[0] ?? 0)) * ((b[1] ?? 0) - (o[1] ?? 0)) -
    ((a[1] ?? 0) - (o[1] ?? 0)) * ((b[0] ?? 0) - (o[0] ?? 0));
  const lower: [number, number][] = [];
  for (const p of ps) {
    while (lower.length >= 2 && cross(lower[lower.length - 2] ?? [], lower[lower.length - 1] ?? [], p) <= 0)
      lower.pop();
    lower.push(p);
  }
  const upper: [number, number][] = [];
  for (const p of [...ps].reverse()) {
    while (upper.length >= 2 && cross(upper[upper.length - 2] ?? [], upper[upper.length - 1] ?? [], p) <= 0)
      upper.pop();
    upper.push(p);
  }
  return [...lower.slice(0, -1), ...upper.slice(0, -1)];
}

/** Inside a counter-clockwise convex polygon (within eps). */
function insideConvex(poly: [number, number][], p: readonly [number, number], eps: number): boolean {
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i] ?? [0, 0];
    const b = poly[(i + 1) % poly.length] ?? [0, 0];
    const c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    if (c < -eps * Math.hypot(b[0] - a[0], b[1] - a[1])) return false;
  }
  return true;
}

/** Area of (polygon ∩ window) by the midpoint rule on a fine grid over the window: independent of the clipper. */
function gridArea(inside: (p: [number, number]) => boolean, r: ClipRect, n: number): number {
  let k = 0;
  const hx = (r.xmax - r.xmin) / n;
  const hy = (r.ymax - r.ymin) / n;
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) if (inside([r.xmin + (i + 0.5) * hx, r.ymin + (j + 0.5) * hy])) k++;
  return k * hx * hy;
}

describe('Cohen-Sutherland', () => {
  it('computes the lecture outcodes (top, bottom, right, left)', () => {
    expect(outcodeBits(outcode(0, 0, R))).toBe('0000');
    expect(outcodeBits(outcode(-5, 5, R))).toBe('1001');
    expect(outcodeBits(outcode(5, -5, R))).toBe('0110');
  });

  it('clips a hand case across two edges, step by step', () => {
    const steps = [...cohenSutherlandSteps([-4, 0], [5, 0], R)];
    expect(steps.map((s) => s.action)).toEqual(['clip', 'clip', 'accept']);
    expect(steps[0]?.edge).toBe(1); // left
    expect(cohenSutherland([-4, 0], [5, 0], R)).toEqual([
      [-2, 0],
      [3, 0],
    ]);
    expect(cohenSutherland([-5, 3], [-3, 5], R)).toBeNull();
  });

  it('keeps exactly the visible part of random segments', () => {
    fc.assert(
      fc.property(pt, pt, (a, b) => {
        const got = cohenSutherland(a, b, R);
        const ref = paramRange(a, b, R);
        const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
        if (ref === null || (ref[1] - ref[0]) * len < 1e-9) {
          if (got !== null)
            expect(Math.hypot(got[1][0] - got[0][0], got[1][1] - got[0][1])).toBeLessThan(1e-6);
          return;
        }
        expect(got).not.toBeNull();
        if (got === null) return;
        const at = (t: number) => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        const [p0, p1] = [at(ref[0]), at(ref[1])];
        for (const [u, v] of [
          [got[0], p0],
          [got[1], p1],
        ] as const) {
          expect(u[0]).toBeCloseTo(v[0] ?? 0, 6);
          expect(u[1]).toBeCloseTo(v[1] ?? 0, 6);
        }
      }),
      { seed: 41, numRuns: 800 },
    );
  });
});

describe('Sutherland-Hodgman', () => {
  it('shows the four cases of the lecture per clip edge', () => {
    const steps = [
      ...sutherlandHodgmanSteps(
        [
          [-4, 0],
          [1, 0],
          [1, 1],
        ],
        R,
      ),
    ];
    expect(steps.map((s) => s.edge)).toEqual(['left', 'right', 'bottom', 'top']);
    const left = steps[0];
    expect(left?.cases.map((c) => c.kind)).toEqual(['in-out', 'out-in', 'in-in']);
    expect(left?.cases[1]?.emitted).toEqual([
      [-2, 0],
      [1, 0],
    ]);
  });

  it('clips a square overlapping a corner to the overlap', () => {
    const out = sutherlandHodgman(
      [
        [2, 1],
        [5, 1],
        [5, 4],
        [2, 4],
      ],
      R,
    );
    expect(Math.abs(area(out))).toBeCloseTo(1, 12);
  });

  it('keeps exactly the inside of random convex polygons: vertices and area', () => {
    fc.assert(
      fc.property(fc.array(pt, { minLength: 3, maxLength: 12 }), (pts) => {
        const poly = hull(pts);
        fc.pre(poly.length >= 3 && area(poly) > 1e-3);
        const out = sutherlandHodgman(poly, R);
        const eps = 1e-9;
        // Every output vertex lies in the window and in the polygon.
        for (const p of out) {
          expect(p[0]).toBeGreaterThanOrEqual(R.xmin - eps);
          expect(p[0]).toBeLessThanOrEqual(R.xmax + eps);
          expect(p[1]).toBeGreaterThanOrEqual(R.ymin - eps);
          expect(p[1]).toBeLessThanOrEqual(R.ymax + eps);
          expect(insideConvex(poly, p, 1e-7)).toBe(true);
        }
        // Every polygon vertex inside the window, and every window corner inside the polygon, survives.
        const has = (q: readonly [number, number]) =>
          out.some((p) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-9);
        for (const p of poly) if (outcode(p[0], p[1], R) === 0) expect(has(p)).toBe(true);
        for (const c of [
          [R.xmin, R.ymin],
          [R.xmax, R.ymin],
          [R.xmax, R.ymax],
          [R.xmin, R.ymax],
        ] as const)
          if (insideConvex(poly, c, -1e-7)) expect(has(c)).toBe(true);
        // The area equals the grid estimate of the intersection (its error is bounded by perimeter · cell).
        const n = 150;
        const ref = gridArea((p) => insideConvex(poly, p, 0), R, n);
        const cell = Math.max((R.xmax - R.xmin) / n, (R.ymax - R.ymin) / n);
        expect(Math.abs(Math.abs(area(out)) - ref)).toBeLessThanOrEqual(16 * cell + 1e-9);
      }),
      { seed: 42, numRuns: 80 },
    );
  });

  it('rejects fewer than 3 vertices and non-finite input', () => {
    expect(() =>
      sutherlandHodgman(
        [
          [0, 0],
          [1, 1],
        ],
        R,
      ),
    ).toThrow(RangeError);
    expect(() =>
      sutherlandHodgman(
        [
          [0, 0],
          [1, NaN],
          [2, 0],
        ],
        R,
      ),
    ).toThrow(RangeError);
  });
});

describe('clipping in homogeneous clip space', () => {
  const v4 = fc.tuple(coord, coord, coord, fc.double({ min: -3, max: 8, noNaN: true }));

  it('keeps the part with z >= -w: inside vertices survive, new ones lie on the plane', () => {
    fc.assert(
      fc.property(fc.array(v4, { minLength: 3, maxLength: 8 }), (poly) => {
        const out = clipPolygonNear(poly);
        for (const p of out) expect(p[2] + p[3]).toBeGreaterThanOrEqual(-1e-9);
        for (const p of poly)
          if (p[2] + p[3] >= 0) expect(out.some((q) => q.every((c, k) => c === p[k]))).toBe(true);
        const fresh = out.filter((q) => !poly.some((p) => q.every((c, k) => c === p[k])));
        for (const q of fresh) expect(Math.abs(q[2] + q[3])).toBeLessThan(1e-9);
        if (poly.every((p) => p[2] + p[3] < 0)) expect(out).toEqual([]);
      }),
      { seed: 43, numRuns: 400 },
    );
  });

  it('interpolates attributes with the same parameter and gives shared edges the same new vertex', () => {
    // x, y, z, w, attribute; the edge a–b crosses z = -w at t = 1/4 from a.
    const a = [0, 0, 1, 3, 10];
    const b = [4, 0, -5, 1, 20];
    const c = [0, 4, 1, 3, 30];
    const d = [4, 4, -5, 1, 40];
    const dst1 = new Float64Array(5 * 5);
    const n1 = clipPolygonPlane([...a, ...b, ...c], 3, 5, [0, 0, 1, 1], dst1);
    const dst2 = new Float64Array(5 * 5);
    const n2 = clipPolygonPlane([...b, ...a, ...d], 3, 5, [0, 0, 1, 1], dst2);
    expect(n1).toBe(4);
    expect(n2).toBe(3);
    const rows = (d: Float64Array, n: number) =>
      Array.from({ length: n }, (_, i) => [...d.subarray(i * 5, i * 5 + 5)]);
    // t = 4 / (4 + 4) = 0.5: (2, 0, -2, 2, 15)
    expect(rows(dst1, n1)).toContainEqual([2, 0, -2, 2, 15]);
    expect(rows(dst2, n2)).toContainEqual([2, 0, -2, 2, 15]);
  });
});

describe('nearClipSteps', () => {
  it('emits, case by case, exactly what clipPolygonNear returns', () => {
    const c = fc.double({ min: -8, max: 8, noNaN: true });
    fc.assert(
      fc.property(fc.array(fc.tuple(c, c, c, c), { minLength: 3, maxLength: 7 }), (poly) => {
        const emitted = [...nearClipSteps(poly)].flatMap((s) => s.emitted);
        expect(emitted).toEqual(clipPolygonNear(poly));
      }),
      { seed: 44, numRuns: 300 },
    );
  });
});
