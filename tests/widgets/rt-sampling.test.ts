// The antialiasing model: supersampling converges to the exact coverage, and one ray per pixel is all-or-nothing.
import { describe, expect, it } from 'vitest';
import {
  coverage,
  IMG_H,
  IMG_W,
  inside,
  patternsFor,
  referenceCoverage,
  rmsError,
} from '../../src/widgets/rt-sampling/model';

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
});
