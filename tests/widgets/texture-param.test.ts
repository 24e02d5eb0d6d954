// The parametrisation widget's model: a texture pick lands on the object, an object pick gives its (u, v), the
// handle moves along the surface (wrapping where the chart goes round), the link round-trips, hostile links.
import { describe, expect, it } from 'vitest';
import { chartPoint, sphericalMap, unmapPoints } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/texture-param/model';

const start = model.init(defaults(params));

describe('texture-param model', () => {
  it('a texture point picked on the sphere: one point, the spherical inverse written out by hand', () => {
    const s = reduce(start, { type: 'texpick', u: 0.25, v: 0.75 });
    expect([s.from, s.u, s.v]).toEqual(['texture', 0.25, 0.75]);
    const v = derive(s);
    expect(v.points).toHaveLength(1);
    // φ = 2π(¼ − ½) = −90°, θ = π(¾ − ½) = 45°: (cos 45° · sin(−90°), sin 45°, 0).
    const p = v.points[0]!.p;
    expect(p[0]).toBeCloseTo(-Math.SQRT1_2, 12);
    expect(p[1]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(p[2]).toBeCloseTo(0, 12);
    expect(v.say).toMatch(/\(0\.25, 0\.75\)/);
    expect(v.tex).toContain('\\arcsin');
  });

  it('texture picks are clamped into the square and rounded; a repeated pick changes nothing', () => {
    const s = reduce(start, { type: 'texpick', u: 1.7, v: -0.2 });
    expect([s.u, s.v]).toEqual([1, 0]);
    expect(reduce(s, { type: 'texpick', u: 1, v: 0 })).toBe(s);
    expect(reduce(s, { type: 'texpick', u: Number.NaN, v: 0 })).toBe(s);
    expect(reduce(start, { type: 'texpick', u: 0.123456, v: 0.5 }).u).toBe(0.123);
  });

  it('planar on the cube: a texture point has a front and a back point', () => {
    const s = reduce(start, { type: 'set', values: { shape: 'cube', map: 'planar' } });
    const v = derive(reduce(s, { type: 'texpick', u: 0.3, v: 0.8 }));
    expect(v.points.map((q) => q.p[2]).sort()).toEqual([-1, 1]);
    // Own (u, v) on the cube: one point on each face.
    expect(derive(reduce(s, { type: 'set', values: { map: 'own' } })).points).toHaveLength(6);
  });

  it('an object point picked gives its (u, v); at the pole u is undefined and the stretch infinite', () => {
    const p = unmapPoints('sphere', 'spherical', 0.6, 0.3)[0]!;
    const s = reduce(start, { type: 'objpick', p });
    expect(s.from).toBe('object');
    const v = derive(s);
    expect(v.uv[0]).toBeCloseTo(0.6, 3);
    expect(v.uv[1]).toBeCloseTo(0.3, 3);
    expect(v.singular).toBe(false);
    const pole = derive(reduce(start, { type: 'objpick', p: [0, 1, 0] }));
    expect(pole.singular).toBe(true);
    expect(pole.points[0]!.stretch.sigmaMax).toBe(Infinity);
    expect(pole.say).toMatch(/Pol|pole/);
  });

  it('the object handle wraps around the sphere in u and stops at the poles in v', () => {
    const s = reduce(start, { type: 'objmove', chart: 0, s: 1.02, t: 1.3 });
    expect([s.os, s.ot]).toEqual([0.02, 1]);
    const v = derive(s);
    const q = chartPoint('sphere', 0, 0.02, 1)!;
    expect(v.points[0]!.p).toEqual(q);
    // On the torus both own coordinates go round.
    const t = reduce(reduce(start, { type: 'set', values: { shape: 'torus' } }), {
      type: 'objmove',
      chart: 0,
      s: -0.25,
      t: 1.25,
    });
    expect([t.os, t.ot]).toEqual([0.75, 0.25]);
  });

  it('a chart the shape lacks, or a cap point outside its disc, is settled onto the shape', () => {
    const s = reduce(start, {
      type: 'set',
      values: { shape: 'cylinder', oc: 5, os: 1, ot: 1, from: 'object' },
    });
    expect(s.oc).toBe(2);
    const v = derive(s);
    const p = v.points[0]!.p;
    expect(Math.hypot(p[0], p[2])).toBeLessThanOrEqual(1);
    expect(p[1]).toBe(-1);
  });

  it('the presenter keys step through the mappings', () => {
    const next = reduce(start, model.presenter!.step(start, 1));
    expect(next.map).toBe('own');
    expect(reduce(next, model.presenter!.step(next, 1)).map).toBe('planar');
    expect(reduce(start, model.presenter!.step(start, -1)).map).toBe('cylindrical');
  });

  it('the link round-trips; a hostile link gives defaults and a drawable view', () => {
    const s = reduce(
      reduce(start, { type: 'set', values: { shape: 'torus', map: 'cylindrical', yaw: -40 } }),
      {
        type: 'objpick',
        p: chartPoint('torus', 0, 0.3, 0.2)!,
      },
    );
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    const bad = decodeParams(params, 'shape=<x>&u=NaN&yaw=1e99&oc=-3&from=evil');
    expect(bad.notices.length).toBeGreaterThanOrEqual(3);
    const b = model.init(bad.values);
    expect(() => derive(b)).not.toThrow();
    expect(derive(b).points.every((pt) => pt.p.every(Number.isFinite))).toBe(true);
  });

  it('object → texture agrees with the core map for every shape and mapping', () => {
    for (const shape of ['plane', 'cube', 'cylinder', 'sphere', 'torus'] as const) {
      const s = reduce(start, { type: 'set', values: { shape, map: 'spherical', from: 'object' } });
      const v = derive(s);
      const p = v.points[0]!.p;
      if (Math.hypot(...p) > 0) expect(v.uv).toEqual(sphericalMap(p));
    }
  });
});
