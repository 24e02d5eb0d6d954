// The acceleration model: the BVH's work per ray grows far slower than n, and the camera projection puts the target in the image centre.
import { describe, expect, it } from 'vitest';
import {
  CONFIGS,
  comparePlan,
  derive,
  differingPixels,
  keyOf,
  measureScaling,
  median,
  model,
  params,
  projector,
  reduce,
  rootSlab,
  structureOf,
  type State,
} from '../../src/widgets/rt-accel/model';
import { meshScene } from '../../src/render/rtscenes';
import { buildScene } from '../../src/render/rtjob';
import { buildBVH, buildKdTree } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { setLang } from '../../src/services/i18n';
import type { RenderResult } from '../../src/widgets/kit/rtpool';

const result = (ms: number, buildMs = 5): RenderResult => ({
  ms,
  traceMs: ms,
  stats: { rays: 100, shadowRays: 0, meshRays: 100, triangleTests: 400, nodeVisits: 900 },
  buildMs,
  depth: 9,
  nodes: 511,
  triangles: 1000,
  workers: 2,
  shared: true,
});

/** Finishes the render the state asks for. */
const done = (s: State, ms: number, buildMs = 5): State =>
  reduce(s, { type: 'done', job: s.job, r: result(ms, buildMs), same: 0 });

describe('rt-accel model', () => {
  it('BVH work per ray grows like log n while brute force grows like n', () => {
    const s = measureScaling([100, 1600, 25600], 8);
    expect(s[2]!.brute / s[0]!.brute).toBeGreaterThan(200);
    expect(s[2]!.bvh / s[0]!.bvh).toBeLessThan(6);
    expect(s[2]!.bvh).toBeLessThan(s[2]!.brute / 100);
  }, 60_000);

  it('the projection maps the camera target to the image centre and points behind the eye to null', () => {
    const sc = meshScene(8);
    const p = projector(sc, 100, 100);
    const c = p(...sc.camera.target);
    expect(c?.[0]).toBeCloseTo(50, 9);
    expect(c?.[1]).toBeCloseTo(50, 9);
    const e = sc.camera.eye;
    expect(p(e[0], e[1] + 1, e[2] + 10)).toBeNull();
  });

  it('counts differing pixels', () => {
    const a = new Uint8ClampedArray([1, 2, 3, 255, 4, 5, 6, 255]);
    const b = new Uint8ClampedArray([1, 2, 3, 255, 4, 5, 7, 255]);
    expect([differingPixels(a, a), differingPixels(a, b)]).toEqual([0, 1]);
  });

  it('a comparison warms each method up once, then times it three times; the median is the middle time', () => {
    const plan = comparePlan(['brute', 'bvh']);
    expect(plan).toEqual([
      { config: 'brute', round: 0 },
      { config: 'brute', round: 1 },
      { config: 'brute', round: 2 },
      { config: 'brute', round: 3 },
      { config: 'bvh', round: 0 },
      { config: 'bvh', round: 1 },
      { config: 'bvh', round: 2 },
      { config: 'bvh', round: 3 },
    ]);
    // A cold first render (the JIT, the build) does not count: the median of three ignores one outlier.
    expect(median([1200, 70, 66])).toBe(70);
    expect(median([3, 1, 2, 4])).toBe(2.5);
    expect(median([])).toBeNaN();
  });

  const base = model.init(defaults(params));

  it('a view-only change keeps the render, a scene change asks for a new one and ends a comparison', () => {
    const s1 = reduce(base, { type: 'set', key: 'level', value: 5 });
    expect([s1.level, s1.job]).toEqual([5, base.job]);
    expect(reduce(s1, { type: 'set', key: 'level', value: 5 })).toBe(s1);
    // Clamped like the link: level 99 becomes 24.
    expect(reduce(s1, { type: 'set', key: 'level', value: 99 }).level).toBe(24);
    const c = reduce(done(s1, 20), { type: 'compare' });
    expect(c.running).toEqual({ config: CONFIGS[0], round: 0 });
    const s2 = reduce(c, { type: 'set', key: 'tris', value: '250' });
    expect([s2.running, s2.queue.length, s2.job > c.job, s2.busy]).toEqual([null, 0, true, true]);
  });

  it('"Compare all" warms every method up, times it three times, takes the median and renders the chosen one again', () => {
    let s = done(base, 1500);
    s = reduce(s, { type: 'compare' });
    // A second press while it runs does nothing.
    expect(reduce(s, { type: 'compare' })).toBe(s);
    const times: Record<string, number[]> = {};
    let k = 0;
    while (s.running !== null) {
      const run = s.running;
      const ms = run.round === 0 ? 2000 : 10 + 10 * CONFIGS.indexOf(run.config) + (k++ % 3);
      if (run.round > 0) (times[keyOf(run.config, s)] ??= []).push(ms);
      // A late message of an older job changes nothing.
      expect(reduce(s, { type: 'done', job: s.job - 1, r: result(1), same: 0 })).toBe(s);
      s = done(s, ms, run.round === 0 ? 33 : 1);
    }
    expect(s.busy).toBe(true);
    s = done(s, 12);
    setLang('en');
    const v = derive(s);
    for (const [i, c] of CONFIGS.entries()) {
      const key = keyOf(c, s);
      expect(s.timings[key]?.times).toEqual(times[key]);
      expect(s.timings[key]?.buildMs).toBe(33);
      expect(v.table[i]?.[1]).toBe(`${median(times[key] ?? [])} ms`);
      expect(v.table[i]?.[4]).toBe('33 ms');
    }
    // Everything timed: another press has nothing to do.
    expect(reduce(s, { type: 'compare' })).toBe(s);
    expect(v.status).toMatch(/^BVH .*: 12 ms$/);
  });

  it('the link round trip gives the same parameters; a hostile link gives the defaults', () => {
    const s = reduce(reduce(base, { type: 'set', key: 'accel', value: 'kd' }), {
      type: 'set',
      key: 'res',
      value: 64,
    });
    const back = decodeParams(params, encodeParams(params, model.toParams(s)));
    expect(model.toParams(model.init(back.values))).toEqual(model.toParams(s));
    const bad = decodeParams(params, 'accel=octree&res=-5&level=x');
    expect(bad.values.accel).toBe('bvh');
    expect(bad.notices.length).toBeGreaterThan(0);
  });

  it('BVH against k-d tree (#18.13): BVH boxes overlap, k-d cells do not; k-d references exceed n', () => {
    const mesh = buildScene({ preset: 'mesh', triangles: 1000, areaLight: false, lightSize: 0 }).mesh!;
    const n = mesh.length / 9;
    const bvh = buildBVH(mesh);
    const kd = buildKdTree(mesh);
    // Independent: all pairs of a level, by their corners, without the sibling pairing.
    const overlaps = (list: ReturnType<typeof bvh.nodeBounds>): number => {
      let c = 0;
      for (let i = 0; i < list.length; i++)
        for (let j = i + 1; j < list.length; j++) {
          const a = list[i]!;
          const b = list[j]!;
          if ([0, 1, 2].every((k) => Math.min(a.max[k]!, b.max[k]!) - Math.max(a.min[k]!, b.min[k]!) > 1e-3))
            c++;
        }
      return c;
    };
    let bvhOverlaps = 0;
    for (let level = 1; level <= 4; level++) {
      const b = structureOf(bvh, level);
      const k = structureOf(kd, level);
      expect(b.pairs).toBe(bvh.nodeBounds(level).length / 2);
      expect(k.overlapping).toBe(0);
      expect(overlaps(kd.nodeBounds(level))).toBe(0);
      expect(b.overlapping).toBeLessThanOrEqual(overlaps(bvh.nodeBounds(level)));
      bvhOverlaps += b.overlapping;
      expect(b.references).toBe(n);
      expect(k.references).toBe(kd.referenceCount);
    }
    expect(bvhOverlaps).toBeGreaterThan(0);
    expect(kd.referenceCount).toBeGreaterThan(n);
    setLang('en');
    const v = derive({ ...base, tris: '1000', level: 3 });
    expect(v.structure?.kd).toMatch(/cells of 0 of the 4 sibling pairs overlap/);
    expect(v.structure?.bvh).toContain(`${n} references for ${n} triangles`);
  });

  it('the slab test of the central camera ray against the root box agrees with marching along the ray', () => {
    const mesh = buildScene({ preset: 'mesh', triangles: 250, areaLight: false, lightSize: 0 }).mesh!;
    const r = rootSlab(buildBVH(mesh));
    expect(r).not.toBeNull();
    if (r === null) return;
    const inside = (t: number): boolean =>
      [0, 1, 2].every((i) => {
        const x = r.e[i]! + t * r.d[i]!;
        return x >= r.min[i]! && x <= r.max[i]!;
      });
    // The camera looks at the torus: its box is hit, and the marched points agree with [t_enter, t_exit].
    expect(r.slab.hit).toBe(true);
    for (let t = 0; t < 4; t += 0.01) {
      const mid = t > r.slab.tEnter + 1e-9 && t < r.slab.tExit - 1e-9;
      const out = t < r.slab.tEnter - 1e-9 || t > r.slab.tExit + 1e-9;
      if (mid) expect(inside(t)).toBe(true);
      if (out) expect(inside(t)).toBe(false);
    }
    expect(derive(base).slabTex).toContain('\\max_i t_{0,i}');
  });
});
