// Label placement: worked cases and properties of the greedy placer (boxes checked by plain interval arithmetic).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { labelParts, placeLabels } from '../../src/render/labels';

const none = { ax: [], ay: [], n: 0 };

function boxes(
  n: number,
  ax: number[],
  ay: number[],
  w: number[],
  h: number[],
  gap: number[],
  W = 400,
  H = 300,
) {
  const x: number[] = [];
  const y: number[] = [];
  placeLabels(n, ax, ay, w, h, gap, none, 3, W, H, x, y);
  return x.map((l, i) => ({ l, t: y[i] ?? 0, r: l + (w[i] ?? 0), b: (y[i] ?? 0) + (h[i] ?? 0) }));
}
const disjoint = (a: { l: number; t: number; r: number; b: number }, b: typeof a): boolean =>
  a.r <= b.l || b.r <= a.l || a.b <= b.t || b.b <= a.t;

describe('placeLabels', () => {
  it('puts a lone label to the upper right of its point, gap px away', () => {
    const [b] = boxes(1, [100], [100], [30], [12], [6]);
    expect(b).toEqual({ l: 106, t: 82, r: 136, b: 94 });
  });

  it('keeps a label with gap 0 where it was asked to, and moves the others off it', () => {
    // A vertex name set to the upper right of (100, 100) and an edge label whose usual spot is the same place.
    const bs = boxes(2, [100, 94], [100, 106], [20, 30], [12, 12], [0, 6]);
    expect(bs[0]).toEqual({ l: 100, t: 88, r: 120, b: 100 });
    expect(disjoint(bs[0]!, bs[1]!)).toBe(true);
  });

  it('moves a label off the right edge to the left of its point', () => {
    const [b] = boxes(1, [390], [100], [30], [12], [6]);
    expect(b?.r).toBeLessThanOrEqual(390);
  });

  it('gives four labels of one point four corners that do not touch', () => {
    const bs = boxes(
      4,
      [200, 200, 200, 200],
      [150, 150, 150, 150],
      [30, 30, 30, 30],
      [12, 12, 12, 12],
      [6, 6, 6, 6],
    );
    for (let i = 0; i < 4; i++) for (let j = i + 1; j < 4; j++) expect(disjoint(bs[i]!, bs[j]!)).toBe(true);
  });

  it('moves a label whose usual spot covers another point (vertex B beside the edge label)', () => {
    // The second point lies where the first one's label would go.
    const bs = boxes(2, [100, 115], [100, 88], [30, 30], [12, 12], [6, 6]);
    const b0 = bs[0]!;
    expect(115 >= b0.l - 3 && 115 <= b0.r + 3 && 88 >= b0.t - 3 && 88 <= b0.b + 3).toBe(false);
  });

  it('property: labels whose points are far apart all keep the upper-right spot', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 5 }), (n) => {
        const ax = Array.from({ length: n }, (_, i) => 40 + i * 70);
        const ay = ax.map((_, i) => 60 + (i % 2) * 120);
        const w = ax.map(() => 24);
        const h = ax.map(() => 12);
        const g = ax.map(() => 6);
        const bs = boxes(n, ax, ay, w, h, g);
        return bs.every((b, i) => b.l === (ax[i] ?? 0) + 6 && b.b === (ay[i] ?? 0) - 6);
      }),
    );
  });

  it('property: where there is room, no two placed labels overlap', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 60, max: 340 }), fc.integer({ min: 40, max: 260 })), {
          minLength: 1,
          maxLength: 4,
        }),
        (pts) => {
          const n = pts.length;
          const bs = boxes(
            n,
            pts.map((p) => p[0]),
            pts.map((p) => p[1]),
            pts.map(() => 20),
            pts.map(() => 10),
            pts.map(() => 5),
          );
          // Four labels of 20 × 10 always find free corners among 8 spots each on a 400 × 300 canvas.
          for (let i = 0; i < n; i++)
            for (let j = i + 1; j < n; j++) if (!disjoint(bs[i]!, bs[j]!)) return false;
          return true;
        },
      ),
    );
  });
});

describe('labelParts', () => {
  it('lowers what follows "_" (a run or a braced group) and leaves the rest', () => {
    expect(labelParts('E_AB')).toEqual([
      { text: 'E', sub: false },
      { text: 'AB', sub: true },
    ]);
    expect(labelParts('k_{ambient} + 1')).toEqual([
      { text: 'k', sub: false },
      { text: 'ambient', sub: true },
      { text: ' + 1', sub: false },
    ]);
    expect(labelParts('M')).toEqual([{ text: 'M', sub: false }]);
  });
});
