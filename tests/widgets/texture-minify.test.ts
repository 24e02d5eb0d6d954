// The minification widget's model: picking, clamping and the link; λ far against near; the levels per method.
import { describe, expect, it } from 'vitest';
import { mipLevel } from '../../src/core';
import { floorUvAt } from '../../src/render/texfloor';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, IMG_H, IMG_W, model, params, reduce } from '../../src/widgets/texture-minify/model';

const start = model.init(defaults(params));

describe('texture-minify model', () => {
  it('a pixel near the horizon has a larger footprint and λ than one near the camera', () => {
    const near = derive(reduce(start, { type: 'pick', x: 80, y: IMG_H - 2 }));
    const far = derive(reduce(start, { type: 'pick', x: 80, y: 56 }));
    expect(near.fp).not.toBeNull();
    expect(far.fp).not.toBeNull();
    expect(far.fp!.lambda).toBeGreaterThan(near.fp!.lambda + 1);
    // λ from finite differences of the ray-cast (u, v), by hand: the same as the model's.
    const uv = new Float64Array(2);
    const at = (x: number, y: number): number[] => (floorUvAt(far.scene, x, y, uv), [uv[0] ?? 0, uv[1] ?? 0]);
    const [u0 = 0, v0 = 0] = at(80, 56);
    const [u1 = 0, v1 = 0] = at(81, 56);
    const [u2 = 0, v2 = 0] = at(80, 57);
    expect(far.fp!.lambda).toBeCloseTo(mipLevel(u1 - u0, v1 - v0, u2 - u0, v2 - v0, 16, 16), 9);
    // Trilinear reads ⌊λ⌋ and the next level with the fraction; nearest and bilinear read level 0.
    const tri = far.methods.find((m) => m.filter === 'trilinear')!;
    expect(tri.levels[0]).toBe(Math.floor(Math.min(4, far.fp!.lambda)));
    expect(far.methods.find((m) => m.filter === 'nearest')!.levels).toEqual([0]);
  });

  it('the sky has no footprint: the model says so instead of numbers', () => {
    const v = derive(reduce(start, { type: 'pick', x: 10, y: 0 }));
    expect(v.fp).toBeNull();
    expect(v.say).toMatch(/Himmel|sky/);
  });

  it('picks clamp into the picture; the link round-trips; a hostile link gives defaults', () => {
    const s = reduce(start, { type: 'pick', x: 999.7, y: -5 });
    expect([s.px, s.py]).toEqual([IMG_W - 1, 0]);
    expect(reduce(s, { type: 'pick', x: IMG_W - 1, y: 0 })).toBe(s);
    const t = reduce(s, { type: 'set', values: { n: '64', repeat: 80, height: 2.5, zoom: '1' } });
    const q = encodeParams(params, model.toParams(t));
    expect(model.init(decodeParams(params, q).values)).toEqual(t);
    const bad = decodeParams(params, 'n=7&height=-1&px=1e99&pattern=<x>');
    expect(bad.notices.length).toBeGreaterThanOrEqual(3);
    const b = model.init(bad.values);
    expect(b.height).toBeGreaterThan(0);
    expect(() => derive(b)).not.toThrow();
  });
});
