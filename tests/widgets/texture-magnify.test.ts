// The magnification widget's model: the lecture's example, the weights by the hand formula, wrap modes, the link.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { texel } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/texture-magnify/model';

const start = model.init(defaults(params));

describe('texture-magnify model', () => {
  it("the lecture's example: halfway between four texel centres every weight is ¼", () => {
    for (const n of [4, 5, 8, 16]) {
      const s = reduce(reduce(start, { type: 'set', values: { n } }), { type: 'lecture' });
      const v = derive(s);
      expect(v.taps.map((t) => t.weight)).toEqual([0.25, 0.25, 0.25, 0.25]);
      expect(v.allQuarter).toBe(true);
    }
    // The default opens on it: W = 4, (u, v) = (0.5, 0.5), texels (1, 1), (2, 1), (1, 2), (2, 2).
    const v = derive(start);
    expect(v.taps.map((t) => [t.i, t.j])).toEqual([
      [1, 1],
      [2, 1],
      [1, 2],
      [2, 2],
    ]);
    expect(v.texX).toContain('= {1.5}');
  });

  it('the sum of the table equals the hand formula (1−fx)(1−fy)t00 + fx(1−fy)t10 + (1−fx)fy t01 + fx fy t11', () => {
    const u01 = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(u01, u01, fc.integer({ min: 4, max: 16 }), (u, v, n) => {
        const s = reduce(start, { type: 'set', values: { n, pu: u, pv: v, wrap: 'clamp' } });
        const d = derive(s);
        // Independently: texel centres at (i + ½)/W; the cell of centres around the probe.
        const x = s.pu * n - 0.5;
        const y = s.pv * n - 0.5;
        const i = Math.floor(x);
        const j = Math.floor(y);
        const fx = x - i;
        const fy = y - j;
        const t = (a: number, b: number): number[] => texel(d.tex, a, b, 'clamp');
        for (let k = 0; k < 3; k++) {
          const hand =
            (1 - fx) * (1 - fy) * (t(i, j)[k] ?? 0) +
            fx * (1 - fy) * (t(i + 1, j)[k] ?? 0) +
            (1 - fx) * fy * (t(i, j + 1)[k] ?? 0) +
            fx * fy * (t(i + 1, j + 1)[k] ?? 0);
          expect(d.sum[k]).toBeCloseTo(hand, 9);
          expect(d.bilinear[k]).toBeCloseTo(hand, 9);
        }
        expect(d.taps.reduce((a, tp) => a + tp.weight, 0)).toBeCloseTo(1, 12);
      }),
      { seed: 8 },
    );
  });

  it('outside [0, 1] the wrap mode picks the texel that is read', () => {
    const wide = reduce(start, { type: 'set', values: { view: 'wide', pu: 1.1, pv: 0.1 } });
    expect(derive({ ...wide, wrap: 'repeat' }).nearest).toMatchObject({ i: 4, readI: 0 });
    expect(derive({ ...wide, wrap: 'mirror' }).nearest).toMatchObject({ i: 4, readI: 3 });
    expect(derive({ ...wide, wrap: 'clamp' }).nearest).toMatchObject({ i: 4, readI: 3 });
    // Back to the unit window: the probe is pulled inside it.
    const unit = reduce(wide, { type: 'set', values: { view: 'unit' } });
    expect([unit.pu, unit.pv]).toEqual([1, 0.1]);
  });

  it('round-trips through the link and clamps hostile values', () => {
    const s = reduce(start, {
      type: 'set',
      values: { pattern: 'bricks', n: 7, wrap: 'mirror', pu: 0.33, pv: 0.9 },
    });
    const q = encodeParams(params, model.toParams(s));
    const back = model.init(decodeParams(params, q).values);
    expect(back).toEqual(s);
    const bad = reduce(start, { type: 'set', values: { n: 1000, pu: Number.NaN } });
    expect(bad.n).toBe(16);
    expect(bad.pu).toBe(0.5);
    expect(reduce(start, { type: 'probe', u: start.pu, v: start.pv })).toBe(start);
  });
});
