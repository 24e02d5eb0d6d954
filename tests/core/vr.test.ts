// The VR chapter's core against hand-worked values: toe-in's vertical parallax at the window's corners by
// explicit rotation, the comfort range, the anaglyph matrices and their crosstalk, the latency predictors.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  accommodationConflict,
  anaglyphCrosstalk,
  anaglyphPixel,
  angularLag,
  comfortRange,
  headYaw,
  integrateTwice,
  latencyErrorTrace,
  motionToPhoton,
  predictYaw,
  screenParallax,
  screenWindow,
  shownYaw,
  stereoParallaxPx,
  vergenceAngle,
  type StereoParams,
} from '../../src/core';

const P: StereoParams = {
  ipd: 0.063,
  convergence: 2,
  fovY: Math.PI / 3,
  aspect: 16 / 9,
  near: 0.1,
  far: 100,
  mode: 'toe-in',
};

/** NDC y of a point for an eye at x = ex turned to look at (0, 0, −D), by hand: rotate about y, divide. */
function toeInY(ex: number, pt: readonly number[], D: number, fovY: number): number {
  const fx = -ex;
  const fz = -D;
  const len = Math.hypot(fx, fz);
  // Depth along the viewing direction (the y axis stays the y axis: the eye only turns about y).
  const depth = ((pt[0]! - ex) * fx + pt[2]! * fz) / len;
  return pt[1]! / (depth * Math.tan(fovY / 2));
}

describe('stereo parallax in pixels', () => {
  it('toe-in: the top-right corner of the window, worked by rotating each eye by hand', () => {
    const [, , tr] = screenWindow(P);
    const yl = toeInY(-0.0315, tr!, 2, P.fovY);
    const yr = toeInY(0.0315, tr!, 2, P.fovY);
    const got = stereoParallaxPx(P, tr!, 1920, 1080)!;
    expect(got.vertical).toBeCloseTo(((yl - yr) * 1080) / 2, 3);
    // About −17 px: the right eye, nearer to the right edge, sees the corner larger (higher).
    expect(got.vertical).toBeLessThan(-15);
    expect(got.vertical).toBeGreaterThan(-20);
  });

  it('off-axis: no vertical parallax anywhere, and the horizontal one is the screen parallax in pixels', () => {
    const off = { ...P, mode: 'off-axis' as const };
    const [bl, br] = screenWindow(off);
    const width = br![0] - bl![0];
    fc.assert(
      fc.property(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.3, max: 40, noNaN: true }),
        (x, y, d) => {
          const q = stereoParallaxPx(off, [x, y, -d], 1920, 1080)!;
          expect(q.vertical).toBeCloseTo(0, 3); // float32 matrices: within 1/1000 px
          expect(q.horizontal).toBeCloseTo((screenParallax(0.063, 2, d) / width) * 1920, 3);
        },
      ),
      { seed: 17 },
    );
  });

  it('the four window corners of toe-in all show vertical parallax; the centre lines none', () => {
    for (const c of screenWindow(P))
      expect(Math.abs(stereoParallaxPx(P, c, 1920, 1080)!.vertical)).toBeGreaterThan(10);
    expect(stereoParallaxPx(P, [0.7, 0, -3], 1920, 1080)!.vertical).toBeCloseTo(0, 3);
    expect(stereoParallaxPx(P, [0, 0, 0.5], 1920, 1080)).toBeNull();
  });
});

describe('comfort range and the vergence–accommodation conflict', () => {
  it('the 1° rule: the vergence at near and far differs from the screen’s by exactly 1°', () => {
    const one = Math.PI / 180;
    const r = comfortRange(0.063, 2, one);
    expect(vergenceAngle(0.063, r.near) - vergenceAngle(0.063, 2)).toBeCloseTo(one, 12);
    expect(vergenceAngle(0.063, 2) - vergenceAngle(0.063, r.far)).toBeCloseTo(one, 12);
    // The screen's vergence at 4 m is 0.9°: less than 1°, so everything behind is comfortable.
    expect(comfortRange(0.063, 4, one).far).toBe(Infinity);
  });

  it('dioptres: an object at 0.5 m on a screen at 2 m is 1.5 D off the focus', () => {
    expect(accommodationConflict(2, 0.5)).toBeCloseTo(1.5, 12);
    expect(accommodationConflict(2, 2)).toBe(0);
    expect(() => accommodationConflict(0, 1)).toThrow(RangeError);
  });
});

describe('anaglyph', () => {
  it('colour: red from the left image, green and blue from the right', () => {
    expect(anaglyphPixel('colour', [0.9, 0.2, 0.1], [0.3, 0.6, 0.7])).toEqual([0.9, 0.6, 0.7]);
    const [r] = anaglyphPixel('half', [1, 0, 0], [0, 0, 0]);
    expect(r).toBeCloseTo(0.299, 12);
  });

  it('Dubois maps white and white to white (its rows sum to about 1) and keeps results in [0, 1]', () => {
    const w = anaglyphPixel('dubois', [1, 1, 1], [1, 1, 1]);
    w.forEach((c) => expect(c).toBeGreaterThan(0.97));
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 6, maxLength: 6 }),
        (c) => {
          for (const v of anaglyphPixel('dubois', c.slice(0, 3), c.slice(3)))
            expect(v >= 0 && v <= 1).toBe(true);
        },
      ),
      { seed: 3 },
    );
  });

  it('crosstalk: 0 with ideal filters, 2λ and λ with a leak for the colour anaglyph, negative for Dubois', () => {
    expect(anaglyphCrosstalk('colour', 'left', 0)).toBe(0);
    expect(anaglyphCrosstalk('colour', 'left', 0.1)).toBeCloseTo(0.2, 12);
    expect(anaglyphCrosstalk('colour', 'right', 0.1)).toBeCloseTo(0.1 / 2, 12);
    expect(anaglyphCrosstalk('dubois', 'left', 0)).toBeLessThan(0);
    expect(() => anaglyphCrosstalk('dubois', 'left', 2)).toThrow(RangeError);
  });
});

describe('latency and prediction', () => {
  it('the latency sum and the lag: 120 °/s for 50 ms is 6°', () => {
    expect(motionToPhoton(0.01, 0.025, 0.015)).toBeCloseTo(0.05, 12);
    expect(angularLag(120, 0.05)).toBeCloseTo(6, 12);
    expect(() => motionToPhoton(-1, 0, 0)).toThrow(RangeError);
  });

  it('prediction with ω is exact for constant ω, with ω and α for constant α', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: 0, max: 0.2, noNaN: true }),
        (th, om, al, dt) => {
          expect(predictYaw('omega', th, om, 0, dt)).toBeCloseTo(th + om * dt, 12);
          const truth = th + om * dt + (al * dt * dt) / 2;
          expect(predictYaw('omega-alpha', th, om, al, dt)).toBeCloseTo(truth, 12);
          expect(predictYaw('none', th, om, al, dt)).toBe(th);
        },
      ),
      { seed: 9 },
    );
  });

  it('the head turn: ω and α are the derivatives of θ (central differences)', () => {
    const m = { amplitude: 0.5, frequency: 0.7 };
    const h = 1e-5;
    for (const t of [0, 0.13, 0.5, 1.1]) {
      const d = (headYaw(m, t + h).theta - headYaw(m, t - h).theta) / (2 * h);
      const dd = (headYaw(m, t + h).omega - headYaw(m, t - h).omega) / (2 * h);
      expect(headYaw(m, t).omega).toBeCloseTo(d, 6);
      expect(headYaw(m, t).alpha).toBeCloseTo(dd, 4);
    }
  });

  it('without hold (a very high frame rate) and no prediction the error is θ(t) − θ(t − latency)', () => {
    const s = {
      motion: { amplitude: 0.5, frequency: 0.5 },
      latency: 0.05,
      fps: 1e6,
      predictor: 'none' as const,
    };
    const t = 0.3;
    const e = shownYaw(s, t).error;
    expect(e).toBeCloseTo(0.5 * Math.sin(Math.PI * t) - 0.5 * Math.sin(Math.PI * (t - 0.05)), 5);
  });

  it('the peak error falls with prediction: none > ω > ω + α', () => {
    const base = { motion: { amplitude: 0.5, frequency: 0.5 }, latency: 0.05, fps: 1000 };
    const peak = (p: 'none' | 'omega' | 'omega-alpha'): number =>
      latencyErrorTrace({ ...base, predictor: p }, 4, 2001).peak;
    // No prediction: at most ω_max · latency = A·2πf·L (≈ 0.0785 rad), plus the hold.
    expect(peak('none')).toBeLessThan(0.5 * Math.PI * 0.051 + 0.5 * Math.PI * 0.001);
    expect(peak('none')).toBeGreaterThan(0.07);
    expect(peak('omega')).toBeLessThan(peak('none') / 5);
    expect(peak('omega-alpha')).toBeLessThan(peak('omega'));
  });

  it('integrating a constant accelerometer bias twice drifts like ½·b·t²', () => {
    const b = 0.02;
    const dt = 0.001;
    const x = integrateTwice(new Float64Array(10000).fill(b), dt);
    // Semi-implicit Euler: x_n = b·dt²·n(n+1)/2, within one step of ½·b·t².
    expect(x[10000]).toBeCloseTo((b * dt * dt * 10000 * 10001) / 2, 12);
    expect(x[10000]).toBeCloseTo(0.5 * b * 100, 2);
  });
});
