// The projection widget's reducer and derive: fields, the dragged point, the presenter's switch, the point's spaces.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  insideVolume,
  model,
  params,
  reduce,
  SCENE_DIST,
} from '../../src/widgets/viewing-projection/model';

const p0 = defaults(params);

describe('viewing-projection reducer', () => {
  it('the dragged point is camera space: world z − 5, rounded to hundredths, clamped', () => {
    const s = reduce(p0, { type: 'point', pos: [2, -1, 1.234] });
    expect([s.px, s.py, s.pz]).toEqual([2, -1, -3.77]);
    expect(reduce(p0, { type: 'point', pos: [50, 0, -99] })).toMatchObject({ px: 10, pz: -30 });
  });

  it('fields are clamped; the same value gives the same state; presenter → toggles, Home is perspective', () => {
    expect(reduce(p0, { type: 'set', key: 'fov', value: 500 }).fov).toBe(170);
    expect(reduce(p0, { type: 'set', key: 'near', value: p0.near })).toBe(p0);
    const pr = model.presenter;
    if (pr === undefined) throw new Error('no presenter');
    const o = reduce(p0, pr.step(p0, 1));
    expect(o.proj).toBe('orthographic');
    expect(reduce(o, pr.step(o, -1)).proj).toBe('perspective');
    expect(reduce(o, pr.reset(o)).proj).toBe('perspective');
  });

  it('the link round-trips through the model', () => {
    const s = reduce(reduce(p0, { type: 'toggle' }), { type: 'point', pos: [0.5, 0.25, 2] });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });
});

describe('viewing-projection derive', () => {
  it('a point on the axis halfway between near and far in an orthographic box has NDC z 0 and is inside', () => {
    const s = { ...p0, proj: 'orthographic' as const, px: 0, py: 0, pz: -(p0.near + p0.far) / 2 };
    const v = derive(s);
    expect(v.status).toBe('inside');
    // Clip = NDC for the orthographic matrix: (0, 0, 0, 1).
    expect(v.rows[2]?.value).toBe('0, 0, 0');
    expect(insideVolume(v.P, 0, 0, s.pz + SCENE_DIST)).toBe(true);
    // Behind the near plane (between the eye and n) the point is outside.
    expect(insideVolume(v.P, 0, 0, SCENE_DIST - p0.near / 2)).toBe(false);
  });

  it('perspective: a point behind the camera is not divided; near ≥ far is the core’s RangeError', () => {
    const v = derive({ ...p0, pz: 2 });
    expect(v.status).toBe('behind');
    expect(v.rows[2]?.value).toBe('—');
    expect(() => derive({ ...p0, near: 8, far: 7.5 })).toThrow(RangeError);
  });

  it('the world corners of the perspective frustum: the near face at z = 5 − n with half height n·tan(fov/2)', () => {
    const v = derive(p0);
    const t = p0.near * Math.tan((p0.fov * Math.PI) / 360);
    expect(v.corners[2]?.[1]).toBeCloseTo(t, 12);
    expect(v.corners[2]?.[2]).toBeCloseTo(SCENE_DIST - p0.near, 12);
    expect(v.corners[2]?.[0]).toBeCloseTo(t * p0.aspect, 12);
  });
});
