// The "Linked pickers" model: every representation follows one colour, greys keep the picker's hue, links round-trip.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  derive,
  EXAMPLES,
  model,
  params,
  reduce,
  stateFrom,
  type State,
} from '../../src/widgets/colour-pickers/model';

const start = (): State => stateFrom({ c: { r: 1, g: 0, b: 0 } });

describe('colour-pickers model', () => {
  it('an 8-bit channel edit updates CMY, both CMYK forms and HSV (worked example #336699)', () => {
    let s = start();
    s = reduce(s, { type: 'channel', channel: 'r', value: 0x33 / 255 });
    s = reduce(s, { type: 'channel', channel: 'g', value: 0x66 / 255 });
    s = reduce(s, { type: 'channel', channel: 'b', value: 0x99 / 255 });
    const d = derive(s);
    expect(d.hex).toBe('#336699');
    // By hand: C = 1 − 0.2 = 0.8, M = 0.6, Y = 0.4; K = 0.4, lecture (0.4, 0.2, 0, 0.4); print (2/3, 1/3, 0, 0.4).
    expect(d.cmy.c).toBeCloseTo(0.8, 12);
    expect(d.cmyk).toMatchObject({
      k: expect.closeTo(0.4, 12) as number,
      y: expect.closeTo(0, 12) as number,
    });
    expect(d.cmyk.c).toBeCloseTo(0.4, 12);
    expect(d.cmykPrint.c).toBeCloseTo(2 / 3, 12);
    expect(d.cmykPrint.m).toBeCloseTo(1 / 3, 12);
    // max = b = 0.6, Δ = 0.4: h = 60·((r − g)/Δ + 4) = 60·(−0.5 + 4) = 210°, s = 2/3, v = 0.6.
    expect(s.hsv.h).toBeCloseTo(210, 9);
    expect(s.hsv.s).toBeCloseTo(2 / 3, 12);
    expect(s.hsv.v).toBeCloseTo(0.6, 12);
  });

  it('the lecture’s examples: red 0°, green 120°, blue 240°, black (x, 0, 0), white (x, 0, 1)', () => {
    let s = reduce(start(), { type: 'example', name: 'green' });
    expect(derive(s).hex).toBe('#00ff00');
    expect(s.hsv.h).toBe(120);
    s = reduce(s, { type: 'example', name: 'black' });
    expect(derive(s).hex).toBe('#000000');
    expect(s.hsv).toEqual({ h: 120, s: 0, v: 0 });
    expect(derive(s).grey && derive(s).black).toBe(true);
    s = reduce(s, { type: 'example', name: 'white' });
    expect(derive(s).hex).toBe('#ffffff');
    expect(reduce(s, { type: 'example', name: 'blue' }).hsv.h).toBe(240);
  });

  it('a grey keeps the picker’s hue, while the core’s own hue for it is 0', () => {
    let s = reduce(start(), { type: 'hsv', h: 200, s: 0.8, v: 0.7 });
    s = reduce(s, { type: 'hsv', s: 0 });
    expect(s.hsv.h).toBe(200);
    expect(derive(s).coreHsv.h).toBe(0);
    s = reduce(s, { type: 'rgb', rgb: { r: 0.3, g: 0.3, b: 0.3 } });
    expect(s.hsv.h).toBe(200);
    expect(reduce(s, { type: 'hsv', s: 1 }).hsv.h).toBe(200);
  });

  it('hue wraps: 360 is 0, −30 is 330, 720 is 0', () => {
    expect(reduce(start(), { type: 'hsv', h: 360 }).hsv.h).toBe(0);
    expect(reduce(start(), { type: 'hsv', h: -30 }).hsv.h).toBe(330);
    expect(reduce(start(), { type: 'hsv', h: 720 }).hsv.h).toBe(0);
  });

  it('a hue edit changes the hue only: saturation and value stay (a drag on the ring)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 3599 }),
        fc.double({ min: 0.05, max: 1, noNaN: true }),
        fc.double({ min: 0.05, max: 1, noNaN: true }),
        fc.integer({ min: 0, max: 3599 }),
        (h10, sat, v, h210) => {
          const h = h10 / 10;
          const h2 = h210 / 10;
          const s = reduce(reduce(start(), { type: 'hsv', h, s: sat, v }), { type: 'hsv', h: h2 });
          expect(s.hsv).toEqual({ h: h2, s: sat, v });
          // The colour really has that saturation and value.
          expect(derive(s).coreHsv.v).toBeCloseTo(v, 12);
          expect(derive(s).coreHsv.s).toBeCloseTo(sat, 9);
        },
      ),
      { seed: 3 },
    );
  });

  it('a CMY edit and a lecture-CMYK edit give the colour the formulas promise', () => {
    const s = reduce(start(), { type: 'cmy', cmy: { c: 0.25, m: 0.5, y: 1 } });
    expect(s.rgb).toEqual({ r: 0.75, g: 0.5, b: 0 });
    const t = reduce(start(), { type: 'cmyk', cmyk: { c: 0.2, m: 0, y: 0.1, k: 0.5 } });
    // CMY = (0.7, 0.5, 0.6) so RGB = (0.3, 0.5, 0.4).
    expect(t.rgb.r).toBeCloseTo(0.3, 12);
    expect(t.rgb.g).toBeCloseTo(0.5, 12);
    expect(t.rgb.b).toBeCloseTo(0.4, 12);
  });

  it('bad numbers never reach a NaN colour', () => {
    const s = reduce(start(), { type: 'channel', channel: 'g', value: NaN });
    expect(Number.isNaN(s.rgb.g)).toBe(false);
    const t = reduce(start(), { type: 'hsv', h: Number.POSITIVE_INFINITY });
    expect(Number.isFinite(t.hsv.h)).toBe(true);
  });

  it('the colour travels in the link as six hex digits; a hostile value falls back to the default', () => {
    const q = encodeParams(params, { c: { r: 0x33 / 255, g: 0x66 / 255, b: 0x99 / 255 } });
    expect(q).toBe('c=336699');
    expect(decodeParams(params, q).values.c).toEqual({ r: 0.2, g: 0.4, b: 0.6 });
    const bad = decodeParams(params, 'c=%3Cscript%3E');
    expect(bad.values.c).toEqual({ r: 1, g: 0, b: 0 });
    expect(bad.notices[0]).toMatchObject({ kind: 'bad', key: 'c' });
  });

  it('the link round-trips through the model: toParams → encode → decode → init gives the same colour', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 0xffffff }), (v) => {
        const hex = v.toString(16).padStart(6, '0');
        const s = model.init(decodeParams(params, `c=${hex}`).values);
        const q = encodeParams(params, model.toParams(s));
        expect(q).toBe(`c=${hex}`);
        expect(derive(model.init(decodeParams(params, q).values)).hex).toBe(`#${hex}`);
      }),
      { seed: 5 },
    );
  });

  it('presenter keys walk the lecture’s examples in order, wrap around, and reset to red', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    let s = start();
    s = reduce(s, p.step(s, 1));
    expect(derive(s).hex).toBe('#000000'); // black first
    s = reduce(s, p.step(s, 1));
    expect(derive(s).hex).toBe('#ffffff');
    s = reduce(s, p.step(s, 1));
    expect(derive(s).hex).toBe('#ff0000');
    s = reduce(s, p.step(s, -1));
    s = reduce(s, p.step(s, -1));
    expect(derive(s).hex).toBe('#000000');
    s = reduce(s, p.step(s, -1)); // wraps to the last example, grey
    expect(s.ex).toBe(EXAMPLES.length - 1);
    expect(derive(s).hex).toBe('#808080');
    const r = reduce(s, p.reset(s));
    expect(r.ex).toBe(-1);
    expect(derive(r).hex).toBe('#ff0000');
  });

  it('derive writes the hand-worked numbers into the formulas and the fields (#336699)', () => {
    const d = derive(reduce(start(), { type: 'rgb', rgb: { r: 0.2, g: 0.4, b: 0.6 } }));
    // C = 1 − 0.2 = 0.8, K = min(0.8, 0.6, 0.4) = 0.4; Δ = 0.6 − 0.2 = 0.4, sector max = b: h = 210°.
    expect(d.texCmy).toContain('1-{0.2}');
    expect(d.texCmy).toContain('{0.8}');
    expect(d.texCmyk).toContain('=\\min({0.8},{0.6},{0.4})={0.4}');
    expect(d.texHsv).toContain('\\frac{{0.2}-{0.4}}{{0.4}}+4');
    expect(d.texHsv).toContain('={210}^\\circ');
    expect(d.cmyFields).toEqual([0.8, 0.6, 0.4]);
    expect(d.hsvFields).toEqual([210, 66.7, 60]);
    expect(d.greyNote).toBe('');
    expect(d.swatchText).toContain('RGB (51, 102, 153)');
  });

  it('K = 1 (black): the print form says 0/0 and gives (0, 0, 0, 1); greys get a note', () => {
    const d = derive(reduce(start(), { type: 'example', name: 'black' }));
    expect(d.texPrint).toContain('\\tfrac{0}{0}');
    expect(d.printCells[3]).toMatch(/^1\b/);
    expect(d.greyNote).not.toBe('');
    expect(d.say).not.toBe('');
  });
});

describe('HSV → RGB with the numbers (#18.14)', () => {
  it('works h = 200°, S = 0.5, V = 0.8 through the sector by hand: h_i = 3, (R, G, B) = (p, q, V)', () => {
    const s = reduce(start(), { type: 'hsv', h: 200, s: 0.5, v: 0.8 });
    // texNum writes each number in braces; the test reads them without.
    const tex = derive(s).texHsvRgb.replace(/\{(-?[\d.]+)\}/g, '$1');
    // f = 200/60 − 3 = 1/3; p = 0.8·0.5 = 0.4; q = 0.8·(1 − 0.5/3) = 0.667; t = 0.8·(1 − 0.5·2/3) = 0.533.
    expect(tex).toContain('=3,');
    expect(tex).toContain('f=h/60^\\circ-h_i=0.333');
    expect(tex).toContain('p=V(1-S)=0.4');
    expect(tex).toContain('q=V(1-Sf)=0.667');
    expect(tex).toContain('t=V(1-S(1-f))=0.533');
    expect(tex).toContain('(R,G,B)=(p,q,V)=(0.4,\\,0.667,\\,0.8)');
  });
});
