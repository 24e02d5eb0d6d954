// The "flat vs Gouraud vs Phong" model: the lost-highlight preset looks straight at a face, orbiting wraps and clamps, the
// difference image, the reducer's coercion and presenter actions, and derive's three views.
import { describe, expect, it } from 'vitest';
import { defaults } from '../../src/services/params';
import { faceNormals, icosahedron } from '../../src/render/meshshade';
import { unpackRGBA } from '../../src/render/framebuffer';
import {
  buildMesh,
  derive,
  diffImage,
  lightDir,
  model,
  params,
  reduce,
} from '../../src/widgets/interp/model';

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

  it('set coerces into the table, reset gives the defaults, the presenter keys orbit by 15°', () => {
    const p = reduce(base, { type: 'set', p: { tess: 999, ns: -5 } });
    expect(p.tess).toBe(40);
    expect(p.ns).toBe(1);
    expect(reduce(p, { type: 'reset' })).toEqual(base);
    const step = model.presenter?.step(base, 1);
    expect(step).toEqual({ type: 'orbit', dyaw: 15, dpitch: 0 });
    if (step !== undefined) expect(reduce(base, step).yaw).toBe(base.yaw + 15);
    expect(model.toParams(model.init(base))).toEqual(base);
  });

  it('derive: flat has at most one colour per visible face, Gouraud many; no difference image by default', () => {
    const v = derive(base);
    expect(v.views.map((x) => x.mode)).toEqual(['flat', 'gouraud', 'phong']);
    expect(v.diff).toBeNull();
    const colours = (i: number): number => {
      const fb = v.views[i]?.fb;
      const seen = new Set<number>();
      fb?.depth.forEach((d, k) => {
        if (d !== Infinity) seen.add(fb.color[k] ?? 0);
      });
      return seen.size;
    };
    const faces = Number(/(\d+) (sichtbare|visible)/.exec(v.views[0]?.label ?? '')?.[1] ?? '0');
    expect(faces).toBeGreaterThan(20);
    expect(colours(0)).toBeLessThanOrEqual(faces);
    expect(colours(1)).toBeGreaterThan(faces);
    expect(v.views[0]?.normals).toMatch(/^M[\d.-]+ [\d.-]+L/);
    expect(derive({ ...base, normals: false }).views[0]?.normals).toBe('M0 0');
  });

  it('derive: the preset keeps the highlight in Phong and loses it in Gouraud, and the difference shows it', () => {
    const v = derive(reduce(base, { type: 'presetLostHighlight' }));
    const [, g, ph] = v.views;
    expect(ph?.peak).toBeGreaterThan(240);
    expect(g?.peak ?? 255).toBeLessThan((ph?.peak ?? 0) - 60);
    expect(v.diff).not.toBeNull();
    let max = 0;
    v.diff?.fb.color.forEach((c) => (max = Math.max(max, unpackRGBA(c)[0])));
    expect(max).toBeGreaterThan(100);
    expect(v.say).toContain(String(ph?.peak));
  });

  it('derive throws a RangeError for a state the renderer refuses (the runtime shows it)', () => {
    expect(() => derive({ ...base, ns: 0 })).toThrow(RangeError);
  });
});
