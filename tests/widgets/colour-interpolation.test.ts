// The interpolation model: strips are the core's lerp column by column, CMY equals RGB, the HSV arc explains lerpColor.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { hsvToRgb, lerpColor, parseHex, rgbToHsv, toHex, type RGB } from '../../src/core';
import {
  derive,
  gradients,
  hueArc,
  model,
  params,
  probe,
  reduce,
  STRIP_W,
  stripColours,
} from '../../src/widgets/colour-interpolation/model';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const rgbArb = fc.record({ r: unit, g: unit, b: unit });

describe('colour-interpolation model', () => {
  it('red → blue at t = 0.5: RGB (and CMY) is dark purple (0.5, 0, 0.5), HSV is full magenta (300°)', () => {
    const rows = probe(defaults(params));
    expect(rows.map((r) => r.hex)).toEqual(['#800080', '#800080', '#ff00ff']);
    expect(rows[2]?.hsv.h).toBeCloseTo(300, 9);
    expect(rows[0]?.rgb).toEqual({ r: 0.5, g: 0, b: 0.5 });
  });

  it('blue → yellow: RGB passes through grey, HSV keeps full saturation', () => {
    const p = reduce(defaults(params), { type: 'preset', id: 'blueYellow' }, parseHex);
    const rows = probe(p);
    expect(rows[0]?.hex).toBe('#808080');
    expect(rows[2]?.hsv.s).toBeCloseTo(1, 12);
  });

  it('strip column x holds lerpColor at t = x / (W − 1); the middle column of 401 is t = 0.5 exactly', () => {
    const a = { r: 0.9, g: 0.2, b: 0.1 };
    const b = { r: 0.1, g: 0.3, b: 0.8 };
    for (const space of ['rgb', 'cmy', 'hsv'] as const) {
      const buf = stripColours(new Float64Array(3 * 401), a, b, space, 401);
      const mid = lerpColor(a, b, 0.5, space);
      expect([buf[600], buf[601], buf[602]]).toEqual([mid.r, mid.g, mid.b]);
      const first = lerpColor(a, b, 0, space);
      expect(buf[0]).toBe(first.r);
    }
  });

  it('CMY interpolation equals RGB interpolation (CMY is an affine image of RGB)', () => {
    fc.assert(
      fc.property(rgbArb, rgbArb, unit, (a, b, t) => {
        const x = lerpColor(a, b, t, 'rgb');
        const y = lerpColor(a, b, t, 'cmy');
        expect(y.r).toBeCloseTo(x.r, 12);
        expect(y.g).toBeCloseTo(x.g, 12);
        expect(y.b).toBeCloseTo(x.b, 12);
      }),
      { seed: 5 },
    );
  });

  it('the arc the widget prints reproduces the core’s HSV colours and is never longer than 180°', () => {
    fc.assert(
      fc.property(rgbArb, rgbArb, unit, (a: RGB, b: RGB, t) => {
        const arc = hueArc(a, b);
        expect(Math.abs(arc.dh)).toBeLessThanOrEqual(180);
        const ha = rgbToHsv(a);
        const hb = rgbToHsv(b);
        const mine = hsvToRgb({
          h: arc.h0 + t * arc.dh,
          s: ha.s + (hb.s - ha.s) * t,
          v: ha.v + (hb.v - ha.v) * t,
        });
        const core = lerpColor(a, b, t, 'hsv');
        expect(mine.r).toBeCloseTo(core.r, 9);
        expect(mine.g).toBeCloseTo(core.g, 9);
        expect(mine.b).toBeCloseTo(core.b, 9);
      }),
      { seed: 9 },
    );
  });

  it('a grey end takes the other end’s hue: white → red stays red-hued all the way', () => {
    const p = reduce(defaults(params), { type: 'preset', id: 'whiteRed' }, parseHex);
    expect(hueArc(p.a, p.b)).toMatchObject({ h0: 0, dh: 0, greyA: true });
    expect(probe(p)[2]?.hex).toBe(toHex({ r: 1, g: 0.5, b: 0.5 }));
  });

  it('swap exchanges the ends; t is clamped and a NaN t is ignored', () => {
    const p = defaults(params);
    const s = reduce(p, { type: 'swap' }, parseHex);
    expect([toHex(s.a), toHex(s.b)]).toEqual(['#0000ff', '#ff0000']);
    expect(reduce(p, { type: 't', t: 7 }, parseHex).t).toBe(1);
    expect(reduce(p, { type: 't', t: NaN }, parseHex).t).toBe(0.5);
  });

  it('the same state comes back when nothing changes', () => {
    const p = defaults(params);
    expect(reduce(p, { type: 't', t: 0.5 })).toBe(p);
    expect(reduce(p, { type: 'preset', id: 'redBlue' })).toBe(p);
  });

  it('presenter keys walk t in twentieths (from a typed t, from its nearest twentieth); Home is t = 0', () => {
    const pr = model.presenter;
    if (pr === undefined) throw new Error('no presenter');
    const p = defaults(params);
    const a = reduce(p, pr.step(p, 1));
    expect(a.t).toBe(0.55);
    expect(reduce(a, pr.step(a, -1)).t).toBe(0.5);
    const typed = reduce(p, { type: 't', t: 0.33 });
    expect(reduce(typed, pr.step(typed, 1)).t).toBe(0.4);
    const end = reduce(p, { type: 't', t: 1 });
    expect(reduce(end, pr.step(end, 1))).toBe(end);
    expect(reduce(a, pr.reset(a)).t).toBe(0);
  });

  it('the link round-trips through the model', () => {
    const s = reduce(reduce(defaults(params), { type: 'preset', id: 'magentaGreen' }), {
      type: 't',
      t: 0.25,
    });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('derive: the strips are the core’s lerp, the stepper frame follows t, the formula has the numbers', () => {
    const p = reduce(defaults(params), { type: 't', t: 0.25 });
    const v = derive(p);
    // Column 100 of 401 is t = 0.25: red → blue in RGB is (0.75, 0, 0.25).
    const rgb = v.gradients.strips[0];
    expect([rgb?.[300], rgb?.[301], rgb?.[302]]).toEqual([0.75, 0, 0.25]);
    expect(v.notch).toBe(100);
    expect(v.frame).toBe(5);
    expect(derive({ ...p, t: 0.33 }).frame).toBeNull();
    expect(v.texRgb).toContain('{0.75}');
    // Red (0°) → blue (240°): the shorter arc is −120°, so h(0.25) = 0 − 30 ≡ 330°.
    expect(v.texHsv).toContain('({-120}');
    expect(v.texHsv).toContain('\\equiv{330}');
    expect(v.rows[2]?.hsv.h).toBeCloseTo(330, 9);
    // The gradients are reused while only t changes, and the paths sample every (W − 1)/64-th column.
    expect(derive({ ...p, t: 0.9 }).gradients).toBe(v.gradients);
    const g = gradients(p.a, p.b);
    expect(g.pathRgb[3 * 32]).toBe(rgb?.[3 * ((STRIP_W - 1) / 2)]);
  });

  it('a grey end or ends half a turn apart are explained under the formula', () => {
    const white = derive(reduce(defaults(params), { type: 'preset', id: 'whiteRed' }));
    expect(white.arcNote).not.toBe('');
    const half = derive(reduce(defaults(params), { type: 'preset', id: 'blueYellow' }));
    expect(half.arcNote).not.toBe('');
    expect(derive(defaults(params)).arcNote).toBe('');
  });
});
