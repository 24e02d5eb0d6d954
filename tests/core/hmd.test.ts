// HMD optics against hand-worked values and from-above geometry: the lens's field, the overlap and total field
// of two canted eyes (checked against intersecting the frustum edges as lines), the eye cameras and the AR mix.
import { mat4, vec4 } from 'gl-matrix';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arMix,
  binocularFov,
  degToRad,
  hmdEyeCamera,
  lensFov,
  overlapInImage,
  overlapWidth,
} from '../../src/core';

const deg = (d: number): number => degToRad(d);
const SEED = { seed: 1717, numRuns: 300 };

describe('lensFov', () => {
  it('display 35 mm half-wide at f = 35 mm: 90°, the rim (20 mm at 15 mm) allows 106.26°', () => {
    const l = lensFov(35, 35, 20, 15);
    expect(l.fov).toBeCloseTo(Math.PI / 2, 12);
    expect((l.rimFov * 180) / Math.PI).toBeCloseTo(106.2602, 3);
    expect(l.limitedBy).toBe('display');
  });

  it('a small lens far from the eye limits the field: 2·atan(10/15) = 67.38°', () => {
    const l = lensFov(35, 35, 10, 15);
    expect((l.fov * 180) / Math.PI).toBeCloseTo(67.3801, 3);
    expect(l.limitedBy).toBe('lens');
  });

  it('refuses lengths that are not positive', () => {
    expect(() => lensFov(0, 35, 20, 15)).toThrow(RangeError);
    expect(() => lensFov(35, Number.NaN, 20, 15)).toThrow(RangeError);
  });
});

describe('binocularFov', () => {
  it('100° per eye, parallel: overlap 100°, total 100°, the overlap starts 26.43 mm in front (IPD 63 mm)', () => {
    const b = binocularFov(deg(100), 0, 63);
    expect(b.overlap).toBeCloseTo(deg(100), 12);
    expect(b.total).toBeCloseTo(deg(100), 12);
    expect(b.overlapStart).toBeCloseTo(31.5 / 1.19175359259421, 6);
  });

  it('canted out by 10°: inner 40°, outer 60°, overlap 80°, total 120°, start 32/tan 40° = 38.14 mm', () => {
    const b = binocularFov(deg(100), deg(10), 64);
    expect(b.inner).toBeCloseTo(deg(40), 12);
    expect(b.outer).toBeCloseTo(deg(60), 12);
    expect(b.overlap).toBeCloseTo(deg(80), 12);
    expect(b.total).toBeCloseTo(deg(120), 12);
    expect(b.overlapStart).toBeCloseTo(32 / 0.83909963117728, 6);
  });

  it('canted past fov/2: no overlap, a gap straight ahead, the union is both fields', () => {
    const b = binocularFov(deg(100), deg(60), 63);
    expect(b.overlap).toBe(0);
    expect(b.gap).toBeCloseTo(deg(20), 12);
    expect(b.total).toBeCloseTo(deg(200), 12);
    expect(b.overlapStart).toBe(Infinity);
  });

  it('refuses a field outside (0, π) and a cant that turns an edge behind the ear', () => {
    expect(() => binocularFov(0, 0, 63)).toThrow(RangeError);
    expect(() => binocularFov(Math.PI, 0, 63)).toThrow(RangeError);
    expect(() => binocularFov(deg(100), deg(-5), 63)).toThrow(RangeError);
    expect(() => binocularFov(deg(170), deg(100), 63)).toThrow(RangeError);
    expect(() => binocularFov(deg(100), 0, -1)).toThrow(RangeError);
  });

  const arb = fc.record({
    fov: fc.double({ min: 0.2, max: 2.5, noNaN: true }),
    k: fc.double({ min: 0, max: 1.2, noNaN: true }),
    ipd: fc.double({ min: 0, max: 100, noNaN: true }),
  });

  it('overlap ≤ each eye’s field, total + overlap = 2·fov', () => {
    fc.assert(
      fc.property(arb, ({ fov, k, ipd }) => {
        const cant = k * (fov / 2);
        const b = binocularFov(fov, cant, ipd);
        expect(b.overlap).toBeLessThanOrEqual(fov + 1e-12);
        expect(b.total + b.overlap).toBeCloseTo(2 * fov, 9);
        expect(b.total).toBeGreaterThanOrEqual(b.overlap - 1e-9);
      }),
      SEED,
    );
  });

  it('canting further out shrinks the overlap and widens the total field', () => {
    fc.assert(
      fc.property(arb, fc.double({ min: 0.001, max: 0.3, noNaN: true }), ({ fov, k, ipd }, dk) => {
        const cant = k * (fov / 2);
        const a = binocularFov(fov, cant, ipd);
        const b = binocularFov(fov, cant + dk * (fov / 2), ipd);
        expect(b.overlap).toBeLessThanOrEqual(a.overlap);
        expect(b.total).toBeGreaterThanOrEqual(a.total - 1e-12);
        if (a.inner > 0) expect(b.overlap).toBeLessThan(a.overlap);
        if (b.inner > 0) expect(b.total).toBeGreaterThan(a.total);
      }),
      SEED,
    );
  });

  it('the overlap starts where the two inner edges cross (intersecting them as lines)', () => {
    fc.assert(
      fc.property(arb, ({ fov, k, ipd }) => {
        const cant = k * (fov / 2);
        const b = binocularFov(fov, cant, ipd);
        if (!(b.inner > 0.01)) return;
        // Left eye at (−ipd/2, 0) with its inner edge at the angle inner to the right of straight ahead
        // (x across, d forward); the right eye's mirrored. Solve −ipd/2 + d·sin/cos = ipd/2 − d·sin/cos.
        const [dx, dd] = [Math.sin(b.inner), Math.cos(b.inner)];
        // Parametric: L(s) = (−ipd/2 + s·dx, s·dd), R(t) = (ipd/2 − t·dx, t·dd) ⇒ s = t, s·2dx = ipd.
        const s = ipd / (2 * dx);
        expect(b.overlapStart).toBeCloseTo(s * dd, 6);
        expect(b.overlapStart).toBeCloseTo(ipd / 2 / Math.tan(b.inner), 9);
        expect(overlapWidth(fov, cant, ipd, b.overlapStart)).toBeCloseTo(0, 6);
      }),
      SEED,
    );
  });

  it('the overlap widens by 2·tan(inner) per unit of distance; its angle from the centre tends to 2·inner', () => {
    const fov = deg(90);
    const cant = deg(5);
    const w1 = overlapWidth(fov, cant, 63, 1000);
    const w2 = overlapWidth(fov, cant, 63, 2000);
    expect(w2 - w1).toBeCloseTo(2000 * Math.tan(deg(40)), 6);
    expect(overlapWidth(fov, cant, 63, 10)).toBe(0);
    const far = 1e7;
    expect(2 * Math.atan(overlapWidth(fov, cant, 63, far) / (2 * far))).toBeCloseTo(deg(80), 5);
  });
});

function ndc(eye: 'left' | 'right', p: Parameters<typeof hmdEyeCamera>[1], pt: number[]): number[] {
  const { view, projection } = hmdEyeCamera(eye, p);
  const m = mat4.multiply(mat4.create(), projection, view);
  const c = vec4.transformMat4(vec4.create(), [pt[0] ?? 0, pt[1] ?? 0, pt[2] ?? 0, 1], m);
  return [(c[0] ?? 0) / (c[3] ?? 1), (c[1] ?? 0) / (c[3] ?? 1)];
}

describe('hmdEyeCamera', () => {
  const p = { ipd: 0.064, fov: deg(100), cant: deg(10), near: 0.05, far: 50 };
  it('the canted axis lands in the image centre and the outer edge at the image’s outer border', () => {
    for (const eye of ['left', 'right'] as const) {
      const sgn = eye === 'left' ? -1 : 1;
      const e = [(sgn * p.ipd) / 2, 0, 0];
      const along = (az: number, d: number): number[] => [
        (e[0] ?? 0) + sgn * Math.sin(az) * d,
        0,
        -Math.cos(az) * d,
      ];
      const c = ndc(eye, p, along(p.cant, 3));
      expect(c[0]).toBeCloseTo(0, 6);
      expect(c[1]).toBeCloseTo(0, 6);
      expect(ndc(eye, p, along(p.cant + p.fov / 2, 3))[0]).toBeCloseTo(sgn, 6);
      expect(ndc(eye, p, along(p.cant - p.fov / 2, 3))[0]).toBeCloseTo(-sgn, 6);
    }
  });

  it('the overlap in each image lies on its nasal side and ends at the border', () => {
    const l = overlapInImage('left', p.fov, p.cant)!;
    const r = overlapInImage('right', p.fov, p.cant)!;
    expect(l[0]).toBeCloseTo(Math.tan(deg(-30)) / Math.tan(deg(50)), 12);
    expect(l[1]).toBeCloseTo(1, 12);
    expect(r[0]).toBeCloseTo(-1, 12);
    expect(r[1]).toBeCloseTo(-l[0], 12);
    expect(overlapInImage('left', p.fov, 0)).toEqual([-1, 1]);
    expect(overlapInImage('left', p.fov, deg(55))).toBeNull();
    // A far point straight ahead at the overlap's edge lands where overlapInImage says.
    const edge = [Math.sin(deg(40)) * 1e4, 0, -Math.cos(deg(40)) * 1e4];
    expect(ndc('left', p, edge)[0]).toBeCloseTo(l[1], 4);
  });
});

describe('arMix', () => {
  it('additive: out = T·B + a·C; black adds nothing (it is transparent)', () => {
    const red = arMix([1, 0, 0, 1], [0.5, 0.5, 0.5], 0.8, 1, 'additive');
    expect(red[0]).toBeCloseTo(1, 12);
    expect(red[1]).toBeCloseTo(0.4, 12);
    expect(red[2]).toBeCloseTo(0.4, 12);
    expect(arMix([0, 0, 0, 1], [0.5, 0.5, 0.5], 0.8, 1, 'additive')).toEqual(
      arMix([0, 0, 0, 0], [0.5, 0.5, 0.5], 0.8, 1, 'additive'),
    );
  });

  it('occlusion ("over"): out = a·C + (1 − a)·T·B, so black can hide the world', () => {
    const half = arMix([1, 0, 0, 1], [0, 0, 1], 1, 0.5, 'occlusion');
    expect(half[0]).toBeCloseTo(0.5, 12);
    expect(half[1]).toBeCloseTo(0, 12);
    expect(half[2]).toBeCloseTo(0.5, 12);
    expect(arMix([0, 0, 0, 1], [0.9, 0.9, 0.9], 0.7, 1, 'occlusion')).toEqual([0, 0, 0]);
  });

  it('no coverage shows the world through the glass; additive is never darker than occlusion', () => {
    fc.assert(
      fc.property(
        fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })),
        fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true })),
        ([t, op], [c, bg]) => {
          const none = arMix([c, c, c, 0], [bg, bg, bg], t, op, 'occlusion');
          expect(none[0]).toBeCloseTo(t * bg, 12);
          const add = arMix([c, c, c, 1], [bg, bg, bg], t, op, 'additive');
          const over = arMix([c, c, c, 1], [bg, bg, bg], t, op, 'occlusion');
          expect(add[0]).toBeGreaterThanOrEqual(over[0] - 1e-12);
          expect(add[0]).toBeLessThanOrEqual(1);
        },
      ),
      SEED,
    );
  });

  it('refuses a transmission or opacity outside [0, 1] and an unknown mode', () => {
    expect(() => arMix([1, 1, 1, 1], [0, 0, 0], 1.5, 1, 'additive')).toThrow(RangeError);
    expect(() => arMix([1, 1, 1, 1], [0, 0, 0], 0.5, -0.1, 'additive')).toThrow(RangeError);
    expect(() => arMix([1, 1, 1, 1], [0, 0, 0], 0.5, 1, 'video' as 'additive')).toThrow(RangeError);
  });
});

describe('hmdEyeCamera with an aspect', () => {
  it('keeps the horizontal field across a 16:10 image', () => {
    const p = { ipd: 0, fov: degToRad(110), cant: 0, near: 0.05, far: 50, aspect: 1.6 };
    const az = degToRad(55);
    expect(ndc('left', p, [Math.sin(az) * 2, 0, -Math.cos(az) * 2])[0]).toBeCloseTo(1, 6);
    // The top edge: tan(fovY/2) = tan 55° / 1.6.
    const ty = Math.tan(az) / 1.6;
    expect(ndc('left', p, [0, ty * 2, -2])[1]).toBeCloseTo(1, 6);
  });
});
