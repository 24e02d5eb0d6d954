// The blending widget's model: the probe's colour against the formula worked by hand, every order, the
// premultiplied groupings, the reordering actions, clamping and the link.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { coverage, derive, model, params, reduce, ORDERS } from '../../src/widgets/visibility-blending/model';

const start = model.init(defaults(params));

describe('visibility-blending model', () => {
  it('the probe under all three layers: the summary’s formula by hand, A then B then C over white', () => {
    expect(coverage(start.px, start.py)).toEqual(['A', 'B', 'C']);
    const v = derive(start);
    // P1 = 0.5·(1,1,1) + 0.5·(0.9,0.1,0.1) = (0.95, 0.55, 0.55)
    // P2 = 0.5·P1 + 0.5·(0.1,0.7,0.2) = (0.525, 0.625, 0.375)
    // P3 = 0.5·P2 + 0.5·(0.1,0.3,0.9) = (0.3125, 0.4625, 0.6375)
    const c = v.probe.colour;
    expect([c.r, c.g, c.b].map((x) => Number(x.toFixed(6)))).toEqual([0.3125, 0.4625, 0.6375]);
    expect(v.probe.steps.map((s) => s.name)).toEqual(['A', 'B', 'C']);
    // C, B, A: P1 = (0.55, 0.65, 0.95), P2 = (0.325, 0.675, 0.575), P3 = (0.6125, 0.3875, 0.3375)
    const cba = v.orders.find((o) => o.order === 'CBA')!.colour;
    expect([cba.r, cba.g, cba.b].map((x) => Number(x.toFixed(6)))).toEqual([0.6125, 0.3875, 0.3375]);
    expect(v.distinct).toBe(6);
  });

  it('premultiplied "over" grouped from the front and from the back equals the straight blend', () => {
    for (const order of ORDERS) {
      for (const [px, py] of [
        [0.5, 0.52],
        [0.3, 0.7],
        [0.5, 0.75],
        [0.02, 0.02],
      ] as const) {
        const v = derive(
          reduce(start, { type: 'set', values: { order, px, py, aA: 0.3, aB: 0.8, bg: 'grey' } }),
        );
        const { left, right, straight } = v.premul;
        for (const k of ['r', 'g', 'b'] as const) {
          expect(left[k]).toBeCloseTo(right[k], 12);
          expect(left[k]).toBeCloseTo(straight[k], 12);
        }
        expect(left.a).toBeCloseTo(1, 12);
      }
    }
    // Outside every disc: the background, whatever the order.
    const out = derive(reduce(start, { type: 'probe', x: 0.02, y: 0.02 }));
    expect(out.distinct).toBe(1);
    expect(out.probe.colour).toEqual({ r: 1, g: 1, b: 1 });
  });

  it('moving a layer forward and back; the ends do nothing; the presenter cycles the orders', () => {
    const s = reduce(start, { type: 'shift', layer: 'A', by: 1 });
    expect(s.order).toBe('BAC');
    expect(reduce(s, { type: 'shift', layer: 'A', by: -1 }).order).toBe('ABC');
    expect(reduce(start, { type: 'shift', layer: 'C', by: 1 })).toBe(start);
    expect(reduce(start, { type: 'shift', layer: 'A', by: -1 })).toBe(start);
    const p = model.presenter!;
    expect(reduce(start, p.step(start, 1)).order).toBe('ACB');
    expect(reduce(start, p.step(start, -1)).order).toBe('CBA');
  });

  it('the region colours follow the order; clamping, the link and a hostile link', () => {
    const v = derive(start);
    // Mask 0 (no disc) is the background, mask 1 (A only) is A over it.
    expect(v.regionColours[0]).toEqual({ r: 1, g: 1, b: 1 });
    expect(v.regionColours[1]!.r).toBeCloseTo(0.95, 12);
    const moved = reduce(start, { type: 'probe', x: 1.7, y: 0.333 });
    expect([moved.px, moved.py]).toEqual([1, 0.33]);
    const s = reduce(moved, { type: 'set', values: { order: 'CAB', aB: 0.85, bg: 'black' } });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    const bad = decodeParams(params, 'order=ABCD&aA=2&bg=javascript:1');
    expect(bad.notices).toHaveLength(3);
    expect(model.init(bad.values).order).toBe('ABC');
    expect(model.init(bad.values).aA).toBe(1);
  });
});
