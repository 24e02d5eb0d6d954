// Procedural textures for the texture chapter: checkerboard, UV grid, bricks, a smooth gradient and seeded
// noise, as RGB float textures of a chosen size (texel (i, j): column i, row j from v = 0).
import { createTexture, mulberry32, type Texture } from '../core';

export const PATTERNS = ['checker', 'uvgrid', 'bricks', 'gradient', 'noise'] as const;
export type Pattern = (typeof PATTERNS)[number];

/** The RGB of texel (i, j) of an n×m pattern. */
function texelOf(
  p: Pattern,
  i: number,
  j: number,
  n: number,
  m: number,
  rnd: () => number,
): [number, number, number] {
  switch (p) {
    case 'checker':
      return (i + j) % 2 === 0 ? [0.95, 0.95, 0.92] : [0.12, 0.14, 0.2];
    case 'uvgrid': {
      // u in red, v in green, a light line every quarter: the (u, v) of a texel can be read off its colour.
      const line = n >= 8 && (i % Math.max(1, n / 4) === 0 || j % Math.max(1, m / 4) === 0);
      const r = (i + 0.5) / n;
      const g = (j + 0.5) / m;
      return line ? [1, 1, 1] : [r, g, 0.35];
    }
    case 'bricks': {
      const rowH = Math.max(1, Math.round(m / 4));
      const brickW = Math.max(2, Math.round(n / 2));
      const row = Math.floor(j / rowH);
      const shift = row % 2 === 0 ? 0 : Math.floor(brickW / 2);
      const mortar = j % rowH === 0 || (i + shift) % brickW === 0;
      return mortar ? [0.82, 0.8, 0.76] : [0.66, 0.24 + 0.04 * (row % 3), 0.16];
    }
    case 'gradient':
      return [(i + 0.5) / n, 0.2 + (0.6 * (j + 0.5)) / m, 1 - (i + 0.5) / n];
    case 'noise':
      return [rnd(), rnd(), rnd()];
  }
}

/** An n×m RGB texture of the pattern (noise is the same for the same size: a fixed seed). */
export function makePattern(p: Pattern, n: number, m = n): Texture {
  const data = new Float32Array(n * m * 3);
  const rnd = mulberry32(n * 131 + m);
  for (let j = 0; j < m; j++) {
    for (let i = 0; i < n; i++) {
      const [r, g, b] = texelOf(p, i, j, n, m, rnd);
      const o = (j * n + i) * 3;
      data[o] = Math.round(r * 100) / 100;
      data[o + 1] = Math.round(g * 100) / 100;
      data[o + 2] = Math.round(b * 100) / 100;
    }
  }
  return createTexture(n, m, 3, data);
}

const imageIds = new WeakMap<Texture, number>();
let nextImageId = 1;
/** A cache key for a texture object (an own image): the same object keeps its key. */
export function imageKey(t: Texture | null): string {
  if (t === null) return '';
  let id = imageIds.get(t);
  if (id === undefined) imageIds.set(t, (id = nextImageId++));
  return `img${id}`;
}
