// The "Phong at one point" model: hand-computed cases (normal incidence, 60°, mirror, behind), viewer independence of diffuse, angle wrapping, colour links.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { params, reduce, terms, wrapDeg, type Params } from '../../src/widgets/phong-point/model';

const WHITE = { r: 1, g: 1, b: 1 };
const base: Params = {
  ...defaults(params),
  ka: WHITE,
  kd: WHITE,
  ks: WHITE,
  ia: 0.5,
  il: 1,
  ns: 10,
};

describe('phong-point model', () => {
  it('normal incidence, viewer on the normal: diffuse = kd·I, specular = ks·I', () => {
    const t = terms({ ...base, light: 0, viewer: 0 });
    expect(t.ambient.r).toBeCloseTo(0.5, 12);
    expect(t.diffuse.r).toBeCloseTo(1, 12);
    expect(t.specular.r).toBeCloseTo(1, 12);
    expect(t.color.r).toBeCloseTo(2.5, 12); // not clamped
  });

  it('light at 60°: n·l = cos 60° = 0.5; viewer at the mirror angle −60° sees the full highlight', () => {
    const t = terms({ ...base, light: 60, viewer: -60 });
    expect(t.nDotL).toBeCloseTo(0.5, 12);
    expect(t.diffuse.g).toBeCloseTo(0.5, 12);
    expect(t.r[0]).toBeCloseTo(-Math.sin(Math.PI / 3), 12);
    expect(t.rDotV).toBeCloseTo(1, 12);
    expect(t.specular.b).toBeCloseTo(1, 12);
  });

  it('viewer 30° off the mirror: r·v = cos 30°, specular = cos(30°)^n_s', () => {
    const t = terms({ ...base, light: 60, viewer: -30 });
    expect(t.specularFactor).toBeCloseTo(Math.cos(Math.PI / 6) ** 10, 12);
  });

  it('light from behind (120°): diffuse and specular are clamped to 0, ambient stays', () => {
    const t = terms({ ...base, light: 120, viewer: -120 });
    expect(t.nDotL).toBeCloseTo(-0.5, 12);
    expect(t.diffuse.r).toBe(0);
    expect(t.specular.r).toBe(0);
    expect(t.color.r).toBeCloseTo(0.5, 12);
  });

  it('the diffuse term does not depend on the viewer; all terms stay >= 0', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -180, max: 180 }),
        fc.integer({ min: -180, max: 180 }),
        fc.integer({ min: -180, max: 180 }),
        (l, v1, v2) => {
          const a = terms({ ...base, light: l, viewer: v1 });
          const b = terms({ ...base, light: l, viewer: v2 });
          expect(a.diffuse.r).toBe(b.diffuse.r);
          for (const c of [a.ambient, a.diffuse, a.specular]) expect(c.r).toBeGreaterThanOrEqual(0);
          // Energy: with unit coefficients each of diffuse and specular is at most I.
          expect(a.diffuse.r).toBeLessThanOrEqual(1 + 1e-12);
          expect(a.specular.r).toBeLessThanOrEqual(1 + 1e-12);
        },
      ),
      { seed: 3 },
    );
  });

  it('angles wrap into [−180, 180] and round to whole degrees', () => {
    expect(wrapDeg(190)).toBe(-170);
    expect(wrapDeg(-181)).toBe(179);
    expect(wrapDeg(44.6)).toBe(45);
    expect(wrapDeg(NaN)).toBe(0);
    expect(reduce(base, { type: 'light', deg: 370 }).light).toBe(10);
    expect(reduce({ ...base, ns: 99 }, { type: 'reset' })).toEqual(defaults(params));
  });

  it('colours travel through the link; a bad colour falls back to the default', () => {
    const q = encodeParams(params, { ...base, kd: { r: 1, g: 0x88 / 255, b: 0 } });
    expect(q).toContain('kd=ff8800');
    expect(decodeParams(params, q).values.kd).toEqual({ r: 1, g: 0x88 / 255, b: 0 });
    const bad = decodeParams(params, 'kd=red&ks=12345g');
    expect(bad.values.kd).toEqual(params.kd.default);
    expect(bad.notices.map((n) => n.kind)).toEqual(['bad', 'bad']);
  });
});
