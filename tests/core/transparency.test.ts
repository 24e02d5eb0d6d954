// Occlusion with transparency per pixel: each strategy against hand-worked values and against independent
// references (a selection of the farthest fragment written out per channel, a nearest-fragment search).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  blendOver,
  compositeExact,
  compositeOpaqueThenBlend,
  compositePainter,
  compositePeeled,
  compositeWeighted,
  nearestOpaque,
  rmsError,
  wboitWeight,
  type Fragment,
  type RGB,
} from '../../src/core';

const SEED = { seed: 23 };
const WHITE: RGB = { r: 1, g: 1, b: 1 };
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const colour = fc.record({ r: unit, g: unit, b: unit });
const alpha = fc.oneof(fc.constant(1), fc.double({ min: 0, max: 0.99, noNaN: true }));
/** Fragments of distinct depths (one per object, object k at depth depths[k]). */
const fragments = fc
  .uniqueArray(fc.double({ min: 0.001, max: 0.999, noNaN: true }), { minLength: 0, maxLength: 7 })
  .chain((depths) =>
    fc
      .tuple(
        fc.array(colour, { minLength: depths.length, maxLength: depths.length }),
        fc.array(alpha, { minLength: depths.length, maxLength: depths.length }),
      )
      .map(([cs, as]): Fragment[] =>
        depths.map((depth, k) => ({ depth, color: cs[k] as RGB, alpha: as[k] as number, object: k })),
      ),
  );

const close = (a: RGB, b: RGB, eps = 1e-9): void => {
  expect(Math.abs(a.r - b.r)).toBeLessThan(eps);
  expect(Math.abs(a.g - b.g)).toBeLessThan(eps);
  expect(Math.abs(a.b - b.b)).toBeLessThan(eps);
};

/** Independent reference: take the farthest remaining fragment, mix it in by hand, repeat. */
function farthestFirst(bg: RGB, list: readonly Fragment[]): RGB {
  const left = [...list];
  let [r, g, b] = [bg.r, bg.g, bg.b];
  while (left.length > 0) {
    let k = 0;
    for (let i = 1; i < left.length; i++)
      if ((left[i] as Fragment).depth > (left[k] as Fragment).depth) k = i;
    const f = left.splice(k, 1)[0] as Fragment;
    r = r * (1 - f.alpha) + f.color.r * f.alpha;
    g = g * (1 - f.alpha) + f.color.g * f.alpha;
    b = b * (1 - f.alpha) + f.color.b * f.alpha;
  }
  return { r, g, b };
}

const RED: Fragment = { depth: 0.3, color: { r: 1, g: 0, b: 0 }, alpha: 0.5, object: 0 };
const BLUE: Fragment = { depth: 0.6, color: { r: 0, g: 0, b: 1 }, alpha: 0.5, object: 1 };
const GREY: Fragment = { depth: 0.8, color: { r: 0.2, g: 0.2, b: 0.2 }, alpha: 1, object: 2 };

describe('compositeExact', () => {
  it('hand-worked: blue behind red over white, in either submission order', () => {
    // Blue over white: (0.5, 0.5, 1); red over that: (0.75, 0.25, 0.5).
    close(compositeExact(WHITE, [RED, BLUE]), { r: 0.75, g: 0.25, b: 0.5 });
    close(compositeExact(WHITE, [BLUE, RED]), { r: 0.75, g: 0.25, b: 0.5 });
  });
  it('equals the farthest-first selection written out per channel', () => {
    fc.assert(
      fc.property(colour, fragments, (bg, list) => close(compositeExact(bg, list), farthestFirst(bg, list))),
      SEED,
    );
  });
  it('with opaque fragments only it is the z-buffer: the colour of the nearest fragment', () => {
    fc.assert(
      fc.property(colour, fragments, (bg, list) => {
        const opaque = list.map((f) => ({ ...f, alpha: 1 }));
        let best: Fragment | null = null;
        for (const f of opaque) if (best === null || f.depth < best.depth) best = f;
        close(compositeExact(bg, opaque), best === null ? bg : best.color);
        close(nearestOpaque(bg, opaque).color, best === null ? bg : best.color);
      }),
      SEED,
    );
  });
});

describe('the three strategies of the lecture', () => {
  it('painter in depth order equals the exact answer; in the wrong order the opaque one hides all', () => {
    close(compositePainter(WHITE, [RED, BLUE, GREY], [2, 1, 0]), compositeExact(WHITE, [RED, BLUE, GREY]));
    close(compositePainter(WHITE, [RED, BLUE, GREY], [0, 1, 2]), GREY.color);
  });
  it('sorted back to front it equals the exact answer for objects that do not interpenetrate', () => {
    fc.assert(
      fc.property(colour, fragments, (bg, list) => {
        // One fragment per object and distinct depths: the per-pixel depth order is the objects' order.
        const order = [...list].sort((a, b) => b.depth - a.depth).map((f) => f.object);
        close(compositeOpaqueThenBlend(bg, list, order), compositeExact(bg, list));
      }),
      SEED,
    );
  });
  it('unsorted ("fast but bad"): the near red drawn first ends up behind the blue', () => {
    // Red over white (1, 0.5, 0.5), then blue over that: (0.5, 0.25, 0.75), not (0.75, 0.25, 0.5).
    close(compositeOpaqueThenBlend(WHITE, [RED, BLUE], [0, 1]), { r: 0.5, g: 0.25, b: 0.75 });
    close(compositeOpaqueThenBlend(WHITE, [RED, BLUE], [1, 0]), { r: 0.75, g: 0.25, b: 0.5 });
  });
  it('transparent fragments behind the nearest opaque one fail the depth test', () => {
    const behind: Fragment = { ...RED, depth: 0.9 };
    close(compositeOpaqueThenBlend(WHITE, [GREY, behind], [1, 0]), GREY.color);
  });
});

describe('depth peeling', () => {
  it('with as many layers as fragments it equals the exact answer', () => {
    fc.assert(
      fc.property(colour, fragments, (bg, list) =>
        close(compositePeeled(bg, list, list.length), compositeExact(bg, list)),
      ),
      SEED,
    );
  });
  it('one layer keeps only the nearest transparent fragment', () => {
    close(compositePeeled(WHITE, [BLUE, RED, GREY], 1), blendOver(GREY.color, RED.color, 0.5));
    close(compositePeeled(WHITE, [BLUE, RED, GREY], 0), GREY.color);
  });
});

describe('weighted blended OIT', () => {
  it('the weight: α · max(0.01, 3000 (1 − d)³)', () => {
    expect(wboitWeight(0, 0.5)).toBeCloseTo(1500, 9);
    expect(wboitWeight(0.5, 1)).toBeCloseTo(375, 9);
    expect(wboitWeight(1, 0.4)).toBeCloseTo(0.004, 12);
  });
  it('with one transparent layer it equals "over", for any positive weight', () => {
    fc.assert(
      fc.property(colour, colour, unit, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (bg, c, a, w) => {
        const list: Fragment[] = [GREY, { depth: 0.4, color: c, alpha: a, object: 0 }];
        const want = blendOver(GREY.color, c, a);
        close(compositeWeighted(bg, list), want, 1e-7);
        close(
          compositeWeighted(bg, list, () => w),
          want,
          1e-7,
        );
      }),
      SEED,
    );
  });
  it('does not depend on the submission order', () => {
    fc.assert(
      fc.property(colour, fragments, (bg, list) =>
        close(compositeWeighted(bg, list), compositeWeighted(bg, [...list].reverse()), 1e-9),
      ),
      SEED,
    );
  });
  it('two layers: the weighted mean of the colours times the total coverage (hand-worked, equal weights)', () => {
    // Σαcw/Σαw = ((1,0,0) + (0,0,1)) / 2, coverage 1 − 0.25 = 0.75, white · 0.25 behind.
    close(
      compositeWeighted(WHITE, [RED, BLUE], () => 1),
      { r: 0.625, g: 0.25, b: 0.625 },
    );
  });
});

describe('rmsError', () => {
  it('hand-worked', () => {
    expect(rmsError([0, 0, 0, 0], [1, 1, 1, 1])).toBe(1);
    expect(rmsError([3, 0], [0, 4])).toBeCloseTo(Math.sqrt(12.5), 12);
    expect(rmsError([], [])).toBe(0);
    expect(() => rmsError([1], [])).toThrow(RangeError);
  });
});
