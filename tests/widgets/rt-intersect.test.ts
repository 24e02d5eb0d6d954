// The "Rays and intersections" model: the cross-section objects give the hits a hand computation gives.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { segmentDetail } from '../../src/core';
import { setLang } from '../../src/services/i18n';
import {
  analyse,
  derive,
  hitT,
  model,
  moveHandle,
  params,
  reduce,
  type Block,
} from '../../src/widgets/rt-intersect/model';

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

  it('moves a handle by an action, clamps it into the window, and ignores a move that changes nothing', () => {
    const s0 = model.init(base);
    const s1 = reduce(s0, { type: 'move', id: 'e', x: -5, y: 9 });
    expect([s1.ex, s1.ey]).toEqual([-5, 4]);
    expect(reduce(s1, { type: 'move', id: 'e', x: -5, y: 4 })).toBe(s1);
    expect(reduce(s1, { type: 'move', id: 'zz', x: 0, y: 0 })).toBe(s1);
    expect(reduce(s1, { type: 'move', id: 'e', x: NaN, y: 0 })).toBe(s1);
    const s2 = reduce(s1, { type: 'shape', shape: 'line' });
    expect(s2.shape).toBe('line');
    expect(reduce(s2, { type: 'shape', shape: 'line' })).toBe(s2);
  });

  it('the link round trip gives the same state, and a hostile link gives the defaults', () => {
    const s = reduce(reduce(model.init(base), { type: 'shape', shape: 'square' }), {
      type: 'move',
      id: 'q',
      x: 2.25,
      y: -1.5,
    });
    const back = decodeParams(params, encodeParams(params, model.toParams(s)));
    expect(model.init(back.values)).toEqual(s);
    const bad = decodeParams(params, 'shape=cube&ex=NaN&ey=1e999');
    expect(bad.values.shape).toBe('sphere');
    expect(bad.notices.length).toBeGreaterThan(0);
  });

  const texts = (blocks: Block[]): string =>
    blocks.map((b) => (b.kind === 'tex' ? b.tex : b.text)).join(' | ');

  it('the sphere panel names the quadratic coefficients a_q, b_q, c_q so that c_q is not the centre c (#18.4)', () => {
    setLang('en');
    const v = derive({ ...base, shape: 'sphere', ex: -4, ey: 0, ax: -3, ay: 0, px: 2, py: 0, qx: 3, qy: 0 });
    const all = texts(v.blocks);
    // The worked example above: a = 1, b = −12, c = 35, disc = 4, under their new names.
    expect(all).toMatch(/c_q &= \(e-c\)\\cdot\(e-c\)-r\^2 = \{35\}/);
    expect(all).toMatch(/a_q &= d\\cdot d = \{1\}/);
    expect(all).not.toMatch(/(^|[^_])\bc &=/);
    expect(all).toContain('|d| = 1');
    // A longer d: a_q = d·d is not 1, and the panel says so with its numbers.
    const long = derive({
      ...base,
      shape: 'sphere',
      ex: -4,
      ey: 0,
      ax: -2,
      ay: 0,
      px: 2,
      py: 0,
      qx: 3,
      qy: 0,
    });
    expect(texts(long.blocks)).toContain('d·d = 4: it is 1 only for a d of length 1');
  });

  it('the 2D ray–segment system gives the crossing a line equation gives (#18.13, fast-check)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.integer({ min: -40, max: 40 }), { minLength: 8, maxLength: 8 }),
        ([ex, ey, dx, dy, px, py, qx, qy]) => {
          const e = [ex! / 10, ey! / 10];
          const d = [dx! / 10, dy! / 10];
          const P = [px! / 10, py! / 10];
          const Q = [qx! / 10, qy! / 10];
          if ((d[0] === 0 && d[1] === 0) || (P[0] === Q[0] && P[1] === Q[1])) return;
          const r = segmentDetail(e, d, P, Q);
          // Independent: the line through P and Q as n·x = n·P with n ⟂ (Q − P).
          const nx = -(Q[1]! - P[1]!);
          const ny = Q[0]! - P[0]!;
          const nd = nx * d[0]! + ny * d[1]!;
          if (Math.abs(nd) < 1e-6) return;
          const t = (nx * (P[0]! - e[0]!) + ny * (P[1]! - e[1]!)) / nd;
          const x = e[0]! + t * d[0]!;
          const y = e[1]! + t * d[1]!;
          const ux = Q[0]! - P[0]!;
          const uy = Q[1]! - P[1]!;
          const s = ((x - P[0]!) * ux + (y - P[1]!) * uy) / (ux * ux + uy * uy);
          expect(r.t).toBeCloseTo(t, 9);
          expect(r.s).toBeCloseTo(s, 9);
          if (s > 1e-9 && s < 1 - 1e-9 && Math.abs(t) > 1e-9) expect(r.hit).toBe(t > 0);
        },
      ),
      { seed: 13 },
    );
  });

  it('the line shape: a worked example, and parallel is no hit', () => {
    // e = (−4, 0), d = (1, 0); segment from (1, −1) to (1, 1): t = 5, s = 1/2.
    const p = { ...base, shape: 'line' as const, ex: -4, ey: 0, ax: -3, ay: 0, px: 1, py: -1, qx: 1, qy: 1 };
    const a = analyse(p);
    if (a.shape !== 'line') throw new Error('shape');
    expect([a.r.t, a.r.s, a.r.hit]).toEqual([5, 0.5, true]);
    setLang('en');
    expect(derive(p).verdict).toBe('Hit at t = 5, point (1, 0).');
    expect(hitT(analyse({ ...p, px: -5, py: 1, qx: 5, qy: 1 }))).toBeNull();
    expect(analyse({ ...p, px: -5, py: 1, qx: 5, qy: 1 }).r).toMatchObject({ parallel: true });
  });
});
