// The mip-map widget's model: box steps against the checkerboard's closed form, the memory series, trilinear.
import { describe, expect, it } from 'vitest';
import { texel } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { builtTexels, derive, model, params, reduce } from '../../src/widgets/texture-mipmap/model';

const start = model.init(defaults(params));

describe('texture-mipmap model', () => {
  it("the lecture's 4×4 → 2×2 → 1×1: five construction steps, each ¼ of the sum of its four texels", () => {
    expect(builtTexels(4)).toBe(5);
    const s = reduce(reduce(start, { type: 'set', values: { pattern: 'checker' } }), {
      type: 'seek',
      to: 99,
    });
    expect(s.s).toBe(5);
    const v = derive(s);
    // Every 2×2 block of a checkerboard holds two light (0.95, 0.95, 0.92) and two dark (0.12, 0.14, 0.2)
    // texels: every higher texel is their mean, by hand.
    const mean = [(0.95 + 0.12) / 2, (0.95 + 0.14) / 2, (0.92 + 0.2) / 2];
    for (const step of v.steps) {
      step.value.forEach((x, k) => expect(x).toBeCloseTo(mean[k] ?? NaN, 6));
      // …and the core's chain holds the same texel.
      const core = texel(v.chain[step.level] ?? v.chain[0]!, step.i, step.j);
      core.forEach((x, k) => expect(x).toBeCloseTo(step.value[k] ?? NaN, 6));
      expect(step.sources.map((src) => [src.i, src.j])).toEqual([
        [2 * step.i, 2 * step.j],
        [2 * step.i + 1, 2 * step.j],
        [2 * step.i, 2 * step.j + 1],
        [2 * step.i + 1, 2 * step.j + 1],
      ]);
    }
    expect(v.current).toMatchObject({ level: 2, i: 0, j: 0 });
  });

  it('the memory of all levels: 21/16 for 4×4, 85/64 for 8×8, towards 4/3', () => {
    expect(derive(start).memoryRatio).toBe(21 / 16);
    const v8 = derive(reduce(start, { type: 'set', values: { n: '8' } }));
    expect(v8.memoryRatio).toBe(85 / 64);
    expect(derive(reduce(start, { type: 'set', values: { n: '16' } })).memoryRatio).toBeCloseTo(4 / 3, 2);
  });

  it('trilinear is the blend of the two bilinear samples and equals the core sampler', () => {
    for (const lod of [0, 0.25, 0.5, 1, 1.75, 2]) {
      const v = derive(reduce(start, { type: 'set', values: { lod, pu: 0.37, pv: 0.81 } }));
      const t = v.trilinear;
      expect(t.l0).toBe(Math.floor(lod));
      t.result.forEach((x, k) => {
        expect(x).toBeCloseTo((1 - t.f) * (t.b0[k] ?? 0) + t.f * (t.b1[k] ?? 0), 12);
        expect(x).toBeCloseTo(t.core[k] ?? NaN, 6);
      });
    }
  });

  it('steps, presenter keys, clamping and the link', () => {
    const p = model.presenter!;
    let s = start;
    s = reduce(s, p.step(s, 1));
    s = reduce(s, p.step(s, 1));
    expect(s.s).toBe(2);
    expect(reduce(s, p.reset(s)).s).toBe(0);
    // λ only runs over the levels there are: log2 4 = 2.
    expect(reduce(start, { type: 'set', values: { lod: 4 } }).lod).toBe(2);
    // A smaller texture pulls the step back into its trace.
    const big = reduce(reduce(start, { type: 'set', values: { n: '16' } }), { type: 'seek', to: 60 });
    expect(reduce(big, { type: 'set', values: { n: '4' } }).s).toBe(5);
    const q = encodeParams(params, model.toParams(big));
    expect(model.init(decodeParams(params, q).values)).toEqual(big);
    expect(decodeParams(params, 's=abc&n=7').notices).toHaveLength(2);
  });
});
