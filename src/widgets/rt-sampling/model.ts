// The "Antialiasing by supersampling" model: parameters, the test figure (a slanted edge and a disc), and coverage per pixel from a sampling pattern.
import { choice, int, num, type ParamValues } from '../../services/params';
import { degToRad, type Sample2, samplePattern, type SamplePatternKind } from '../../core';

export const KINDS = [
  'regular',
  'random',
  'jittered',
  'rotated',
  'poisson',
] as const satisfies readonly SamplePatternKind[];
export const COUNTS = ['1', '4', '9', '16', '25', '36', '64'] as const;

export const params = {
  kind: choice(KINDS, 'jittered', 'kind'),
  spp: choice(COUNTS, '16', 'spp'),
  angle: num(20, 0, 90, 'angle', 1),
  seed: int(1, 1, 9999, 'seed'),
  // The pixel shown enlarged with its samples (x to the right, y down as in the image).
  px: int(11, 0, 23, 'pxX'),
  py: int(8, 0, 15, 'pxY'),
} as const;
export type Params = ParamValues<typeof params>;

/** The zoomed image: this many pixels, a half-plane edge through the middle and a small disc. */
export const IMG_W = 24;
export const IMG_H = 16;

/** 1 where the figure is dark at the point (x, y) of the image (pixel (i, j) is the square [i, i+1]×[j, j+1], y down). */
export function inside(x: number, y: number, angleDeg: number): boolean {
  const a = degToRad(angleDeg);
  // The edge: a line through (6, 15) rising at the angle (in the usual y-up sense), dark below it.
  const along = (x - 6) * Math.sin(a) + (y - 15) * Math.cos(a);
  const disc = (x - 17.3) ** 2 + (y - 6.4) ** 2 < 3.2 ** 2;
  return along > 0 || disc;
}

/** Patterns for the pixels: the deterministic kinds once, random kinds a fresh seeded set for each of a few pixels. */
export function patternsFor(
  kind: SamplePatternKind,
  count: number,
  seed: number,
  variants = 16,
): Sample2[][] {
  const det = kind === 'regular' || kind === 'rotated';
  const out: Sample2[][] = [];
  for (let v = 0; v < (det ? 1 : variants); v++) out.push(samplePattern(kind, count, seed * 131 + v));
  return out;
}

/** Coverage (share of samples inside the figure) of every pixel, row by row from the top. */
export function coverage(
  patterns: readonly Sample2[][],
  angleDeg: number,
  out = new Float64Array(IMG_W * IMG_H),
): Float64Array {
  for (let j = 0; j < IMG_H; j++) {
    for (let i = 0; i < IMG_W; i++) {
      const k = j * IMG_W + i;
      const pat = patterns[(i * 7 + j * 13) % patterns.length] ?? [];
      let hits = 0;
      for (const [sx, sy] of pat) if (inside(i + sx, j + sy, angleDeg)) hits++;
      out[k] = pat.length === 0 ? 0 : hits / pat.length;
    }
  }
  return out;
}

/** The reference: a 32×32 regular grid per pixel (1024 samples) stands in for the exact area. */
export function referenceCoverage(angleDeg: number): Float64Array {
  return coverage([samplePattern('regular', 1024, 1)], angleDeg);
}

/** Root mean square difference of two coverage images. */
export function rmsError(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let k = 0; k < a.length; k++) s += ((a[k] ?? 0) - (b[k] ?? 0)) ** 2;
  return Math.sqrt(s / a.length);
}
