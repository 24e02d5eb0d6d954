// The shading chapter's meshes: counts, outward face normals, torus normals, and the flat mesh's faces apart.
import { describe, expect, it } from 'vitest';
import { faceNormals, flatMesh, icosahedron, torus, uvSphere } from '../../src/render/meshshade';

describe('meshes', () => {
  it('a UV sphere has (stacks+1)(slices+1) vertices on the unit sphere, normals = positions, 2·slices·(stacks−1) faces', () => {
    const m = uvSphere(6, 10);
    expect(m.positions.length / 3).toBe(7 * 11);
    expect(m.indices.length / 3).toBe(2 * 10 * 5);
    for (let i = 0; i < m.positions.length; i += 3) {
      expect(Math.hypot(m.positions[i] ?? 0, m.positions[i + 1] ?? 0, m.positions[i + 2] ?? 0)).toBeCloseTo(
        1,
        6,
      );
      expect(m.normals[i]).toBe(m.positions[i]);
    }
  });

  it('face normals point outwards (the winding is counter-clockwise from outside)', () => {
    for (const m of [uvSphere(5, 8), icosahedron(), torus(12, 8)]) {
      const fn = faceNormals(m);
      for (let f = 0; f < m.indices.length / 3; f++) {
        // Outwards: the face normal agrees with the (averaged) vertex normals.
        let d = 0;
        for (let j = 0; j < 3; j++) {
          const v = m.indices[f * 3 + j] ?? 0;
          d +=
            (fn[f * 3] ?? 0) * (m.normals[v * 3] ?? 0) +
            (fn[f * 3 + 1] ?? 0) * (m.normals[v * 3 + 1] ?? 0) +
            (fn[f * 3 + 2] ?? 0) * (m.normals[v * 3 + 2] ?? 0);
        }
        expect(d).toBeGreaterThan(0);
      }
    }
    expect(icosahedron().indices.length / 3).toBe(20);
  });

  it('torus vertex normals are unit and perpendicular to the tube centre circle', () => {
    const m = torus(16, 8, 0.7, 0.3);
    for (let i = 0; i < m.positions.length / 3; i++) {
      const nx = m.normals[i * 3] ?? 0;
      const ny = m.normals[i * 3 + 1] ?? 0;
      const nz = m.normals[i * 3 + 2] ?? 0;
      expect(Math.hypot(nx, ny, nz)).toBeCloseTo(1, 6);
      // p − r·n lies on the centre circle of radius R in the xz plane.
      const cx = (m.positions[i * 3] ?? 0) - 0.3 * nx;
      const cy = (m.positions[i * 3 + 1] ?? 0) - 0.3 * ny;
      const cz = (m.positions[i * 3 + 2] ?? 0) - 0.3 * nz;
      expect(Math.hypot(cx, cz)).toBeCloseTo(0.7, 5);
      expect(cy).toBeCloseTo(0, 6);
    }
  });
});

describe('flatMesh', () => {
  it('gives every face three vertices of its own at the same places, each with the face normal', () => {
    const m = torus(6, 4);
    const fn = faceNormals(m);
    const f = flatMesh(m, fn);
    const nf = m.indices.length / 3;
    expect(f.indices.length).toBe(nf * 3);
    expect(f.positions.length).toBe(nf * 9);
    for (let t = 0; t < nf; t++) {
      for (let j = 0; j < 3; j++) {
        const v = (m.indices[t * 3 + j] ?? 0) * 3;
        const w = (f.indices[t * 3 + j] ?? 0) * 3;
        for (let k = 0; k < 3; k++) {
          expect(f.positions[w + k]).toBe(m.positions[v + k]);
          expect(f.normals[w + k]).toBe(fn[t * 3 + k]);
        }
      }
    }
  });
});
