// Transformation tests: each builder against the lecture's matrix written out by hand and gl-matrix, composition order, inverses, Euler, Rodrigues, quaternions.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3, mat4, quat, vec3, type ReadonlyMat3, type ReadonlyMat4, type ReadonlyQuat } from 'gl-matrix';
import {
  applyMat3ToPoint,
  applyMat4ToPoint,
  axisAngle,
  compose2,
  compose3,
  eulerFromMat4,
  eulerXYZ,
  invert2,
  invert3,
  isGimbalLock,
  mat3Rows,
  mat4Rows,
  quatFromAxisAngle,
  quatToMat4,
  reflect2,
  reflect3,
  rodriguesParts,
  rotate2,
  rotate3,
  scale2,
  scale3,
  shear2,
  shear3,
  slerp,
  translate2,
  translate3,
} from '../../src/core';

const SEED = { seed: 42 };

// gl-matrix's create() gives Float32Arrays; these Float64 twins (identity for matrices and quaternions, as
// create() is) keep gl-matrix's reference values at double precision.
const m3 = (): mat3 => mat3.identity(new Float64Array(9));
const m4 = (): mat4 => mat4.identity(new Float64Array(16));
const q4 = (): quat => quat.identity(new Float64Array(4));
const v3 = (): vec3 => new Float64Array(3);

/** A matrix written row by row as in the lecture, turned into column-major storage by gl-matrix's transpose. */
function lecture3(rows: number[][]): mat3 {
  return mat3.transpose(new Float64Array(9), rows.flat());
}
function lecture4(rows: number[][]): mat4 {
  return mat4.transpose(new Float64Array(16), rows.flat());
}

function expectMat(actual: ArrayLike<number>, expected: ArrayLike<number>, eps = 1e-12): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const a = actual[i] ?? Number.NaN;
    const e = expected[i] ?? Number.NaN;
    if (!(Math.abs(a - e) <= eps)) {
      throw new Error(`entry ${i} (column ${Math.floor(i / Math.sqrt(expected.length))}): ${a} != ${e}`);
    }
  }
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs((a[i] ?? Number.NaN) - (b[i] ?? Number.NaN)));
  return d;
}

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const axisArb = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1);

describe('2D builders match the lecture matrices', () => {
  it("translates by the lecture's example x + 2", () => {
    expectMat(
      translate2(2, 0),
      lecture3([
        [1, 0, 2],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    expectMat(
      translate2(-1.5, 4),
      lecture3([
        [1, 0, -1.5],
        [0, 1, 4],
        [0, 0, 1],
      ]),
    );
  });

  it("scales by the lecture's example factor 2", () => {
    expectMat(
      scale2(2, 2),
      lecture3([
        [2, 0, 0],
        [0, 2, 0],
        [0, 0, 1],
      ]),
    );
    expectMat(
      scale2(3, 0.5),
      lecture3([
        [3, 0, 0],
        [0, 0.5, 0],
        [0, 0, 1],
      ]),
    );
  });

  it('mirrors across the x-axis (y -> -y) and across the y-axis (x -> -x)', () => {
    expectMat(
      reflect2('x'),
      lecture3([
        [1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    );
    expectMat(
      reflect2('y'),
      lecture3([
        [-1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
  });

  it('rotates counter-clockwise: 90° takes (1, 0) to (0, 1)', () => {
    const phi = 0.7;
    expectMat(
      rotate2(phi),
      lecture3([
        [Math.cos(phi), -Math.sin(phi), 0],
        [Math.sin(phi), Math.cos(phi), 0],
        [0, 0, 1],
      ]),
    );
    const p = applyMat3ToPoint(rotate2(Math.PI / 2), [1, 0]);
    expect(p[0]).toBeCloseTo(0, 15);
    expect(p[1]).toBeCloseTo(1, 15);
  });

  it("shears in x as the lecture's square: 0.5 turns the y column into (0.5, 1, 0)", () => {
    const m = shear2('x', 0.5);
    expectMat(
      m,
      lecture3([
        [1, 0.5, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    expect([m[3], m[4], m[5]]).toEqual([0.5, 1, 0]);
    expectMat(
      shear2('y', 2),
      lecture3([
        [1, 0, 0],
        [2, 1, 0],
        [0, 0, 1],
      ]),
    );
    expect(Array.from(applyMat3ToPoint(shear2('y', 2), [3, 1]))).toEqual([3, 7]);
  });

  it('agrees with gl-matrix for translation, scaling and rotation', () => {
    fc.assert(
      fc.property(coord, coord, angle, (a, b, phi) => {
        expect(maxDiff(translate2(a, b), mat3.fromTranslation(m3(), [a, b]))).toBeLessThan(1e-12);
        expect(maxDiff(scale2(a, b), mat3.fromScaling(m3(), [a, b]))).toBeLessThan(1e-12);
        expect(maxDiff(rotate2(phi), mat3.fromRotation(m3(), phi))).toBeLessThan(1e-12);
      }),
      SEED,
    );
  });

  it('rejects NaN parameters and unknown axes with a RangeError', () => {
    expect(() => translate2(Number.NaN, 0)).toThrow(/tx must be a finite number/);
    expect(() => rotate2(Infinity)).toThrow(RangeError);
    expect(() => reflect2('z' as 'x')).toThrow(/axis must be one of/);
    expect(() => shear2('x', Number.NaN)).toThrow(RangeError);
  });
});

describe('3D builders match the lecture matrices', () => {
  const c = Math.cos(0.4);
  const s = Math.sin(0.4);

  it("translates by the lecture's example (3, 0, -2) and scales by its 0.5", () => {
    expectMat(
      translate3(3, 0, -2),
      lecture4([
        [1, 0, 0, 3],
        [0, 1, 0, 0],
        [0, 0, 1, -2],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      scale3(0.5, 0.5, 0.5),
      lecture4([
        [0.5, 0, 0, 0],
        [0, 0.5, 0, 0],
        [0, 0, 0.5, 0],
        [0, 0, 0, 1],
      ]),
    );
  });

  it('rotates about x, y and z as the lecture writes them', () => {
    expectMat(
      rotate3('x', 0.4),
      lecture4([
        [1, 0, 0, 0],
        [0, c, -s, 0],
        [0, s, c, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      rotate3('y', 0.4),
      lecture4([
        [c, 0, s, 0],
        [0, 1, 0, 0],
        [-s, 0, c, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      rotate3('z', 0.4),
      lecture4([
        [c, -s, 0, 0],
        [s, c, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
  });

  it('turns counter-clockwise looking down each axis: x: y -> z, y: z -> x, z: x -> y', () => {
    const q = Math.PI / 2;
    expectMat(applyMat4ToPoint(rotate3('x', q), [0, 1, 0]), [0, 0, 1], 1e-15);
    expectMat(applyMat4ToPoint(rotate3('y', q), [0, 0, 1]), [1, 0, 0], 1e-15);
    expectMat(applyMat4ToPoint(rotate3('z', q), [1, 0, 0]), [0, 1, 0], 1e-15);
  });

  it("agrees with gl-matrix's fromXRotation, fromYRotation, fromZRotation, fromTranslation, fromScaling", () => {
    fc.assert(
      fc.property(angle, coord, coord, coord, (phi, x, y, z) => {
        expect(maxDiff(rotate3('x', phi), mat4.fromXRotation(m4(), phi))).toBeLessThan(1e-12);
        expect(maxDiff(rotate3('y', phi), mat4.fromYRotation(m4(), phi))).toBeLessThan(1e-12);
        expect(maxDiff(rotate3('z', phi), mat4.fromZRotation(m4(), phi))).toBeLessThan(1e-12);
        expect(maxDiff(translate3(x, y, z), mat4.fromTranslation(m4(), [x, y, z]))).toBeLessThan(1e-12);
        expect(maxDiff(scale3(x, y, z), mat4.fromScaling(m4(), [x, y, z]))).toBeLessThan(1e-12);
      }),
      SEED,
    );
  });

  it("mirrors in a plane by setting that plane's normal axis to -1 ('xy' negates z)", () => {
    expectMat(
      reflect3('xy'),
      lecture4([
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, -1, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      reflect3('yz'),
      lecture4([
        [-1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      reflect3('xz'),
      lecture4([
        [1, 0, 0, 0],
        [0, -1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
  });

  it("shears as the lecture's three matrices: the named axis's column tilts", () => {
    expectMat(
      shear3('x', 2, 3),
      lecture4([
        [1, 0, 0, 0],
        [2, 1, 0, 0],
        [3, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      shear3('y', 2, 3),
      lecture4([
        [1, 2, 0, 0],
        [0, 1, 0, 0],
        [0, 3, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
    expectMat(
      shear3('z', 2, 3),
      lecture4([
        [1, 0, 2, 0],
        [0, 1, 3, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
      ]),
    );
    // 'x': y' = y + a x, z' = z + b x
    expect(Array.from(applyMat4ToPoint(shear3('x', 2, 3), [1, 1, 1]))).toEqual([1, 3, 4]);
  });

  it('rejects non-finite parameters and unknown planes', () => {
    expect(() => translate3(0, 0, Number.NaN)).toThrow(/tz/);
    expect(() => reflect3('zz' as 'xy')).toThrow(RangeError);
    expect(() => rotate3('w' as 'x', 1)).toThrow(RangeError);
    expect(() => shear3('y', 1, -Infinity)).toThrow(/b must be a finite number/);
  });
});

describe('composition', () => {
  it('applies the last factor first: T * R rotates, then translates', () => {
    const tr = applyMat3ToPoint(compose2(translate2(1, 0), rotate2(Math.PI / 2)), [1, 0]);
    expectMat(tr, [1, 1], 1e-15);
    const rt = applyMat3ToPoint(compose2(rotate2(Math.PI / 2), translate2(1, 0)), [1, 0]);
    expectMat(rt, [0, 2], 1e-15);
  });

  it('is the identity with no factors and the factor itself with one', () => {
    expectMat(compose2(), m3());
    expectMat(compose3(), m4());
    const m = shear3('z', 1, 2);
    expectMat(compose3(m), m);
  });

  it("equals gl-matrix's left-to-right products", () => {
    fc.assert(
      fc.property(angle, coord, coord, (phi, a, b) => {
        const ms = [rotate3('y', phi), translate3(a, b, 1), scale3(1, a, b), shear3('x', b, a)];
        let ref = m4();
        for (const m of ms) ref = mat4.multiply(m4(), ref, m);
        return maxDiff(compose3(...ms), ref) < 1e-12;
      }),
      SEED,
    );
  });

  it('composes with its inverse to the identity, both ways (2D and 3D)', () => {
    fc.assert(
      fc.property(angle, coord, coord, fc.double({ min: 0.2, max: 5, noNaN: true }), (phi, a, b, k) => {
        const t2 = compose2(translate2(a, b), rotate2(phi), scale2(k, 1 / k), shear2('x', b / 10));
        expect(maxDiff(compose2(t2, invert2(t2)), m3())).toBeLessThan(1e-9);
        expect(maxDiff(compose2(invert2(t2), t2), m3())).toBeLessThan(1e-9);
        const t3 = compose3(
          translate3(a, b, 1),
          eulerXYZ(phi, a, b),
          scale3(k, 1, 1 / k),
          shear3('y', a / 10, 0),
        );
        expect(maxDiff(compose3(t3, invert3(t3)), m4())).toBeLessThan(1e-9);
        expect(maxDiff(invert3(t3), mat4.invert(m4(), t3) ?? [])).toBeLessThan(1e-9);
      }),
      SEED,
    );
  });

  it('refuses to invert a singular matrix (scale by 0) with a RangeError', () => {
    expect(() => invert2(scale2(0, 1))).toThrow(/singular/);
    expect(() => invert3(scale3(1, 1, 0))).toThrow(RangeError);
    expect(() => invert3(new Float64Array(16))).toThrow(RangeError);
  });

  it('inverts a tiny but regular scale', () => {
    expectMat(compose2(scale2(1e-8, 1e-8), invert2(scale2(1e-8, 1e-8))), m3(), 1e-12);
  });

  it('divides by w for a projective 2D matrix, and refuses w = 0', () => {
    const m = lecture3([
      [1, 0, 0],
      [0, 1, 0],
      [1, 0, 1],
    ]);
    expectMat(applyMat3ToPoint(m, [1, 2]), [0.5, 1], 1e-15);
    expect(() => applyMat3ToPoint(m, [-1, 0])).toThrow(/w = 0/);
  });

  it('prints matrices row by row, as the lecture writes them', () => {
    expect(mat3Rows(translate2(2, 3))).toEqual([
      [1, 0, 2],
      [0, 1, 3],
      [0, 0, 1],
    ]);
    expect(mat4Rows(translate3(3, 0, -2))[2]).toEqual([0, 0, 1, -2]);
  });

  it('leaves its factors unchanged and returns a fresh matrix each call', () => {
    const a = rotate2(0.3);
    const b = translate2(1, 2);
    const before = [Array.from(a), Array.from(b)];
    const c1 = compose2(a, b);
    const c2 = compose2(a, b);
    expect([Array.from(a), Array.from(b)]).toEqual(before);
    expect(c1).not.toBe(c2);
    expect(compose3()).not.toBe(compose3());
  });

  it('stores no -0, so a printed rotation by 0 shows 0 where -sin sits', () => {
    expect(Object.is(rotate2(0)[3], 0)).toBe(true);
    expect(Object.is(rotate3('x', 0)[9], 0)).toBe(true);
  });

  it('rejects a matrix with the wrong length or a NaN entry', () => {
    expect(() => compose2(new Float64Array(16) as unknown as ReadonlyMat3)).toThrow(/exactly 9/);
    const bad = m4();
    bad[5] = Number.NaN;
    expect(() => compose3(bad as ReadonlyMat4)).toThrow(/ms\[0\]\[5\]/);
  });
});

describe('Euler angles', () => {
  it('is Rx(alpha) * Ry(beta) * Rz(gamma)', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, g) => {
        const ref = m4();
        mat4.multiply(ref, mat4.fromXRotation(m4(), a), mat4.fromYRotation(m4(), b));
        mat4.multiply(ref, ref, mat4.fromZRotation(m4(), g));
        return maxDiff(eulerXYZ(a, b, g), ref) < 1e-12;
      }),
      SEED,
    );
  });

  it('recovers angles that rebuild the same matrix', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, g) => {
        const m = eulerXYZ(a, b, g);
        const e = eulerFromMat4(m);
        return maxDiff(eulerXYZ(e.alpha, e.beta, e.gamma), m) < 1e-9 && Math.abs(e.beta) <= Math.PI / 2;
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('detects gimbal lock at beta = ±90°, where only alpha + gamma (or alpha - gamma) matters', () => {
    expect(isGimbalLock(Math.PI / 2)).toBe(true);
    expect(isGimbalLock(-Math.PI / 2)).toBe(true);
    expect(isGimbalLock(Math.PI / 2 - 0.01)).toBe(false);
    expect(isGimbalLock(0)).toBe(false);
    // The lost degree of freedom: at beta = 90° two different (alpha, gamma) give one matrix.
    expect(maxDiff(eulerXYZ(0.3, Math.PI / 2, 0.2), eulerXYZ(0.5, Math.PI / 2, 0))).toBeLessThan(1e-15);
    expect(maxDiff(eulerXYZ(0.3, -Math.PI / 2, 0.2), eulerXYZ(0.1, -Math.PI / 2, 0))).toBeLessThan(1e-15);
    const e = eulerFromMat4(eulerXYZ(0.3, Math.PI / 2, 0.2));
    expect(e.gimbalLock).toBe(true);
    expect(maxDiff(eulerXYZ(e.alpha, e.beta, e.gamma), eulerXYZ(0.3, Math.PI / 2, 0.2))).toBeLessThan(1e-12);
  });
});

/** Rodrigues' vector form, written independently: v cos a + (n x v) sin a + n (n . v)(1 - cos a). */
function rodriguesRotate(
  axis: readonly [number, number, number],
  a: number,
  v: readonly [number, number, number],
): number[] {
  const len = Math.hypot(...axis);
  const n = axis.map((x) => x / len) as [number, number, number];
  const nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
  const cr = [n[1] * v[2] - n[2] * v[1], n[2] * v[0] - n[0] * v[2], n[0] * v[1] - n[1] * v[0]];
  return v.map(
    (vi, i) => vi * Math.cos(a) + (cr[i] ?? 0) * Math.sin(a) + (n[i] ?? 0) * nv * (1 - Math.cos(a)),
  );
}

describe('axis and angle', () => {
  it("rotates points as Rodrigues' vector form does, on random axes and angles", () => {
    fc.assert(
      fc.property(axisArb, angle, fc.tuple(coord, coord, coord), (axis, a, p) => {
        return maxDiff(applyMat4ToPoint(axisAngle(axis, a), p), rodriguesRotate(axis, a, p)) < 1e-12;
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it("equals gl-matrix's mat4.fromRotation and the matrix of the matching quaternion", () => {
    fc.assert(
      fc.property(axisArb, angle, (axis, a) => {
        const R = axisAngle(axis, a);
        const ref = mat4.fromRotation(m4(), a, axis);
        return maxDiff(R, ref ?? []) < 1e-12 && maxDiff(R, quatToMat4(quatFromAxisAngle(axis, a))) < 1e-12;
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('gives the coordinate rotations for the coordinate axes, and normalises a long axis', () => {
    expectMat(axisAngle([1, 0, 0], 0.9), rotate3('x', 0.9), 1e-15);
    expectMat(axisAngle([0, 5, 0], 0.9), rotate3('y', 0.9), 1e-15);
    expectMat(axisAngle([0, 0, -2], 0.9), rotate3('z', -0.9), 1e-15);
  });

  it('splits into P = n nᵀ (projects onto n), I - P and Q with Q v = n x v', () => {
    fc.assert(
      fc.property(axisArb, angle, fc.tuple(coord, coord, coord), (axis, a, v) => {
        const parts = rodriguesParts(axis, a);
        const n = parts.n;
        expect(vec3.length(n)).toBeCloseTo(1, 12);
        const Pv = vec3.transformMat3(v3(), v, parts.P);
        const along = vec3.scale(v3(), n, vec3.dot(n, v));
        expect(maxDiff(Pv, along)).toBeLessThan(1e-12);
        const Qv = vec3.transformMat3(v3(), v, parts.Q);
        expect(maxDiff(Qv, vec3.cross(v3(), n, v))).toBeLessThan(1e-12);
        expect(maxDiff(mat3.add(m3(), parts.P, parts.IminusP), m3())).toBeLessThan(1e-12);
        expect(maxDiff(mat3.multiply(m3(), parts.P, parts.P), parts.P)).toBeLessThan(1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('rejects a zero axis and a NaN angle with a RangeError', () => {
    expect(() => axisAngle([0, 0, 0], 1)).toThrow(/axis must be a non-zero vector/);
    expect(() => quatFromAxisAngle([0, 0, 0], 1)).toThrow(RangeError);
    expect(() => axisAngle([1, 0, 0], Number.NaN)).toThrow(/alpha/);
    expect(() => axisAngle([1, Number.NaN, 0], 1)).toThrow(/axis\[1\]/);
  });
});

describe('quaternions', () => {
  it('stores (n sin(alpha/2), cos(alpha/2)) in x, y, z, w order, as gl-matrix does', () => {
    const q = quatFromAxisAngle([0, 0, 2], Math.PI / 3);
    expectMat(q, [0, 0, 0.5, Math.cos(Math.PI / 6)], 1e-15);
    fc.assert(
      fc.property(axisArb, angle, (axis, a) => {
        const n = vec3.normalize(v3(), axis);
        return maxDiff(quatFromAxisAngle(axis, a), quat.setAxisAngle(q4(), n, a)) < 1e-12;
      }),
      SEED,
    );
  });

  it("turns into gl-matrix's mat4.fromQuat, and q and -q give the same rotation", () => {
    fc.assert(
      fc.property(axisArb, angle, (axis, a) => {
        const q = quatFromAxisAngle(axis, a);
        const neg = quat.scale(q4(), q, -1);
        return (
          maxDiff(quatToMat4(q), mat4.fromQuat(m4(), q)) < 1e-12 &&
          maxDiff(quatToMat4(neg), quatToMat4(q)) < 1e-12
        );
      }),
      SEED,
    );
  });

  it('normalises a non-unit quaternion and rejects the zero quaternion', () => {
    const q = quatFromAxisAngle([1, 1, 0], 1);
    expectMat(quatToMat4(quat.scale(q4(), q, 3)), quatToMat4(q), 1e-12);
    expect(() => quatToMat4([0, 0, 0, 0])).toThrow(/non-zero quaternion/);
  });
});

describe('slerp', () => {
  const quatArb = fc.tuple(axisArb, angle).map(([axis, a]) => quatFromAxisAngle(axis, a));
  const dot4 = (a: ReadonlyQuat, b: ReadonlyQuat): number => quat.dot(a, b);
  const sameRotation = (a: ReadonlyQuat, b: ReadonlyQuat, eps: number): boolean =>
    Math.abs(Math.abs(dot4(a, b)) - 1) < eps;

  it('gives a at t = 0 and b (or -b) at t = 1', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (a, b) => {
        return maxDiff(slerp(a, b, 0), a) < 1e-12 && sameRotation(slerp(a, b, 1), b, 1e-12);
      }),
      SEED,
    );
  });

  it('stays at unit length for every t', () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        return Math.abs(quat.length(slerp(a, b, t)) - 1) < 1e-12;
      }),
      SEED,
    );
  });

  it('takes the shorter arc: b and -b give the same path', () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const negB = quat.scale(q4(), b, -1);
        const s = slerp(a, b, t);
        // On the shorter arc the path never gets further from a than the end does.
        return maxDiff(s, slerp(a, negB, t)) < 1e-9 && Math.abs(dot4(s, a)) >= Math.abs(dot4(a, b)) - 1e-9;
      }),
      SEED,
    );
  });

  it('meets in the middle: slerp(a, b, 0.5) and slerp(b, a, 0.5) are one rotation', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (a, b) => sameRotation(slerp(a, b, 0.5), slerp(b, a, 0.5), 1e-12)),
      SEED,
    );
  });

  it('turns at constant speed: the angle to a grows linearly in t, the rest goes to b', () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const theta = Math.acos(Math.min(1, Math.abs(dot4(a, b))));
        fc.pre(theta > 1e-3);
        const s = slerp(a, b, t);
        const toA = Math.acos(Math.min(1, Math.abs(dot4(s, a))));
        const toB = Math.acos(Math.min(1, Math.abs(dot4(s, b))));
        return Math.abs(toA - t * theta) < 1e-7 && Math.abs(toB - (1 - t) * theta) < 1e-7;
      }),
      SEED,
    );
  });

  it("agrees with gl-matrix's quat.slerp, and rotates half-way about a shared axis", () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        return sameRotation(slerp(a, b, t), quat.slerp(q4(), a, b, t), 1e-5);
      }),
      SEED,
    );
    const half = slerp(quatFromAxisAngle([0, 1, 0], 0.2), quatFromAxisAngle([0, 1, 0], 1.4), 0.5);
    expect(sameRotation(half, quatFromAxisAngle([0, 1, 0], 0.8), 1e-14)).toBe(true);
  });

  it('handles equal end points without dividing by sin 0', () => {
    const q = quatFromAxisAngle([1, 2, 3], 0.5);
    expectMat(slerp(q, q, 0.3), q, 1e-15);
  });
});
