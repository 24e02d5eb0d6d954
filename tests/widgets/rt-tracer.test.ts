// The tracer's model without a DOM: orbit, zoom, pick, display size and cancel as actions; derive's render plan (coarse only while dragging), the display resolution and its cap, the orbit's camera against the preset's.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { coerceParams } from '../../src/widgets/kit/runtime';
import {
  derive,
  describeRay,
  opticsOf,
  optionsOf,
  specOf,
  MAX_SIDE,
  model,
  params,
  reduce,
  sideOf,
  type Action,
  type State,
} from '../../src/widgets/rt-tracer/model';
import { buildScene, cameraOf, orbitOf } from '../../src/render/rtjob';
import { classicScene } from '../../src/render/rtscenes';
import { RayTracer, type RayNode } from '../../src/render/raytracer';
import { setLang } from '../../src/services/i18n';

const defaults = (): State => model.init(coerceParams(params, {} as never));

describe('rt-tracer model', () => {
  it('starts unmeasured, then renders at the display resolution, capped at MAX_SIDE', () => {
    const s = defaults();
    expect(s.display).toBe(0);
    const measured = reduce(s, { type: 'display', px: 560 });
    expect(derive(measured).side).toBe(560);
    expect(sideOf(reduce(s, { type: 'display', px: 5000 }))).toBe(MAX_SIDE);
    // A teaching resolution ignores the display.
    const low = reduce(measured, { type: 'set', key: 'res', value: '32' });
    expect(derive(low).side).toBe(32);
    // The picked pixel stays inside a smaller image.
    expect(derive(low).tx).toBeLessThan(32);
  });

  it('dragging renders the coarse pass only; at rest every pixel, then accumulated samples', () => {
    const s = reduce(defaults(), { type: 'display', px: 400 });
    expect(derive(s).plan).toEqual({ steps: [8, 1], samples: 8 });
    const dragging = reduce(s, { type: 'drag', on: true });
    expect(derive(dragging).plan).toEqual({ steps: [8], samples: 1 });
    expect(reduce(dragging, { type: 'drag', on: true })).toBe(dragging);
  });

  it('orbit and zoom move the camera within its limits and the link keeps them; nothing else changes', () => {
    const s = defaults();
    const turned = reduce(s, { type: 'orbit', dyaw: -30, dpitch: 100 });
    expect(turned.yaw).toBe(-30);
    expect(turned.pitch).toBe(params.pitch.max);
    expect(model.toParams(turned)).toMatchObject({ yaw: -30, pitch: params.pitch.max });
    expect(model.toParams(turned)).not.toHaveProperty('display');
    // Yaw wraps around.
    expect(reduce(s, { type: 'orbit', dyaw: 200, dpitch: 0 }).yaw).toBeCloseTo(-160, 9);
    expect(reduce(s, { type: 'zoom', factor: 100 }).dist).toBe(params.dist.max);
    expect(reduce(s, { type: 'zoom', factor: NaN })).toBe(s);
    expect(reduce(s, { type: 'orbit', dyaw: 0, dpitch: 0 })).toBe(s);
    // The render changes with the camera, the tree request too.
    const a = derive(reduce(s, { type: 'display', px: 300 }));
    const b = derive(reduce(reduce(s, { type: 'display', px: 300 }), { type: 'orbit', dyaw: 5, dpitch: 0 }));
    expect(b.renderKey).not.toBe(a.renderKey);
    expect(b.treeKey).not.toBe(a.treeKey);
  });

  it('cancel counts up (the view stops the render), pick only changes the ray tree', () => {
    const s = reduce(defaults(), { type: 'display', px: 300 });
    expect(reduce(s, { type: 'cancel' }).cancels).toBe(1);
    const picked = reduce(s, { type: 'pick', x: 12, y: 34 });
    expect([picked.tx, picked.ty]).toEqual([12, 34]);
    expect(derive(picked).renderKey).toBe(derive(s).renderKey);
    expect(derive(picked).treeKey).not.toBe(derive(s).treeKey);
  });

  it('any sequence of actions keeps a state whose link values are valid and whose derive succeeds', () => {
    const action: fc.Arbitrary<Action> = fc.oneof(
      fc.record({ type: fc.constant('orbit' as const), dyaw: fc.double(), dpitch: fc.double() }),
      fc.record({ type: fc.constant('zoom' as const), factor: fc.double() }),
      fc.record({ type: fc.constant('display' as const), px: fc.double() }),
      fc.record({ type: fc.constant('pick' as const), x: fc.double(), y: fc.double() }),
      fc.record({ type: fc.constant('drag' as const), on: fc.boolean() }),
      fc.constant({ type: 'cancel' as const }),
      fc.record({
        type: fc.constant('set' as const),
        key: fc.constantFrom(...(Object.keys(params) as (keyof typeof params)[])),
        value: fc.oneof(fc.double(), fc.string(), fc.boolean()),
      }),
    );
    fc.assert(
      fc.property(fc.array(action, { maxLength: 30 }), (actions) => {
        const s = actions.reduce(reduce, defaults());
        const p = model.toParams(s);
        expect(coerceParams(params, p)).toEqual(p);
        const v = derive(s);
        expect(v.side).toBeGreaterThanOrEqual(16);
        expect(v.side).toBeLessThanOrEqual(MAX_SIDE);
        expect(v.tx).toBeLessThan(v.side);
        expect(Number.isFinite(v.spec.orbit?.dist)).toBe(true);
      }),
      { seed: 2020, numRuns: 300 },
    );
  });
});

describe('the orbit camera', () => {
  it("the preset's own camera is an orbit: orbitOf then cameraOf gives its eye back", () => {
    const scene = classicScene(0, false);
    const o = orbitOf(scene.camera);
    const eye = cameraOf(
      { preset: 'classic', triangles: 0, areaLight: false, lightSize: 0, orbit: o },
      scene,
    ).eye;
    for (let k = 0; k < 3; k++) expect(eye[k]).toBeCloseTo(scene.camera.eye[k]!, 9);
  });

  it('yaw 90° puts the eye on +x at the orbit distance from the target', () => {
    const sc = buildScene({
      preset: 'classic',
      triangles: 0,
      areaLight: false,
      lightSize: 0,
      orbit: { yaw: 90, pitch: 0, dist: 5 },
    });
    const [x, y, z] = sc.camera.eye;
    const [tx, ty, tz] = sc.camera.target;
    expect(x - tx).toBeCloseTo(5, 9);
    expect(y - ty).toBeCloseTo(0, 9);
    expect(z - tz).toBeCloseTo(0, 9);
  });

  /** The ray tree of the pixel the glass sphere covers (found by scanning the default view). */
  function glassTree(): { nodes: RayNode[]; x: number; y: number } {
    const s = defaults();
    const rt = new RayTracer(buildScene(specOf(s)), optionsOf({ ...s, fresnel: 'exact' }));
    for (let y = 40; y < 64; y += 2)
      for (let x = 30; x < 64; x += 2) {
        const nodes = rt.rayTree(x, y, 64, 64);
        if (nodes[0]?.object === 'glass' && nodes.some((n) => n.kind === 'refraction'))
          return { nodes, x, y };
      }
    throw new Error('no pixel on the glass sphere');
  }

  it('the ray tree names the objects in the current language: "trifft die Glaskugel", not "glass" (#21.8)', () => {
    const { nodes } = glassTree();
    setLang('de');
    const de = describeRay(nodes[0]!);
    expect(de).toMatch(/^Primärstrahl, trifft die Glaskugel bei t = /);
    expect(de).not.toContain('glass');
    setLang('en');
    expect(describeRay(nodes[0]!)).toMatch(/^Primary ray, hits the glass sphere at t = /);
    const v = derive({ ...reduce(defaults(), { type: 'display', px: 64 }), tree: null });
    expect(v.tree).toBeNull();
  });

  it('the clicked ray: reflection and refraction vectors obey the laws, and r_s, r_p are the exact Fresnel numbers (#18.16)', () => {
    const { nodes, x, y } = glassTree();
    setLang('en');
    const o = opticsOf(nodes, x, y);
    const hit = nodes[0]!;
    const n = hit.surface!.normal;
    const l = Math.hypot(...hit.dir);
    const d = hit.dir.map((c) => c / l);
    const dot = (a: readonly number[], b: readonly number[]): number =>
      a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
    const nums = (tex: string): number[] =>
      [...tex.replaceAll('{,}', '.').matchAll(/-?\d+(?:\.\d+)?/g)].map((m) => Number(m[0]));
    // The reflection vector printed: |r| = 1, the angle to n equals the incoming one (independent of reflect()).
    const rLine = o.tex.find((t) => t.startsWith('r = d'))!;
    const r = nums(rLine.split('=').pop()!).slice(-3);
    expect(Math.hypot(...r)).toBeCloseTo(1, 2);
    expect(dot(r, n)).toBeCloseTo(-dot(d, n), 2);
    // The tracer's own reflection ray points the same way.
    const refl = nodes.find((m) => m.kind === 'reflection' && m.parent === hit.id)!;
    const rl = Math.hypot(...refl.dir);
    refl.dir.forEach((c, i) => expect(c / rl).toBeCloseTo(r[i]!, 2));
    // Refraction: Snell n1 sin θ1 = n2 sin θ2 from the printed t and the tracer's refraction ray.
    const tLine = o.tex.find((t) => t.startsWith('t = '))!;
    const t = nums(tLine.split('=').pop()!).slice(-3);
    const { n1, n2 } = hit.surface!;
    const sin = (v: readonly number[]): number => Math.sqrt(Math.max(0, 1 - dot(v, n) ** 2 / dot(v, v)));
    expect(n1 * sin(d)).toBeCloseTo(n2 * sin(t), 2);
    const refr = nodes.find((m) => m.kind === 'refraction' && m.parent === hit.id)!;
    const tl = Math.hypot(...refr.dir);
    refr.dir.forEach((c, i) => expect(c / tl).toBeCloseTo(t[i]! / Math.hypot(...t), 2));
    // r_s, r_p: the Fresnel equations written out here, from cos θ1 and cos θ2 of the vectors.
    const c1 = -dot(d, n);
    const c2 = Math.sqrt(1 - sin(t) ** 2);
    const rs = (n1 * c1 - n2 * c2) / (n1 * c1 + n2 * c2);
    const rp = (n2 * c1 - n1 * c2) / (n2 * c1 + n1 * c2);
    expect(nums(o.tex.find((x) => x.startsWith('r_s'))!).pop()).toBeCloseTo(rs, 2);
    expect(nums(o.tex.find((x) => x.startsWith('r_p'))!).pop()).toBeCloseTo(rp, 2);
    expect(o.intro).toContain('the glass sphere');
  });

  it('Snell and Fresnel for the glass come as several short lines (#21.1: the one long line was cut off)', () => {
    const v = derive(reduce(defaults(), { type: 'display', px: 64 }));
    expect(v.snellTex.length).toBeGreaterThan(1);
    expect(v.snellTex.join(' ')).toContain('\\theta_c');
  });
});
