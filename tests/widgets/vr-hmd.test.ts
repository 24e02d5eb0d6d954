// The HMD and AR model: the link, clamping, the two handles, the presenter keys, and derive against hand-worked
// angles (overlap 2·inner, total 2·outer, the start (IPD/2)/tan(inner)) and the lens's field.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { AXIS_HANDLE, derive, model, params, reduce } from '../../src/widgets/vr-hmd/model';

const start = model.init(defaults(params));
const deg = (r: number): number => (r * 180) / Math.PI;

describe('vr-hmd model', () => {
  it('defaults: 100° per eye, parallel: overlap 100°, total 100°, the overlap from 26.4 mm', () => {
    const v = derive(start);
    expect(deg(v.b.overlap)).toBeCloseTo(100, 9);
    expect(deg(v.b.total)).toBeCloseTo(100, 9);
    expect(v.b.overlapStart).toBeCloseTo(31.5 / Math.tan((50 * Math.PI) / 180), 9);
    expect(v.inLeft).toEqual([-1, 1]);
    expect(v.say).toContain('100');
  });

  it('canting 10° out: overlap 80°, total 120°, the start moves out to 31.5/tan 40° mm', () => {
    const v = derive(reduce(start, { type: 'set', values: { cant: 10 } }));
    expect(deg(v.b.overlap)).toBeCloseTo(80, 9);
    expect(deg(v.b.total)).toBeCloseTo(120, 9);
    expect(v.b.overlapStart).toBeCloseTo(31.5 / Math.tan((40 * Math.PI) / 180), 9);
    expect(v.texAngles).toContain('80');
    expect(v.texStart).toContain('37.5');
  });

  it('from display and lens: w = f gives 90°, a small rim far away limits it', () => {
    const s = reduce(start, { type: 'set', values: { src: 'lens' } });
    const v = derive(s);
    expect(deg(v.fov)).toBeCloseTo(90, 9);
    expect(v.lens?.limitedBy).toBe('display');
    const small = derive(reduce(s, { type: 'set', values: { lensR: 10 } }));
    expect(deg(small.fov)).toBeCloseTo(2 * deg(Math.atan(10 / 15)), 9);
    expect(small.lens?.limitedBy).toBe('lens');
    expect(small.texLens).toContain('\\min');
  });

  it('no overlap at all: a gap straight ahead, the start never, nothing marked in the images', () => {
    const v = derive(reduce(start, { type: 'set', values: { fov: 40, cant: 30 } }));
    expect(v.b.overlap).toBe(0);
    expect(deg(v.b.gap)).toBeCloseTo(20, 9);
    expect(v.inLeft).toBeNull();
    expect(v.say).toMatch(/gap|Lücke/);
  });

  it('the eye handle sets the IPD, the axis handle the canting (rounded to 0.5)', () => {
    const a = reduce(start, { type: 'eye', x: 3.4 });
    expect(a.ipd).toBe(68);
    const k = (12 * Math.PI) / 180;
    const b = reduce(a, { type: 'axis', x: 3.4 + AXIS_HANDLE * Math.sin(k), y: AXIS_HANDLE * Math.cos(k) });
    expect(b.cant).toBe(12);
    // Dragged inwards or far out, it clamps to the table's range.
    expect(reduce(b, { type: 'axis', x: -20, y: 5 }).cant).toBe(0);
    expect(reduce(b, { type: 'axis', x: 30, y: 1 }).cant).toBe(30);
    expect(reduce(start, { type: 'eye', x: 100 }).ipd).toBe(80);
  });

  it('returns the same state for a no-op; reset, presenter keys and the link round trip', () => {
    expect(reduce(start, { type: 'set', values: { cant: 0 } })).toBe(start);
    const s = reduce(start, model.presenter!.step(start, 1));
    expect(s.cant).toBe(5);
    expect(reduce(s, model.presenter!.step(s, -1)).cant).toBe(0);
    expect(reduce(s, model.presenter!.reset(s))).toEqual(start);
    const t = reduce(start, { type: 'set', values: { mode: 'ar', mix: 'occlusion', trans: 0.5, cant: 7.5 } });
    const back = decodeParams(params, encodeParams(params, model.toParams(t)));
    expect(model.init(back.values)).toEqual(t);
    expect(derive(t).texMix).toContain('(1 - a)');
    expect(derive(t).say).toMatch(/T = 0.5/);
  });

  it('the AR display’s field sits inside the eye’s view and turns out with the cant', () => {
    const s = reduce(start, { type: 'set', values: { mode: 'ar', fov: 40 } });
    const w = derive(s).arWindow;
    expect(w.x0).toBeGreaterThan(0);
    expect(w.x1).toBeLessThan(1);
    expect((w.x0 + w.x1) / 2).toBeCloseTo(0.5, 9);
    const c = derive(reduce(s, { type: 'set', values: { cant: 10 } })).arWindow;
    expect((c.x0 + c.x1) / 2).toBeLessThan(0.5);
  });
});
