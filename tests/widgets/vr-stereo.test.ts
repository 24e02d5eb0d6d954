// The two-cameras model: the link, clamping, the handles, and derive against independent references (the
// lecture's parallax formula off-axis, a hand-rotated toe-in eye, the frusta meeting at the screen).
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, IMAGE_H, model, params, reduce } from '../../src/widgets/vr-stereo/model';

const start = model.init(defaults(params));

describe('vr-stereo model', () => {
  it('toe-in: about 17.5 px vertical parallax at the corners (a hand-rotated eye), off-axis none', () => {
    const v = derive(start);
    // Top-right corner (2.0528, 1.1547, −2) seen by the left eye turned by atan(0.0315 / 2): its depth along
    // the turned axis is (2.0843·0.0315 + 2·2) / |(0.0315, −2)|, and y_ndc = 1.1547 / (depth · tan 30°).
    const depth = (x: number, ex: number): number => ((x - ex) * -ex + 4) / Math.hypot(ex, 2);
    const halfH = 2 * Math.tan(Math.PI / 6);
    const halfW = (halfH * 16) / 9;
    const yl = halfH / (depth(halfW, -0.0315) * Math.tan(Math.PI / 6));
    const yr = halfH / (depth(halfW, 0.0315) * Math.tan(Math.PI / 6));
    const tr = v.corners.find((c) => c.corner === 'tr')!;
    expect(tr.vertical).toBeCloseTo(((yl - yr) * IMAGE_H) / 2, 2);
    expect(v.maxVertical).toBeGreaterThan(17);
    const off = derive(reduce(start, { type: 'set', values: { mode: 'off-axis' } }));
    expect(off.maxVertical).toBeLessThan(1e-3);
    // Off-axis both eyes see the window exactly as the image's border.
    for (const e of [off.left, off.right]) {
      e.window.forEach((p, i) => {
        expect(Math.abs(p![0])).toBeCloseTo(1, 4);
        expect(Math.abs(p![1])).toBeCloseTo(1, 4);
        expect(Math.sign(p![0])).toBe(i === 0 || i === 3 ? -1 : 1);
      });
    }
  });

  it('off-axis: each object’s measured parallax is IPD·(1 − D_s/D_o) on the screen, in pixels', () => {
    const s = reduce(start, { type: 'set', values: { mode: 'off-axis', ipd: 70, conv: 3 } });
    const v = derive(s);
    for (const o of v.objects) {
      expect(o.formulaMm).toBeCloseTo(70 * (1 - 3 / o.distance), 9);
      expect(o.horizontal).toBeCloseTo(o.formulaPx, 2);
    }
    // Zero parallax for the object whose distance is the screen's; negative in front.
    const near = derive(reduce(s, { type: 'set', values: { conv: 1.2 } })).objects[0]!;
    expect(near.horizontal).toBeCloseTo(0, 2);
    expect(v.objects[0]!.horizontal).toBeLessThan(0);
  });

  it('the frusta from above: off-axis edges of both eyes cross the screen plane at the window’s edges', () => {
    const v = derive(reduce(start, { type: 'set', values: { mode: 'off-axis', ipd: 200 } }));
    for (const e of [v.left, v.right]) {
      for (const [k, edge] of e.edges.entries()) {
        // The line from the eye through the edge point, at depth = conv.
        const x = e.at[0] + ((edge[0] - e.at[0]) * 2) / edge[1];
        expect(x).toBeCloseTo(k === 0 ? -v.halfWidth : v.halfWidth, 4);
      }
    }
  });

  it('handles, clamping, presenter keys and the link round trip', () => {
    const a = reduce(start, { type: 'eye', x: 0.04 });
    expect(a.ipd).toBe(80);
    expect(reduce(start, { type: 'eye', x: 5 }).ipd).toBe(250);
    expect(reduce(start, { type: 'screen', d: 3.333 }).conv).toBe(3.35);
    expect(reduce(start, { type: 'set', values: { fov: Number.NaN } }).fov).toBe(60);
    expect(reduce(start, { type: 'set', values: { ipd: 63 } })).toBe(start);
    const p = model.presenter!;
    expect(reduce(start, p.step(start, 1)).mode).toBe('off-axis');
    expect(reduce(a, p.reset(a))).toEqual(start);
    const q = encodeParams(params, model.toParams(a));
    expect(model.init(decodeParams(params, q).values)).toEqual(a);
    const bad = decodeParams(params, 'ipd=abc&mode=sideways&conv=1e99');
    expect(bad.notices).toHaveLength(3);
    expect(model.init(bad.values).conv).toBe(8);
  });
});
