// Back-face test and alpha compositing: hand-worked cases, the two forms of the test, associativity of "over".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  backFaceTest,
  blendLayers,
  blendOver,
  blendSteps,
  isBackFace,
  overPremultiplied,
  premultiply,
  screenWinding,
  viewDirectionDot,
} from '../../src/core';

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

describe('the back-face test in its other forms', () => {
  it('the viewing-direction form d · n flips the sign; a constant direction is wrong in perspective', () => {
    // A wall facing +x at x = 1, seen by an eye at the origin looking along −z: (eye − a) · n < 0, a back face.
    const a: [number, number, number] = [1, 0, -1];
    const b: [number, number, number] = [1, 0, -3];
    const c: [number, number, number] = [1, 1, -1];
    const t = backFaceTest(a, b, c, [0, 0, 0]);
    expect(t.normal.map((v) => v + 0)).toEqual([2, 0, 0]);
    expect(t.towardsEye).toBe(-2);
    expect(t.backFace).toBe(true);
    // With d = a − eye the product is +2 (> 0: back face); with the constant view direction (0, 0, −1) it is
    // 0 and the test cannot tell: in perspective the direction differs per triangle.
    expect(viewDirectionDot(a, b, c, [1, 0, -1])).toBe(2);
    expect(viewDirectionDot(a, b, c, [0, 0, -1])).toBe(0);
  });

  it('the screen winding of the perspective image has the sign of (eye − a) · n', () => {
    const ahead = fc.tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -12, max: -0.5, noNaN: true }),
    );
    fc.assert(
      fc.property(ahead, ahead, ahead, (a, b, c) => {
        const w = screenWinding(a, b, c, [0, 0, 0], [0, 0, -1], [0, 1, 0]);
        const { towardsEye } = backFaceTest(a, b, c, [0, 0, 0]);
        expect(w).not.toBeNull();
        if (Math.abs(towardsEye) > 1e-6 && Math.abs(w ?? 0) > 1e-9)
          expect(Math.sign(w ?? 0)).toBe(Math.sign(towardsEye));
      }),
      SEED,
    );
    // A counter-clockwise triangle facing the camera: positive; behind the eye: null.
    expect(screenWinding([0, 0, -2], [1, 0, -2], [0, 1, -2], [0, 0, 0], [0, 0, -1], [0, 1, 0])).toBeCloseTo(
      0.25,
      12,
    );
    expect(screenWinding([0, 0, 2], [1, 0, -2], [0, 1, -2], [0, 0, 0], [0, 0, -1], [0, 1, 0])).toBeNull();
    expect(() => screenWinding([0, 0, -2], [1, 0, -2], [0, 1, -2], [0, 0, 0], [0, 1, 0], [0, 1, 0])).toThrow(
      /parallel/,
    );
  });
});

describe('blending layers in order', () => {
  const bg = { r: 1, g: 1, b: 1 };
  const red = { color: { r: 1, g: 0, b: 0 }, alpha: 0.5 };
  const blue = { color: { r: 0, g: 0, b: 1 }, alpha: 0.5 };
  it('by hand: red then blue over white, and the other order', () => {
    // Red over white: (1, 0.5, 0.5); blue over that: (0.5, 0.25, 0.75).
    const rb = blendLayers(bg, [red, blue]);
    expect([rb.r, rb.g, rb.b]).toEqual([0.5, 0.25, 0.75]);
    const br = blendLayers(bg, [blue, red]);
    expect([br.r, br.g, br.b]).toEqual([0.75, 0.25, 0.5]);
    const steps = [...blendSteps(bg, [red, blue])];
    expect(steps.map((s) => [s.layer, s.after.r, s.after.g, s.after.b])).toEqual([
      [0, 1, 0.5, 0.5],
      [1, 0.5, 0.25, 0.75],
    ]);
  });

  it('equals folding premultiplied "over" from the front, grouped either way', () => {
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    const layer = fc.record({ color: fc.record({ r: unit, g: unit, b: unit }), alpha: unit });
    fc.assert(
      fc.property(
        fc.record({ r: unit, g: unit, b: unit }),
        fc.array(layer, { minLength: 1, maxLength: 4 }),
        (b, ls) => {
          const straight = blendLayers(b, ls);
          // Front to back: the front layers composited first, the background last.
          let acc = premultiply({ r: 0, g: 0, b: 0 }, 0);
          for (let i = ls.length - 1; i >= 0; i--)
            acc = overPremultiplied(acc, premultiply(ls[i]!.color, ls[i]!.alpha));
          const pre = overPremultiplied(acc, premultiply(b, 1));
          expect(pre.r).toBeCloseTo(straight.r, 10);
          expect(pre.g).toBeCloseTo(straight.g, 10);
          expect(pre.b).toBeCloseTo(straight.b, 10);
        },
      ),
      SEED,
    );
  });
});
