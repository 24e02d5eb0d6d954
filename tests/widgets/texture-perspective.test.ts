// The perspective widget's model: the lecture's worked example row by row, and the geometric meaning of
// perspective-correct interpolation (a point of the 3D triangle gets the (u, v) of its 3D weights).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, fracText, model, params, reduce } from '../../src/widgets/texture-perspective/model';

const start = model.init(defaults(params));

describe('texture-perspective model', () => {
  it("the lecture's example: A′ = (0, 0, 1), B′ = (0, ½, ½), C′ = (½, 0, ½), sum (⅙, ⅙, ⁴⁄₆), (¼, ¼)", () => {
    const v = derive(reduce(start, { type: 'seek', to: 4 }));
    expect(v.frame).toBe(4);
    const h = v.verts.map((q) => q.h.map((x) => fracText(x)));
    expect(h).toEqual([
      ['0', '0', '1'],
      ['0', '1/2', '1/2'],
      ['1/2', '0', '1/2'],
    ]);
    expect(v.bary.map((x) => fracText(x))).toEqual(['1/3', '1/3', '1/3']);
    // 4/6 is 2/3 reduced.
    expect(v.sum.map((x) => fracText(x))).toEqual(['1/6', '1/6', '2/3']);
    expect(v.result.map((x) => fracText(x))).toEqual(['1/4', '1/4']);
    // Without the division by z the centre of the screen triangle would get the plain mean.
    expect(v.affine.map((x) => fracText(x))).toEqual(['1/3', '1/3']);
    expect(v.say).toContain('1/4');
  });

  it('property: P, the projection of a 3D point of the triangle, gets the (u, v) of its 3D weights', () => {
    fc.assert(
      fc.property(
        fc.array(fc.integer({ min: 0, max: 60 }), { minLength: 6, maxLength: 6 }),
        fc.array(fc.integer({ min: 5, max: 100 }), { minLength: 3, maxLength: 3 }),
        fc.array(fc.integer({ min: -20, max: 20 }), { minLength: 6, maxLength: 6 }),
        fc.tuple(
          fc.integer({ min: 1, max: 10 }),
          fc.integer({ min: 1, max: 10 }),
          fc.integer({ min: 1, max: 10 }),
        ),
        (xy, zs, uvs, tw) => {
          const x = xy.map((k) => k / 10);
          const z = zs.map((k) => k / 10);
          const uv = uvs.map((k) => k / 10);
          const area =
            ((x[2] ?? 0) - (x[0] ?? 0)) * ((x[5] ?? 0) - (x[1] ?? 0)) -
            ((x[3] ?? 0) - (x[1] ?? 0)) * ((x[4] ?? 0) - (x[0] ?? 0));
          if (Math.abs(area) < 0.5) return true;
          // The 3D vertices (x·z, y·z, z) project to (x, y) on the screen z = 1.
          const t = tw.map((k) => k / (tw[0] + tw[1] + tw[2]));
          const P3 = [0, 1, 2].map((d) =>
            [0, 1, 2].reduce(
              (acc, k) => acc + (t[k] ?? 0) * (d === 2 ? (z[k] ?? 1) : (x[k * 2 + d] ?? 0) * (z[k] ?? 1)),
              0,
            ),
          );
          const px = (P3[0] ?? 0) / (P3[2] ?? 1);
          const py = (P3[1] ?? 0) / (P3[2] ?? 1);
          const s = reduce(start, {
            type: 'set',
            values: {
              ax: x[0],
              ay: x[1],
              bx: x[2],
              by: x[3],
              cx: x[4],
              cy: x[5],
              za: z[0],
              zb: z[1],
              zc: z[2],
              ua: uv[0],
              va: uv[1],
              ub: uv[2],
              vb: uv[3],
              uc: uv[4],
              vc: uv[5],
              px,
              py,
            },
          });
          const v = derive(s);
          const want = [0, 1].map((d) =>
            [0, 1, 2].reduce((acc, k) => acc + (t[k] ?? 0) * (uv[k * 2 + d] ?? 0), 0),
          );
          return want.every((w, d) => Math.abs(w - (v.result[d] ?? NaN)) < 1e-9);
        },
      ),
      { seed: 14, numRuns: 200 },
    );
  });

  it('handles move on the 0.1 grid, the lecture button restores the example, steps clamp', () => {
    let s = reduce(start, { type: 'move', id: 'b', x: 3.04, y: 4.96 });
    expect([s.bx, s.by]).toEqual([3, 5]);
    s = reduce(s, { type: 'move', id: 'p', x: 99, y: -99 });
    expect([s.px, s.py]).toEqual([8, -2]);
    s = reduce(reduce(s, { type: 'seek', to: 3 }), { type: 'lecture' });
    expect(s).toEqual({ ...start, s: 3 });
    expect(reduce(s, { type: 'seek', to: 99 }).s).toBe(4);
    const p = model.presenter!;
    expect(reduce(s, p.step(s, 1)).s).toBe(4);
    expect(reduce(s, p.reset(s)).s).toBe(0);
    // Nothing changes: the same object.
    expect(reduce(start, { type: 'move', id: 'a', x: 0, y: 0 })).toBe(start);
  });

  it('the link round-trips; a hostile link gives defaults and notices; a degenerate triangle throws', () => {
    const s = reduce(reduce(start, { type: 'set', values: { za: 3.5, uc: -1.2, tilt: 40 } }), {
      type: 'seek',
      to: 2,
    });
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    const bad = decodeParams(params, 'za=0&s=x&pattern=evil&ax=NaN');
    expect(bad.notices.length).toBeGreaterThanOrEqual(3);
    expect(model.init(bad.values).za).toBeGreaterThan(0);
    const flat = reduce(start, { type: 'set', values: { bx: 2, by: 2, cx: 4, cy: 4 } });
    expect(() => derive(flat)).toThrow(RangeError);
  });

  it('fracText writes fractions up to 64ths and decimals otherwise', () => {
    expect(fracText(1 / 6)).toBe('1/6');
    expect(fracText(-0.5)).toBe('−1/2');
    expect(fracText(3)).toBe('3');
    expect(fracText(Math.PI)).toBe('3.1416');
  });
});
