// Depth precision against hand-worked values, the closed form Δd ≈ d² (f − n)/(f n) · Δz, a brute-force
// search for where the stored value changes, and a per-pixel recount of the wall-and-poster scene.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bufferDepth,
  DEPTH_FORMATS,
  depthCode,
  depthFight,
  depthNeighbour,
  depthStep,
  eyeDistance,
  fightCentreGap,
  formatDepthPasses,
  quantizeDepth,
  windowDepth,
  type DepthFormat,
  type FightScene,
} from '../../src/core';

const SEED = { seed: 1515, numRuns: 300 };

/** A depth range with 2 ≤ f/n ≤ 10⁵ and a distance d inside it (log-uniform). */
const rangeAndD = fc
  .record({
    logN: fc.double({ min: -2, max: 1, noNaN: true }),
    logRatio: fc.double({ min: 0.3, max: 5, noNaN: true }),
    t: fc.double({ min: 0, max: 1, noNaN: true }),
  })
  .map(({ logN, logRatio, t }) => {
    const near = 10 ** logN;
    const far = near * 10 ** logRatio;
    return { range: { near, far }, d: near * 10 ** (logRatio * t) };
  })
  .filter(({ range, d }) => d >= range.near && d <= range.far);

/** The float32 spacing above (dir 1) or below (dir −1) a positive normal float q, from its exponent. */
function ulp32(q: number, dir: 1 | -1): number {
  const e = dir > 0 ? Math.floor(Math.log2(q)) : Math.ceil(Math.log2(q)) - 1;
  return 2 ** (e - 23);
}

describe('the perspective depth map', () => {
  it('gives the hand-worked values for n = 1, f = 3', () => {
    const r = { near: 1, far: 3 };
    // z_w = 3/2 · (1 − 1/d)
    expect(windowDepth(1, r)).toBe(0);
    expect(windowDepth(3, r)).toBe(1);
    expect(windowDepth(1.5, r)).toBeCloseTo(0.5, 15);
    expect(windowDepth(2, r)).toBeCloseTo(0.75, 15);
    expect(windowDepth(2, r, true)).toBeCloseTo(0.25, 15);
    expect(windowDepth(1, r, true)).toBe(1);
    expect(windowDepth(3, r, true)).toBe(0);
    expect(eyeDistance(0.75, r)).toBeCloseTo(2, 14);
    expect(eyeDistance(0.25, r, true)).toBeCloseTo(2, 14);
  });

  it('is increasing (standard) and decreasing (reversed), and eyeDistance undoes it', () => {
    fc.assert(
      fc.property(rangeAndD, fc.double({ min: 0, max: 1, noNaN: true }), ({ range, d }, u) => {
        const d2 = d + u * (range.far - d);
        fc.pre(d2 > d * (1 + 1e-9));
        expect(windowDepth(d2, range)).toBeGreaterThan(windowDepth(d, range));
        expect(windowDepth(d2, range, true)).toBeLessThan(windowDepth(d, range, true));
        for (const rev of [false, true]) {
          const back = eyeDistance(windowDepth(d, range, rev), range, rev);
          expect(Math.abs(back - d)).toBeLessThan(1e-9 * range.far);
        }
      }),
      SEED,
    );
  });

  it('refuses a bad range with a RangeError', () => {
    expect(() => windowDepth(1, { near: 0, far: 10 })).toThrow(RangeError);
    expect(() => windowDepth(1, { near: 2, far: 1 })).toThrow(/far must be greater than near/);
    expect(() => bufferDepth(20, { near: 1, far: 10 }, 'unorm24')).toThrow(/\[near, far\]/);
  });
});

describe('quantisation per format', () => {
  it('rounds fixed point to round(z · (2ⁿ − 1)) and float to the nearest float32', () => {
    expect(depthCode(0.5, 'unorm16')).toBe(32768); // 32767.5 rounds up
    expect(quantizeDepth(0.5, 'unorm16')).toBe(32768 / 65535);
    expect(depthCode(1, 'unorm24')).toBe(2 ** 24 - 1);
    expect(quantizeDepth(0.1, 'float32')).toBe(Math.fround(0.1));
    expect(quantizeDepth(1 / 3, 'float32rev')).toBe(Math.fround(1 / 3));
    // The float32 neighbours by hand: below 1 the spacing is 2⁻²⁴, above it 2⁻²³.
    expect(depthNeighbour(1, 'float32', -1)).toBe(1 - 2 ** -24);
    expect(depthNeighbour(1, 'float32', 1)).toBe(1 + 2 ** -23);
    expect(depthNeighbour(0, 'float32rev', 1)).toBe(2 ** -149);
    expect(depthNeighbour(3 / 65535, 'unorm16', 1)).toBe(4 / 65535);
  });

  it('stores a monotone value: nearer never stores a value that loses the depth test', () => {
    fc.assert(
      fc.property(
        rangeAndD,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.constantFrom(...DEPTH_FORMATS),
        ({ range, d }, u, format) => {
          const d2 = d + u * (range.far - d);
          const a = bufferDepth(d, range, format);
          const b = bufferDepth(d2, range, format);
          // The nearer one passes over the farther or ties with it; never the reverse.
          expect(formatDepthPasses(b, a, format)).toBe(false);
        },
      ),
      SEED,
    );
  });
});

describe('the smallest resolvable step', () => {
  it('matches d² (f − n)/(f n) / (2ⁿ − 1) for fixed point (first order)', () => {
    fc.assert(
      fc.property(rangeAndD, fc.constantFrom<DepthFormat>('unorm16', 'unorm24'), ({ range, d }, format) => {
        const { near: n, far: f } = range;
        const m = format === 'unorm16' ? 65535 : 2 ** 24 - 1;
        const approx = ((d * d * (f - n)) / (f * n)) * (1 / m);
        fc.pre(approx < 0.01 * d && d < f * 0.99);
        const step = depthStep(d, range, format);
        expect(Math.abs(step / approx - 1)).toBeLessThan((4 * approx) / d + 1e-9);
      }),
      SEED,
    );
  });

  it('matches d² (f − n)/(f n) · ulp(q) for float32, standard and reversed', () => {
    fc.assert(
      fc.property(rangeAndD, fc.boolean(), ({ range, d }, rev) => {
        const { near: n, far: f } = range;
        const format: DepthFormat = rev ? 'float32rev' : 'float32';
        const q = bufferDepth(d, range, format);
        fc.pre(q > 2 ** -120 && q < 1 && d < f * 0.999);
        const approx = ((d * d * (f - n)) / (f * n)) * ulp32(q, rev ? -1 : 1);
        fc.pre(approx < 0.01 * d);
        const step = depthStep(d, range, format);
        expect(Math.abs(step / approx - 1)).toBeLessThan((4 * approx) / d + 1e-6);
      }),
      SEED,
    );
  });

  it('equals the width of the interval of distances that store the same value (bisection)', () => {
    /** The boundary between the distances that store `q` and the ones beyond, searched from d towards `to`. */
    const edge = (
      range: { near: number; far: number },
      format: DepthFormat,
      d: number,
      to: number,
    ): number => {
      const q = bufferDepth(d, range, format);
      if (bufferDepth(to, range, format) === q) return to;
      let inside = d;
      let outside = to;
      for (let k = 0; k < 200; k++) {
        const mid = (inside + outside) / 2;
        if (mid === inside || mid === outside) break;
        if (bufferDepth(mid, range, format) === q) inside = mid;
        else outside = mid;
      }
      return (inside + outside) / 2;
    };
    fc.assert(
      fc.property(rangeAndD, fc.constantFrom(...DEPTH_FORMATS), ({ range, d }, format) => {
        const q = bufferDepth(d, range, format);
        // Away from the ends, and where the spacing is the same on both sides (not at a power of two).
        fc.pre(q > 2 ** -100 && q < 1 - 1e-6 && Math.log2(q) % 1 !== 0);
        const up = depthNeighbour(q, format, 1) - q;
        const down = q - depthNeighbour(q, format, -1);
        fc.pre(Math.abs(up - down) <= 1e-9 * up);
        const step = depthStep(d, range, format);
        fc.pre(step < 0.01 * d && d + 4 * step < range.far && d - 4 * step > range.near);
        const width = edge(range, format, d, d + 4 * step) - edge(range, format, d, d - 4 * step);
        // Second order in step / d, plus the float64 spacing of d against the step.
        const tol = (8 * step) / d + (16 * Number.EPSILON * d) / step + 1e-9;
        expect(Math.abs(width / step - 1)).toBeLessThan(tol);
      }),
      SEED,
    );
  });

  it('is finer with reversed-Z float than with standard float32 beyond a few times near', () => {
    fc.assert(
      fc.property(rangeAndD, ({ range, d }) => {
        fc.pre(d >= 4 * range.near && range.far >= 8 * range.near);
        expect(depthStep(d, range, 'float32rev')).toBeLessThanOrEqual(depthStep(d, range, 'float32'));
      }),
      SEED,
    );
    // Near the far plane by orders of magnitude.
    const r = { near: 0.1, far: 1000 };
    expect(depthStep(900, r, 'float32') / depthStep(900, r, 'float32rev')).toBeGreaterThan(1000);
  });

  it('shrinks tenfold when near moves out tenfold, and hardly changes when far comes in (fixed point)', () => {
    const d = 20;
    const base = depthStep(d, { near: 0.1, far: 1000 }, 'unorm24');
    expect(base / depthStep(d, { near: 1, far: 1000 }, 'unorm24')).toBeCloseTo(10, 0);
    expect(base / depthStep(d, { near: 0.1, far: 100 }, 'unorm24')).toBeCloseTo(1, 1);
  });
});

describe('z-fighting between a wall and a poster on it', () => {
  const scene = (over: Partial<FightScene> = {}): FightScene => ({
    range: { near: 0.1, far: 1000 },
    format: 'unorm24',
    dist: 20,
    sep: 0.001,
    tilt: 0,
    width: 96,
    height: 60,
    ...over,
  });

  it('fights everywhere when the two coincide, and nowhere when they are far apart', () => {
    const same = depthFight(scene({ sep: 0 }));
    expect(same.overlap).toBeGreaterThan(0);
    expect(same.fights).toBe(same.overlap);
    const apart = depthFight(scene({ sep: 1 }));
    expect(apart.fights).toBe(0);
    expect(apart.wrong).toBe(0);
  });

  it('counts what a per-pixel recount with bufferDepth and the wall’s closed form finds', () => {
    const s = scene({ format: 'unorm16', tilt: 0.01 });
    const img = depthFight(s);
    const alpha = Math.atan(1.5);
    const beta = alpha + s.tilt;
    let overlap = 0;
    let fights = 0;
    let wrong = 0;
    for (let j = 0; j < s.height; j++) {
      for (let i = 0; i < s.width; i++) {
        const x = ((i + 0.5) / s.width - 0.5) * 1.2;
        const y = (0.5 - (j + 0.5) / s.height) * 1.2 * (s.height / s.width);
        // The wall: t = D / (1 − x tan α); the poster: the same for its plane through C + sep·n_wall.
        const tw = s.dist / (1 - x * Math.tan(alpha));
        const c = s.dist * Math.cos(beta) - s.sep * Math.cos(s.tilt);
        const tp = c / (Math.cos(beta) - x * Math.sin(beta));
        const inR = (t: number): boolean => t >= s.range.near && t <= s.range.far;
        if (!(tw > 0 && tp > 0 && inR(tw) && inR(tp))) continue;
        if (Math.abs(y * tw) > 0.3 * s.dist || Math.abs(y * tp) > 0.15 * s.dist) continue;
        overlap++;
        const a = bufferDepth(tw, s.range, s.format);
        const b = bufferDepth(tp, s.range, s.format);
        if (a === b || b < a !== tp < tw) fights++;
        if (b < a !== tp < tw) wrong++;
        expect(img.shown[j * s.width + i]).toBe(b < a ? 2 : 1);
      }
    }
    expect(img.overlap).toBe(overlap);
    expect(img.fights).toBe(fights);
    expect(img.wrong).toBe(wrong);
    expect(fights).toBeGreaterThan(0);
  });

  it('has the gap on the centre line that the two planes’ distances give there', () => {
    // Parallel: sep / cos α with cos α = 1 / √(1 + 1.5²).
    expect(fightCentreGap(0.01, 0)).toBeCloseTo(0.01 * Math.sqrt(1 + 2.25), 12);
    // A one-column image looks along the centre line: the wall at dist, the gap as the closed form says.
    const img = depthFight(scene({ sep: 0.01, tilt: 0.02, width: 1, height: 3 }));
    expect(img.rowDistance[0]).toBeCloseTo(20, 12);
    expect(img.rowGap[0]).toBeCloseTo(fightCentreGap(0.01, 0.02), 12);
  });

  it('fights more with 16 bits and a tiny near, and not at all with reversed-Z float', () => {
    const f24 = depthFight(scene()).fights;
    expect(depthFight(scene({ format: 'unorm16' })).fights).toBeGreaterThan(f24);
    expect(depthFight(scene({ range: { near: 0.001, far: 1000 } })).fights).toBeGreaterThan(f24);
    expect(depthFight(scene({ format: 'float32rev' })).fights).toBe(0);
  });

  it('never shows the farther surface without a tie (the stored order is never inverted)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...DEPTH_FORMATS),
        fc.double({ min: 0, max: 0.05, noNaN: true }),
        fc.double({ min: -0.05, max: 0.05, noNaN: true }),
        fc.double({ min: 0.5, max: 500, noNaN: true }),
        (format, sep, tilt, dist) => {
          const img = depthFight(scene({ format, sep, tilt, dist, width: 32, height: 20 }));
          expect(img.wrong).toBeLessThanOrEqual(img.fights);
          expect(img.fights).toBeLessThanOrEqual(img.overlap);
        },
      ),
      { seed: 15, numRuns: 60 },
    );
  });
});
