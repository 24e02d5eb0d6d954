// The BRDF widget's model: dragging the directions, the presenter's walk through the BRDFs, hostile links, the
// lobe against the core and the reciprocity verdict.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, dirOf, model, params, reduce } from '../../src/widgets/rt-brdf/model';

const s0 = model.init(defaults(params));

describe('rt-brdf reducer', () => {
  it('a handle dragged to (x, y) sets its angle from the normal; below the surface it stays at ±89°', () => {
    expect(reduce(s0, { type: 'drag', id: 'viewer', x: 1, y: 1 }).viewer).toBe(45);
    expect(reduce(s0, { type: 'drag', id: 'light', x: -1, y: Math.sqrt(3) }).light).toBe(-30);
    expect(reduce(s0, { type: 'drag', id: 'light', x: -1, y: -3 }).light).toBe(-89);
  });

  it('the presenter walks Lambert → Phong → modified Phong → Torrance-Sparrow and wraps; Home is Lambert', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    let s = reduce(s0, p.reset(s0));
    const seen: string[] = [];
    for (let i = 0; i < 5; i++) {
      seen.push(s.kind);
      s = reduce(s, p.step(s, 1));
    }
    expect(seen).toEqual(['lambert', 'phong', 'mphong', 'torrance', 'lambert']);
  });

  it('the link round-trips; a hostile one falls back to the defaults', () => {
    const s = reduce(s0, { type: 'set', key: 'kind', value: 'torrance' });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    const bad = decodeParams(params, 'kind=__proto__&ns=1e9999&ior=abc');
    expect(model.init(bad.values)).toEqual(s0);
  });
});

describe('rt-brdf derive', () => {
  it('Lambert: the lobe is a half circle, ρ_d/π · cos θ_l in every direction, and reciprocal', () => {
    const v = derive({ ...s0, kind: 'lambert', light: -60 });
    const expected = (0.5 / Math.PI) * Math.cos(Math.PI / 3);
    // Every direction strictly above the surface; the two grazing ends (±90°) have n · v = 0.
    for (const x of v.lobe.slice(1, -1)) expect(x).toBeCloseTo(expected, 12);
    expect(v.reciprocal).toBe(true);
    expect(v.out).toBeCloseTo(expected, 12);
  });

  it('modified Phong peaks in the mirror direction of l; the lecture’s Phong is not reciprocal there', () => {
    const v = derive({ ...s0, kind: 'mphong', light: -40 });
    const at = v.lobe.indexOf(v.peak);
    expect(-90 + 2 * at).toBe(40);
    const ph = derive({ ...s0, kind: 'phong', light: -70, viewer: 60 });
    expect(ph.reciprocal).toBe(false);
    expect(ph.f).not.toBeCloseTo(ph.swapped, 3);
    expect(dirOf(90)[1]).toBeCloseTo(0, 12);
  });
});
