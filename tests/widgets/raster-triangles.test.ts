import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaults } from '../../src/services/params';
import { params, probe, triangleModel } from '../../src/widgets/raster-triangles/model';

const c = (hi: number): fc.Arbitrary<number> => fc.integer({ min: 0, max: hi });

describe('raster-triangles model', () => {
  it('a triangle and its neighbour across AB never share a pixel, and every sample strictly inside AB goes to exactly one', () => {
    fc.assert(
      fc.property(
        c(15),
        c(11),
        c(15),
        c(11),
        c(15),
        c(11),
        c(15),
        c(11),
        (ax, ay, bx, by, cx, cy, dx, dy) => {
          const p = { ...defaults(params), ax, ay, bx, by, cx, cy, dx, dy, pair: true };
          const m = triangleModel(p);
          // Only C and D on opposite sides of AB make two neighbours (on one side they overlap).
          const side = (x: number, y: number): number =>
            Math.sign((bx - ax) * (y - ay) - (by - ay) * (x - ax));
          fc.pre(side(cx, cy) * side(dx, dy) < 0);
          expect(m.twice).toEqual([]);
          for (const s of m.onShared) expect(s.owner).not.toBe(0);
        },
      ),
      { seed: 99 },
    );
  });

  it('the probe: barycentrics are the edge values over twice the area (worked default example)', () => {
    const p = defaults(params);
    const m = triangleModel(p);
    const r = probe(m.first, { ...p, px: 7, py: 6 });
    expect(r.e).toEqual([20, 20, 28]);
    expect(m.first.area2).toBe(68);
    expect(r.bary?.map((v) => v * 68)).toEqual(
      [20, 28, 20].map((v) => expect.closeTo(v, 9) as unknown as number),
    );
  });
});
