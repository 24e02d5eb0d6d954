import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  defaultsState,
  derive,
  model,
  params,
  reduce,
  T_STEPS,
} from '../../src/widgets/transform-interpolate/model';

describe('interpolating rotations: the runtime model', () => {
  it('seek sets t in twentieths, clamped into [0, 1]; the same t changes nothing', () => {
    const s = defaultsState();
    expect(reduce(s, { type: 'seek', to: 5 }).p.t).toBe(0.25);
    expect(reduce(s, { type: 'seek', to: 99 }).p.t).toBe(1);
    expect(reduce(s, { type: 'seek', to: -4 }).p.t).toBe(0);
    expect(reduce(s, { type: 'seek', to: NaN }).p.t).toBe(0);
    expect(reduce(s, { type: 'seek', to: T_STEPS / 2 })).toBe(s);
    expect(reduce(s, { type: 'set', key: 'a1', value: s.p.a1 })).toBe(s);
  });

  it('fields clamp to the table: β stays in [−90°, 90°], NaN falls back', () => {
    const s = reduce(defaultsState(), { type: 'set', key: 'b1', value: 400 });
    expect(s.p.b1).toBe(90);
    const n = reduce(defaultsState(), { type: 'set', key: 't', value: NaN });
    expect(Number.isFinite(n.p.t)).toBe(true);
  });

  it('presenter: → walks t up by 1/20, Home goes back to t = 0', () => {
    const pres = model.presenter;
    if (pres === undefined) throw new Error('no presenter');
    let s = defaultsState();
    s = reduce(s, pres.step(s, 1));
    expect(s.p.t).toBeCloseTo(0.55, 12);
    s = reduce(s, pres.reset(s));
    expect(s.p.t).toBe(0);
    expect(derive(s).frame).toBe(0);
  });

  it('the link round-trips every state', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -180, max: 180 }),
        fc.integer({ min: -90, max: 90 }),
        fc.nat(20),
        (a, b, k) => {
          let s = reduce(defaultsState(), { type: 'set', key: 'a2', value: a });
          s = reduce(s, { type: 'set', key: 'b2', value: b });
          s = reduce(s, { type: 'seek', to: k });
          const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
          expect(back.p).toEqual(s.p);
        },
      ),
      { seed: 31 },
    );
  });

  it('derive: a quarter turn about z, by hand — both methods agree at the ends, slerp turns t·90°', () => {
    let s = defaultsState();
    for (const [key, value] of [
      ['a1', 0],
      ['b1', 0],
      ['c1', 0],
      ['a2', 0],
      ['b2', 0],
      ['c2', 90],
    ] as const)
      s = reduce(s, { type: 'set', key, value });
    s = reduce(s, { type: 'seek', to: 10 });
    const v = derive(s);
    // Rz(45°): the x-axis goes to (cos 45°, sin 45°, 0).
    expect(v.slerpR[0]).toBeCloseTo(Math.SQRT1_2, 9);
    expect(v.slerpR[1]).toBeCloseTo(Math.SQRT1_2, 9);
    expect(v.lerpR[1]).toBeCloseTo(Math.SQRT1_2, 9);
    expect(v.turnedSlerp).toMatch(/45/);
    expect(v.uniform).toMatch(/45/);
    expect(v.frame).toBe(10);
    expect(v.lerpPath).toHaveLength(65 * 3);
  });
});
