// The colour chapter's drawing helpers: the scratch HSV formula equals the core's, and the wheel's geometry inverts.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { hsvToRgb } from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import {
  drawWheel,
  hsvInto,
  hueAtPoint,
  huePoint,
  svAtPoint,
  svPoint,
  wheelLayout,
  wheelPart,
} from '../../src/render/colourpics';

describe('hsvInto', () => {
  it('gives exactly the core hsvToRgb on a dense lattice (h every 0.5° from −360° to 720°, s and v in eighths)', () => {
    const out = new Float64Array(3);
    // One expect at the end: thousands of expect calls would dominate the run time.
    const bad: string[] = [];
    for (let h = -360; h <= 720; h += 0.5) {
      for (let si = 0; si <= 32; si += 4) {
        for (let vi = 0; vi <= 32; vi += 4) {
          const ref = hsvToRgb({ h, s: si / 32, v: vi / 32 });
          hsvInto(out, h, si / 32, vi / 32);
          if (out[0] !== ref.r || out[1] !== ref.g || out[2] !== ref.b) bad.push(`${h},${si},${vi}`);
        }
      }
    }
    expect(bad).toEqual([]);
  });

  it('equals the core for random hues, saturations and values', () => {
    const out = new Float64Array(3);
    fc.assert(
      fc.property(
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (h, s, v) => {
          const ref = hsvToRgb({ h, s, v });
          hsvInto(out, h, s, v);
          expect([out[0], out[1], out[2]]).toEqual([ref.r, ref.g, ref.b]);
        },
      ),
      { seed: 7 },
    );
  });
});

describe('wheel geometry', () => {
  const l = wheelLayout(320);
  it('a hue maps to a ring point whose hue is the same, and that point is on the ring', () => {
    for (let h = 0; h < 360; h += 7.5) {
      const [x, y] = huePoint(l, h);
      expect(hueAtPoint(l, x, y)).toBeCloseTo(h, 9);
      expect(wheelPart(l, x, y)).toBe('ring');
    }
  });
  it('the lecture’s hues sit where a clock reader expects: red right, green upper left, blue lower left', () => {
    const [rx, ry] = huePoint(l, 0);
    expect(rx).toBeGreaterThan(l.cx);
    expect(ry).toBeCloseTo(l.cy, 9);
    const [gx, gy] = huePoint(l, 120);
    expect(gx < l.cx && gy < l.cy).toBe(true);
    const [bx, by] = huePoint(l, 240);
    expect(bx < l.cx && by > l.cy).toBe(true);
  });
  it('S-V square points round-trip and clamp outside the square', () => {
    const [x, y] = svPoint(l, 0.25, 0.75);
    expect(svAtPoint(l, x, y)).toEqual([0.25, 0.75]);
    expect(wheelPart(l, x, y)).toBe('square');
    expect(svAtPoint(l, -100, 1000)).toEqual([0, 0]);
  });
  it('the drawn ring pixel at hue 120° is pure green and the square corner at (s, v) = (1, 1) is the hue', () => {
    const fb = new Framebuffer(320, 320);
    drawWheel(fb, l, 240, 0);
    const [gx, gy] = huePoint(l, 120);
    const [r, g, b] = unpackRGBA(fb.get(Math.floor(gx), Math.floor(gy)));
    expect(g).toBe(255);
    expect(r).toBeLessThan(12);
    expect(b).toBeLessThan(12);
    const [sx, sy] = svPoint(l, 1, 1);
    const [cr, cg, cb] = unpackRGBA(fb.get(Math.floor(sx) - 1, Math.floor(sy)));
    expect(cb).toBeGreaterThanOrEqual(250);
    expect(Math.max(cr, cg)).toBeLessThanOrEqual(5);
  });
});

describe('cssPixel', () => {
  it('reads #rgb (what the minified build leaves) and #rrggbb custom properties', async () => {
    const { cssPixel } = await import('../../src/render/colourpics');
    const { packRGBA } = await import('../../src/render/framebuffer');
    const g = globalThis as unknown as { getComputedStyle?: unknown; document?: unknown };
    const saved = [g.getComputedStyle, g.document];
    const values: Record<string, string> = {
      '--a': ' #000',
      '--b': '#12ab3c',
      '--c': 'rgb(1, 2, 3)',
      '--d': 'bogus',
    };
    g.document = { documentElement: {} };
    g.getComputedStyle = () => ({ getPropertyValue: (n: string) => values[n] ?? '' });
    try {
      expect(cssPixel('--a', 7)).toBe(packRGBA(0, 0, 0));
      expect(cssPixel('--b', 7)).toBe(packRGBA(0x12, 0xab, 0x3c));
      expect(cssPixel('--c', 7)).toBe(packRGBA(1, 2, 3));
      expect(cssPixel('--d', 7)).toBe(7);
    } finally {
      [g.getComputedStyle, g.document] = saved;
    }
  });
});
