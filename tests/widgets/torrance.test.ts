// The Torrance-Sparrow model: the factor curves at their known limits (F(0°) = ((n−1)/(n+1))², F(90°) = 1, G <= 1, D peaks at α = 0) and the probe's values.
import { describe, expect, it } from 'vitest';
import { setLang } from '../../src/services/i18n';
import { defaults } from '../../src/services/params';
import { cookTorrance, f0FromIor } from '../../src/core';
import {
  curves,
  derive,
  factorsAt,
  model,
  newCurves,
  params,
  reduce,
} from '../../src/widgets/torrance/model';
import { unpackRGBA } from '../../src/render/framebuffer';

const base = defaults(params);

describe('torrance model', () => {
  it('F starts at ((n − 1)/(n + 1))² and reaches 1 at grazing incidence', () => {
    for (const ior of [1.33, 1.5, 2.4]) {
      const c = curves({ ...base, ior }, newCurves());
      expect(c.Fexact[0]).toBeCloseTo(((ior - 1) / (ior + 1)) ** 2, 12);
      expect(c.Fschlick[0]).toBeCloseTo(((ior - 1) / (ior + 1)) ** 2, 12);
      expect(c.Fexact[90]).toBeCloseTo(1, 6);
      // Both grow monotonically with the angle.
      for (let k = 1; k <= 90; k++)
        expect(c.Fexact[k] ?? 0).toBeGreaterThanOrEqual((c.Fexact[k - 1] ?? 0) - 1e-12);
    }
  });

  it('D peaks at α = 0 with 1/(π m²) and falls off faster for smoother surfaces; G stays in [0, 1]', () => {
    const smooth = curves({ ...base, m: 0.1 }, newCurves());
    const rough = curves({ ...base, m: 0.6 }, newCurves());
    expect(smooth.D[0]).toBeCloseTo(1 / (Math.PI * 0.01), 9);
    expect((smooth.D[20] ?? 0) / (smooth.D[0] ?? 1)).toBeLessThan((rough.D[20] ?? 0) / (rough.D[0] ?? 1));
    for (const g of [...smooth.G, ...rough.G]) {
      expect(g).toBeGreaterThanOrEqual(0);
      expect(g).toBeLessThanOrEqual(1);
    }
  });

  it('the probe values equal the core cookTorrance at the same vectors', () => {
    const p = { ...base, light: 50, probe: 35, m: 0.3, ior: 1.7 };
    const f = factorsAt(p);
    const r = (d: number): number => (d * Math.PI) / 180;
    const core = cookTorrance({
      normal: [Math.sin(r(35)), 0, Math.cos(r(35))],
      toLight: [Math.sin(r(50)), 0, Math.cos(r(50))],
      toViewer: [0, 0, 1],
      roughness: 0.3,
      f0: f0FromIor(1.7),
      fresnel: 'dielectric',
    });
    expect(f.D).toBeCloseTo(core.D, 9);
    expect(f.F).toBeCloseTo(core.F, 9);
    expect(f.G).toBeCloseTo(core.G, 9);
    expect(f.brdf).toBeCloseTo(core.specular, 9);
  });

  it('at the highlight centre (n = h) the matched Phong equals Cook-Torrance for normal incidence', () => {
    const f = factorsAt({ ...base, light: 0, probe: 0 });
    expect(f.phong).toBeCloseTo(f.ct, 9);
  });

  it('the light angle steps stay in 0…85', () => {
    expect(reduce({ ...base, light: 83 }, { type: 'light', delta: 5 }).light).toBe(85);
    expect(reduce({ ...base, light: 2 }, { type: 'light', delta: -5 }).light).toBe(0);
  });

  it('set coerces and takes kd as RGB, reset gives the defaults, the presenter keys move the light by 5°', () => {
    const base = defaults(params);
    const p = reduce(base, { type: 'set', p: { m: 7, kd: { r: 1, g: 0, b: 0 } } });
    expect(p.m).toBe(1);
    expect(p.kd).toEqual({ r: 1, g: 0, b: 0 });
    expect(reduce(p, { type: 'reset' })).toEqual(base);
    const step = model.presenter?.step(base, -1);
    expect(step).toEqual({ type: 'light', delta: -5 });
    expect(model.toParams(model.init(base))).toEqual(base);
  });

  it('derive: the values shown are the factors at the probe; a red kd makes the diffuse part red', () => {
    const base = defaults(params);
    const f = factorsAt(base);
    const v = derive({ ...base, kd: { r: 1, g: 0, b: 0 } });
    expect(v.plots.D.marker).toBeCloseTo(f.alphaDeg, 12);
    expect(v.plots.G.marker).toBe(base.probe);
    expect(v.values).toContain('\\alpha');
    // The sphere's centre faces the viewer: lit mostly diffusely there, so red dominates.
    const [r, g] = unpackRGBA(v.ct.color[(v.ct.height >> 1) * v.ct.width + (v.ct.width >> 1)] ?? 0);
    expect(r).toBeGreaterThan(g);
  });

  it('the matched Phong caption marks its subscripts _{…} (shown as <sub>, #21.6)', () => {
    setLang('en');
    expect(derive(defaults(params)).phCaption).toMatch(
      /^Phong, matched: n_\{s\} = [\d.]+, k_\{s\} = [\d.]+$/,
    );
  });
});
