// The visibility exercises against independent computations: the changed pixels by a nearest-fragment
// search, the back-face numbers by a hand-written cross product, the blend by the formula written out.
import { describe, expect, it } from 'vitest';
import { rasterizeTriangle } from '../../src/core';
import { EXERCISE_TYPES } from '../../src/quiz';

const type = (id: string) => EXERCISE_TYPES.find((t) => t.id === id)!;
const nums = (q: string): number[][] =>
  [...q.matchAll(/\((-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\)/g)].map((m) => [
    Number(m[1]),
    Number(m[2]),
    Number(m[3]),
  ]);

describe('visibility exercises', () => {
  it('z-buffer: the changed pixels are where triangle 2 is strictly nearer than triangle 1 (or alone)', () => {
    for (let seed = 0; seed < 40; seed++) {
      const ex = type('visibility-zbuffer').generate(seed, (1 + (seed % 3)) as 1 | 2 | 3);
      const v = nums(ex.question.en);
      const [a1, b1, c1, a2, b2, c2] = v as [number[], number[], number[], number[], number[], number[]];
      const plane = (a: number[], b: number[], c: number[], x: number, y: number): number => {
        const det = (b[0]! - a[0]!) * (c[1]! - a[1]!) - (c[0]! - a[0]!) * (b[1]! - a[1]!);
        const u = ((x - a[0]!) * (c[1]! - a[1]!) - (c[0]! - a[0]!) * (y - a[1]!)) / det;
        const w = ((b[0]! - a[0]!) * (y - a[1]!) - (x - a[0]!) * (b[1]! - a[1]!)) / det;
        return a[2]! + u * (b[2]! - a[2]!) + w * (c[2]! - a[2]!);
      };
      const inside = (x: number, y: number) => x >= 0 && y >= 0 && x < 7 && y < 6;
      const first = new Set(rasterizeTriangle(a1, b1, c1).map(([x, y]) => `${x},${y}`));
      const expected = rasterizeTriangle(a2, b2, c2)
        .filter(([x, y]) => inside(x, y))
        .filter(
          ([x, y]) => !first.has(`${x},${y}`) || plane(a2, b2, c2, x, y) < plane(a1, b1, c1, x, y) - 1e-9,
        );
      const f = ex.fields.find((x) => x.id === 'changed');
      expect(f?.kind === 'pixels' ? f.expected : null).toEqual(expected);
    }
  });

  it('back-face: n, n · v and the verdict by hand', () => {
    for (let seed = 0; seed < 30; seed++) {
      const ex = type('visibility-backface').generate(seed, 3);
      const [a, b, c, e] = nums(ex.question.en) as [number[], number[], number[], number[]];
      const u = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
      const w = [c[0]! - a[0]!, c[1]! - a[1]!, c[2]! - a[2]!];
      const nrm = [
        u[1]! * w[2]! - u[2]! * w[1]!,
        u[2]! * w[0]! - u[0]! * w[2]!,
        u[0]! * w[1]! - u[1]! * w[0]!,
      ];
      const nv = nrm[0]! * (e[0]! - a[0]!) + nrm[1]! * (e[1]! - a[1]!) + nrm[2]! * (e[2]! - a[2]!);
      const get = (id: string) => ex.fields.find((f) => f.id === id);
      expect([get('nx'), get('ny'), get('nz')].map((f) => (f?.kind === 'number' ? f.expected : NaN))).toEqual(
        nrm.map((x) => x + 0),
      );
      expect(get('nv')).toMatchObject({ expected: nv });
      expect(get('verdict')).toMatchObject({ expected: nv > 0 ? 0 : 1 });
      expect(get('nd')).toMatchObject({ expected: -nv });
      expect(get('ng')).toMatchObject({ expected: -nrm[2]! + 0 });
    }
  });

  it('blending: P = (1 − α)·B + α·O written out for each layer in the given order', () => {
    for (let seed = 0; seed < 30; seed++) {
      const ex = type('visibility-blending').generate(seed, 2);
      const cols = nums(ex.question.en);
      const alphas = [...ex.question.en.matchAll(/α = (\d+(?:\.\d+)?)/g)].map((m) => Number(m[1]));
      let p = cols[0]!;
      cols.slice(1).forEach((o, i) => {
        const a = alphas[i]!;
        p = p.map((x, k) => (1 - a) * x + a * o[k]!);
      });
      ['r', 'g', 'b'].forEach((id, k) => {
        const f = ex.fields.find((x) => x.id === id);
        expect(f?.kind === 'number' ? f.expected : NaN).toBeCloseTo(p[k]!, 12);
      });
    }
  });
});
