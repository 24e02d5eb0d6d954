// The mixing model: the textbook overlap colours, partial strengths, and regions found where the discs overlap.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  discLayout,
  MASKS,
  maskAt,
  model,
  params,
  probe,
  reduce,
  derive,
  SIZE,
  regionPoints,
  regions,
} from '../../src/widgets/colour-mixing/model';

const p0 = defaults(params);

describe('colour-mixing model', () => {
  it('full lights: R + G = yellow, R + B = magenta, G + B = cyan, all three = white', () => {
    const hex = Object.fromEntries(regions(p0, 'additive').map((r) => [r.mask, r.hex]));
    expect(hex).toEqual({
      1: '#ff0000',
      2: '#00ff00',
      4: '#0000ff',
      3: '#ffff00',
      5: '#ff00ff',
      6: '#00ffff',
      7: '#ffffff',
    });
  });

  it('full inks: C + M = blue, C + Y = green, M + Y = red, all three = black', () => {
    const hex = Object.fromEntries(regions(p0, 'subtractive').map((r) => [r.mask, r.hex]));
    expect(hex).toEqual({
      1: '#00ffff',
      2: '#ff00ff',
      4: '#ffff00',
      3: '#0000ff',
      5: '#00ff00',
      6: '#ff0000',
      7: '#000000',
    });
  });

  it('partial strengths: light adds per channel, ink subtracts per channel from white', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.constantFrom(...MASKS),
        (a, b, mask) => {
          const p = { ...p0, lr: a, lg: b, lb: a, ic: a, im: b, iy: a };
          const add = regions(p, 'additive').find((r) => r.mask === mask)?.rgb;
          const sub = regions(p, 'subtractive').find((r) => r.mask === mask)?.rgb;
          expect(add).toEqual({ r: mask & 1 ? a : 0, g: mask & 2 ? b : 0, b: mask & 4 ? a : 0 });
          // Complementary: the ink region equals white minus the light region of the same masks and strengths.
          expect(sub?.r).toBeCloseTo(1 - (add?.r ?? 0), 12);
          expect(sub?.g).toBeCloseTo(1 - (add?.g ?? 0), 12);
          expect(sub?.b).toBeCloseTo(1 - (add?.b ?? 0), 12);
        },
      ),
      { seed: 13 },
    );
  });

  it('at the default spread all seven regions exist and each region point lies in its region', () => {
    const pts = regionPoints(300, p0.spread);
    expect([...pts.keys()].sort()).toEqual([1, 2, 3, 4, 5, 6, 7]);
    const l = discLayout(300, p0.spread);
    for (const [m, [x, y]] of pts) expect(maskAt(l, x, y)).toBe(m);
    expect(maskAt(l, 150, 150 + l.r * 0.08)).toBe(7);
  });

  it('discs pulled far apart leave no triple overlap', () => {
    expect(regionPoints(300, 1.2).has(7)).toBe(false);
  });
});

describe('colour-mixing reducer and derive', () => {
  const s0 = model.init(p0);

  it('a field sets its value; out-of-range and NaN values are clamped; no change gives the same state', () => {
    expect(reduce(s0, { type: 'set', patch: { ic: 0.25 } })).toEqual({ ...s0, ic: 0.25 });
    expect(reduce(s0, { type: 'set', patch: { ic: 7, spread: -1 } })).toMatchObject({ ic: 1, spread: 0.2 });
    expect(reduce(s0, { type: 'set', patch: { lr: Number.NaN } }).lr).toBe(params.lr.default);
    expect(reduce(s0, { type: 'set', patch: { ic: 1 } })).toBe(s0);
  });

  it('the presets put every light and ink at one strength', () => {
    const h = reduce(s0, { type: 'strength', value: 0.5 });
    expect([h.lr, h.lg, h.lb, h.ic, h.im, h.iy]).toEqual([0.5, 0.5, 0.5, 0.5, 0.5, 0.5]);
    expect(h.spread).toBe(s0.spread);
  });

  it('a drag sets the spread to the pointer’s distance from the centre in disc radii', () => {
    // The radius is 0.27·300 = 81 px; a pointer 40.5 px right of the centre is half a radius out.
    const s = reduce(s0, { type: 'drag', x: SIZE / 2 + 40.5, y: SIZE / 2 });
    expect(s.spread).toBe(0.5);
    // Beyond the range: clamped to 1.2.
    expect(reduce(s0, { type: 'drag', x: SIZE, y: SIZE }).spread).toBe(1.2);
  });

  it('presenter steps move the discs by tenths and reset to the default spread', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    const a = reduce(s0, p.step(s0, 1));
    expect(a.spread).toBe(0.72);
    const b = reduce(a, p.step(a, -1));
    expect(b.spread).toBe(0.62);
    expect(reduce(reduce(a, p.step(a, 1)), p.reset(a)).spread).toBe(0.62);
  });

  it('the link round-trips through the model', () => {
    const s = reduce(s0, { type: 'set', patch: { lg: 0.3, iy: 0.75, spread: 0.9 } });
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    // A hostile value falls back to the default with a notice.
    const bad = decodeParams(params, 'ic=%3Cb%3E');
    expect(model.init(bad.values).ic).toBe(1);
    expect(bad.notices.length).toBeGreaterThan(0);
  });

  it('derive: half-strength inks give mid grey for the triple overlap; the ground is black light and white paper', () => {
    const v = derive(reduce(s0, { type: 'set', patch: { ic: 0.5, im: 0.5, iy: 0.5 } }));
    expect(v.subtractive.rows.find((r) => r.mask === 7)?.rgb8).toEqual([128, 128, 128]);
    expect(v.subtractive.colours[0]).toEqual({ r: 1, g: 1, b: 1 });
    expect(v.additive.colours[0]).toEqual({ r: 0, g: 0, b: 0 });
    expect(v.additive.rows.find((r) => r.mask === 7)?.hex).toBe('#ffffff');
    // One label per region at the default spread, each at a point inside its region.
    expect(v.additive.labels.map((l) => l.mask).sort()).toEqual([1, 2, 3, 4, 5, 6, 7]);
    for (const l of v.subtractive.labels) expect(maskAt(v.layout, l.x, l.y)).toBe(l.mask);
    expect(v.texSub).toContain('(1,1,1)-(0.5,');
  });

  it('the probe names the region under the pointer and its colour', () => {
    const l = discLayout(SIZE, s0.spread);
    const inRed = probe(s0, 'additive', l.cx[0] ?? 0, (l.cy[0] ?? 0) - l.r * 0.9);
    expect(inRed).toContain('(255, 0, 0)');
    expect(probe(s0, 'subtractive', 1, 1)).toContain('#ffffff');
  });
});
