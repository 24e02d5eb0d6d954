// Stereo cameras against hand-computed projections: off-axis frusta meet at the screen plane with no vertical
// parallax, toe-in has vertical parallax off the centre; parallax and vergence in closed form.
import { mat4, vec4 } from 'gl-matrix';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { screenParallax, stereoCamera, vergenceAngle, type StereoParams } from '../../src/core';

const P: StereoParams = {
  ipd: 0.063,
  convergence: 2,
  fovY: Math.PI / 3,
  aspect: 16 / 9,
  near: 0.1,
  far: 100,
  mode: 'off-axis',
};

/** NDC (x, y) of a world point for one eye. */
function ndc(eye: 'left' | 'right', p: StereoParams, pt: [number, number, number]): [number, number] {
  const { view, projection } = stereoCamera(eye, p);
  const m = mat4.multiply(mat4.create(), projection, view);
  const c = vec4.transformMat4(vec4.create(), [pt[0], pt[1], pt[2], 1], m);
  return [(c[0] ?? 0) / (c[3] ?? 1), (c[1] ?? 0) / (c[3] ?? 1)];
}

describe('stereoCamera', () => {
  it('off-axis: the projection is the frustum through the shared window, worked by hand', () => {
    const { projection, view } = stereoCamera('left', P);
    const halfH = 2 * Math.tan(Math.PI / 6);
    const halfW = halfH * (16 / 9);
    // Left eye at x = −0.0315: the window spans x = −halfW + 0.0315 … halfW + 0.0315 in its coordinates.
    const l = ((-halfW + 0.0315) * 0.1) / 2;
    const r = ((halfW + 0.0315) * 0.1) / 2;
    expect(projection[0]).toBeCloseTo((2 * 0.1) / (r - l), 6);
    expect(projection[8]).toBeCloseTo((r + l) / (r - l), 6);
    expect(view[12]).toBeCloseTo(0.0315, 6);
  });

  it('off-axis: a point on the screen plane lands on the same NDC in both eyes; no point has vertical parallax', () => {
    const c = fc.double({ min: -1, max: 1, noNaN: true });
    fc.assert(
      fc.property(c, c, fc.double({ min: 0.5, max: 50, noNaN: true }), (x, y, d) => {
        const onScreen: [number, number, number] = [x, y, -P.convergence];
        const [lx, ly] = ndc('left', P, onScreen);
        const [rx, ry] = ndc('right', P, onScreen);
        expect(lx).toBeCloseTo(rx, 9);
        expect(ly).toBeCloseTo(ry, 9);
        const anywhere: [number, number, number] = [x, y, -d];
        expect(ndc('left', P, anywhere)[1]).toBeCloseTo(ndc('right', P, anywhere)[1], 9);
      }),
      { seed: 5 },
    );
  });

  it('toe-in: both eyes look at the convergence point; a corner point shows vertical parallax', () => {
    const t: StereoParams = { ...P, mode: 'toe-in', ipd: 0.2 };
    const [lx, ly] = ndc('left', t, [0, 0, -2]);
    const [rx, ry] = ndc('right', t, [0, 0, -2]);
    expect([lx, ly, rx, ry].map((v) => Math.abs(v) < 1e-12)).toEqual([true, true, true, true]);
    const corner: [number, number, number] = [1.5, 1, -2];
    expect(Math.abs(ndc('left', t, corner)[1] - ndc('right', t, corner)[1])).toBeGreaterThan(1e-3);
  });

  it('bad parameters are refused', () => {
    expect(() => stereoCamera('left', { ...P, near: 0 })).toThrow(RangeError);
    expect(() => stereoCamera('left', { ...P, convergence: Number.NaN })).toThrow(RangeError);
    expect(() => stereoCamera('left', { ...P, fovY: Math.PI })).toThrow(RangeError);
  });
});

describe('screenParallax and vergenceAngle', () => {
  it('zero on the screen, negative in front, towards the ipd far away', () => {
    expect(screenParallax(0.063, 2, 2)).toBe(0);
    expect(screenParallax(0.063, 2, 1)).toBeCloseTo(-0.063, 12);
    expect(screenParallax(0.063, 2, 4)).toBeCloseTo(0.0315, 12);
    expect(screenParallax(0.063, 2, 1e9)).toBeCloseTo(0.063, 6);
    expect(() => screenParallax(0.063, 2, 0)).toThrow(RangeError);
  });

  it('the vergence angle is the angle between the two lines of sight', () => {
    // At 0.5 m with 63 mm: each eye turns atan(0.0315 / 0.5).
    expect(vergenceAngle(0.063, 0.5)).toBeCloseTo(2 * Math.atan(0.0315 / 0.5), 14);
    // Equal to the angle between the vectors from the eyes to the point (acos of their dot product).
    const d = 0.7;
    const u = [0.0315, 0, -d];
    const v = [-0.0315, 0, -d];
    const cos = ((u[0] ?? 0) * (v[0] ?? 0) + d * d) / (Math.hypot(0.0315, d) * Math.hypot(0.0315, d));
    expect(vergenceAngle(0.063, d)).toBeCloseTo(Math.acos(cos), 12);
    expect(() => vergenceAngle(0.063, -1)).toThrow(RangeError);
  });
});
