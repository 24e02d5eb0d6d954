// The simple-projections widget's model: the dragged point, the presenter's cycle, hostile links, and the numbers
// shown against hand-worked similar triangles.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { cubeCorners, derive, model, params, reduce } from '../../src/widgets/viewing-simple/model';
import { msg } from '../../src/widgets/viewing-simple/messages';

const s0 = model.init(defaults(params));

describe('viewing-simple reducer', () => {
  it('a drag sets z and y (rounded to hundredths) and is clamped; the same values give the same state', () => {
    const s = reduce(s0, { type: 'move', z: 4.256, y: -1.234 });
    expect([s.pz, s.py]).toEqual([4.26, -1.23]);
    expect(reduce(s0, { type: 'move', z: 99, y: -99 })).toMatchObject({ pz: 8, py: -3 });
    expect(reduce(s0, { type: 'move', z: s0.pz, y: s0.py })).toBe(s0);
    expect(reduce(s0, { type: 'set', key: 'size', value: Number.NaN }).size).toBe(s0.size);
  });

  it('the presenter cycles both → z = 0 → z = 1 → both, and back; Home shows both', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    const seen: string[] = [];
    let s = s0;
    for (let i = 0; i < 4; i++) {
      seen.push(s.show);
      s = reduce(s, p.step(s, 1));
    }
    expect(seen).toEqual(['both', 'z0', 'z1', 'both']);
    expect(reduce(s0, p.step(s0, -1)).show).toBe('z1');
    expect(reduce(reduce(s0, p.step(s0, 1)), p.reset(s0)).show).toBe('both');
  });

  it('the link round-trips; a hostile one falls back to the defaults', () => {
    const s = reduce(s0, { type: 'move', z: 5, y: 2 });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    const bad = decodeParams(params, 'pz=<script>&show=javascript:alert(1)&size=1e999');
    expect(model.init(bad.values)).toEqual(s0);
    expect(bad.notices.length).toBeGreaterThan(0);
  });
});

describe('viewing-simple derive', () => {
  it('the defaults: p = (1.2, 1, 3) lands on (1.2, 1, 0) and on (0.4, 1/3, 1) (similar triangles: y/z = 1/3)', () => {
    const v = derive(s0);
    expect(v.onZ0).toEqual([1.2, 1, 0]);
    expect(v.onZ1?.[0]).toBeCloseTo(0.4, 12);
    expect(v.onZ1?.[1]).toBeCloseTo(1 / 3, 12);
    expect(v.pointCase).toBe('front');
    // The divide shows the homogeneous w = z = 3.
    expect(v.texZ1).toContain('\\frac{1}{{3}}');
  });

  it('the cube: orthographically front and back coincide; in perspective the front is (d + a)/d times the back', () => {
    const s = reduce(reduce(s0, { type: 'set', key: 'depth', value: 1.5 }), {
      type: 'set',
      key: 'size',
      value: 3,
    });
    const v = derive(s);
    expect(v.cubeZ0.slice(0, 4)).toEqual(v.cubeZ0.slice(4));
    const width = (q: number[][], k: number): number => (q[k + 1]?.[0] ?? 0) - (q[k]?.[0] ?? 0);
    expect(width(v.cubeZ1, 0) / width(v.cubeZ1, 4)).toBeCloseTo((1.5 + 3) / 1.5, 12);
    expect(v.ratioZ1).toBeCloseTo(3, 12);
    expect(cubeCorners(s)[4]?.[2]).toBe(4.5);
  });

  it("p in the eye's plane has no image on z = 1; behind the eye it is mirrored, and both are said in words", () => {
    const eye = derive(reduce(s0, { type: 'move', z: 0, y: 1 }));
    expect(eye.onZ1).toBeNull();
    expect(eye.status).toBe(msg.t('case_eye'));
    expect(eye.texZ1).not.toContain('NaN');
    const behind = derive(reduce(s0, { type: 'move', z: -2, y: 1 }));
    expect(behind.pointCase).toBe('behind');
    expect(behind.onZ1?.[1]).toBeCloseTo(-0.5, 12);
    expect(behind.say).toContain(msg.t('case_behind'));
  });
});
