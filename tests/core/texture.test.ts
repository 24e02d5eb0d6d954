// Texture tests: the lecture's perspective example, perspective-correct weights against a real 3D projection, sampling, mip chains, trilinear.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  affineInterpolate,
  bilinearWeights,
  buildMipChain,
  createTexture,
  mipLevel,
  perspectiveCorrect,
  perspectiveCorrectSteps,
  sampleBilinear,
  sampleNearest,
  sampleTrilinear,
  texel,
  wrapIndex,
} from '../../src/core';

const SEED = { seed: 42 };

function expectClose(actual: readonly number[], expected: readonly number[], digits = 12): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((a, i) => expect(a).toBeCloseTo(expected[i] ?? Number.NaN, digits));
}

describe('perspective-correct interpolation', () => {
  const third: [number, number, number] = [1 / 3, 1 / 3, 1 / 3];
  const uv: [number[], number[], number[]] = [
    [0, 0],
    [0, 1],
    [1, 0],
  ];
  const z: [number, number, number] = [1, 2, 2];

  it("gives the lecture's (1/4, 1/4) for A z=1 (0,0), B z=2 (0,1), C z=2 (1,0) at weights 1/3", () => {
    expectClose(perspectiveCorrect(third, uv, z), [0.25, 0.25], 15);
  });

  it("shows the lecture's steps: A'(0,0,1), B'(0,1/2,1/2), C'(1/2,0,1/2), sum (1/6,1/6,4/6)", () => {
    const st = perspectiveCorrectSteps(third, uv, z);
    expect(st.homogenised).toEqual([
      [0, 0, 1],
      [0, 0.5, 0.5],
      [0.5, 0, 0.5],
    ]);
    expectClose(st.sum, [1 / 6, 1 / 6, 4 / 6], 15);
    expect(st.result).toEqual(perspectiveCorrect(third, uv, z));
  });

  it('differs from plain screen-space interpolation, which gives (1/3, 1/3) there', () => {
    expectClose(affineInterpolate(third, uv), [1 / 3, 1 / 3], 15);
  });

  it('returns a vertex attribute at that vertex, and equals affine interpolation when all z are equal', () => {
    expect(perspectiveCorrect([0, 1, 0], uv, z)).toEqual([0, 1]);
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0.1, max: 50, noNaN: true }),
        (s, t, depth) => {
          const b: [number, number, number] = [1 - s * t - (1 - s) * t, s * t, (1 - s) * t];
          const attrs: [number[], number[], number[]] = [
            [1, -2],
            [4, 0.5],
            [-3, 7],
          ];
          const a = perspectiveCorrect(b, attrs, [depth, depth, depth]);
          const ref = affineInterpolate(b, attrs);
          return a.every((x, i) => Math.abs(x - (ref[i] ?? Number.NaN)) < 1e-12);
        },
      ),
      SEED,
    );
  });

  it('recovers the attribute of the 3D point behind a screen position (a real pinhole projection)', () => {
    const coord = fc.double({ min: -3, max: 3, noNaN: true });
    const depth = fc.double({ min: 0.5, max: 20, noNaN: true });
    const w = fc.double({ min: 0.01, max: 1, noNaN: true });
    fc.assert(
      fc.property(
        coord,
        coord,
        depth,
        coord,
        coord,
        depth,
        coord,
        coord,
        depth,
        w,
        w,
        w,
        (ax, ay, az, bx, by, bz, cx, cy, cz, l0, l1, l2) => {
          const V = [
            [ax, ay, az],
            [bx, by, bz],
            [cx, cy, cz],
          ];
          // screen positions x/z, y/z of the vertices, and of the 3D point with object-space weights λ
          const S = V.map(([x = 0, y = 0, zz = 1]) => [x / zz, y / zz]);
          const sum = l0 + l1 + l2;
          const lam = [l0 / sum, l1 / sum, l2 / sum];
          const P = [0, 1, 2].map((k) => lam.reduce((acc, li, i) => acc + li * (V[i]?.[k] ?? 0), 0));
          const sp = [(P[0] ?? 0) / (P[2] ?? 1), (P[1] ?? 0) / (P[2] ?? 1)];
          // screen barycentric weights from signed areas
          const area = (p: number[], q: number[], r: number[]): number =>
            ((q[0] ?? 0) - (p[0] ?? 0)) * ((r[1] ?? 0) - (p[1] ?? 0)) -
            ((r[0] ?? 0) - (p[0] ?? 0)) * ((q[1] ?? 0) - (p[1] ?? 0));
          const [s0 = [], s1 = [], s2 = []] = S;
          const total = area(s0, s1, s2);
          fc.pre(Math.abs(total) > 1e-2);
          const bary: [number, number, number] = [
            area(sp, s1, s2) / total,
            area(s0, sp, s2) / total,
            area(s0, s1, sp) / total,
          ];
          const attrs: [number[], number[], number[]] = [
            [0, 0],
            [0, 1],
            [1, 0],
          ];
          const got = perspectiveCorrect(bary, attrs, [az, bz, cz]);
          // the attribute of P itself is the λ-weighted mean: (u, v) = (λ2, λ1)
          return (
            Math.abs((got[0] ?? NaN) - (lam[2] ?? 0)) < 1e-7 &&
            Math.abs((got[1] ?? NaN) - (lam[1] ?? 0)) < 1e-7
          );
        },
      ),
      { seed: 42, numRuns: 500 },
    );
  });

  it('rejects z = 0, attribute lists of different lengths and NaN weights', () => {
    expect(() => perspectiveCorrect(third, uv, [1, 0, 2])).toThrow(/z\[1\] must be non-zero/);
    expect(() => perspectiveCorrect(third, [[0], [0, 1], [1, 0]], z)).toThrow(/must match/);
    expect(() => perspectiveCorrect([Number.NaN, 0, 1], uv, z)).toThrow(/bary\[0\]/);
    expect(() => perspectiveCorrect([1, -1, 0], uv, [1, 1, 2])).toThrow(/1\/z is 0/);
  });
});

describe('sampling', () => {
  // 2x2 with one channel: row 0 (v near 0) = 0, 1; row 1 = 2, 3
  const tex = createTexture(2, 2, 1, [0, 1, 2, 3]);

  it('picks the texel whose cell holds (u, v) for nearest neighbour', () => {
    expect(sampleNearest(tex, 0.25, 0.25)).toEqual([0]);
    expect(sampleNearest(tex, 0.75, 0.25)).toEqual([1]);
    expect(sampleNearest(tex, 0.25, 0.75)).toEqual([2]);
    expect(sampleNearest(tex, 0.99, 0.99)).toEqual([3]);
    expect(sampleNearest(tex, 0.5, 0.5)).toEqual([3]);
  });

  it("averages the four texels with weight 1/4 at the centre, as the lecture's square", () => {
    expect(sampleBilinear(tex, 0.5, 0.5)).toEqual([(0 + 1 + 2 + 3) / 4]);
  });

  it('returns a texel exactly at its centre', () => {
    for (let j = 0; j < 2; j++) {
      for (let i = 0; i < 2; i++)
        expect(sampleBilinear(tex, (i + 0.5) / 2, (j + 0.5) / 2)).toEqual(texel(tex, i, j));
    }
  });

  it('reproduces a linear ramp between texel centres', () => {
    // value = 2i + 3j at texel (i, j): bilinear is exact on a function linear in u and v
    const W = 8;
    const H = 4;
    const data: number[] = [];
    for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) data.push(2 * i + 3 * j);
    const ramp = createTexture(W, H, 1, data);
    fc.assert(
      fc.property(
        fc.double({ min: 0.5 / W, max: 1 - 0.5 / W, noNaN: true }),
        fc.double({ min: 0.5 / H, max: 1 - 0.5 / H, noNaN: true }),
        (u, v) => {
          const expected = 2 * (u * W - 0.5) + 3 * (v * H - 0.5);
          return Math.abs((sampleBilinear(ramp, u, v)[0] ?? NaN) - expected) < 1e-5;
        },
      ),
      SEED,
    );
  });

  it('has four weights that sum to 1', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        (u, v) => {
          const w = bilinearWeights(5, 3, u, v);
          return (
            Math.abs(w.taps.reduce((s, t) => s + t.weight, 0) - 1) < 1e-12 &&
            w.taps.every((t) => t.weight >= 0)
          );
        },
      ),
      SEED,
    );
  });

  it('clamps to the edge or repeats outside [0, 1]', () => {
    expect(sampleBilinear(tex, -1, 0.25)).toEqual([0]);
    expect(sampleNearest(tex, 1.5, 0.25)).toEqual([1]);
    expect(sampleNearest(tex, 1.25, 0.25, 'repeat')).toEqual(sampleNearest(tex, 0.25, 0.25));
    expect(sampleNearest(tex, -0.75, 0.25, 'repeat')).toEqual(sampleNearest(tex, 0.25, 0.25));
    // repeating, the lookup at u = 0 blends the last column with the first
    expect(sampleBilinear(tex, 0, 0.25, 'repeat')).toEqual([0.5]);
  });

  it('mirrors every other repetition (OpenGL MIRRORED_REPEAT): 0 1 2 3 | 3 2 1 0 | 0 1 …', () => {
    // Written out by hand for a row of four texels, indices −8 … 11.
    const expected = [0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3];
    expect(Array.from({ length: 20 }, (_, k) => wrapIndex(k - 8, 4, 'mirror'))).toEqual(expected);
    const row = createTexture(4, 1, 1, [10, 20, 30, 40]);
    // u in (1, 1.25) reads the last texel again, u in (1.75, 2) the first: the mirror image of [0, 1].
    expect(sampleNearest(row, 1.1, 0.5, 'mirror')).toEqual([40]);
    expect(sampleNearest(row, 1.9, 0.5, 'mirror')).toEqual([10]);
    expect(sampleNearest(row, -0.1, 0.5, 'mirror')).toEqual([10]);
    // At u = 1 bilinear blends texel 3 with its mirror image, texel 3: no seam.
    expectClose(sampleBilinear(row, 1, 0.5, 'mirror'), [40]);
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), (u) => {
        // Mirroring u about 0 (and about 1) gives the same nearest texel away from texel borders.
        if (Math.abs(u * 4 - Math.round(u * 4)) < 1e-9) return;
        expect(sampleNearest(row, -u, 0.5, 'mirror')).toEqual(sampleNearest(row, u, 0.5, 'mirror'));
        expect(sampleNearest(row, 2 - u, 0.5, 'mirror')).toEqual(sampleNearest(row, u, 0.5, 'mirror'));
      }),
      SEED,
    );
  });

  it('keeps every channel apart', () => {
    const rgb = createTexture(1, 2, 3, [1, 0, 0, 0, 0, 1]);
    expectClose(sampleBilinear(rgb, 0.5, 0.5), [0.5, 0, 0.5]);
  });

  it('rejects bad sizes, data and coordinates with a RangeError', () => {
    expect(() => createTexture(0, 2, 1)).toThrow(/width must be a positive integer/);
    expect(() => createTexture(2, 2, 1, [1, 2, 3])).toThrow(/must hold/);
    expect(() => createTexture(1, 1, 1, [Number.NaN])).toThrow(/data\[0\]/);
    expect(() => sampleNearest(tex, Number.NaN, 0)).toThrow(/u must be a finite number/);
    expect(() => sampleBilinear(tex, 0, 0, 'wrap' as 'clamp')).toThrow(/wrap/);
  });
});

describe('mip-mapping', () => {
  // The lecture's example: a 4x4 texture, each 2x2 block of the next level is 1/4 of the sum below it.
  const data4 = [0, 2, 4, 8, 2, 4, 0, 4, 1, 1, 9, 9, 1, 5, 1, 1];
  const tex4 = createTexture(4, 4, 1, data4);

  it("box-filters 4x4 -> 2x2 -> 1x1 with p0 = 1/4 Σ p_i, as the lecture's example", () => {
    const chain = buildMipChain(tex4);
    expect(chain.map((t) => [t.width, t.height])).toEqual([
      [4, 4],
      [2, 2],
      [1, 1],
    ]);
    // blocks: (0,2,2,4) (4,8,0,4) (1,1,1,5) (9,9,1,1)
    expect(Array.from(chain[1]?.data ?? [])).toEqual([2, 4, 2, 5]);
    expect(Array.from(chain[2]?.data ?? [])).toEqual([13 / 4]);
  });

  it('halves the longer side down to 1 for non-square textures, and keeps the mean on every level', () => {
    const t = createTexture(
      8,
      2,
      2,
      Array.from({ length: 32 }, (_, i) => (i * 7) % 5),
    );
    const chain = buildMipChain(t);
    expect(chain.map((c) => [c.width, c.height])).toEqual([
      [8, 2],
      [4, 1],
      [2, 1],
      [1, 1],
    ]);
    const mean = (c: { data: Float32Array }, k: number): number => {
      let s = 0;
      for (let i = k; i < c.data.length; i += 2) s += c.data[i] ?? 0;
      return s / (c.data.length / 2);
    };
    for (const c of chain) {
      expect(mean(c, 0)).toBeCloseTo(mean(t, 0), 5);
      expect(mean(c, 1)).toBeCloseTo(mean(t, 1), 5);
    }
  });

  it('refuses sizes that are not powers of two', () => {
    expect(() => buildMipChain(createTexture(3, 4, 1))).toThrow(/power-of-two/);
  });

  it('takes the level of detail as log2 of the footprint in texels', () => {
    expect(mipLevel(1 / 64, 0, 0, 1 / 64, 64, 64)).toBeCloseTo(0, 15);
    expect(mipLevel(4 / 64, 0, 0, 1 / 64, 64, 64)).toBeCloseTo(2, 15);
    expect(mipLevel(0, 0, 0, 0, 64, 64)).toBe(-Infinity);
  });
});

describe('trilinear sampling', () => {
  const chain = buildMipChain(createTexture(4, 4, 1, [0, 2, 4, 8, 2, 4, 0, 4, 1, 1, 9, 9, 1, 5, 1, 1]));
  const level = (i: number): ReturnType<typeof buildMipChain>[number] => {
    const t = chain[i];
    if (t === undefined) throw new Error(`no level ${i}`);
    return t;
  };

  it('is bilinear on a level at an integer lod, and the mean of two levels half-way', () => {
    const [u, v] = [0.3, 0.6];
    expect(sampleTrilinear(chain, u, v, 0)).toEqual(sampleBilinear(level(0), u, v));
    expect(sampleTrilinear(chain, u, v, 1)).toEqual(sampleBilinear(level(1), u, v));
    const a = sampleBilinear(level(0), u, v)[0] ?? NaN;
    const b = sampleBilinear(level(1), u, v)[0] ?? NaN;
    expect(sampleTrilinear(chain, u, v, 0.5)[0]).toBeCloseTo((a + b) / 2, 6);
    expect(sampleTrilinear(chain, u, v, 0.25)[0]).toBeCloseTo(0.75 * a + 0.25 * b, 6);
  });

  it('clamps lod to the chain: below 0 is level 0, beyond the last is the 1x1 mean', () => {
    expect(sampleTrilinear(chain, 0.3, 0.6, -3)).toEqual(sampleBilinear(level(0), 0.3, 0.6));
    expect(sampleTrilinear(chain, 0.3, 0.6, 9)).toEqual([13 / 4]);
    expect(sampleTrilinear(chain, 0.3, 0.6, -Infinity)).toEqual(sampleBilinear(level(0), 0.3, 0.6));
    expect(() => sampleTrilinear(chain, 0.3, 0.6, Number.NaN)).toThrow(RangeError);
    expect(() => sampleTrilinear([], 0, 0, 0)).toThrow(/at least one level/);
  });
});
