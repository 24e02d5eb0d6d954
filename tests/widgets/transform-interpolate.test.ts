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

describe('the slerp panel: the flip to −q_B and both angles (issue 18.1)', () => {
  const at = (a1: number, a2: number, t: number) => {
    let s = defaultsState();
    for (const [key, value] of [
      ['a1', a1],
      ['b1', 0],
      ['c1', 0],
      ['a2', a2],
      ['b2', 0],
      ['c2', 0],
      ['t', t],
    ] as const)
      s = reduce(s, { type: 'set', key, value });
    return derive(s);
  };

  it('α from 170° to −170°: q_A·q_B < 0, so the panel flips q_B and its numbers give its q(t)', () => {
    const v = at(170, -170, 0.5);
    expect(v.flipped).toBe(true);
    expect(v.flip).toMatch(/q_B → −q_B/);
    // By hand: q_A = (cos 85°; sin 85°, 0, 0), q_B = (cos 85°; −sin 85°, 0, 0) (w ≥ 0), q_A·q_B = cos 170° < 0.
    // −q_B = (−cos 85°; sin 85°, 0, 0); the shorter arc is θ = 10° on the 4D sphere, a 20° turn.
    expect(v.angles).toContain('= 10°');
    expect(v.angles).toContain('2θ = 20°');
    expect(v.texSlerp).toContain('-q_B = ({-0.087};\\ {0.996}, {0}, {0})');
    expect(v.texSlerp).toContain('(-q_B)');
    // The printed formula with −q_B at t = 0.5: sin(5°)/sin(10°)·(q_A − q_B) = (0; 1, 0, 0) — α = 180°.
    expect(v.texSlerp).toContain('q({0.5}) &= ({0};\\ {1}, {0}, {0})');
    expect(v.uniform).toContain('t·2θ = 10°');
  });

  it('without a flip the panel says so and prints q_B as it is', () => {
    const v = at(0, 90, 0.5);
    expect(v.flipped).toBe(false);
    expect(v.flip).toMatch(/≥ 0/);
    expect(v.texSlerp).not.toContain('-q_B');
    // A 90° turn: θ = 45° on the 4D sphere.
    expect(v.angles).toContain('= 45°');
    expect(v.angles).toContain('2θ = 90°');
  });
});
