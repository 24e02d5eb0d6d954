import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  model,
  params,
  probe,
  reduce,
  triangleModel,
} from '../../src/widgets/raster-triangles/model';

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

describe('raster-triangles reducer and derive', () => {
  const start = model.init(defaults(params));

  it('a dragged corner or the probe moves, clamped into the grid; the same place is no change', () => {
    const s = reduce(start, { type: 'handle', id: 'd', x: 30, y: -2 });
    expect([s.dx, s.dy]).toEqual([15, 0]);
    expect(reduce(s, { type: 'handle', id: 'd', x: 15, y: 0 })).toBe(s);
    const q = reduce(start, { type: 'handle', id: 'p', x: 7, y: 6 });
    expect([q.px, q.py]).toEqual([7, 6]);
  });

  it('controls: the pair switch and the edge choice; a bad choice falls back to the default', () => {
    const s = reduce(start, { type: 'set', key: 'pair', value: false });
    expect(s.pair).toBe(false);
    expect(reduce(s, { type: 'set', key: 'edge', value: 'BC' }).edge).toBe('BC');
    expect(reduce(s, { type: 'set', key: 'edge', value: 'XY' }).edge).toBe('AB');
    expect(reduce(s, { type: 'set', key: 'ax', value: 3.7 }).ax).toBe(4);
  });

  it('the link round-trips the state', () => {
    const s = { ...start, ax: 3, pair: false, edge: 'CA' as const, px: 1, py: 11 };
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('derive at the worked probe (7, 6): E = (20, 20, 28), 2F = 68, inside triangle 1 only', () => {
    const v = derive({ ...start, px: 7, py: 6 });
    // Subscripts marked _{…} (shown as <sub>, #21.6), never a bare E_AB.
    expect(v.probeText).toMatch(/^E_\{AB\} = 20, E_\{BC\} = 20, E_\{CA\} = 28: /);
    expect(v.texBary).toContain('\\tfrac{{20}}{{68}}');
    expect(v.degenerate).toBe(false);
    expect(v.chosen?.name).toBe('AB');
    // The union counts each pixel once: the two triangles share none.
    expect(v.counts).toContain(String(v.pixels1.length + v.pixels2.length));
  });

  it('a collinear triangle is degenerate: no pixels, no barycentrics, the view says so', () => {
    const v = derive({ ...start, ax: 1, ay: 1, bx: 5, by: 5, cx: 9, cy: 9, pair: false });
    expect(v.degenerate).toBe(true);
    expect(v.pixels1).toEqual([]);
    expect(v.texBary).toContain('\\text{');
  });
});
