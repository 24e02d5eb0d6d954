// The solids model: rotation wraps and clamps, the cut height is the colour's value, the cone radius is s·v.
import { describe, expect, it } from 'vitest';
import { defaults, decodeParams, encodeParams } from '../../src/services/params';
import { derive, model, params, place, reduce } from '../../src/widgets/colour-solids/model';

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

  it('the same state comes back when nothing changes; set clamps the angles', () => {
    expect(reduce(p0, { type: 'rotate', dyaw: 0, dpitch: 0 })).toBe(p0);
    expect(reduce(p0, { type: 'set', patch: { yaw: p0.yaw } })).toBe(p0);
    expect(reduce(p0, { type: 'set', patch: { yaw: 500, pitch: -40 } })).toMatchObject({
      yaw: 180,
      pitch: -10,
    });
  });

  it('presenter: → turns by 15°, Home goes back to the first view and colour', () => {
    const pr = model.presenter;
    if (pr === undefined) throw new Error('no presenter');
    const a = reduce(p0, pr.step(p0, 1));
    expect(a.yaw).toBe(50);
    const b = reduce(reduce(a, { type: 'colour', rgb: { r: 0, g: 0, b: 1 } }), pr.step(a, -1));
    expect(b.yaw).toBe(35);
    const r = reduce({ ...b, yaw: -90, pitch: 85 }, pr.reset(b));
    expect(r).toMatchObject({ yaw: 35, pitch: 28 });
    expect(r.c).toEqual(p0.c);
  });

  it('the link round-trips through the model', () => {
    const s = reduce(reduce(p0, { type: 'colour', rgb: { r: 0.2, g: 0.4, b: 0.8 } }), {
      type: 'set',
      patch: { yaw: -90, pitch: 85, cut: false },
    });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('derive: pure red sits on the cone’s rim at hue 0 (x = 1, height 1); white on the axis at the top', () => {
    const red = derive({ ...p0, c: { r: 1, g: 0, b: 0 } });
    expect(red.conePoint[0]).toBeCloseTo(1, 12);
    expect(red.conePoint[1]).toBeCloseTo(0, 12);
    expect(red.conePoint[2]).toBeCloseTo(1, 12);
    expect(red.cubePoint).toEqual([1, 0, 0]);
    const white = derive({ ...p0, c: { r: 1, g: 1, b: 1 } });
    expect(Math.hypot(white.conePoint[0], white.conePoint[1])).toBeCloseTo(0, 12);
    expect(white.conePoint[2]).toBeCloseTo(1, 12);
    // #3366cc: v = 0.8, s = 0.75, S·V = 0.6 (max − min = 0.8 − 0.2).
    const v = derive({ ...p0, c: { r: 0.2, g: 0.4, b: 0.8 } });
    expect(v.tex).toContain('{0.75}\\cdot{0.8}={0.6}');
    expect(v.cubeLabel.hidden).not.toBe(v.cubeLabel.front);
    expect(v.say).toContain('#3366cc');
  });
});
