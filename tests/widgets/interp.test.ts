// The "flat vs Gouraud vs Phong" model: the lost-highlight preset looks straight at a face, orbiting wraps and clamps, the difference image.
import { describe, expect, it } from 'vitest';
import { defaults } from '../../src/services/params';
import { faceNormals, icosahedron } from '../../src/render/meshshade';
import { buildMesh, diffImage, lightDir, params, reduce } from '../../src/widgets/interp/model';

const base = defaults(params);

describe('interp model', () => {
  it('the preset puts the camera on face 0’s normal and the light at the viewer', () => {
    const p = reduce(base, { type: 'presetLostHighlight' });
    const fn = faceNormals(icosahedron());
    const y = (p.yaw * Math.PI) / 180;
    const x = (p.pitch * Math.PI) / 180;
    const eye = [Math.cos(x) * Math.sin(y), Math.sin(x), Math.cos(x) * Math.cos(y)];
    const dot = (eye[0] ?? 0) * (fn[0] ?? 0) + (eye[1] ?? 0) * (fn[1] ?? 0) + (eye[2] ?? 0) * (fn[2] ?? 0);
    expect(dot).toBeGreaterThan(Math.cos((0.2 * Math.PI) / 180));
    const l = lightDir(p);
    expect(l.z).toBeCloseTo(1, 12);
    expect(p.mesh).toBe('ico');
    expect(p.diff).toBe('gouraud-phong');
  });

  it('orbiting wraps the yaw and clamps the pitch', () => {
    const p = reduce({ ...base, yaw: 170, pitch: 80 }, { type: 'orbit', dyaw: 20, dpitch: 20 });
    expect(p.yaw).toBe(-170);
    expect(p.pitch).toBe(85);
  });

  it('meshes follow the tessellation', () => {
    expect(buildMesh('sphere', 4).indices.length / 3).toBe(2 * 8 * 3);
    expect(buildMesh('torus', 4).indices.length / 3).toBe(2 * 8 * 4);
    expect(buildMesh('ico', 40).indices.length / 3).toBe(20);
  });

  it('the difference image is |a − b| amplified, and counts the differing pixels', () => {
    const a = Uint8ClampedArray.from([10, 20, 30, 255, 5, 5, 5, 255]);
    const b = Uint8ClampedArray.from([12, 20, 0, 255, 5, 5, 5, 255]);
    const out = new Uint8ClampedArray(8);
    expect(diffImage(a, b, out, 4)).toEqual({ max: 30, differing: 1 });
    expect(Array.from(out)).toEqual([8, 0, 120, 255, 0, 0, 0, 255]);
  });
});
