// Colour model tests: lecture examples, an independent HSV formula, dense round trips, CMYK both ways, interpolation, hex.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  cmykNormalisedToCmy,
  cmykToCmy,
  cmyToCmyk,
  cmyToCmykNormalised,
  cmyToRgb,
  hsvToRgb,
  lerpColor,
  parseHex,
  rgbToCmy,
  rgbToHsv,
  rgbToHsvSteps,
  toHex,
  type ColorSpace,
  type HSV,
  type RGB,
} from '../../src/core';

const SEED = { seed: 42 };
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const rgbArb = fc.record({ r: unit, g: unit, b: unit });

function expectRgb(actual: RGB, expected: RGB, digits = 12): void {
  expect(actual.r).toBeCloseTo(expected.r, digits);
  expect(actual.g).toBeCloseTo(expected.g, digits);
  expect(actual.b).toBeCloseTo(expected.b, digits);
}

function closeRgb(a: RGB, b: RGB, eps = 1e-9): boolean {
  return Math.abs(a.r - b.r) <= eps && Math.abs(a.g - b.g) <= eps && Math.abs(a.b - b.b) <= eps;
}

/** An independent HSV -> RGB: the chroma / second-largest-component form (C = v s, X = C (1 - |h' mod 2 - 1|)). */
function referenceHsvToRgb({ h, s, v }: HSV): RGB {
  const hh = (((h % 360) + 360) % 360) / 60;
  const C = v * s;
  const X = C * (1 - Math.abs((hh % 2) - 1));
  const m = v - C;
  const [r, g, b] =
    hh < 1
      ? [C, X, 0]
      : hh < 2
        ? [X, C, 0]
        : hh < 3
          ? [0, C, X]
          : hh < 4
            ? [0, X, C]
            : hh < 5
              ? [X, 0, C]
              : [C, 0, X];
  return { r: r + m, g: g + m, b: b + m };
}

describe('RGB -> HSV', () => {
  it("gives the lecture's examples: black, white, red 0°, green 120°, blue 240°", () => {
    expect(rgbToHsv({ r: 0, g: 0, b: 0 })).toEqual({ h: 0, s: 0, v: 0 });
    expect(rgbToHsv({ r: 1, g: 1, b: 1 })).toEqual({ h: 0, s: 0, v: 1 });
    expect(rgbToHsv({ r: 1, g: 0, b: 0 })).toEqual({ h: 0, s: 1, v: 1 });
    expect(rgbToHsv({ r: 0, g: 1, b: 0 })).toEqual({ h: 120, s: 1, v: 1 });
    expect(rgbToHsv({ r: 0, g: 0, b: 1 })).toEqual({ h: 240, s: 1, v: 1 });
  });

  it('puts the secondaries at 60°, 180°, 300° and a dark orange at 30°', () => {
    expect(rgbToHsv({ r: 1, g: 1, b: 0 })).toEqual({ h: 60, s: 1, v: 1 });
    expect(rgbToHsv({ r: 0, g: 1, b: 1 })).toEqual({ h: 180, s: 1, v: 1 });
    expect(rgbToHsv({ r: 1, g: 0, b: 1 })).toEqual({ h: 300, s: 1, v: 1 });
    // max 0.5, min 0, Δ 0.5: h = 60 * (0.25 - 0) / 0.5 = 30, s = 0.5/0.5 = 1, v = 0.5
    expect(rgbToHsv({ r: 0.5, g: 0.25, b: 0 })).toEqual({ h: 30, s: 1, v: 0.5 });
  });

  it('gives greys h = 0 and s = 0 at every level', () => {
    for (const g of [0, 0.2, 0.5, 0.99, 1]) expect(rgbToHsv({ r: g, g, b: g })).toEqual({ h: 0, s: 0, v: g });
  });

  it('shows the steps: max, min, Δ, the sector formula and the raw hue before wrapping', () => {
    const st = rgbToHsvSteps({ r: 1, g: 0, b: 0.5 });
    expect(st).toMatchObject({ max: 1, min: 0, delta: 1, sector: 'max=r', hRaw: -30, h: 330, s: 1, v: 1 });
    expect(rgbToHsvSteps({ r: 0.2, g: 0.6, b: 0.4 })).toMatchObject({ sector: 'max=g', max: 0.6, min: 0.2 });
    expect(rgbToHsvSteps({ r: 0.2, g: 0.4, b: 0.6 }).sector).toBe('max=b');
    expect(rgbToHsvSteps({ r: 0.3, g: 0.3, b: 0.3 }).sector).toBe('grey');
  });

  it('gives the same h, s, v as its step trace', () => {
    fc.assert(
      fc.property(rgbArb, (c) => {
        const st = rgbToHsvSteps(c);
        expect(rgbToHsv(c)).toEqual({ h: st.h, s: st.s, v: st.v });
      }),
      SEED,
    );
  });

  it('keeps h in [0, 360) and s, v in [0, 1]', () => {
    fc.assert(
      fc.property(rgbArb, (c) => {
        const { h, s, v } = rgbToHsv(c);
        return h >= 0 && h < 360 && s >= 0 && s <= 1 && v >= 0 && v <= 1;
      }),
      { seed: 42, numRuns: 2000 },
    );
  });

  it('clamps finite components outside [0, 1] and rejects non-finite ones with a RangeError', () => {
    expect(rgbToHsv({ r: 1.5, g: -0.2, b: 0 })).toEqual(rgbToHsv({ r: 1, g: 0, b: 0 }));
    expect(() => rgbToHsv({ r: Number.NaN, g: 0, b: 0 })).toThrow(RangeError);
    expect(() => rgbToHsv({ r: 0, g: Infinity, b: 0 })).toThrow(/g must be a finite number/);
  });
});

describe('HSV -> RGB', () => {
  it('agrees with the independent chroma formula', () => {
    fc.assert(
      fc.property(fc.double({ min: -1000, max: 1000, noNaN: true }), unit, unit, (h, s, v) => {
        expect(closeRgb(hsvToRgb({ h, s, v }), referenceHsvToRgb({ h, s, v }), 1e-9)).toBe(true);
      }),
      { seed: 42, numRuns: 2000 },
    );
  });

  it('takes hue modulo 360: -120 is 240, and 360, 720 and -360 are 0', () => {
    const at = (h: number): RGB => hsvToRgb({ h, s: 0.8, v: 0.6 });
    expectRgb(at(-120), at(240));
    expectRgb(at(360), at(0));
    expectRgb(at(720), at(0));
    expectRgb(at(-360), at(0));
    expectRgb(at(-1e-20), at(0));
    expectRgb(at(725), at(5));
  });

  it('gives grey for s = 0 whatever the hue, and black for v = 0', () => {
    expect(hsvToRgb({ h: 123, s: 0, v: 0.4 })).toEqual({ r: 0.4, g: 0.4, b: 0.4 });
    expect(hsvToRgb({ h: 200, s: 1, v: 0 })).toEqual({ r: 0, g: 0, b: 0 });
  });

  it('rejects a non-finite hue', () => {
    expect(() => hsvToRgb({ h: Number.NaN, s: 1, v: 1 })).toThrow(RangeError);
  });
});

describe('HSV round trips', () => {
  it('returns every colour of a dense 8-bit lattice (every 15th level per channel, 18³ colours)', () => {
    let count = 0;
    for (let r = 0; r <= 255; r += 15) {
      for (let g = 0; g <= 255; g += 15) {
        for (let b = 0; b <= 255; b += 15) {
          const c = { r: r / 255, g: g / 255, b: b / 255 };
          const back = hsvToRgb(rgbToHsv(c));
          if (!closeRgb(back, c, 1e-12)) throw new Error(`round trip failed at ${r},${g},${b}`);
          count++;
        }
      }
    }
    expect(count).toBe(18 ** 3);
  });

  it('returns random RGB colours', () => {
    fc.assert(
      fc.property(rgbArb, (c) => closeRgb(hsvToRgb(rgbToHsv(c)), c, 1e-12)),
      { seed: 42, numRuns: 3000 },
    );
  });

  it('returns random HSV colours with s, v > 0 (hue compared on the circle)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 359.999, noNaN: true }),
        fc.double({ min: 0.01, max: 1, noNaN: true }),
        fc.double({ min: 0.01, max: 1, noNaN: true }),
        (h, s, v) => {
          const back = rgbToHsv(hsvToRgb({ h, s, v }));
          const dh = Math.abs(back.h - h);
          return Math.min(dh, 360 - dh) < 1e-7 && Math.abs(back.s - s) < 1e-9 && Math.abs(back.v - v) < 1e-12;
        },
      ),
      { seed: 42, numRuns: 3000 },
    );
  });
});

describe('CMY and CMYK', () => {
  it('is 1 - RGB, both ways', () => {
    expect(rgbToCmy({ r: 1, g: 0.25, b: 0 })).toEqual({ c: 0, m: 0.75, y: 1 });
    expect(cmyToRgb({ c: 0, m: 0.75, y: 1 })).toEqual({ r: 1, g: 0.25, b: 0 });
    fc.assert(
      fc.property(rgbArb, (c) => closeRgb(cmyToRgb(rgbToCmy(c)), c, 1e-15)),
      SEED,
    );
  });

  it("takes k = min(c, m, y) and subtracts it in the lecture's form", () => {
    const k = cmyToCmyk({ c: 0.2, m: 0.5, y: 0.7 });
    expect(k.k).toBe(0.2);
    expect(k.c).toBe(0);
    expect(k.m).toBeCloseTo(0.3, 15);
    expect(k.y).toBeCloseTo(0.5, 15);
    expect(cmyToCmyk({ c: 1, m: 1, y: 1 })).toEqual({ c: 0, m: 0, y: 0, k: 1 });
    expect(cmyToCmyk({ c: 0, m: 0, y: 0 })).toEqual({ c: 0, m: 0, y: 0, k: 0 });
  });

  it('adds k back: CMYK -> CMY inverts the lecture form', () => {
    expect(cmykToCmy({ c: 0, m: 0.3, y: 0.5, k: 0.2 })).toEqual({ c: 0.2, m: 0.5, y: 0.7 });
    fc.assert(
      fc.property(unit, unit, unit, (c, m, y) => {
        const back = cmykToCmy(cmyToCmyk({ c, m, y }));
        return Math.abs(back.c - c) < 1e-15 && Math.abs(back.m - m) < 1e-15 && Math.abs(back.y - y) < 1e-15;
      }),
      SEED,
    );
  });

  it("normalises in the print form, C' = (C - K)/(1 - K), with pure black (0, 0, 0, 1)", () => {
    const k = cmyToCmykNormalised({ c: 0.6, m: 0.8, y: 1 });
    expect(k.k).toBe(0.6);
    expect(k.c).toBe(0);
    expect(k.m).toBeCloseTo(0.5, 14);
    expect(k.y).toBeCloseTo(1, 14);
    expect(cmyToCmykNormalised({ c: 1, m: 1, y: 1 })).toEqual({ c: 0, m: 0, y: 0, k: 1 });
    expect(cmykNormalisedToCmy({ c: 0, m: 0.5, y: 1, k: 0.6 }).m).toBeCloseTo(0.8, 14);
  });

  it('round-trips the print form, and its values stay in [0, 1]', () => {
    fc.assert(
      fc.property(unit, unit, unit, (c, m, y) => {
        const n = cmyToCmykNormalised({ c, m, y });
        const inRange = [n.c, n.m, n.y, n.k].every((x) => x >= 0 && x <= 1 + 1e-15);
        const back = cmykNormalisedToCmy(n);
        return (
          inRange &&
          Math.abs(back.c - c) < 1e-12 &&
          Math.abs(back.m - m) < 1e-12 &&
          Math.abs(back.y - y) < 1e-12
        );
      }),
      SEED,
    );
  });

  it('rejects a NaN ink with a RangeError naming it', () => {
    expect(() => cmyToCmyk({ c: 0, m: Number.NaN, y: 0 })).toThrow(/m must be a finite number/);
    expect(() => cmykToCmy({ c: 0, m: 0, y: 0, k: -Infinity })).toThrow(RangeError);
  });
});

describe('lerpColor', () => {
  const red = { r: 1, g: 0, b: 0 };
  const green = { r: 0, g: 1, b: 0 };
  const blue = { r: 0, g: 0, b: 1 };

  it('gives a at t = 0 and b at t = 1 in every space', () => {
    fc.assert(
      fc.property(rgbArb, rgbArb, fc.constantFrom<ColorSpace[]>('rgb', 'hsv', 'cmy'), (a, b, sp) => {
        return closeRgb(lerpColor(a, b, 0, sp), a, 1e-12) && closeRgb(lerpColor(a, b, 1, sp), b, 1e-12);
      }),
      SEED,
    );
  });

  it('mixes red and green to (0.5, 0.5, 0) in RGB but to yellow in HSV', () => {
    expectRgb(lerpColor(red, green, 0.5, 'rgb'), { r: 0.5, g: 0.5, b: 0 });
    expectRgb(lerpColor(red, green, 0.5, 'hsv'), { r: 1, g: 1, b: 0 });
  });

  it('goes the shorter way round the hue circle: red -> blue passes magenta, not green', () => {
    expectRgb(lerpColor(red, blue, 0.5, 'hsv'), { r: 1, g: 0, b: 1 });
    // 350° -> 10°: the short arc crosses 0°, so the midpoint is pure red.
    const a = hsvToRgb({ h: 350, s: 1, v: 1 });
    const b = hsvToRgb({ h: 10, s: 1, v: 1 });
    expect(rgbToHsv(lerpColor(a, b, 0.5, 'hsv')).h).toBeCloseTo(0, 9);
    expect(rgbToHsv(lerpColor(a, b, 0.25, 'hsv')).h).toBeCloseTo(355, 9);
  });

  it('never moves the hue more than 180° in total', () => {
    fc.assert(
      fc.property(rgbArb, rgbArb, (a, b) => {
        const ha = rgbToHsv(a);
        const hb = rgbToHsv(b);
        fc.pre(ha.s > 0.05 && hb.s > 0.05 && ha.v > 0.05 && hb.v > 0.05);
        const mid = rgbToHsv(lerpColor(a, b, 0.5, 'hsv')).h;
        const circ = (x: number, y: number): number => Math.min(Math.abs(x - y), 360 - Math.abs(x - y));
        // The midpoint lies on the short arc: half-way in angle from both ends.
        return (
          Math.abs(circ(mid, ha.h) - circ(ha.h, hb.h) / 2) < 1e-6 &&
          Math.abs(circ(mid, hb.h) - circ(ha.h, hb.h) / 2) < 1e-6
        );
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it("lets a grey end take the other end's hue, so grey -> blue stays blue", () => {
    const grey = { r: 0.5, g: 0.5, b: 0.5 };
    for (const t of [0.1, 0.5, 0.9]) {
      expect(rgbToHsv(lerpColor(grey, blue, t, 'hsv')).h).toBeCloseTo(240, 9);
      expect(rgbToHsv(lerpColor(blue, grey, t, 'hsv')).h).toBeCloseTo(240, 9);
    }
    // Black (h 0, s 0, v 0) -> red (0, 1, 1): half-way is h 0, s 0.5, v 0.5, i.e. (0.5, 0.25, 0.25), not RGB's (0.5, 0, 0).
    expectRgb(lerpColor({ r: 0, g: 0, b: 0 }, red, 0.5, 'hsv'), { r: 0.5, g: 0.25, b: 0.25 });
  });

  it('gives the same colours in CMY as in RGB, since CMY is an affine image of RGB', () => {
    fc.assert(
      fc.property(rgbArb, rgbArb, unit, (a, b, t) =>
        closeRgb(lerpColor(a, b, t, 'cmy'), lerpColor(a, b, t, 'rgb'), 1e-12),
      ),
      SEED,
    );
  });

  it('clamps t to [0, 1] and rejects NaN t and an unknown space', () => {
    expectRgb(lerpColor(red, blue, 2, 'rgb'), blue);
    expectRgb(lerpColor(red, blue, -1, 'hsv'), red);
    expect(() => lerpColor(red, blue, Number.NaN, 'rgb')).toThrow(RangeError);
    expect(() => lerpColor(red, blue, 0.5, 'lab' as 'rgb')).toThrow(/space must be/);
  });
});

describe('hex strings', () => {
  it('parses #rrggbb and #rgb in any case, with or without #', () => {
    expect(parseHex('#ff8000')).toEqual({ r: 1, g: 128 / 255, b: 0 });
    expect(parseHex('FF8000')).toEqual({ r: 1, g: 128 / 255, b: 0 });
    expect(parseHex('#F80')).toEqual(parseHex('#ff8800'));
    expect(parseHex('#000')).toEqual({ r: 0, g: 0, b: 0 });
  });

  it('rejects anything else with a RangeError', () => {
    for (const bad of ['', '#', '#ff80', '#gg0000', 'red', '#ff80001', 'ff 800']) {
      expect(() => parseHex(bad)).toThrow(RangeError);
    }
  });

  it('formats lower-case #rrggbb, rounding to 8 bits and clamping', () => {
    expect(toHex({ r: 1, g: 0.5, b: 0 })).toBe('#ff8000');
    expect(toHex({ r: 2, g: -1, b: 1 / 255 })).toBe('#ff0001');
    expect(() => toHex({ r: Number.NaN, g: 0, b: 0 })).toThrow(RangeError);
  });

  it('round-trips every 8-bit level in each channel', () => {
    for (let v = 0; v < 256; v++) {
      const h = v.toString(16).padStart(2, '0');
      for (const s of [`#${h}0000`, `#00${h}00`, `#0000${h}`]) expect(toHex(parseHex(s))).toBe(s);
    }
  });
});
