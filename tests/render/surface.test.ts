import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  backingSize,
  canvasScale,
  keyMove,
  PLANE_KEYS,
  snap,
  SPACE_KEYS,
  WindowMap,
  wheelZoomFactor,
  zoomKeyFactor,
} from '../../src/render/surface';

const SEED = { seed: 1307, verbose: true } as const;

describe('handle key steps', () => {
  it('arrow keys move a 2D handle by one step, y up', () => {
    expect(keyMove([2, 3], 'ArrowRight', false, 1, 5)).toEqual([3, 3]);
    expect(keyMove([2, 3], 'ArrowLeft', false, 1, 5)).toEqual([1, 3]);
    expect(keyMove([2, 3], 'ArrowUp', false, 1, 5)).toEqual([2, 4]);
    expect(keyMove([2, 3], 'ArrowDown', false, 1, 5)).toEqual([2, 2]);
  });

  it('Shift moves by the big step', () => {
    expect(keyMove([0, 0], 'ArrowRight', true, 0.1, 10)).toEqual([1, 0]);
    expect(keyMove([0, 0], 'ArrowDown', true, 2, 5)).toEqual([0, -10]);
  });

  it('keys that do not move handles give null, and the position is not changed', () => {
    const p = [1, 2];
    expect(keyMove(p, 'Enter', false, 1, 5)).toBeNull();
    expect(keyMove(p, 'PageUp', false, 1, 5, PLANE_KEYS)).toBeNull();
    expect(keyMove(p, 'toString', false, 1, 5)).toBeNull();
    keyMove(p, 'ArrowUp', false, 1, 5);
    expect(p).toEqual([1, 2]);
  });

  it('in space, up goes away from the viewer (−z) and Page Up raises y', () => {
    expect(keyMove([0, 0, 0], 'ArrowUp', false, 0.5, 10, SPACE_KEYS)).toEqual([0, 0, -0.5]);
    expect(keyMove([0, 0, 0], 'ArrowDown', false, 0.5, 10, SPACE_KEYS)).toEqual([0, 0, 0.5]);
    expect(keyMove([0, 0, 0], 'PageUp', true, 0.5, 10, SPACE_KEYS)).toEqual([0, 5, 0]);
    expect(keyMove([0, 0, 0], 'PageDown', false, 0.5, 10, SPACE_KEYS)).toEqual([0, -0.5, 0]);
  });

  it('a step there and back returns to the start (after snapping)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -50, max: 50 }),
        fc.integer({ min: -50, max: 50 }),
        fc.constantFrom(0.1, 0.25, 0.5, 1),
        fc.boolean(),
        (i, j, step, shift) => {
          const p = [i * step, j * step];
          const a = keyMove(p, 'ArrowRight', shift, step, 5) ?? [];
          const b = keyMove(a, 'ArrowLeft', shift, step, 5) ?? [];
          expect(b.map((v) => snap(v, step))).toEqual(p.map((v) => snap(v, step)));
        },
      ),
      SEED,
    );
  });

  it('snap lands on multiples of the step without a float tail', () => {
    expect(snap(0.1 + 0.2, 0.1)).toBe(0.3);
    expect(snap(2.49, 0.5)).toBe(2.5);
    expect(snap(-1.26, 0.25)).toBe(-1.25);
    expect(snap(7.4, 1)).toBe(7);
  });
});

describe('canvas sizing', () => {
  it('takes the screen ratio, capped at four', () => {
    expect(canvasScale(1, 480)).toBe(1);
    expect(canvasScale(2, 480)).toBe(2);
    expect(canvasScale(6, 480)).toBe(4);
  });

  it('a software-rendered figure caps the scale and the backing width', () => {
    // 800 CSS px at ratio 3 would be 2400 device px: the 1600 budget gives 2.
    expect(canvasScale(3, 800, { maxScale: 2, maxWidth: 1600 })).toBe(2);
    expect(canvasScale(3, 1000, { maxScale: 2, maxWidth: 1600 })).toBe(1.6);
    expect(canvasScale(1, 10000, { maxWidth: 1600 })).toBe(0.25);
  });

  it('a missing or broken ratio counts as 1', () => {
    expect(canvasScale(NaN, 480)).toBe(1);
    expect(canvasScale(0, 480)).toBe(1);
    expect(canvasScale(-2, 480)).toBe(1);
  });

  it('the backing store is the CSS size times the scale, rounded, at least 1 × 1', () => {
    expect(backingSize(301, 200, 1.5)).toEqual([452, 300]);
    expect(backingSize(0, 0, 2)).toEqual([1, 1]);
    fc.assert(
      fc.property(
        fc.integer({ min: 4, max: 3000 }),
        fc.integer({ min: 4, max: 3000 }),
        fc.double({ min: 0.25, max: 4, noNaN: true }),
        (w, hh, s) => {
          const [bw, bh] = backingSize(w, hh, s);
          expect(Math.abs(bw - w * s)).toBeLessThanOrEqual(0.5);
          expect(Math.abs(bh - hh * s)).toBeLessThanOrEqual(0.5);
        },
      ),
      SEED,
    );
  });
});

describe('zoom', () => {
  it('+ magnifies and − shrinks by the same factor; other keys do nothing', () => {
    const up = zoomKeyFactor('+') ?? 0;
    const down = zoomKeyFactor('-') ?? 0;
    expect(up).toBeGreaterThan(1);
    expect(up * down).toBeCloseTo(1, 12);
    expect(zoomKeyFactor('=')).toBe(up);
    expect(zoomKeyFactor('a')).toBeNull();
  });

  it('wheel up magnifies, wheel down shrinks, and the two cancel', () => {
    expect(wheelZoomFactor(-100)).toBeGreaterThan(1);
    expect(wheelZoomFactor(100)).toBeLessThan(1);
    expect(wheelZoomFactor(100) * wheelZoomFactor(-100)).toBeCloseTo(1, 12);
    expect(wheelZoomFactor(NaN)).toBe(1);
  });
});

describe('WindowMap', () => {
  it('maps the window onto the canvas y up, centred where the aspects differ', () => {
    const m = new WindowMap(-2, 2, -1, 1);
    m.fit(400, 300); // scale 100 (width-bound), the window is 200 high: 50 px above and below
    expect(m.scale).toBe(100);
    expect([m.toX(-2), m.toY(1)]).toEqual([0, 50]);
    expect([m.toX(2), m.toY(-1)]).toEqual([400, 250]);
    expect([m.toX(0), m.toY(0)]).toEqual([200, 150]);
    expect(m.heightFor(400)).toBe(200);
  });

  it('from and to are inverse', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -10, max: 10, noNaN: true }),
        fc.double({ min: -10, max: 10, noNaN: true }),
        fc.integer({ min: 100, max: 1200 }),
        fc.integer({ min: 100, max: 1200 }),
        (x, y, w, hh) => {
          const m = new WindowMap(-3, 5, -2, 4);
          m.fit(w, hh);
          expect(m.fromX(m.toX(x))).toBeCloseTo(x, 9);
          expect(m.fromY(m.toY(y))).toBeCloseTo(y, 9);
        },
      ),
      SEED,
    );
  });
});
