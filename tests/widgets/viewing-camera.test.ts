// The camera widget's reducer and derive: handles and fields, the link, the degenerate cases as the widget's message.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/viewing-camera/model';

const p0 = defaults(params);

describe('viewing-camera reducer', () => {
  it('a field sets its value clamped into its range; the same value gives the same state', () => {
    expect(reduce(p0, { type: 'set', key: 'tz', value: -3 })).toEqual({ ...p0, tz: -3 });
    expect(reduce(p0, { type: 'set', key: 'upx', value: 99 }).upx).toBe(5);
    expect(reduce(p0, { type: 'set', key: 'ex', value: 4 })).toBe(p0);
  });

  it('the target handle rounds to hundredths; reset goes back to the defaults', () => {
    const s = reduce(p0, { type: 'target', p: [1.234, -0.006, 2] });
    expect([s.tx, s.ty, s.tz]).toEqual([1.23, -0.01, 2]);
    expect(reduce(s, model.presenter?.reset(s) ?? { type: 'reset' })).toEqual(p0);
  });

  it('the link round-trips through the model', () => {
    const s = reduce(reduce(p0, { type: 'eye', p: [-3, 1, 6.5] }), { type: 'upTip', p: [-3, 2, 7] });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });
});

describe('viewing-camera derive', () => {
  it('eye (0, 0, 5) looking at the origin with up y: u = x, v = y, w = z, and V translates by −5 in z', () => {
    const v = derive({ ...p0, ex: 0, ey: 0, ez: 5 });
    expect(v.u[0]).toBeCloseTo(1, 12);
    expect(v.v[1]).toBeCloseTo(1, 12);
    expect(v.w[2]).toBeCloseTo(1, 12);
    expect(v.uText).toBe('(1, 0, 0)');
    expect(v.gLength).toBe('5');
    expect(v.texMatrix).toContain('-w\\cdot e = {-5}');
    // The pyramid's corners lie 1.2 in front of the eye (z = 5 − 1.2), at ±tan(25°)·1.2 in y.
    for (const c of v.pyramid) expect(c[2]).toBeCloseTo(3.8, 12);
    expect(Math.abs(v.pyramid[0]?.[1] ?? 0)).toBeCloseTo(Math.tan((25 * Math.PI) / 180) * 1.2, 12);
    expect(v.tips.w).toEqual([0, 0, 6.3]);
  });

  it('a degenerate camera is a RangeError that names the case', () => {
    expect(() => derive({ ...p0, tx: 4, ty: 2.5, tz: 5 })).toThrow(RangeError);
    expect(() => derive({ ...p0, upx: 0, upy: 0, upz: 0 })).toThrow(RangeError);
  });
});
