// Viewing and projection tests: lookAt against gl-matrix and hand cases, projections against gl-matrix and the lecture, the frustum filling NDC, the viewport map.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, vec3, type ReadonlyVec3 } from 'gl-matrix';
import {
  clipToNdc,
  frustum,
  insideNdc,
  lookAt,
  ndcToViewport,
  ortho,
  perspective,
  projectOntoPlane,
  simpleProjectionMatrix,
  transformPoint4,
} from '../../src/core';

const SEED = { seed: 42 };
const m4 = (): mat4 => mat4.identity(new Float64Array(16));

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs((a[i] ?? Number.NaN) - (b[i] ?? Number.NaN)));
  return d;
}

/** A matrix written row by row, turned into column-major storage by gl-matrix's transpose. */
function lecture4(rows: number[][]): mat4 {
  return mat4.transpose(new Float64Array(16), rows.flat());
}

const coord = fc.double({ min: -20, max: 20, noNaN: true });
const point = fc.tuple(coord, coord, coord);

function project(m: mat4, p: ReadonlyVec3): ReturnType<typeof clipToNdc> {
  return clipToNdc(transformPoint4(m, p));
}

describe('lookAt', () => {
  it('looks from +z at the origin with the identity basis and a shift by -5', () => {
    const { u, v, w, view } = lookAt([0, 0, 5], [0, 0, 0], [0, 1, 0]);
    expect(Array.from(u)).toEqual([1, 0, 0]);
    expect(Array.from(v)).toEqual([0, 1, 0]);
    expect(Array.from(w)).toEqual([0, 0, 1]);
    expect(
      maxDiff(
        view,
        lecture4([
          [1, 0, 0, 0],
          [0, 1, 0, 0],
          [0, 0, 1, -5],
          [0, 0, 0, 1],
        ]),
      ),
    ).toBe(0);
  });

  it('looks from +x: w = (1, 0, 0), u = up x w = (0, 0, -1), v = (0, 1, 0), the target 5 in front on -z', () => {
    const { u, v, w, view } = lookAt([5, 0, 0], [0, 0, 0], [0, 1, 0]);
    expect(maxDiff(w, [1, 0, 0])).toBe(0);
    expect(maxDiff(u, [0, 0, -1])).toBe(0);
    expect(maxDiff(v, [0, 1, 0])).toBe(0);
    expect(maxDiff(transformPoint4(view, [0, 0, 0]), [0, 0, -5, 1])).toBeLessThan(1e-15);
    expect(maxDiff(transformPoint4(view, [5, 0, 0]), [0, 0, 0, 1])).toBeLessThan(1e-15);
  });

  it('puts -u.e, -v.e, -w.e (dot products with the whole eye) in the last column', () => {
    const e: [number, number, number] = [1, 2, 3];
    const { u, v, w, view } = lookAt(e, [4, -1, 0], [0, 1, 0]);
    expect(view[12]).toBeCloseTo(-vec3.dot(u, e), 14);
    expect(view[13]).toBeCloseTo(-vec3.dot(v, e), 14);
    expect(view[14]).toBeCloseTo(-vec3.dot(w, e), 14);
    // rows u, v, w: entry (row r, column c) sits at c * 4 + r
    expect([view[0], view[4], view[8]]).toEqual(Array.from(u));
    expect([view[2], view[6], view[10]]).toEqual(Array.from(w));
  });

  it("equals gl-matrix's mat4.lookAt and gives a right-handed orthonormal basis", () => {
    fc.assert(
      fc.property(point, point, point, (e, t, up) => {
        const g = vec3.sub(new Float64Array(3), t, e);
        fc.pre(
          vec3.length(g) > 1e-3 &&
            vec3.length(vec3.cross(new Float64Array(3), up, g)) > 1e-3 * vec3.length(g),
        );
        const r = lookAt(e, t, up);
        expect(maxDiff(r.view, mat4.lookAt(m4(), e, t, up))).toBeLessThan(1e-9);
        expect(vec3.length(r.u)).toBeCloseTo(1, 12);
        expect(vec3.length(r.v)).toBeCloseTo(1, 12);
        expect(
          Math.abs(vec3.dot(r.u, r.v)) + Math.abs(vec3.dot(r.v, r.w)) + Math.abs(vec3.dot(r.u, r.w)),
        ).toBeLessThan(1e-12);
        expect(maxDiff(vec3.cross(new Float64Array(3), r.u, r.v), r.w)).toBeLessThan(1e-12);
        // the target lies straight ahead, on the -z axis at distance |g|
        expect(maxDiff(transformPoint4(r.view, t), [0, 0, -vec3.length(g), 1])).toBeLessThan(1e-9);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('refuses eye == target, an up parallel to g, and a zero up', () => {
    expect(() => lookAt([1, 1, 1], [1, 1, 1], [0, 1, 0])).toThrow(/eye and target must differ/);
    expect(() => lookAt([0, 0, 0], [0, 5, 0], [0, 2, 0])).toThrow(/not parallel/);
    expect(() => lookAt([0, 0, 0], [0, 5, 0], [0, -1, 0])).toThrow(RangeError);
    expect(() => lookAt([0, 0, 0], [0, 0, -1], [0, 0, 0])).toThrow(RangeError);
    expect(() => lookAt([0, Number.NaN, 0], [0, 0, -1], [0, 1, 0])).toThrow(/eye\[1\]/);
  });
});

describe('projection matrices', () => {
  it("are gl-matrix's ortho, frustum and perspective", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -10, max: -0.1, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        fc.double({ min: 0.01, max: 10, noNaN: true }),
        fc.double({ min: 1.01, max: 100, noNaN: true }),
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        (l, r, n, k, fov) => {
          const f = n * k;
          expect(maxDiff(ortho(l, r, -r, -l, n, f), mat4.ortho(m4(), l, r, -r, -l, n, f))).toBeLessThan(
            1e-12,
          );
          expect(maxDiff(frustum(l, r, l, r, n, f), mat4.frustum(m4(), l, r, l, r, n, f))).toBeLessThan(
            1e-12,
          );
          expect(maxDiff(perspective(fov, r, n, f), mat4.perspective(m4(), fov, r, n, f))).toBeLessThan(1e-9);
        },
      ),
      SEED,
    );
  });

  it("write out as the lecture's matrices, the orthographic with last row 0 0 0 1", () => {
    const [l, r, b, t, n, f] = [-2, 4, -1, 3, 1, 11];
    expect(
      maxDiff(
        ortho(l, r, b, t, n, f),
        lecture4([
          [2 / 6, 0, 0, -2 / 6],
          [0, 2 / 4, 0, -2 / 4],
          [0, 0, 2 / (1 - 11), -12 / 10],
          [0, 0, 0, 1],
        ]),
      ),
    ).toBeLessThan(1e-15);
    expect(
      maxDiff(
        frustum(l, r, b, t, n, f),
        lecture4([
          [2 / 6, 0, 2 / 6, 0],
          [0, 2 / 4, 2 / 4, 0],
          [0, 0, -12 / 10, -22 / 10],
          [0, 0, -1, 0],
        ]),
      ),
    ).toBeLessThan(1e-15);
  });

  it('map the near plane to NDC z = -1 and the far plane to z = +1', () => {
    const P = perspective(Math.PI / 3, 1.5, 0.5, 20);
    expect(project(P, [0, 0, -0.5])[2]).toBeCloseTo(-1, 12);
    expect(project(P, [0, 0, -20])[2]).toBeCloseTo(1, 12);
    const O = ortho(-1, 1, -1, 1, 2, 6);
    expect(project(O, [0, 0, -2])[2]).toBeCloseTo(-1, 14);
    expect(project(O, [0, 0, -6])[2]).toBeCloseTo(1, 14);
  });

  it('send every point inside the perspective frustum into NDC [-1, 1]³', () => {
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        fc.double({ min: 0.2, max: 4, noNaN: true }),
        fc.double({ min: 0.01, max: 5, noNaN: true }),
        fc.double({ min: 1.01, max: 1000, noNaN: true }),
        unit,
        unit,
        unit,
        (fov, aspect, n, k, sx, sy, sd) => {
          const f = n * k;
          const d = n + sd * (f - n);
          // the frustum's cross-section at depth d: the near window scaled by d / n
          const top = d * Math.tan(fov / 2);
          const right = top * aspect;
          const p: [number, number, number] = [(2 * sx - 1) * right, (2 * sy - 1) * top, -d];
          return insideNdc(project(perspective(fov, aspect, n, f), p), 1e-9);
        },
      ),
      { seed: 42, numRuns: 1000 },
    );
  });

  it('send points beyond the far plane or off to the side outside NDC', () => {
    const P = perspective(Math.PI / 2, 1, 1, 10);
    expect(insideNdc(project(P, [0, 0, -10.5]))).toBe(false);
    expect(insideNdc(project(P, [0, 0, -0.9]))).toBe(false);
    expect(insideNdc(project(P, [5.1, 0, -5]))).toBe(false);
    expect(insideNdc(project(P, [4.9, 0, -5]))).toBe(true);
  });

  it('send every point of the orthographic box into NDC [-1, 1]³', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: 1, max: 11, noNaN: true }),
        (x, y, d) => {
          return insideNdc(project(ortho(-5, 5, -5, 5, 1, 11), [x, y, -d]), 1e-12);
        },
      ),
      SEED,
    );
  });

  it('reject degenerate parameters with a RangeError', () => {
    expect(() => ortho(1, 1, 0, 1, 0, 1)).toThrow(/l and r must differ/);
    expect(() => ortho(0, 1, 0, 1, 2, 2)).toThrow(RangeError);
    expect(() => ortho(0, 1, 0, 1, -1, 2)).toThrow(/near must be a distance >= 0/);
    expect(() => ortho(0, 1, 0, 1, 0, 2)).not.toThrow();
    expect(() => frustum(-1, 1, -1, 1, 0, 10)).toThrow(/near must be a positive distance/);
    expect(() => frustum(-1, 1, -1, 1, 2, 1)).toThrow(/far must be greater than near/);
    expect(() => perspective(0, 1, 1, 10)).toThrow(/fovY/);
    expect(() => perspective(Math.PI, 1, 1, 10)).toThrow(/fovY/);
    expect(() => perspective(1, 0, 1, 10)).toThrow(/aspect/);
    expect(() => perspective(1, 1, 1, Infinity)).toThrow(/f must be a finite number/);
  });
});

describe('clip space, NDC and viewport', () => {
  it('treats a vec3 as a point (w = 1) and passes a vec4 through', () => {
    const T = lecture4([
      [1, 0, 0, 2],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    expect(Array.from(transformPoint4(T, [1, 1, 1]))).toEqual([3, 1, 1, 1]);
    expect(Array.from(transformPoint4(T, [1, 1, 1, 0]))).toEqual([1, 1, 1, 0]);
  });

  it('divides by w and refuses w = 0', () => {
    expect(Array.from(clipToNdc([2, -4, 1, 2]))).toEqual([1, -2, 0.5]);
    expect(() => clipToNdc([1, 1, 1, 0])).toThrow(/w must be non-zero/);
  });

  it('maps NDC to y-down pixels whose centres sit on the integers', () => {
    const W = 8;
    const H = 4;
    expect(Array.from(ndcToViewport([-1, 1, -1], W, H))).toEqual([-0.5, -0.5, 0]);
    expect(Array.from(ndcToViewport([1, -1, 1], W, H))).toEqual([W - 0.5, H - 0.5, 1]);
    expect(Array.from(ndcToViewport([0, 0, 0], W, H))).toEqual([(W - 1) / 2, (H - 1) / 2, 0.5]);
    // OpenGL's centre of pixel column i is at NDC x = -1 + (2i + 1)/W; row j from the top at y = 1 - (2j + 1)/H.
    for (let i = 0; i < W; i++)
      expect(ndcToViewport([-1 + (2 * i + 1) / W, 1 - 3 / H, 0], W, H)[0]).toBeCloseTo(i, 12);
    expect(ndcToViewport([0, 1 - 3 / H, 0], W, H)[1]).toBeCloseTo(1, 12);
  });

  it('refuses a non-integer or empty viewport', () => {
    expect(() => ndcToViewport([0, 0, 0], 0, 4)).toThrow(/width must be a positive integer/);
    expect(() => ndcToViewport([0, 0, 0], 4, 2.5)).toThrow(/height/);
  });
});

describe('the simple projections onto z = 0 and z = 1 (before the frustum)', () => {
  it("the summary's matrices, row by row", () => {
    const rows = (m: ArrayLike<number>): number[][] =>
      [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r] ?? 0));
    expect(rows(simpleProjectionMatrix('z0'))).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 0, 0],
      [0, 0, 0, 1],
    ]);
    expect(rows(simpleProjectionMatrix('z1'))).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 1, 0],
    ]);
  });

  it('worked example: (2, 1, 4) lands on (2, 1, 0) and, through the origin, on (0.5, 0.25, 1)', () => {
    const o = projectOntoPlane('z0', [2, 1, 4]);
    expect([...(o.point ?? [])]).toEqual([2, 1, 0]);
    const p = projectOntoPlane('z1', [2, 1, 4]);
    expect([...p.homogeneous]).toEqual([2, 1, 4, 4]);
    expect([...(p.point ?? [])]).toEqual([0.5, 0.25, 1]);
    expect(p.behind).toBe(false);
  });

  it("a point in the eye's plane has no image on z = 1; one behind the eye is flagged", () => {
    expect(projectOntoPlane('z1', [1, 1, 0]).point).toBeNull();
    const b = projectOntoPlane('z1', [1, 2, -2]);
    expect(b.behind).toBe(true);
    expect([...(b.point ?? [])]).toEqual([-0.5, -1, 1]);
    expect(() => projectOntoPlane('z0', [NaN, 0, 1])).toThrow(RangeError);
  });

  it('property: the orthographic image differs from the point only in z; the perspective image lies on z = 1 and on the line through the origin and the point', () => {
    const coord = fc.double({ min: -50, max: 50, noNaN: true });
    fc.assert(
      fc.property(coord, coord, fc.double({ min: 0.01, max: 50, noNaN: true }), (x, y, z) => {
        const o = projectOntoPlane('z0', [x, y, z]).point;
        expect(o?.[0]).toBe(x);
        expect(o?.[1]).toBe(y);
        expect(o?.[2]).toBe(0);
        const q = projectOntoPlane('z1', [x, y, z]).point ?? [NaN, NaN, NaN];
        expect(q[2]).toBeCloseTo(1, 12);
        // Similar triangles: q = p / z, so q × p = 0 (collinear with the origin) and q · p > 0 (same side).
        const c = vec3.cross(vec3.create(), q, [x, y, z]);
        expect(vec3.length(c)).toBeLessThan(1e-9 * (1 + Math.hypot(x, y, z) ** 2));
        expect(q[0] * x + q[1] * y + q[2] * z).toBeGreaterThan(0);
      }),
    );
  });
});
