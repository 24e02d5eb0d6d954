// Scanline fill against an exact even-odd brute force, and its trace (ET, AET, x_inters) against the fill.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { scanlineEdgeTable, scanlineFill, scanlineSteps, type Span } from '../../../src/core';
import { referenceCoverage, sortedKeys, spanPixels } from './reference';

// Exhaustive boxes and property runs: generous on a machine shared with other jobs.
vi.setConfig({ testTimeout: 60_000 });

const params = { seed: 4711, numRuns: 200 };
type Vertex = [number, number];

const intPolygon = fc.array(fc.tuple(fc.integer({ min: -8, max: 8 }), fc.integer({ min: -8, max: 8 })), {
  minLength: 3,
  maxLength: 9,
});
const quarter = fc.integer({ min: -40, max: 40 }).map((k) => k / 4);
const quarterPolygon = fc.array(fc.tuple(quarter, quarter), { minLength: 3, maxLength: 8 });
const real = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const realPolygon = fc.array(fc.tuple(real, real), { minLength: 3, maxLength: 7 });
// Vertices drawn from a small pool: repeated and shared vertices, collinear runs, self-intersections.
const pool: Vertex[] = [
  [0, 0],
  [4, 0],
  [4, 4],
  [0, 4],
  [2, 2],
  [2, 6],
  [-2, 2],
  [0.5, 3],
  [3.5, 1],
];
const poolPolygon = fc.array(fc.constantFrom(...pool), { minLength: 3, maxLength: 10 });

function checkSpans(spans: Span[]): void {
  for (let i = 0; i < spans.length; i++) {
    const s = spans[i];
    if (s === undefined) continue;
    if (!(s.x0 <= s.x1)) throw new Error(`empty span ${JSON.stringify(s)}`);
    const p = spans[i - 1];
    if (p !== undefined && !(p.y < s.y || (p.y === s.y && p.x1 + 1 < s.x0))) {
      throw new Error(`spans out of order or touching: ${JSON.stringify(p)} ${JSON.stringify(s)}`);
    }
  }
}

function agreesWithReference(polygon: Vertex[]): void {
  const spans = scanlineFill(polygon);
  checkSpans(spans);
  expect(sortedKeys(spanPixels(spans))).toEqual(sortedKeys(referenceCoverage(polygon)));
}

describe('scanlineFill', () => {
  it('covers exactly the even-odd pixels of random integer polygons (self-intersecting, horizontal edges)', () => {
    fc.assert(fc.property(intPolygon, agreesWithReference), params);
  });
  it('covers exactly the even-odd pixels of polygons with quarter-pixel vertices (many exact ties)', () => {
    fc.assert(fc.property(quarterPolygon, agreesWithReference), params);
  });
  it('covers exactly the even-odd pixels of polygons with arbitrary double vertices', () => {
    fc.assert(fc.property(realPolygon, agreesWithReference), params);
  });
  it('covers exactly the even-odd pixels of polygons with repeated and shared vertices', () => {
    fc.assert(fc.property(poolPolygon, agreesWithReference), params);
  });

  it('fills a 4×3 rectangle with its min edges in and its max edges out', () => {
    expect(
      scanlineFill([
        [0, 0],
        [4, 0],
        [4, 3],
        [0, 3],
      ]),
    ).toEqual([
      { y: 0, x0: 0, x1: 3 },
      { y: 1, x0: 0, x1: 3 },
      { y: 2, x0: 0, x1: 3 },
    ]);
  });

  it('leaves the hole of a self-intersecting pentagram empty (even-odd)', () => {
    const star: Vertex[] = [];
    for (let k = 0; k < 5; k++) {
      const a = Math.PI / 2 + (k * 4 * Math.PI) / 5;
      star.push([20 * Math.cos(a), 20 * Math.sin(a)]);
    }
    const px = spanPixels(scanlineFill(star));
    expect(px.has('0,0')).toBe(false);
    expect(px.has('0,15')).toBe(true);
    agreesWithReference(star);
  });

  it('merges spans that touch on one row into one', () => {
    // A thin notch between x = 1.55 and 1.65 on row 2 holds no pixel centre: the even-odd spans [0, 1]
    // and [2, 3] touch and become one.
    const notched: Vertex[] = [
      [0, 0],
      [4, 0],
      [4, 3],
      [1.7, 3],
      [1.6, 1],
      [1.5, 3],
      [0, 3],
    ];
    const row2 = [...scanlineSteps(notched)].find((s) => s.y === 2);
    expect(row2?.pairs.map((p) => [p.x0, p.x1])).toEqual([
      [0, 1],
      [2, 3],
    ]);
    expect(row2?.spans).toEqual([{ y: 2, x0: 0, x1: 3 }]);
    agreesWithReference(notched);
  });

  it("keeps the exact pixel where the lecture's incremental x_inters drifts past an integer (pinned)", () => {
    // Edge (0,0)-(12,36): 1/m = 1/3; after 33 additions x_inters = 11.000000000000002, but x is exactly 11.
    const poly: Vertex[] = [
      [0, 0],
      [40, 0],
      [40, 36],
      [12, 36],
    ];
    const step = [...scanlineSteps(poly)].find((s) => s.y === 33);
    const row = step?.aet.find((r) => r.name === 'DA');
    expect(row?.x_inters).toBe(11.000000000000002);
    expect(row?.x).toBe(11);
    expect(row?.xExact).toEqual({ num: 11, den: 1 });
    expect(row?.xCeil).toBe(11);
    expect(scanlineFill(poly).find((s) => s.y === 33)).toEqual({ y: 33, x0: 11, x1: 39 });
    agreesWithReference(poly);
  });

  it('never reports -0 as a pixel coordinate (pinned: Math.ceil(-0.5) is -0)', () => {
    const spans = scanlineFill([
      [-0.5, -0.5],
      [0.5, -0.5],
      [0.5, 0.5],
      [-0.5, 0.5],
    ]);
    expect(spans).toEqual([{ y: 0, x0: 0, x1: 0 }]);
    expect(Object.is(spans[0]?.y, 0) && Object.is(spans[0]?.x0, 0)).toBe(true);
    const step = [
      ...scanlineSteps([
        [-0.5, -0.5],
        [0.5, -0.5],
        [0.5, 0.5],
        [-0.5, 0.5],
      ]),
    ][0];
    expect(Object.is(step?.y, 0) && Object.is(step?.aet[0]?.xCeil, 0)).toBe(true);
  });

  it('gives nothing for a polygon without area, and rejects bad input with a RangeError', () => {
    expect(
      scanlineFill([
        [0, 0],
        [2, 2],
        [4, 4],
      ]),
    ).toEqual([]);
    expect(
      scanlineFill([
        [0, 0],
        [5, 0],
        [2, 0],
      ]),
    ).toEqual([]);
    expect(() =>
      scanlineFill([
        [0, 0],
        [1, 1],
      ]),
    ).toThrow(RangeError);
    expect(() => scanlineFill([])).toThrow(/at least 3/);
    expect(() =>
      scanlineFill([
        [0, 0],
        [1, NaN],
        [2, 0],
      ]),
    ).toThrow(RangeError);
    expect(() =>
      scanlineFill([
        [0, 0],
        [1, 1],
        [Infinity, 0],
      ]),
    ).toThrow(RangeError);
    expect(() => [
      ...scanlineSteps([
        [0, 0],
        [1, 1],
      ]),
    ]).toThrow(RangeError);
  });
});

describe('scanlineSteps and scanlineEdgeTable', () => {
  const anyPolygon = fc.oneof(intPolygon, quarterPolygon, realPolygon, poolPolygon);

  it('gives the same spans as scanlineFill, one step per scanline from ceil(min y) below max y', () => {
    fc.assert(
      fc.property(anyPolygon, (poly) => {
        const steps = [...scanlineSteps(poly)];
        expect(steps.flatMap((s) => s.spans)).toEqual(scanlineFill(poly));
        const ys = poly.map((p) => p[1]);
        const first = Math.ceil(Math.min(...ys));
        const last = Math.ceil(Math.max(...ys)) - 1;
        expect(steps.map((s) => s.y)).toEqual(
          Array.from({ length: Math.max(0, last - first + 1) }, (_, i) => first + i),
        );
      }),
      params,
    );
  });

  it('keeps the AET sorted by x_inters, with the active edges only and a consistent Next column', () => {
    fc.assert(
      fc.property(anyPolygon, (poly) => {
        const et = scanlineEdgeTable(poly);
        const byId = new Map(et.edges.map((e) => [e.id, e]));
        const active = new Set<number>();
        for (const step of scanlineSteps(poly)) {
          for (const id of step.removed) {
            expect(active.delete(id)).toBe(true);
            expect(byId.get(id)?.y_upper).toBeLessThanOrEqual(step.y);
          }
          for (const id of step.entered) {
            expect(byId.get(id)?.firstScanline).toBe(step.y);
            active.add(id);
          }
          expect(new Set(step.aet.map((r) => r.edge))).toEqual(active);
          step.aet.forEach((r, k) => {
            const e = byId.get(r.edge);
            if (e === undefined) throw new Error('unknown edge');
            expect(e.y_lower <= step.y && step.y < e.y_upper).toBe(true);
            expect(r.next).toBe(step.aet[k + 1]?.edge ?? null);
            const prev = step.aet[k - 1];
            if (prev !== undefined) expect(prev.x_inters).toBeLessThanOrEqual(r.x_inters);
            expect(Math.abs(r.x_inters - r.x)).toBeLessThan(1e-9);
            // ceil is exact: it agrees with Math.ceil wherever x is not within rounding of an integer.
            if (Math.abs(r.x - Math.round(r.x)) > 1e-9) expect(r.xCeil).toBe(Math.ceil(r.x) + 0);
            if (r.xExact !== null) expect(r.xExact.num / r.xExact.den).toBeCloseTo(r.x, 9);
          });
          expect(step.pairs.length * 2).toBe(step.aet.length);
          for (const p of step.pairs) expect(p.empty).toBe(p.x1 < p.x0);
        }
      }),
      params,
    );
  });

  it('sorts the ET by y_lower, lists horizontal edges apart, and links each bucket through Next', () => {
    fc.assert(
      fc.property(anyPolygon, (poly) => {
        const et = scanlineEdgeTable(poly);
        expect(et.edges.length + et.horizontal.length).toBe(poly.length);
        for (const h of et.horizontal) expect(poly[h.id]?.[1]).toBe(poly[(h.id + 1) % poly.length]?.[1]);
        et.edges.forEach((e, k) => {
          const prev = et.edges[k - 1];
          if (prev !== undefined) expect(prev.y_lower <= e.y_lower).toBe(true);
          expect(e.y_lower).toBeLessThan(e.y_upper);
          expect(e.invM).toBeCloseTo((e.x_upper - e.x_lower) / (e.y_upper - e.y_lower), 9);
          if (e.next !== null)
            expect(et.edges.find((f) => f.id === e.next)?.firstScanline).toBe(e.firstScanline);
        });
      }),
      params,
    );
  });

  it('shows 1/m as an exact fraction for integer vertices, 0 for a vertical edge', () => {
    const et = scanlineEdgeTable([
      [0, 0],
      [6, 4],
      [6, 8],
      [0, 8],
    ]);
    expect(et.integerVertices).toBe(true);
    const ab = et.edges.find((e) => e.name === 'AB');
    expect(ab).toMatchObject({
      y_lower: 0,
      x_lower: 0,
      y_upper: 4,
      invM: 1.5,
      invMExact: { num: 3, den: 2 },
    });
    expect(et.edges.find((e) => e.name === 'BC')?.invM).toBe(0);
    expect(et.horizontal.map((h) => h.name)).toEqual(['CD']);
    // AB and DA both enter at y = 0: one ET bucket, AB first (same y_lower and x_lower, smaller id).
    expect(ab?.next).toBe(3);
    expect(et.edges.find((e) => e.name === 'DA')?.next).toBe(null);
    expect(
      scanlineEdgeTable([
        [0, 0.5],
        [3, 1],
        [1, 2],
      ]).integerVertices,
    ).toBe(false);
  });
});
