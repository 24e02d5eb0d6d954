// The parallax model: the rays' screen crossings by similar triangles, the sign, the comfort range's limits
// as vergence differences, the dioptre conflict, handles and the link.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/vr-parallax/model';

const start = model.init(defaults(params));

describe('vr-parallax model', () => {
  it('the rays meet the screen where similar triangles say; p is their distance', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 40, max: 80 }),
        fc.integer({ min: 6, max: 120 }),
        fc.integer({ min: 4, max: 240 }),
        (ipd, ds20, do20) => {
          const s = reduce(start, { type: 'set', values: { ipd, ds: ds20 / 20, dobj: do20 / 20 } });
          const v = derive(s);
          // The right eye at x = ipd/2, the object on the axis at depth D_o: at depth D_s the ray is at
          // x = ipd/2 · (1 − D_s/D_o) (the line through (ipd/2, 0) and (0, D_o)).
          const x = (ipd / 2) * (1 - s.ds / s.dobj);
          expect(v.xRight).toBeCloseTo(x, 9);
          expect(v.p).toBeCloseTo(v.xRight - v.xLeft, 9);
          expect(v.sign).toBe(s.dobj > s.ds ? 'positive' : s.dobj < s.ds ? 'negative' : 'zero');
        },
      ),
      { seed: 21 },
    );
  });

  it("the lecture's worked case: object at 1 m, screen at 2 m, 63 mm: p = −63 mm, 0.5 D conflict", () => {
    const v = derive(start);
    expect(v.p).toBeCloseTo(-63, 12);
    expect(v.conflict).toBeCloseTo(0.5, 12);
    expect(v.comfortable).toBe(false);
    const on = derive(reduce(start, { type: 'object', d: 2 }));
    expect(on.p).toBe(0);
    expect(on.comfortable).toBe(true);
  });

  it('the comfort range ends where the vergence differs from the screen’s by the limit', () => {
    const v = derive(reduce(start, { type: 'set', values: { limit: 1.5, ds: 1.5 } }));
    const beta = (d: number): number => (2 * Math.atan(0.063 / (2 * d)) * 180) / Math.PI;
    expect(beta(v.comfort.near) - beta(1.5)).toBeCloseTo(1.5, 9);
    expect(beta(1.5) - beta(v.comfort.far)).toBeCloseTo(1.5, 9);
    expect(derive(reduce(start, { type: 'set', values: { ds: 4 } })).comfort.far).toBe(Infinity);
    // The curve is the formula at every sample.
    v.curveD.forEach((d, i) => expect(v.curveP[i]).toBeCloseTo(63 * (1 - 1.5 / d), 9));
  });

  it('handles round to 5 cm and clamp; the presenter moves the object; the link round trips', () => {
    expect(reduce(start, { type: 'object', d: 3.333 }).dobj).toBe(3.35);
    expect(reduce(start, { type: 'object', d: -4 }).dobj).toBe(0.2);
    expect(reduce(start, { type: 'screen', d: 99 }).ds).toBe(6);
    const p = model.presenter!;
    const s = reduce(start, p.step(start, 1));
    expect(s.dobj).toBe(1.25);
    expect(reduce(s, p.reset(s))).toEqual(start);
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    expect(decodeParams(params, 'dobj=NaN&ds=-').notices).toHaveLength(2);
  });
});
