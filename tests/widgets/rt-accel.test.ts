// The acceleration model: the BVH's work per ray grows far slower than n, and the camera projection puts the target in the image centre.
import { describe, expect, it } from 'vitest';
import {
  comparePlan,
  differingPixels,
  measureScaling,
  median,
  projector,
} from '../../src/widgets/rt-accel/model';
import { meshScene } from '../../src/render/rtscenes';

describe('rt-accel model', () => {
  it('BVH work per ray grows like log n while brute force grows like n', () => {
    const s = measureScaling([100, 1600, 25600], 8);
    expect(s[2]!.brute / s[0]!.brute).toBeGreaterThan(200);
    expect(s[2]!.bvh / s[0]!.bvh).toBeLessThan(6);
    expect(s[2]!.bvh).toBeLessThan(s[2]!.brute / 100);
  }, 60_000);

  it('the projection maps the camera target to the image centre and points behind the eye to null', () => {
    const sc = meshScene(8);
    const p = projector(sc, 100, 100);
    const c = p(...sc.camera.target);
    expect(c?.[0]).toBeCloseTo(50, 9);
    expect(c?.[1]).toBeCloseTo(50, 9);
    const e = sc.camera.eye;
    expect(p(e[0], e[1] + 1, e[2] + 10)).toBeNull();
  });

  it('counts differing pixels', () => {
    const a = new Uint8ClampedArray([1, 2, 3, 255, 4, 5, 6, 255]);
    const b = new Uint8ClampedArray([1, 2, 3, 255, 4, 5, 7, 255]);
    expect([differingPixels(a, a), differingPixels(a, b)]).toEqual([0, 1]);
  });

  it('a comparison warms each method up once, then times it three times; the median is the middle time', () => {
    const plan = comparePlan(['brute', 'bvh']);
    expect(plan).toEqual([
      { config: 'brute', round: 0 },
      { config: 'brute', round: 1 },
      { config: 'brute', round: 2 },
      { config: 'brute', round: 3 },
      { config: 'bvh', round: 0 },
      { config: 'bvh', round: 1 },
      { config: 'bvh', round: 2 },
      { config: 'bvh', round: 3 },
    ]);
    // A cold first render (the JIT, the build) does not count: the median of three ignores one outlier.
    expect(median([1200, 70, 66])).toBe(70);
    expect(median([3, 1, 2, 4])).toBe(2.5);
    expect(median([])).toBeNaN();
  });
});
