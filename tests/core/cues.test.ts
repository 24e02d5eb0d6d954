// Depth cues against closed forms and hand-worked values: the aerial mix (e^(−βd) by hand, the limits), the
// thin-lens circle of confusion (0 at focus, its far limit, the angle c/v), the motion-parallax shift against
// projecting with a moved pinhole camera, and the planar shadow against intersecting the light ray with the plane.
import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  aerialFactor,
  aerialPerspective,
  circleOfConfusion,
  cocAngle,
  motionParallaxShift,
  planarShadowMatrix,
} from '../../src/core';

const SKY = [0.75, 0.85, 1];

describe('aerial perspective', () => {
  it('mixes by t = 1 − e^(−βd): worked by hand for β = 0.1/m at 10 m (t = 1 − 1/e)', () => {
    const t = 1 - Math.exp(-1);
    expect(aerialFactor(0.1, 10)).toBeCloseTo(0.6321205588, 10);
    const c = aerialPerspective([1, 0.5, 0], SKY, 0.1, 10);
    expect(c[0]).toBeCloseTo((1 - t) * 1 + t * 0.75, 12);
    expect(c[1]).toBeCloseTo((1 - t) * 0.5 + t * 0.85, 12);
    expect(c[2]).toBeCloseTo(t, 12);
    // ln 2 / β is where half the colour is sky.
    expect(aerialFactor(0.2, Math.LN2 / 0.2)).toBeCloseTo(0.5, 12);
  });

  it('keeps the colour at the eye and with clear air, and gets bluer with distance', () => {
    expect(aerialPerspective([0.9, 0.4, 0.1], SKY, 0.3, 0)).toEqual([0.9, 0.4, 0.1]);
    expect(aerialPerspective([0.9, 0.4, 0.1], SKY, 0, 50)).toEqual([0.9, 0.4, 0.1]);
    fc.assert(
      fc.property(
        fc.double({ min: 0.001, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 50, noNaN: true }),
        fc.double({ min: 0.01, max: 50, noNaN: true }),
        (beta, d, dd) => {
          const near = aerialPerspective([0.9, 0.4, 0.1], SKY, beta, d);
          const far = aerialPerspective([0.9, 0.4, 0.1], SKY, beta, d + dd);
          // Blue grows towards the sky's 1, red falls towards its 0.75; each channel between object and sky.
          return far[2] >= near[2] && far[0] <= near[0] && far[2] <= 1 && far[0] >= 0.75;
        },
      ),
      { seed: 17 },
    );
  });

  it('rejects a negative density or distance', () => {
    expect(() => aerialFactor(-0.1, 1)).toThrow(RangeError);
    expect(() => aerialFactor(0.1, -1)).toThrow(RangeError);
    expect(() => aerialPerspective([Number.NaN, 0, 0], SKY, 0.1, 1)).toThrow(RangeError);
  });
});

describe('circle of confusion', () => {
  it('is 0 at the focus distance and A·f·|d − d_f| / (d·(d_f − f)) elsewhere (by hand)', () => {
    // A = 25 mm, f = 50 mm, focused at 2 m, a point at 4 m: 0.025·0.05·2 / (4·1.95) = 0.000320513 m.
    expect(circleOfConfusion(0.025, 0.05, 2, 2)).toBe(0);
    expect(circleOfConfusion(0.025, 0.05, 2, 4)).toBeCloseTo(0.0025 / 7.8, 12);
    // Far away: A·f / (d_f − f).
    expect(circleOfConfusion(0.025, 0.05, 2, 1e12)).toBeCloseTo(0.00125 / 1.95, 12);
  });

  it('seen from the lens it is the aperture times the defocus in dioptres: c / v = A·|1/d − 1/d_f|', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.001, max: 0.1, noNaN: true }),
        fc.double({ min: 0.005, max: 0.1, noNaN: true }),
        fc.double({ min: 0.5, max: 20, noNaN: true }),
        fc.double({ min: 0.2, max: 100, noNaN: true }),
        (A, f, df, d) => {
          const v = (f * df) / (df - f); // the thin-lens image distance for the focus distance
          const c = circleOfConfusion(A, f, df, d);
          return Math.abs(c / v - cocAngle(A, df, d)) <= 1e-12 * Math.max(1, cocAngle(A, df, d));
        },
      ),
      { seed: 23 },
    );
    expect(cocAngle(0.02, 2, Infinity)).toBeCloseTo(0.01, 15);
    expect(cocAngle(0.004, 0.5, 2)).toBeCloseTo(0.004 * 1.5, 15);
  });

  it('rejects a focus inside the focal length and non-positive distances', () => {
    expect(() => circleOfConfusion(0.02, 0.05, 0.05, 1)).toThrow(RangeError);
    expect(() => circleOfConfusion(0.02, 0.05, 2, 0)).toThrow(RangeError);
    expect(() => cocAngle(0.02, 2, Number.NaN)).toThrow(RangeError);
    expect(() => cocAngle(-1, 2, 1)).toThrow(RangeError);
  });
});

describe('motion parallax', () => {
  it('is −f·h/Z: the same as projecting with the pinhole camera moved by h', () => {
    const f = 935.3;
    fc.assert(
      fc.property(
        fc.double({ min: -0.3, max: 0.3, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        fc.double({ min: 0.3, max: 40, noNaN: true }),
        (h, x, z) => {
          // A pinhole at (h, 0, 0) looking down −z maps (x, ·, −z) to column f·(x − h)/z.
          const moved = (f * (x - h)) / z;
          const still = (f * x) / z;
          return Math.abs(moved - still - motionParallaxShift(h, z, f)) < 1e-9;
        },
      ),
      { seed: 31 },
    );
    // By hand: 10 cm of head motion, f = 1000 px: 50 px at 2 m, 10 px at 10 m; near shifts more.
    expect(motionParallaxShift(0.1, 2, 1000)).toBeCloseTo(-50, 12);
    expect(motionParallaxShift(0.1, 10, 1000)).toBeCloseTo(-10, 12);
    expect(Object.is(motionParallaxShift(0, 3, 1000), 0)).toBe(true);
    expect(() => motionParallaxShift(0.1, 0, 1000)).toThrow(RangeError);
  });
});

describe('planar shadow', () => {
  it('puts every point on the plane, where the ray towards the light from there meets the point', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: 0.2, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
        ),
        fc.tuple(
          fc.double({ min: -5, max: 5, noNaN: true }),
          fc.double({ min: -0.5, max: 3, noNaN: true }),
          fc.double({ min: -10, max: 0, noNaN: true }),
        ),
        ([lx, ly, lz], [x, y, z]) => {
          const y0 = -0.8;
          const m = planarShadowMatrix([lx, ly, lz], y0);
          const q = vec4.transformMat4(vec4.create(), [x, y, z, 1], m);
          // The ray q + s·l with s = (y − y0)/l_y comes back to the point.
          // (gl-matrix stores float32: compare to its precision.)
          const s = (y - y0) / ly;
          const eps = 2e-5 * (1 + Math.abs(s) * 5);
          return (
            Math.abs((q[1] ?? 0) - y0) < eps &&
            Math.abs((q[0] ?? 0) + s * lx - x) < eps &&
            Math.abs((q[2] ?? 0) + s * lz - z) < eps &&
            q[3] === 1
          );
        },
      ),
      { seed: 41 },
    );
  });

  it('by hand: light straight above drops a point to its foot; a light from below is rejected', () => {
    const m = planarShadowMatrix([0, 1, 0], -1);
    const q = vec4.transformMat4(vec4.create(), [2, 3, -4, 1], m);
    expect(Array.from(q)).toEqual([2, -1, -4, 1]);
    const slant = vec4.transformMat4(vec4.create(), [0, 1, 0, 1], planarShadowMatrix([1, 1, 0], 0));
    expect(Array.from(slant)).toEqual([-1, 0, 0, 1]);
    expect(() => planarShadowMatrix([0, -1, 0], 0)).toThrow(RangeError);
    expect(mat4.determinant(m)).toBe(0);
  });
});
