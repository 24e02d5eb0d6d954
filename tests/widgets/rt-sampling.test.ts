// The antialiasing model: supersampling converges to the exact coverage, one ray per pixel is all-or-nothing, and the
// reducer and derive behind the view.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  coverage,
  IMG_H,
  IMG_W,
  inside,
  patternsFor,
  referenceCoverage,
  rmsError,
  derive,
  model,
  params,
  reduce,
  PIXEL_GRID,
} from '../../src/widgets/rt-sampling/model';
import { defaults } from '../../src/services/params';

describe('rt-sampling model', () => {
  it('one ray per pixel gives only 0 or 1 (the staircase)', () => {
    const c = coverage([[[0.5, 0.5]]], 20);
    expect([...c].every((v) => v === 0 || v === 1)).toBe(true);
    expect(c.length).toBe(IMG_W * IMG_H);
  });

  it('a 45° edge through pixel corners covers the pixels it crosses by one half (closed form)', () => {
    // At 45° the dark side is (x − 6) + (y − 15) > 0: pixel (i, j) with i + j = 20 is cut along its diagonal.
    const ref = referenceCoverage(45);
    expect(ref[14 * IMG_W + 6]).toBeCloseTo(0.5, 1);
    expect(inside(0.5, 0.5, 45)).toBe(false);
  });

  it('more jittered samples per pixel give a smaller error than one sample', () => {
    const ref = referenceCoverage(20);
    const e1 = rmsError(coverage([[[0.5, 0.5]]], 20), ref);
    const e16 = rmsError(coverage(patternsFor('jittered', 16, 1), 20), ref);
    const e64 = rmsError(coverage(patternsFor('jittered', 64, 1), 20), ref);
    expect(e16).toBeLessThan(e1 / 2);
    expect(e64).toBeLessThan(e16);
  });

  it('deterministic patterns come once, random ones in several seeded variants (reproducible)', () => {
    expect(patternsFor('regular', 4, 1)).toHaveLength(1);
    expect(patternsFor('random', 4, 3)).toEqual(patternsFor('random', 4, 3));
    expect(patternsFor('random', 4, 3)).toHaveLength(16);
  });

  it('picking clamps into the image, set coerces, an unchanged pick keeps the state', () => {
    const base = defaults(params);
    expect(reduce(base, { type: 'pick', x: 99.5, y: -3 })).toMatchObject({ px: IMG_W - 1, py: 0 });
    const same = reduce(base, { type: 'pick', x: base.px + 0.7, y: base.py + 0.2 });
    expect(same).toBe(base);
    expect(reduce(base, { type: 'set', p: { seed: 1e9 } }).seed).toBe(9999);
    expect(model.toParams(model.init(base))).toEqual(base);
  });

  it('derive: the picked pixel’s samples agree with its coverage, and the table has every kind', () => {
    const base = defaults(params);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: IMG_W - 1 }), fc.integer({ min: 0, max: IMG_H - 1 }), (x, y) => {
        const v = derive(reduce(base, { type: 'pick', x, y }));
        expect(v.samples.length).toBe(16);
        expect(v.hits / v.samples.length).toBeCloseTo(v.covPicked, 12);
        expect(v.pixelMask.length).toBe(PIXEL_GRID * PIXEL_GRID);
      }),
      { seed: 7, numRuns: 20 },
    );
    const v = derive(base);
    expect(v.rows.map((r) => r.kind)).toEqual(['regular', 'random', 'jittered', 'rotated', 'poisson']);
    expect(v.errMany).toBeLessThan(v.errOne);
    expect(v.strata).toBe(4);
  });
});
