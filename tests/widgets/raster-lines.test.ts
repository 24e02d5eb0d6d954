import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { setLang } from '../../src/services/i18n';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce, type State } from '../../src/widgets/raster-lines/model';

/**
 * The brute-force line written out independently: per major column (from the end with the smaller major
 * coordinate) the ideal minor coordinate in floating point, rounded to the nearest pixel centre; a tie goes
 * toward that end's minor coordinate, or up.
 */
function bruteLine(x0: number, y0: number, x1: number, y1: number, up: boolean): [number, number][] {
  const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
  let [a0, b0, a1, b1] = steep ? [y0, x0, y1, x1] : [x0, y0, x1, y1];
  if (a0 > a1) [a0, b0, a1, b1] = [a1, b1, a0, b0];
  const out: [number, number][] = [];
  const n = Math.abs(a1 - a0);
  for (let i = 0; i <= n; i++) {
    const a = a0 + i;
    const v = n === 0 ? b0 : b0 + ((b1 - b0) * (a - a0)) / (a1 - a0);
    const lo = Math.floor(v);
    const frac = v - lo;
    let b: number;
    if (Math.abs(frac - 0.5) < 1e-9) b = up ? lo + 1 : b0 <= v ? lo : lo + 1;
    else b = frac < 0.5 ? lo : lo + 1;
    out.push(steep ? [b, a] : [a, b]);
  }
  return out;
}

const start = model.init(defaults(params));

describe('raster-lines reducer', () => {
  it('an end point moves and is clamped into the grid; the same point is no change', () => {
    const s = reduce(start, { type: 'ends', x1: 4, y1: 12 });
    expect([s.x0, s.y0, s.x1, s.y1]).toEqual([-6, -3, 4, 9]);
    expect(reduce(s, { type: 'ends', x1: 4, y1: 9 })).toBe(s);
    expect(reduce(start, { type: 'ends', x0: NaN }).x0).toBe(params.x0.default);
  });

  it('the tie rule switches, and a bad choice falls back to the default', () => {
    const s = reduce(start, { type: 'rounding', rounding: 'halfUp' });
    expect(s.rounding).toBe('halfUp');
    expect(reduce(s, { type: 'rounding', rounding: 'halfUp' })).toBe(s);
    expect(reduce(s, { type: 'rounding', rounding: 'sideways' as 'halfUp' }).rounding).toBe('toStart');
  });

  it('the link round-trips the state', () => {
    const s: State = { x0: 2, y0: -7, x1: -5, y1: 8, rounding: 'halfUp' };
    const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(back).toEqual(s);
  });
});

describe('raster-lines derive', () => {
  it('the default line (−6, −3)→(6, 3): both ways the same 13 pixels, 6 ties; rounded up, 6 differ', () => {
    const v = derive(start);
    expect(v.cmp.bresenham).toHaveLength(13);
    expect(v.cmp.onlyBrute).toEqual([]);
    expect(v.cmp.ties).toBe(6);
    expect(v.differ).toBe(false);
    const up = derive(reduce(start, { type: 'rounding', rounding: 'halfUp' }));
    expect(up.cmp.onlyBrute).toHaveLength(6);
    // Every differing pixel lies in a tie column, and the rows say so.
    expect(up.rows.filter((r) => !r.same).every((r) => r.tie)).toBe(true);
    expect(up.rows.filter((r) => r.tie)).toHaveLength(6);
    // m = 3/6 = 1/2 on the x-major line; the tie column x = −5 has ideal y = −5/2.
    expect(up.tex).toContain('\\frac{{6}}{{12}}');
    expect(up.rows.find((r) => r.major === -5)?.ideal).toBe('−5/2 = −2.5');
  });

  it('the brute-force line is the independent nearest-pixel rounding, for both tie rules', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.boolean(),
        (x0, y0, x1, y1, up) => {
          const v = derive({ x0, y0, x1, y1, rounding: up ? 'halfUp' : 'toStart' });
          expect(v.cmp.brute).toEqual(bruteLine(x0, y0, x1, y1, up));
          // Ties toward the start point: Bresenham sets exactly the brute-force pixels.
          if (!up) expect(v.cmp.onlyBrute).toEqual([]);
          expect(v.rows.every((r) => r.same)).toBe(v.cmp.onlyBrute.length === 0);
        },
      ),
      { seed: 13 },
    );
  });

  it('a steep line takes y as the major axis', () => {
    const v = derive({ x0: 0, y0: -4, x1: 1, y1: 5, rounding: 'toStart' });
    expect([v.major, v.minor]).toEqual(['y', 'x']);
    expect(v.rows).toHaveLength(10);
    expect(v.rows[0]).toMatchObject({ major: -4, brute: 0, bres: 0, same: true });
  });
});

describe('the tie rule as shown (lecture fidelity)', () => {
  it('names the end the tie goes to: y0 from left to right, y1 when the line runs right to left', () => {
    setLang('en');
    const base = model.init(defaults(params));
    const ltr = derive({ ...base, x0: 0, y0: 0, x1: 6, y1: 3, rounding: 'toStart' });
    const rtl = derive({ ...base, x0: 6, y0: 3, x1: 0, y1: 0, rounding: 'toStart' });
    expect(ltr.tex).toContain('\\to y_0');
    expect(rtl.tex).toContain('\\to y_1');
  });
  it('writes the words inside the formula in the page language', () => {
    setLang('de');
    const s = { ...model.init(defaults(params)), x0: 0, y0: 0, x1: 6, y1: 3, rounding: 'toStart' as const };
    expect(derive(s).tex).toContain('\\text{Grenzfall}');
    expect(derive(s).tex).not.toContain('tie');
    setLang('en');
  });
});
