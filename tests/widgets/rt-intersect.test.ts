// The "Rays and intersections" model: the cross-section objects give the hits a hand computation gives.
import { describe, expect, it } from 'vitest';
import { defaults } from '../../src/services/params';
import { analyse, hitT, moveHandle, params } from '../../src/widgets/rt-intersect/model';

const base = defaults(params);

describe('rt-intersect model', () => {
  it('a ray along +x from (-4, 0) hits a unit circle at (2, 0) at t = 5 (d = 1 per unit)', () => {
    const a = analyse({ ...base, shape: 'sphere', ex: -4, ey: 0, ax: -3, ay: 0, px: 2, py: 0, qx: 3, qy: 0 });
    expect(a.r.t).toBeCloseTo(5, 12);
    if (a.shape !== 'sphere') throw new Error('shape');
    // a = 1, b = 2·(1)(−6) = −12, c = 36 − 1 = 35, disc = 144 − 140 = 4: roots 5 and 7.
    expect([a.r.a, a.r.b, a.r.c, a.r.discriminant]).toEqual([1, -12, 35, 4]);
    expect(a.r.roots).toEqual([5, 7]);
  });

  it('the standing triangle is hit where its z = 0 section is: halfway between base edge and apex', () => {
    // P = (0, -2), Q = (0, 2): section from (0, -1) to (0, 1). A ray at height 0.9 hits, 1.1 misses.
    const p = { ...base, shape: 'triangle' as const, px: 0, py: -2, qx: 0, qy: 2, ex: -3, ax: -2 };
    expect(hitT(analyse({ ...p, ey: 0.9, ay: 0.9 }))).toBeCloseTo(3, 12);
    expect(hitT(analyse({ ...p, ey: 1.1, ay: 1.1 }))).toBeNull();
  });

  it('disc and square: plane hit, then the inside test against the radius', () => {
    const p = { ...base, px: 0, py: 0, qx: 0, qy: 1, ex: -3, ax: -2 };
    for (const shape of ['disc', 'square'] as const) {
      expect(analyse({ ...p, shape, ey: 0.5, ay: 0.5 }).r.t).toBeCloseTo(3, 12);
      expect(analyse({ ...p, shape, ey: 1.5, ay: 1.5 }).r.t).toBeNull();
    }
  });

  it('a zero direction (aim on the eye) is a RangeError for the message area, not NaN', () => {
    expect(() => analyse({ ...base, ax: base.ex, ay: base.ey })).toThrow(RangeError);
  });

  it('dragging the object anchor moves the whole object', () => {
    const m = moveHandle(base, 'p', base.px + 1, base.py);
    expect(m.qx - m.px).toBeCloseTo(base.qx - base.px, 12);
  });
});
