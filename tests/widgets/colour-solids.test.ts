// The solids model: rotation wraps and clamps, the cut height is the colour's value, the cone radius is s·v.
import { describe, expect, it } from 'vitest';
import { defaults, decodeParams, encodeParams } from '../../src/services/params';
import { params, place, reduce } from '../../src/widgets/colour-solids/model';

const p0 = defaults(params);

describe('colour-solids model', () => {
  it('yaw wraps round into [−180, 180]; pitch is clamped to its range', () => {
    expect(reduce(p0, { type: 'rotate', dyaw: 170, dpitch: 0 }).yaw).toBe(-155);
    expect(reduce(p0, { type: 'rotate', dyaw: -215, dpitch: 0 }).yaw).toBe(-180);
    expect(reduce(p0, { type: 'rotate', dyaw: 145, dpitch: 0 }).yaw).toBe(180);
    expect(reduce(p0, { type: 'rotate', dyaw: 0, dpitch: 500 }).pitch).toBe(85);
    expect(reduce(p0, { type: 'rotate', dyaw: NaN, dpitch: NaN })).toMatchObject({
      yaw: p0.yaw,
      pitch: p0.pitch,
    });
  });

  it('placement: the cube point is (r, g, b), the cut is at v = max(r, g, b), the cone radius is s·v = max − min', () => {
    const p = reduce(p0, { type: 'colour', rgb: { r: 0.2, g: 0.6, b: 0.4 } });
    const pl = place(p);
    expect(pl.cube).toEqual([0.2, 0.6, 0.4]);
    expect(pl.cutAt).toBeCloseTo(0.6, 12);
    expect(pl.coneRadius).toBeCloseTo(0.4, 12);
    expect(pl.hsv.h).toBeCloseTo(150, 9);
    expect(place({ ...p, cut: false }).cutAt).toBe(1);
  });

  it('the link carries colour, angles and the cut; a hostile angle is clamped', () => {
    const q = encodeParams(params, { ...p0, yaw: -90, cut: false });
    expect(q).toBe('yaw=-90&cut=0');
    const back = decodeParams(params, 'yaw=9999&c=00ff00');
    expect(back.values.yaw).toBe(180);
    expect(back.values.c).toEqual({ r: 0, g: 1, b: 0 });
    expect(back.notices).toEqual([{ kind: 'clamped', key: 'yaw', value: '180' }]);
  });
});
