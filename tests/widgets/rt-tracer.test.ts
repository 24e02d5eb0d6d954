// The tracer's model without a DOM: orbit, zoom, pick, display size and cancel as actions; derive's render plan (coarse only while dragging), the display resolution and its cap, the orbit's camera against the preset's.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { coerceParams } from '../../src/widgets/kit/runtime';
import {
  derive,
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
});
