// Shaded meshes through the pipeline: the core's projection, flat gives one colour per face (checked against core phongTerms), Phong covers what Gouraud covers, and Phong keeps a highlight Gouraud loses.
import { describe, expect, it } from 'vitest';
import { lookAt, ndcToViewport, ortho, phongTerms, transformPoint4, type RGB } from '../../src/core';
import { Framebuffer, packColor, unpackRGBA } from '../../src/render/framebuffer';
import { fillTriangle } from '../../src/render/triangles';
import { faceNormals, icosahedron, torus, uvSphere } from '../../src/render/meshshade';
import { renderShaded, shadedMesh, type MeshCamera, type MeshMaterial } from '../../src/render/shaded';

const grey = (x: number): RGB => ({ r: x, g: x, b: x });
const MAT: MeshMaterial = {
  ka: grey(0.1),
  kd: { r: 0.8, g: 0.3, b: 0.2 },
  ks: grey(0.6),
  shininess: 30,
  ia: 1,
  il: 1,
};
const CAM: MeshCamera = { yaw: 0.4, pitch: 0.3, extent: 1.2 };
const LIGHT = { x: -0.4, y: 0.6, z: 0.7 };

describe('renderShaded', () => {
  it('projects the vertices as the core lookAt, ortho and ndcToViewport do', () => {
    // A one-triangle mesh: the covered pixels' bounding box matches the core's projected corners.
    const m = {
      positions: Float32Array.from([-0.5, -0.5, 0, 0.6, -0.4, 0, 0, 0.7, 0]),
      normals: Float32Array.from([0, 0, 1, 0, 0, 1, 0, 0, 1]),
      indices: Uint32Array.from([0, 1, 2]),
    };
    const cam = { yaw: 0, pitch: 0, extent: 1 };
    const fb = new Framebuffer(40, 40);
    renderShaded(fb, shadedMesh(m), cam, LIGHT, MAT, 'gouraud');
    const { view } = lookAt([0, 0, 4], [0, 0, 0], [0, 1, 0]);
    const proj = ortho(-1, 1, -1, 1, 1, 7);
    const corners = [0, 1, 2].map((i) => {
      const c = transformPoint4(
        proj,
        transformPoint4(view, [m.positions[i * 3] ?? 0, m.positions[i * 3 + 1] ?? 0, 0]),
      );
      return ndcToViewport([c[0] ?? 0, c[1] ?? 0, c[2] ?? 0], 40, 40);
    });
    // The same triangle, projected by the core and filled by fillTriangle, covers the same pixels.
    const verts = corners.flatMap((c) => [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, 1, 1, 1]);
    const ref = new Framebuffer(40, 40);
    const n = fillTriangle(ref, verts, 0, 1, 2);
    expect(n).toBeGreaterThan(100);
    for (let i = 0; i < 1600; i++) expect(fb.depth[i] === Infinity).toBe(ref.depth[i] === Infinity);
  });

  it('flat shading gives one colour per face: every pixel has the colour core phongTerms gives its face normal', () => {
    const mesh = icosahedron();
    const fn = faceNormals(mesh);
    const fb = new Framebuffer(96, 96);
    const stats = renderShaded(fb, shadedMesh(mesh), CAM, LIGHT, MAT, 'flat');
    const { view } = lookAt(
      [
        4 * Math.cos(CAM.pitch) * Math.sin(CAM.yaw),
        4 * Math.sin(CAM.pitch),
        4 * Math.cos(CAM.pitch) * Math.cos(CAM.yaw),
      ],
      [0, 0, 0],
      [0, 1, 0],
    );
    const allowed = new Set<number>();
    for (let f = 0; f < 20; f++) {
      const n = [0, 1, 2].map(
        (r) =>
          (view[r] ?? 0) * (fn[f * 3] ?? 0) +
          (view[r + 4] ?? 0) * (fn[f * 3 + 1] ?? 0) +
          (view[r + 8] ?? 0) * (fn[f * 3 + 2] ?? 0),
      );
      if (!((n[2] ?? 0) > 0)) continue;
      const t = phongTerms({
        normal: n,
        toLight: [LIGHT.x, LIGHT.y, LIGHT.z],
        toViewer: [0, 0, 1],
        ka: MAT.ka,
        kd: MAT.kd,
        ks: MAT.ks,
        shininess: MAT.shininess,
        ambient: grey(MAT.ia),
        light: grey(MAT.il),
      });
      const [r, g, b] = unpackRGBA(packColor(t.color.r, t.color.g, t.color.b));
      // fillTriangle rounds each channel as c·255 + 0.5 truncated: allow one step either way.
      for (const dr of [-1, 0, 1])
        for (const dg of [-1, 0, 1])
          for (const db of [-1, 0, 1]) allowed.add(((r + dr) << 16) | ((g + dg) << 8) | (b + db));
    }
    const seen = new Set<number>();
    fb.depth.forEach((d, i) => {
      if (d === Infinity) return;
      const [r, g, b] = unpackRGBA(fb.color[i] ?? 0);
      const key = (r << 16) | (g << 8) | b;
      seen.add(key);
      expect(allowed.has(key)).toBe(true);
    });
    expect(seen.size).toBeLessThanOrEqual(stats.faces);
    expect(stats.faces).toBeGreaterThan(5);
  });

  it('flat, Gouraud and Phong cover exactly the same pixels', () => {
    for (const mesh of [uvSphere(6, 12), torus(14, 8)]) {
      const sm = shadedMesh(mesh);
      const fbs = (['flat', 'gouraud', 'phong'] as const).map((mode) => {
        const fb = new Framebuffer(80, 80);
        return { fb, stats: renderShaded(fb, sm, CAM, LIGHT, MAT, mode) };
      });
      const [a, ...rest] = fbs;
      if (a === undefined) throw new Error('no render');
      expect(a.stats.covered).toBeGreaterThan(1000);
      for (const b of rest) {
        expect(b.stats).toEqual(a.stats);
        for (let i = 0; i < a.fb.depth.length; i++)
          expect(a.fb.depth[i] === Infinity).toBe(b.fb.depth[i] === Infinity);
      }
    }
  });

  it('a highlight in the middle of a big face: Phong keeps it, Gouraud loses it', () => {
    const mesh = icosahedron();
    const fn = faceNormals(mesh);
    // Look straight at face 0 with the light from the viewer: h = v is that face's normal.
    const n0 = [fn[0] ?? 0, fn[1] ?? 0, fn[2] ?? 0];
    const cam = { yaw: Math.atan2(n0[0] ?? 0, n0[2] ?? 0), pitch: Math.asin(n0[1] ?? 0), extent: 1.2 };
    const m = { ...MAT, kd: grey(0.3), ks: grey(0.7), shininess: 100 };
    const peak = (mode: 'gouraud' | 'phong'): number => {
      const fb = new Framebuffer(96, 96);
      renderShaded(fb, shadedMesh(mesh), cam, { x: 0, y: 0, z: 1 }, m, mode);
      let best = 0;
      fb.color.forEach((p) => (best = Math.max(best, unpackRGBA(p)[0])));
      return best;
    };
    expect(peak('phong')).toBeGreaterThan(240);
    expect(peak('gouraud')).toBeLessThan(150);
  });

  it('bad input throws a RangeError', () => {
    const mesh = uvSphere(4, 6);
    const fb = new Framebuffer(8, 8);
    expect(() =>
      renderShaded(fb, shadedMesh(mesh), { ...CAM, pitch: Math.PI / 2 }, LIGHT, MAT, 'flat'),
    ).toThrow(RangeError);
    expect(() => renderShaded(fb, shadedMesh(mesh), CAM, { x: 0, y: 0, z: 0 }, MAT, 'flat')).toThrow(
      RangeError,
    );
    expect(() => renderShaded(fb, shadedMesh(mesh), CAM, LIGHT, { ...MAT, shininess: NaN }, 'flat')).toThrow(
      RangeError,
    );
    expect(() => uvSphere(1, 8)).toThrow(RangeError);
  });
});
