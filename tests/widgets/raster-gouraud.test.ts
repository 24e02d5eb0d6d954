import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  COLOURS,
  COLOUR_NAMES,
  derive,
  model,
  params,
  reduce,
  type State,
} from '../../src/widgets/raster-gouraud/model';

/** Twice the signed area of (a, b, p): the barycentric weights' numerators. */
const area2 = (ax: number, ay: number, bx: number, by: number, px: number, py: number): number =>
  (bx - ax) * (py - ay) - (by - ay) * (px - ax);

/**
 * The independent reference: inside a triangle, interpolating linearly down the edges and then across the
 * span is an affine function of the pixel centre, so it equals the barycentric blend of the corner colours.
 */
function barycentric(s: State, x: number, y: number): number[] {
  const A = area2(s.ax, s.ay, s.bx, s.by, s.cx, s.cy);
  const wa = area2(s.bx, s.by, s.cx, s.cy, x, y) / A;
  const wb = area2(s.cx, s.cy, s.ax, s.ay, x, y) / A;
  const wc = 1 - wa - wb;
  const [ca, cb, cc] = [COLOURS[s.ca], COLOURS[s.cb], COLOURS[s.cc]];
  return [0, 1, 2].map((k) => wa * (ca[k] ?? 0) + wb * (cb[k] ?? 0) + wc * (cc[k] ?? 0));
}

const start = model.init(defaults(params));

describe('raster-gouraud reducer', () => {
  it('a dragged corner moves, clamped into the grid; the current pixel stays where it still exists', () => {
    const at = reduce(start, { type: 'seek', to: 30 });
    expect(at.s).toBe(30);
    const moved = reduce(at, { type: 'vertex', v: 'c', x: 6 });
    expect([moved.cx, moved.cy, moved.s]).toEqual([6, 10, 30]);
    expect(reduce(moved, { type: 'vertex', v: 'c', x: 6, y: 10 })).toBe(moved);
    const far = reduce(at, { type: 'vertex', v: 'b', x: 99, y: -5 });
    expect([far.bx, far.by]).toEqual([15, 0]);
    // A tiny triangle has fewer pixels: the cursor is clamped to its last one.
    const tiny = reduce(at, { type: 'vertex', v: 'b', x: 3, y: 1 });
    const n = derive(tiny).count;
    expect(tiny.s).toBe(n - 1);
  });

  it('typed coordinates and colours; a bad colour falls back to the default', () => {
    const s = reduce(start, { type: 'coord', key: 'ay', value: 2 });
    expect(s.ay).toBe(2);
    const c = reduce(s, { type: 'colour', key: 'cb', colour: 'white' });
    expect(c.cb).toBe('white');
    expect(reduce(c, { type: 'colour', key: 'cb', colour: 'puce' as 'white' }).cb).toBe('green');
  });

  it('the stepper and the presenter keys seek pixels, clamped to the triangle', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    let s = start;
    for (let i = 0; i < 4; i++) s = reduce(s, p.step(s, 1));
    expect(s.s).toBe(4);
    expect(reduce(s, p.reset(s)).s).toBe(0);
    expect(reduce(start, p.step(start, -1))).toBe(start);
    expect(reduce(start, { type: 'seek', to: 9999 }).s).toBe(derive(start).count - 1);
  });

  it('the link round-trips the state; a link pixel beyond the triangle is clamped by init', () => {
    const s: State = { ...start, ax: 2, cy: 9, ca: 'yellow', s: 12 };
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    expect(model.init({ ...defaults(params), s: 999 }).s).toBe(derive(start).count - 1);
  });
});

describe('raster-gouraud derive', () => {
  it('every pixel of the default triangle has the barycentric blend of red, green and blue', () => {
    const v = derive(start);
    expect(v.count).toBeGreaterThan(30);
    for (const q of v.pixels) {
      const want = barycentric(start, q.x, q.y);
      q.rgb.forEach((c, k) => expect(c).toBeCloseTo(want[k] ?? NaN, 9));
    }
    // Corner A (1, 1) is red; its pixel, if set, is pure red.
    const a = v.pixels.find((q) => q.x === 1 && q.y === 1);
    if (a !== undefined) expect(v.bytes[a.index]).toEqual([255, 0, 0]);
  });

  it('the barycentric blend holds for any triangle and colours (property)', () => {
    const coord = (max: number) => fc.integer({ min: 0, max });
    const colour = fc.constantFrom(...COLOUR_NAMES);
    fc.assert(
      fc.property(
        fc.tuple(coord(15), coord(11), coord(15), coord(11), coord(15), coord(11)),
        fc.tuple(colour, colour, colour),
        ([ax, ay, bx, by, cx, cy], [ca, cb, cc]) => {
          const s: State = { ax, ay, bx, by, cx, cy, ca, cb, cc, s: 0 };
          let v;
          try {
            v = derive(s);
          } catch (e) {
            // Only a flat triangle or one without a pixel centre is refused.
            expect(e).toBeInstanceOf(RangeError);
            return;
          }
          for (const q of v.pixels) {
            const want = barycentric(s, q.x, q.y);
            q.rgb.forEach((c, k) => expect(c).toBeCloseTo(want[k] ?? NaN, 9));
          }
        },
      ),
      { seed: 5, numRuns: 200 },
    );
  });

  it('a flat triangle is a RangeError the widget shows, not a picture', () => {
    expect(() => derive({ ...start, ax: 0, ay: 0, bx: 5, by: 5, cx: 10, cy: 10 })).toThrow(RangeError);
  });

  it('the current pixel: its colour, its edge ends and the span formula', () => {
    const v = derive(reduce(start, { type: 'seek', to: 30 }));
    const cur = v.pixels[30];
    if (cur === undefined) throw new Error('no pixel 30');
    expect(v.cur).toBe(cur);
    expect(v.current).toContain(`(${cur.x}, ${cur.y})`);
    expect(cur.left.x).toBeLessThanOrEqual(cur.x + 0.5);
    expect(cur.right.x).toBeGreaterThanOrEqual(cur.x - 0.5);
    expect(v.texSpan).toContain('c = (1 - u)');
  });
});
