// The "Phong at one point" model: hand-computed cases (normal incidence, 60°, mirror, behind), viewer independence of diffuse, angle wrapping, colour links.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { setLang } from '../../src/services/i18n';
import { msg } from '../../src/widgets/phong-point/messages';
import { msg as sphereMsg } from '../../src/widgets/phong-sphere/messages';
import {
  DIAGRAM,
  derive,
  model,
  params,
  plotX,
  reduce,
  terms,
  wrapDeg,
  type Params,
} from '../../src/widgets/phong-point/model';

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

describe('phong-point runtime model', () => {
  it('set actions are coerced into the table: n_s 999 → 256, I_a −1 → 0, a fractional angle rounds', () => {
    const p = reduce(base, { type: 'set', p: { ns: 999, ia: -1, light: 12.4 } });
    expect([p.ns, p.ia, p.light]).toEqual([256, 0, 12]);
    expect(reduce(base, { type: 'set', p: { il: NaN } }).il).toBe(params.il.default);
  });

  it('presenter → turns the viewer by 10° (wrapping at 180°), Home resets everything', () => {
    const pr = model.presenter;
    if (pr === undefined) throw new Error('no presenter');
    const s = reduce(base, pr.step(base, 1));
    expect(s.viewer).toBe(base.viewer + 10);
    const edge = { ...base, viewer: 175 };
    expect(reduce(edge, pr.step(edge, 1)).viewer).toBe(-175);
    expect(reduce(s, pr.reset(s))).toEqual(defaults(params));
  });

  it('the link round-trips every parameter', () => {
    const s = reduce(base, { type: 'set', p: { light: -33, viewer: 71, ns: 7, ia: 0.35 } });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('derive places the handles on the circle: light straight up at (0.5, (OY − R)/H); a light from behind says so', () => {
    setLang('en');
    const v = derive({ ...base, light: 0, viewer: 90 });
    expect(v.lightAt[0]).toBeCloseTo(0.5, 12);
    expect(v.lightAt[1]).toBeCloseTo((DIAGRAM.OY - DIAGRAM.R) / DIAGRAM.H, 12);
    expect(v.viewerAt[0]).toBeCloseTo((DIAGRAM.OX + DIAGRAM.R) / DIAGRAM.W, 12);
    expect(v.viewerAt[1]).toBeCloseTo(DIAGRAM.OY / DIAGRAM.H, 12);
    const b = derive({ ...base, light: 120 });
    expect(b.behind).toBe(true);
    expect(b.texSpecular).toContain('L_s = 0');
    expect(b.say).toContain('behind the surface');
    expect(b.swatches[3].r).toBeCloseTo(0.5, 12);
  });

  it('the plotted specular curve peaks at the mirror angle (viewer = −light), the diffuse one is flat', () => {
    const v = derive({ ...base, light: 30 });
    const pts = v.plotSpecular.split(' ').map((q) => q.split(',').map(Number) as [number, number]);
    // SVG y grows downwards: the peak is the smallest y.
    const peak = pts.reduce((a, b) => (b[1] < a[1] ? b : a));
    expect(peak[0]).toBeCloseTo(plotX(-30), 0);
    expect(new Set(v.plotDiffuse.split(' ').map((q) => q.split(',')[1])).size).toBe(1);
  });
});

describe('Phong labels: no raw _ or ^ (issue 21.6)', () => {
  // Subscripts are marked _{…} (shown as <sub>); a bare "n_s", "I_in" or "…)^n_s" would show the raw mark.
  const raw = /[A-Za-z0-9)][_^](?!\{)/;
  it('neither Phong widget has a bare _ or ^ in its catalogue, in either language', () => {
    for (const cat of [msg, sphereMsg]) {
      for (const [key, text] of [...Object.entries(cat.de), ...Object.entries(cat.en)]) {
        expect(text, key).not.toMatch(raw);
      }
    }
    setLang('en');
    expect(msg.t('ns')).toBe('Shininess n_{s}');
  });
});
