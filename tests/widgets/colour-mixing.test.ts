// The mixing model: the textbook overlap colours, partial strengths, and regions found where the discs overlap.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaults } from '../../src/services/params';
import {
  discLayout,
  MASKS,
  maskAt,
  params,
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
