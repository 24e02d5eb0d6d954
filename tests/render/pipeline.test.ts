// The 3D pipeline: a head-on quad's pixels, nothing behind the near plane, perspective-correct varyings, culling, meshes.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import {
  clipToNdc,
  frustum,
  insideNdc,
  ortho,
  perspective,
  perspectiveCorrect,
  transformPoint4,
} from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import { cube, icosphere, parseMesh, plane, torus, uvSphere } from '../../src/render/meshes';
import { makeCamera, projectPoint, render, type Camera, type Mesh } from '../../src/render/pipeline';

const I4 = mat4.create();

function coveredSet(fb: Framebuffer): string[] {
  const out: string[] = [];
  for (let i = 0; i < fb.depth.length; i++)
    if (fb.depth[i] !== Infinity) out.push(`${i % fb.width},${Math.floor(i / fb.width)}`);
  return out.sort();
}

function rect(x0: number, x1: number, y0: number, y1: number): string[] {
  const out: string[] = [];
  for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) out.push(`${x},${y}`);
  return out.sort();
}

/** The unit quad [-1, 1]² in the plane z = 0, facing +z. */
const quad: Mesh = {
  positions: Float32Array.from([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
  indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
};

function tri(a: number[], b: number[], c: number[]): Mesh {
  return { positions: Float32Array.from([...a, ...b, ...c]), indices: Uint32Array.from([0, 1, 2]) };
}

describe('viewing: the frustum fills NDC', () => {
  it('maps every point inside a random frustum into NDC', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.2, max: 2.8, noNaN: true }),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        fc.double({ min: 0.05, max: 2, noNaN: true }),
        fc.double({ min: 1.5, max: 50, noNaN: true }),
        fc.tuple(
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 1, noNaN: true }),
          fc.double({ min: 0, max: 1, noNaN: true }),
        ),
        (fov, aspect, n, k, [sx, sy, sd]) => {
          const f = n * k;
          const P = perspective(fov, aspect, n, f);
          // A point inside: depth d in [n, f], then x, y inside the frustum's cross-section at that depth.
          const d = n + sd * (f - n);
          const t = d * Math.tan(fov / 2);
          const p = [sx * t * aspect, sy * t, -d] as const;
          expect(insideNdc(clipToNdc(transformPoint4(P, p)), 1e-9)).toBe(true);
        },
      ),
      { seed: 11, numRuns: 1000 },
    );
  });
});

describe('render', () => {
  it('covers the expected pixels for a unit quad seen head-on (orthographic and perspective)', () => {
    const cams: Camera[] = [
      makeCamera([0, 0, 1], [0, 0, 0], [0, 1, 0], ortho(-2, 2, -2, 2, 0.1, 10)),
      // Near window ±0.2 at n = 0.1 and the quad at distance 1: x_ndc = 0.5 x as in the orthographic case.
      makeCamera([0, 0, 1], [0, 0, 0], [0, 1, 0], frustum(-0.2, 0.2, -0.2, 0.2, 0.1, 10)),
    ];
    for (const cam of cams) {
      const fb = new Framebuffer(20, 20);
      render(fb, quad, I4, cam, { color: [1, 0, 0] });
      // NDC ±0.5 is pixel coordinate 4.5 … 14.5: pixel centres 5 … 14 (min inclusive, max exclusive).
      expect(coveredSet(fb)).toEqual(rect(5, 14, 5, 14));
      expect(unpackRGBA(fb.get(9, 9))).toEqual([255, 0, 0, 255]);
    }
  });

  it('culls the back of the quad and draws it with cull "none" or "front"', () => {
    const cam = makeCamera([0, 0, -1], [0, 0, 0], [0, 1, 0], ortho(-2, 2, -2, 2, 0.1, 10));
    const fb = new Framebuffer(20, 20);
    expect(render(fb, quad, I4, cam).culled).toBe(2);
    expect(coveredSet(fb)).toEqual([]);
    render(fb, quad, I4, cam, { cull: 'front' });
    expect(coveredSet(fb)).toEqual(rect(5, 14, 5, 14));
  });

  it('draws nothing of a triangle behind the camera, however large', () => {
    const cam = makeCamera([0, 0, 0], [0, 0, -1], [0, 1, 0], perspective(Math.PI / 2, 1, 0.1, 100));
    const fb = new Framebuffer(32, 32);
    const s = render(fb, tri([-50, -50, 5], [50, -50, 5], [0, 50, 0.5]), I4, cam, { cull: 'none' });
    expect(s.rejected).toBe(1);
    expect(coveredSet(fb)).toEqual([]);
  });

  it('draws only the part of a triangle in front of the near plane (checked by rays through pixel centres)', () => {
    const n = 0.5;
    const W = 40;
    const H = 30;
    const cam = makeCamera([0, 0, 0], [0, 0, -1], [0, 1, 0], perspective(Math.PI / 2, W / H, n, 100));
    const c = fc.double({ min: -4, max: 4, noNaN: true });
    const zc = fc.double({ min: -6, max: 3, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(c, c, zc), fc.tuple(c, c, zc), fc.tuple(c, c, zc), (a, b, d) => {
        const fb = new Framebuffer(W, H);
        render(fb, tri(a, b, d), I4, cam, { cull: 'none' });
        const t = Math.tan(Math.PI / 4);
        for (let i = 0; i < fb.depth.length; i++) {
          const dep = fb.depth[i] ?? Infinity;
          if (dep === Infinity) continue;
          expect(dep).toBeGreaterThanOrEqual(-1e-6);
          expect(dep).toBeLessThanOrEqual(1 + 1e-6);
          // The ray through this pixel centre must meet the triangle at a depth >= n (Cramer's rule here,
          // widened by a pixel: a covered centre can sit up to the snapping and rounding away from an edge).
          const px = i % W;
          const py = Math.floor(i / W);
          let hit = false;
          for (const [ox, oy] of [
            [0, 0],
            [0.7, 0],
            [-0.7, 0],
            [0, 0.7],
            [0, -0.7],
          ] as const) {
            const dx = (((px + ox + 0.5) / W) * 2 - 1) * t * (W / H);
            const dy = (1 - ((py + oy + 0.5) / H) * 2) * t;
            const r = rayTriangle([dx, dy, -1], a, b, d);
            if (r !== null && r >= n - 1e-6) hit = true;
          }
          expect(hit).toBe(true);
        }
      }),
      { seed: 12, numRuns: 300 },
    );
  });

  it('interpolates varyings perspective-correctly: the lecture example gives (0.25, 0.25) at the centroid', () => {
    // Eye space = world (camera at the origin looking down -z); vertex depths 1, 2, 2 with uv (0,0), (0,1), (1,0)
    // as colours r = u, g = v. Screen positions (2, 2), (14, 2), (2, 14) put the centroid on pixel (6, 6).
    const W = 16;
    const cam: Camera = { view: I4, projection: frustum(-1, 1, -1, 1, 1, 10) };
    const eyeAt = (sx: number, sy: number, d: number) => [
      (((sx + 0.5) / W) * 2 - 1) * d,
      (1 - ((sy + 0.5) / W) * 2) * d,
      -d,
    ];
    const mesh: Mesh = {
      positions: Float32Array.from([...eyeAt(2, 2, 1), ...eyeAt(14, 2, 2), ...eyeAt(2, 14, 2)]),
      colors: Float32Array.from([0, 0, 0, 0, 1, 0, 1, 0, 0]),
      indices: Uint32Array.from([0, 1, 2]),
    };
    const fb = new Framebuffer(W, W);
    const seen = new Map<string, number[]>();
    render(fb, mesh, I4, cam, {
      cull: 'none',
      shadePixel: (p, _n, col) => {
        const s = projectPoint(cam, p, W, W);
        if (s !== null) seen.set(`${Math.round(s[0])},${Math.round(s[1])}`, [col[0] ?? 0, col[1] ?? 0, ...p]);
      },
    });
    const c = seen.get('6,6') ?? [];
    expect(c[0]).toBeCloseTo(0.25, 5);
    expect(c[1]).toBeCloseTo(0.25, 5);
    expect(
      perspectiveCorrect(
        [1 / 3, 1 / 3, 1 / 3],
        [
          [0, 0],
          [0, 1],
          [1, 0],
        ],
        [1, 2, 2],
      ),
    ).toEqual([0.25, 0.25]);
    // Every pixel's interpolated world position projects back onto that pixel's centre.
    for (const [key, v] of seen) {
      const [x, y] = key.split(',').map(Number);
      const s = projectPoint(cam, [v[2] ?? 0, v[3] ?? 0, v[4] ?? 0], W, W);
      expect(s?.[0]).toBeCloseTo(x ?? NaN, 3);
      expect(s?.[1]).toBeCloseTo(y ?? NaN, 3);
    }
    expect(seen.size).toBeGreaterThan(40);
  });

  it('hands the per-vertex hook world positions and unit world normals', () => {
    const cam = makeCamera([0, 0, 5], [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, 1, 0.1, 100));
    const fb = new Framebuffer(32, 32);
    const model = mat4.fromScaling(mat4.create(), [2, 1, 1]);
    const normals: number[][] = [];
    render(fb, cube(0.5), model, cam, {
      shade: (p, n, c) => {
        normals.push([...n]);
        expect(Math.abs(p[0] ?? 0)).toBeCloseTo(1, 6); // x scaled by 2
        c[0] = 0.5 + 0.5 * (n[0] ?? 0);
        c[1] = 0.5 + 0.5 * (n[1] ?? 0);
        c[2] = 0.5 + 0.5 * (n[2] ?? 0);
      },
    });
    expect(normals).toHaveLength(24);
    for (const n of normals) expect(Math.hypot(n[0] ?? 0, n[1] ?? 0, n[2] ?? 0)).toBeCloseTo(1, 6);
    // Head-on we see the +z face: colour (0.5, 0.5, 1).
    expect(unpackRGBA(fb.get(16, 16))).toEqual([128, 128, 255, 255]);
  });

  it('gives the same picture with and without back-face culling for a closed mesh (depth test)', () => {
    const cam = makeCamera([2, 1.5, 3], [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, 1, 0.1, 100));
    for (const m of [cube(), icosphere(1, 2), torus(1, 0.4, 24, 12)]) {
      const a = new Framebuffer(48, 48);
      const b = new Framebuffer(48, 48);
      render(a, m, I4, cam, {
        cull: 'back',
        shade: (_p, n, c) => c.set([Math.abs(n[0] ?? 0), Math.abs(n[1] ?? 0), Math.abs(n[2] ?? 0)]),
      });
      render(b, m, I4, cam, {
        cull: 'none',
        shade: (_p, n, c) => c.set([Math.abs(n[0] ?? 0), Math.abs(n[1] ?? 0), Math.abs(n[2] ?? 0)]),
      });
      let diff = 0;
      for (let i = 0; i < a.color.length; i++) if (a.color[i] !== b.color[i]) diff++;
      // Only silhouette pixels may differ (a back face at equal depth).
      expect(diff).toBeLessThan(10);
      expect(coveredSet(a).length).toBeGreaterThan(100);
    }
  });

  it('throws a RangeError for malformed meshes and matrices', () => {
    const cam = makeCamera([0, 0, 1], [0, 0, 0], [0, 1, 0], ortho(-2, 2, -2, 2, 0.1, 10));
    const fb = new Framebuffer(4, 4);
    expect(() =>
      render(fb, { positions: new Float32Array(4), indices: new Uint32Array(0) }, I4, cam),
    ).toThrow(RangeError);
    expect(() => render(fb, { ...quad, indices: Uint32Array.from([0, 1, 9]) }, I4, cam)).toThrow(RangeError);
    expect(() =>
      render(fb, quad, mat4.fromValues(NaN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), cam),
    ).toThrow(RangeError);
  });
});

/** Ray from the origin along d against triangle abc (Cramer's rule): the ray parameter's depth -z, or null. */
function rayTriangle(
  d: number[],
  a: readonly number[],
  b: readonly number[],
  c: readonly number[],
): number | null {
  const e1 = [0, 1, 2].map((k) => (b[k] ?? 0) - (a[k] ?? 0));
  const e2 = [0, 1, 2].map((k) => (c[k] ?? 0) - (a[k] ?? 0));
  const cr = (u: number[], v: number[]) => [
    (u[1] ?? 0) * (v[2] ?? 0) - (u[2] ?? 0) * (v[1] ?? 0),
    (u[2] ?? 0) * (v[0] ?? 0) - (u[0] ?? 0) * (v[2] ?? 0),
    (u[0] ?? 0) * (v[1] ?? 0) - (u[1] ?? 0) * (v[0] ?? 0),
  ];
  const dot = (u: number[], v: number[]) =>
    (u[0] ?? 0) * (v[0] ?? 0) + (u[1] ?? 0) * (v[1] ?? 0) + (u[2] ?? 0) * (v[2] ?? 0);
  const p = cr(d, e2);
  const det = dot(e1, p);
  if (Math.abs(det) < 1e-12) return null;
  const s = [-(a[0] ?? 0), -(a[1] ?? 0), -(a[2] ?? 0)];
  const u = dot(s, p) / det;
  const q = cr(s, e1);
  const v = dot(d, q) / det;
  const t = dot(e2, q) / det;
  const tol = 0.02;
  if (u < -tol || v < -tol || u + v > 1 + tol || t <= 0) return null;
  return t; // d has z = -1, so t is the depth in front of the camera
}

describe('the two depth conventions', () => {
  it("the summary's z-buffer (−depth, start at −∞, keep the larger) draws the same picture as OpenGL's, in any order", () => {
    const cam = makeCamera([0.4, 0.7, 4], [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, 1, 0.5, 20));
    const parts: [Mesh, [number, number, number]][] = [
      [torus(1, 0.35, 24, 12), [0.9, 0.2, 0.1]],
      [uvSphere(0.9, 16, 12), [0.1, 0.5, 0.9]],
      [cube(), [0.2, 0.8, 0.3]],
    ];
    const orders = [
      [0, 1, 2],
      [2, 1, 0],
      [1, 2, 0],
    ];
    for (const order of orders) {
      const gl = new Framebuffer(48, 48);
      const su = new Framebuffer(48, 48);
      su.depth.fill(-Infinity);
      for (const k of order) {
        const [mesh, color] = parts[k] ?? parts[0]!;
        render(gl, mesh, I4, cam, { color, depthConvention: 'opengl' });
        render(su, mesh, I4, cam, { color, depthConvention: 'summary' });
      }
      expect(Array.from(su.color)).toEqual(Array.from(gl.color));
      for (let i = 0; i < gl.depth.length; i++) {
        const d = gl.depth[i] ?? 0;
        expect(su.depth[i]).toBe(d === Infinity ? -Infinity : -d);
      }
    }
    // The opaque fast path (no option) agrees with both.
    const fast = new Framebuffer(48, 48);
    for (const k of [0, 1, 2]) render(fast, parts[k]![0], I4, cam, { color: parts[k]![1] });
    const gl = new Framebuffer(48, 48);
    for (const k of [0, 1, 2])
      render(gl, parts[k]![0], I4, cam, { color: parts[k]![1], depthConvention: 'opengl' });
    expect(Array.from(gl.color)).toEqual(Array.from(fast.color));
    expect(() =>
      render(gl, quad, I4, cam, { depthConvention: 'summary', peel: new Float32Array(48 * 48) }),
    ).toThrow(RangeError);
  });
});

describe('meshes', () => {
  /** Signed volume of a closed mesh (divergence theorem): positive when the triangles face outwards. */
  function volume(m: Mesh): number {
    let v = 0;
    const P = m.positions;
    for (let t = 0; t < m.indices.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => (m.indices[t + k] ?? 0) * 3) as [number, number, number];
      const ax = P[a] ?? 0,
        ay = P[a + 1] ?? 0,
        az = P[a + 2] ?? 0;
      const bx = P[b] ?? 0,
        by = P[b + 1] ?? 0,
        bz = P[b + 2] ?? 0;
      const cx = P[c] ?? 0,
        cy = P[c + 1] ?? 0,
        cz = P[c + 2] ?? 0;
      v += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6;
    }
    return v;
  }

  it('face outwards and enclose the closed-form volume', () => {
    expect(volume(cube(1))).toBeCloseTo(8, 5);
    expect(volume(uvSphere(1, 64, 128))).toBeCloseTo((4 / 3) * Math.PI, 1);
    expect(volume(icosphere(1, 4))).toBeCloseTo((4 / 3) * Math.PI, 1);
    expect(volume(torus(1, 0.25, 128, 64))).toBeCloseTo(2 * Math.PI ** 2 * 1 * 0.25 ** 2, 1);
  });

  it('have unit normals pointing away from the centre (spheres) and the right counts', () => {
    const s = icosphere(2, 2);
    expect(s.indices.length / 3).toBe(20 * 16);
    for (let i = 0; i < s.positions.length; i += 3) {
      const n = [s.normals?.[i] ?? 0, s.normals?.[i + 1] ?? 0, s.normals?.[i + 2] ?? 0];
      expect(Math.hypot(...n)).toBeCloseTo(1, 5);
      expect(
        (n[0] ?? 0) * (s.positions[i] ?? 0) +
          (n[1] ?? 0) * (s.positions[i + 1] ?? 0) +
          (n[2] ?? 0) * (s.positions[i + 2] ?? 0),
      ).toBeCloseTo(2, 4);
    }
    expect(uvSphere(1, 4, 6).indices.length / 3).toBe(2 * 6 * 3);
    expect(plane(1, 3, 2).indices.length / 3).toBe(12);
    expect(() => uvSphere(1, 1, 3)).toThrow(RangeError);
  });

  it('parses the small indexed format and names bad lines', () => {
    const m = parseMesh('# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n');
    expect([...m.indices]).toEqual([0, 1, 2, 0, 2, 3]);
    expect([...(m.normals ?? [])].slice(0, 3)).toEqual([0, 0, 1]);
    expect(() => parseMesh('v 0 0 0\nf 1 2 3')).toThrow(/line 2/);
    expect(() => parseMesh('v 0 0 x')).toThrow(/line 1/);
    expect(() => parseMesh('o thing')).toThrow(RangeError);
  });
});
