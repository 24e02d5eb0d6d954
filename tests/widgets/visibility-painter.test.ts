// The painter widget's model: the reference is a per-pixel nearest search, every failure preset fails for
// every key, splitting repairs all of them, the steps paint in order, and the link.
import { describe, expect, it } from 'vitest';
import { polygonPixels, polygonPlane } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  H,
  model,
  params,
  PRESETS,
  reduce,
  SCENES,
  W,
} from '../../src/widgets/visibility-painter/model';

const start = model.init(defaults(params));

/** Per pixel the polygon whose plane is nearest there among those covering it (independent of the z-buffer). */
function nearest(scene: (typeof SCENES)[number]): number[] {
  const out = new Array<number>(W * H).fill(-1);
  const best = new Array<number>(W * H).fill(Infinity);
  PRESETS[scene].forEach((poly, i) => {
    const [A, B, C, D] = polygonPlane(poly);
    for (const [x, y] of polygonPixels(poly, W, H)) {
      const d = -(A * x + B * y + D) / C;
      if (d < best[y * W + x]! - 1e-9) {
        best[y * W + x] = d;
        out[y * W + x] = i;
      }
    }
  });
  return out;
}

describe('visibility-painter model', () => {
  it('the z-buffer reference equals the per-pixel nearest plane', () => {
    for (const scene of SCENES)
      expect([...derive(reduce(start, { type: 'set', values: { scene } })).reference]).toEqual(
        nearest(scene),
      );
  });

  it('separate layers work with any key; the failure presets fail with every key; splitting repairs each', () => {
    for (const key of ['farthest', 'nearest', 'centroid'] as const) {
      expect(derive(reduce(start, { type: 'set', values: { scene: 'layers', key } })).wrong).toEqual([]);
      for (const scene of ['sticks', 'pierce', 'long'] as const) {
        const v = derive(reduce(start, { type: 'set', values: { scene, key } }));
        expect(v.wrong.length).toBeGreaterThan(0);
        const fixed = derive(reduce(start, { type: 'set', values: { scene, key, split: true } }));
        expect(fixed.wrong).toEqual([]);
        expect(fixed.splits).toBeGreaterThan(0);
      }
    }
  });

  it('the order is back to front by the key; each step overwrites its pixels; frames clamp', () => {
    let s = reduce(start, { type: 'set', values: { scene: 'long', key: 'centroid' } });
    const v0 = derive(s);
    expect(v0.rows.map((r) => r.key)).toEqual([5, 4]);
    expect(v0.owners.every((o) => o === -1)).toBe(true);
    s = reduce(s, model.presenter!.step(s, 1));
    const v1 = derive(s);
    const painted = v1.owners.filter((o) => o === 0).length;
    expect(painted).toBe(v1.rows[0]!.pixels);
    s = reduce(s, { type: 'seek', to: 99 });
    expect(s.s).toBe(2);
    expect(derive(s).say).toMatch(/21/);
  });

  it('link round trip, hostile values, and a scene change clamps the step', () => {
    const s = reduce(start, { type: 'set', values: { scene: 'sticks', split: true, s: 7 } });
    expect(s.s).toBe(6);
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    expect(reduce(s, { type: 'set', values: { scene: 'pierce', split: false } }).s).toBe(2);
    const bad = decodeParams(params, 'scene=x&key=y&split=maybe&s=-1');
    expect(bad.notices).toHaveLength(4);
    expect(model.init(bad.values)).toEqual(start);
  });
});
