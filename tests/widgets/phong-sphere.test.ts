// The "three terms on a sphere" model: light moves and orbits stay in range; the predicted highlight is the half vector.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { setLang } from '../../src/services/i18n';
import { msg } from '../../src/widgets/phong-sphere/messages';
import { phongTerms } from '../../src/core';
import {
  derive,
  EXTENT,
  highlightNormal,
  materialOf,
  model,
  params,
  reduce,
  SIZE,
} from '../../src/widgets/phong-sphere/model';

const base = defaults(params);

describe('phong-sphere model', () => {
  it('moving the light clamps to the view and rounds to 0.01', () => {
    const p = reduce(base, { type: 'moveLight', x: 9, y: -0.123456 });
    expect(p.lx).toBe(EXTENT);
    expect(p.ly).toBe(-0.12);
    expect(reduce(base, { type: 'moveLight', x: NaN, y: 0 }).lx).toBe(0);
  });

  it('orbiting by 90° turns (x, y) into (−y, x); four quarter turns come back', () => {
    const p = reduce({ ...base, lx: 1, ly: 0.5 }, { type: 'orbit', deg: 90 });
    expect(p.lx).toBeCloseTo(-0.5, 12);
    expect(p.ly).toBeCloseTo(1, 12);
    let q = { ...base, lx: 0.8, ly: 0.3 };
    for (let k = 0; k < 4; k++) q = reduce(q, { type: 'orbit', deg: 90 });
    expect(q.lx).toBeCloseTo(0.8, 12);
    expect(q.ly).toBeCloseTo(0.3, 12);
  });

  it('at the predicted highlight normal h the mirror direction r equals v = (0, 0, 1)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.05, max: 2, noNaN: true }),
        (x, y, z) => {
          const h = highlightNormal(x, y, z);
          expect(h).toBeDefined();
          if (h === undefined) return;
          const t = phongTerms({
            ...materialOf(base),
            normal: h,
            toLight: [x, y, z],
            toViewer: [0, 0, 1],
            ambient: { r: 0, g: 0, b: 0 },
            light: { r: 1, g: 1, b: 1 },
          });
          expect(t.rDotV).toBeCloseTo(1, 9);
        },
      ),
      { seed: 5 },
    );
    expect(highlightNormal(0, 0, -1)).toBeUndefined();
  });

  it('a bad colour in the link falls back to the default, and materialOf takes the state’s colours', () => {
    const bad = decodeParams(params, 'kd=zz');
    expect(bad.values.kd).toEqual(params.kd.default);
    expect(bad.notices.map((n) => n.kind)).toEqual(['bad']);
    expect(materialOf(base).kd).toEqual(params.kd.default);
  });
});

describe('phong-sphere runtime model', () => {
  it('set actions are coerced into the table; the presenter orbits the light by 30° and resets', () => {
    const p = reduce(base, { type: 'set', p: { ns: 999, lx: 5, ia: -2 } });
    expect([p.ns, p.lx, p.ia]).toEqual([256, EXTENT, 0]);
    const pr = model.presenter;
    if (pr === undefined) throw new Error('no presenter');
    const q = reduce({ ...base, lx: 1, ly: 0 }, pr.step(base, 1));
    expect(q.lx).toBeCloseTo(Math.cos(Math.PI / 6), 2);
    expect(q.ly).toBeCloseTo(0.5, 2);
    expect(reduce(q, pr.reset(q))).toEqual(defaults(params));
  });

  it('the link round-trips every parameter', () => {
    const s = reduce(base, { type: 'set', p: { kind: 'directional', lx: -0.4, lz: -1.5, ns: 9 } });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('a directional light along v: the brightest pixel and the predicted n = h are the centre', () => {
    setLang('en');
    // A dim specular-only material, so that the peak is one pixel, not a saturated plateau.
    const black = { r: 0, g: 0, b: 0 };
    const grey = { r: 0.5, g: 0.5, b: 0.5 };
    const v = derive({ ...base, kind: 'directional', lx: 0, ly: 0, lz: 1, ka: black, kd: black, ks: grey });
    expect(v.bright).not.toBeNull();
    const [bx, by] = v.bright ?? [0, 0];
    // Within a pixel of the centre (the four centre pixels are equally bright).
    expect(Math.abs(bx - SIZE / 2)).toBeLessThanOrEqual(1);
    expect(Math.abs(by - SIZE / 2)).toBeLessThanOrEqual(1);
    expect(v.predictedText).toBe('h = (0, 0, 1)');
    // The cross: M(cx − 7) cy … around the centre.
    const [mx, my] = (/^M([-\d.]+) ([-\d.]+)L/.exec(v.predicted ?? '') ?? []).slice(1).map(Number);
    expect(Math.abs((mx ?? 0) + 7 - SIZE / 2)).toBeLessThanOrEqual(1);
    expect(Math.abs((my ?? 0) - SIZE / 2)).toBeLessThanOrEqual(1);
    const pt = derive(base);
    expect(pt.predicted).toBeNull();
    expect(pt.say).toContain('point light at (0.9, 0.8, 2)');
  });

  it('the ambient sphere is k_a · I_a in every pixel: doubling I_a doubles it (the sum would not)', () => {
    const red = (ia: number): number => {
      const v = derive({ ...base, ka: { r: 0.8, g: 0.8, b: 0.8 }, ia });
      const px = v.frames[0]?.get(SIZE / 2, SIZE / 2) ?? -1;
      return px & 0xff;
    };
    expect(red(0.25)).toBe(Math.round(0.8 * 0.25 * 255));
    expect(red(0.5)).toBe(Math.round(0.8 * 0.5 * 255));
    expect(red(0)).toBe(0);
  });

  it("the ambient watch-out's reason tells the product from the sum (issue 18.6), in both languages", () => {
    for (const text of [msg.de.watchAmbient, msg.en.watchAmbient]) {
      // The counter-example is right: 0.8 + 0.5 = 1.3 > 1, 0.8 · 0.5 = 0.4.
      expect(text).toContain('0.8');
      expect(text).toContain('1.3');
      expect(text).toContain('0.4');
      expect(text).toContain('I_{ambient} = 0');
    }
    expect(msg.en.watchAmbient).toContain('half as bright');
    expect(msg.en.watchAmbient).not.toContain('(the ambient sphere is one flat colour)');
  });
});
