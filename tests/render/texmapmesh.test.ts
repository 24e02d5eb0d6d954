// The parametrisation meshes: corners on the shapes, (u, v) from the mapping, the seam repair (no triangle spans
// more than half the texture), and the rendered sphere against an independent ray cast with the spherical map.
import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { degToRad, mapPoint, perspective, sampleNearest, SHAPES, type Vec3Tuple } from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import { makeCamera } from '../../src/render/pipeline';
import { cornerUVs, mappedMesh, shadeMesh } from '../../src/render/texmapmesh';
import { renderTextured } from '../../src/render/texpipe';
import { makePattern } from '../../src/render/textures';

function uRanges(shape: (typeof SHAPES)[number], repair: boolean): number[] {
  const m = mappedMesh(shape, 'spherical', repair);
  const out: number[] = [];
  for (let t = 0; t < m.indices.length / 3; t++) {
    const us = [0, 1, 2].map((k) => m.uvs[(t * 3 + k) * 2] ?? 0);
    out.push(Math.max(...us) - Math.min(...us));
  }
  return out;
}

describe('mapped meshes', () => {
  it('every corner’s (u, v) is the mapping’s (up to the seam’s +1)', () => {
    for (const shape of SHAPES) {
      const m = mappedMesh(shape, 'cylindrical', true);
      for (let i = 0; i < m.indices.length; i++) {
        const p = [m.positions[i * 3], m.positions[i * 3 + 1], m.positions[i * 3 + 2]] as Vec3Tuple;
        if (Math.hypot(p[0], p[2]) < 1e-6) continue;
        const [u, v] = mapPoint(shape, 'cylindrical', p);
        const du = Math.abs((m.uvs[i * 2] ?? 0) - u);
        expect(Math.min(du, Math.abs(du - 1))).toBeLessThan(1e-5);
        expect(m.uvs[i * 2 + 1]).toBeCloseTo(v, 5);
      }
    }
  });
  it('with the repair no triangle spans the seam; without it some do', () => {
    for (const shape of ['sphere', 'cube', 'torus', 'cylinder'] as const) {
      expect(Math.max(...uRanges(shape, true))).toBeLessThan(0.5);
      expect(Math.max(...uRanges(shape, false))).toBeGreaterThan(0.5);
    }
  });
  it('a pole corner takes the mean u of the other two', () => {
    const tri = [
      { p: [0, 1, 0] as Vec3Tuple, own: [0, 1] as [number, number] },
      { p: [Math.sin(0.2), 0.9, Math.cos(0.2)] as Vec3Tuple, own: [0, 0] as [number, number] },
      { p: [Math.sin(0.4), 0.9, Math.cos(0.4)] as Vec3Tuple, own: [0, 0] as [number, number] },
    ];
    const uv = cornerUVs('sphere', 'spherical', tri, true);
    expect(uv[0]).toBeCloseTo(((uv[2] ?? 0) + (uv[4] ?? 0)) / 2, 12);
  });
  it('the sphere rendered with spherical mapping shows the texel an analytic ray cast finds', () => {
    const W = 120;
    const fb = new Framebuffer(W, W);
    const tex = makePattern('checker', 8);
    const mesh = mappedMesh('sphere', 'spherical', true);
    shadeMesh(mesh, 0, 0, 1);
    mesh.colors.fill(1);
    const fov = degToRad(40);
    const cam = makeCamera([0, 0, 4.4], [0, 0, 0], [0, 1, 0], perspective(fov, 1, 0.1, 20));
    fb.clear(0);
    renderTextured(fb, mesh, mat4.create(), cam, {
      chain: [tex],
      filter: 'nearest',
      wrap: 'repeat',
      cull: 'none',
    });
    let same = 0;
    let covered = 0;
    const t = Math.tan(fov / 2);
    for (let y = 0; y < W; y++) {
      for (let x = 0; x < W; x++) {
        // The pixel centre's ray from the eye, against the unit sphere by the quadratic.
        const d: Vec3Tuple = [((2 * (x + 0.5)) / W - 1) * t, (1 - (2 * (y + 0.5)) / W) * t, -1];
        const o: Vec3Tuple = [0, 0, 4.4];
        const a = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
        const b = 2 * (o[2] * d[2]);
        const c = o[2] ** 2 - 1;
        const disc = b * b - 4 * a * c;
        // Only rays well inside the silhouette (closest distance to the centre below 0.9): at the rim the
        // facets and the true sphere differ.
        const od = o[2] * d[2];
        if (disc < 0 || o[2] ** 2 - (od * od) / a > 0.81) continue;
        const s = (-b - Math.sqrt(disc)) / (2 * a);
        const p: Vec3Tuple = [o[0] + s * d[0], o[1] + s * d[1], o[2] + s * d[2]];
        const [u, v] = mapPoint('sphere', 'spherical', p);
        const want = sampleNearest(tex, u, v, 'repeat').map((k) => Math.round(k * 255));
        const got = unpackRGBA(fb.color[y * W + x] ?? 0).slice(0, 3);
        covered++;
        if (got.every((g, k) => Math.abs(g - (want[k] ?? 0)) <= 1)) same++;
      }
    }
    expect(covered).toBeGreaterThan(3000);
    // The mesh is faceted (48 × 24): only pixels next to a texel border may differ.
    expect(same / covered).toBeGreaterThan(0.93);
  });
});
