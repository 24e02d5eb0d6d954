// Back-face test and alpha compositing: hand-worked cases, the two forms of the test, associativity of "over".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { backFaceTest, blendOver, isBackFace, overPremultiplied, premultiply } from '../../src/core';

const SEED = { seed: 11 };
const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point = fc.tuple(coord, coord, coord);

describe('isBackFace', () => {
  it('a counter-clockwise triangle in the plane z = 0 faces +z', () => {
    const a: [number, number, number] = [0, 0, 0];
    const b: [number, number, number] = [1, 0, 0];
    const c: [number, number, number] = [0, 1, 0];
    expect(backFaceTest(a, b, c, [0, 0, 5])).toEqual({ normal: [0, 0, 1], towardsEye: 5, backFace: false });
    expect(isBackFace(a, b, c, [0.2, 0.2, -3])).toBe(true);
    // The eye in the triangle's plane sees it edge-on: culled (≤ 0).
    expect(isBackFace(a, b, c, [4, 4, 0])).toBe(true);
    // Swapping two vertices turns the triangle round.
    expect(isBackFace(a, c, b, [0, 0, 5])).toBe(true);
  });

  it('equals the viewing-direction form with the sign flipped: d = a − eye, visible when d · n < 0', () => {
    fc.assert(
      fc.property(point, point, point, point, (a, b, c, eye) => {
        const { normal, towardsEye } = backFaceTest(a, b, c, eye);
        const d = [a[0] - eye[0], a[1] - eye[1], a[2] - eye[2]];
        const dn = (d[0] ?? 0) * normal[0] + (d[1] ?? 0) * normal[1] + (d[2] ?? 0) * normal[2];
        expect(dn).toBeCloseTo(-towardsEye, 6);
        if (Math.abs(towardsEye) > 1e-6) expect(isBackFace(a, b, c, eye)).toBe(!(dn < 0));
      }),
      SEED,
    );
  });

  it('rejects NaN coordinates', () => {
    expect(() => isBackFace([0, 0, Number.NaN], [1, 0, 0], [0, 1, 0], [0, 0, 1])).toThrow(RangeError);
  });
});

describe('blendOver and overPremultiplied', () => {
  it("the summary's P = (1 − α)·B + α·O with numbers", () => {
    const p = blendOver({ r: 0, g: 0, b: 1 }, { r: 1, g: 0, b: 0 }, 0.25);
    expect(p.r).toBeCloseTo(0.25, 12);
    expect(p.g).toBe(0);
    expect(p.b).toBeCloseTo(0.75, 12);
    expect(blendOver({ r: 0.2, g: 0.4, b: 0.6 }, { r: 1, g: 1, b: 1 }, 0)).toEqual({
      r: 0.2,
      g: 0.4,
      b: 0.6,
    });
    expect(() => blendOver({ r: 0, g: 0, b: 0 }, { r: 1, g: 1, b: 1 }, 1.5)).toThrow(/alpha must lie in/);
  });

  const unit = fc.double({ min: 0, max: 1, noNaN: true });
  const rgb = fc.record({ r: unit, g: unit, b: unit });

  it('premultiplied over an opaque background equals the straight blend', () => {
    fc.assert(
      fc.property(rgb, rgb, unit, (bg, obj, alpha) => {
        const straight = blendOver(bg, obj, alpha);
        const pre = overPremultiplied(premultiply(obj, alpha), premultiply(bg, 1));
        expect(pre.a).toBeCloseTo(1, 12);
        expect(pre.r).toBeCloseTo(straight.r, 12);
        expect(pre.g).toBeCloseTo(straight.g, 12);
        expect(pre.b).toBeCloseTo(straight.b, 12);
      }),
      SEED,
    );
  });

  it('"over" on premultiplied colours is associative, and not commutative', () => {
    fc.assert(
      fc.property(rgb, unit, rgb, unit, rgb, unit, (c1, a1, c2, a2, c3, a3) => {
        const x = premultiply(c1, a1);
        const y = premultiply(c2, a2);
        const z = premultiply(c3, a3);
        const left = overPremultiplied(overPremultiplied(x, y), z);
        const right = overPremultiplied(x, overPremultiplied(y, z));
        for (const k of ['r', 'g', 'b', 'a'] as const) expect(left[k]).toBeCloseTo(right[k], 10);
      }),
      SEED,
    );
    const red = premultiply({ r: 1, g: 0, b: 0 }, 0.5);
    const blue = premultiply({ r: 0, g: 0, b: 1 }, 0.5);
    expect(overPremultiplied(red, blue)).toEqual({ r: 0.5, g: 0, b: 0.25, a: 0.75 });
    expect(overPremultiplied(blue, red)).toEqual({ r: 0.25, g: 0, b: 0.5, a: 0.75 });
  });
});
