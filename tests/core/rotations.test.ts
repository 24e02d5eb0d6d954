import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  compose3,
  eulerXYZ,
  gimbalCombined,
  lerpEuler,
  quatAngle,
  quatFromAxisAngle,
  quatFromMat4,
  quatToMat4,
  rotate3,
  slerpEuler,
} from '../../src/core';

const ang = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
function close(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-9): void {
  for (let i = 0; i < a.length; i++) expect(Math.abs((a[i] ?? 0) - (b[i] ?? 0))).toBeLessThan(eps);
}

describe('quatFromMat4', () => {
  it('inverts quatToMat4 up to sign, for every branch of Shepperd’s method', () => {
    fc.assert(
      fc.property(
        fc
          .tuple(
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: -1, max: 1, noNaN: true }),
            fc.double({ min: -1, max: 1, noNaN: true }),
          )
          .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        (axis, alpha) => {
          const q = quatFromAxisAngle(axis, alpha);
          const back = quatFromMat4(quatToMat4(q));
          const s = Math.sign((back[3] ?? 0) * (q[3] ?? 0)) || 1;
          close(
            back,
            Array.from(q).map((v) => s * v),
            1e-7,
          );
          expect(back[3] ?? 0).toBeGreaterThanOrEqual(0);
        },
      ),
      { seed: 41 },
    );
  });

  it('gives the lecture’s q = (cos(α/2), n sin(α/2)) for a quarter turn about z, stored as (x, y, z, w)', () => {
    const q = quatFromMat4(rotate3('z', Math.PI / 2));
    close(q, [0, 0, Math.SQRT1_2, Math.SQRT1_2]);
    // A half turn about x: the trace is −1, the x branch.
    close(quatFromMat4(rotate3('x', Math.PI)), [1, 0, 0, 0]);
  });
});

describe('interpolating orientations', () => {
  it('both ways start and end at the two orientations', () => {
    fc.assert(
      fc.property(ang, ang, ang, ang, ang, ang, (a0, a1, a2, b0, b1, b2) => {
        const A = [a0, a1, a2] as const;
        const B = [b0, b1, b2] as const;
        close(lerpEuler(A, B, 0), eulerXYZ(a0, a1, a2));
        close(lerpEuler(A, B, 1), eulerXYZ(b0, b1, b2));
        close(slerpEuler(A, B, 0).m, eulerXYZ(a0, a1, a2), 1e-7);
        close(slerpEuler(A, B, 1).m, eulerXYZ(b0, b1, b2), 1e-7);
      }),
      { seed: 42 },
    );
  });

  it('slerp turns at a constant rate; lerp of Euler angles does not', () => {
    const A = [0, 0, 0] as const;
    const B = [Math.PI * 0.9, Math.PI * 0.3, Math.PI * 0.9] as const;
    const total = quatAngle(quatFromMat4(eulerXYZ(...B)));
    for (const t of [0.25, 0.5, 0.75]) {
      expect(quatAngle(slerpEuler(A, B, t).q)).toBeCloseTo(t * total, 9);
    }
    const mid = quatAngle(quatFromMat4(lerpEuler(A, B, 0.5)));
    expect(Math.abs(mid - 0.5 * total)).toBeGreaterThan(0.05);
  });
});

describe('gimbal lock', () => {
  it('at β = ±90° only α ± γ matters (checked against the matrices)', () => {
    fc.assert(
      fc.property(ang, ang, fc.constantFrom(1, -1), (alpha, gamma, sign) => {
        const beta = (sign * Math.PI) / 2;
        const c = gimbalCombined(alpha, beta, gamma, 1e-9);
        expect(c).not.toBeNull();
        close(eulerXYZ(alpha, beta, gamma), compose3(rotate3('x', c ?? 0), rotate3('y', beta)), 1e-9);
      }),
      { seed: 43 },
    );
    expect(gimbalCombined(0.3, 0.2, 0.1)).toBeNull();
  });
});
