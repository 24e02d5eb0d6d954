// The "Antialiasing by supersampling" model: parameters, the test figure (a slanted edge and a disc), coverage per pixel
// from a sampling pattern, the reducer and derive (every number and mask the view draws).
import { choice, int, num, type ParamValues } from '../../services/params';
import { degToRad, type Sample2, samplePattern, type SamplePatternKind } from '../../core';
import { coerceParams, paramsModel, type WidgetModel } from '../kit/runtime';

export const KINDS = [
  'regular',
  'random',
  'jittered',
  'rotated',
  'poisson',
] as const satisfies readonly SamplePatternKind[];
const COUNTS = ['1', '4', '9', '16', '25', '36', '64'] as const;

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

/** The state is the link's parameters. */
export type State = Params;

/** A control changed, or a pixel of the zoomed image was picked (image coordinates, clamped into it). */
export type Action = { type: 'set'; p: Partial<Params> } | { type: 'pick'; x: number; y: number };

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set':
      return coerceParams(params, { ...s, ...a.p });
    case 'pick': {
      const px = Math.max(0, Math.min(IMG_W - 1, Math.floor(a.x)));
      const py = Math.max(0, Math.min(IMG_H - 1, Math.floor(a.y)));
      return px === s.px && py === s.py ? s : { ...s, px, py };
    }
  }
}

/** The enlarged pixel: the figure's dark part on a fine grid (row by row), and each sample with its verdict. */
export const PIXEL_GRID = 70;

export interface View {
  n: number;
  /** Coverage of every pixel with one ray (its centre) and with the chosen pattern. */
  covOne: Float64Array;
  covMany: Float64Array;
  rows: Array<{ kind: Kind; e: number }>;
  selected: number;
  errOne: number;
  errMany: number;
  /** PIXEL_GRID² cells of the picked pixel, 1 where dark. */
  pixelMask: Uint8Array;
  samples: Array<{ x: number; y: number; hit: boolean }>;
  /** Strata lines drawn for the grid-based patterns: the pattern's side, 0 for none. */
  strata: number;
  hits: number;
  covPicked: number;
  refPicked: number;
}

type Kind = (typeof KINDS)[number];

// The reference changes only with the angle (1024 samples per pixel): kept from one derive to the next.
let ref: { angle: number; cov: Float64Array } | null = null;

export function derive(s: State): View {
  const n = Number(s.spp);
  if (ref?.angle !== s.angle) ref = { angle: s.angle, cov: referenceCoverage(s.angle) };
  const patterns = patternsFor(s.kind, n, s.seed);
  const covOne = coverage([[[0.5, 0.5]]], s.angle);
  const covMany = coverage(patterns, s.angle);
  const rows = KINDS.map((kind) => ({
    kind,
    e: rmsError(coverage(patternsFor(kind, n, s.seed), s.angle), ref?.cov ?? covMany),
  }));
  const pixelMask = new Uint8Array(PIXEL_GRID * PIXEL_GRID);
  for (let j = 0; j < PIXEL_GRID; j++)
    for (let i = 0; i < PIXEL_GRID; i++)
      pixelMask[j * PIXEL_GRID + i] = inside(
        s.px + (i + 0.5) / PIXEL_GRID,
        s.py + (j + 0.5) / PIXEL_GRID,
        s.angle,
      )
        ? 1
        : 0;
  const pat = patterns[(s.px * 7 + s.py * 13) % patterns.length] ?? [];
  const samples = pat.map(([x, y]) => ({ x, y, hit: inside(s.px + x, s.py + y, s.angle) }));
  const idx = s.py * IMG_W + s.px;
  return {
    n,
    covOne,
    covMany,
    rows,
    selected: KINDS.indexOf(s.kind),
    errOne: rmsError(covOne, ref.cov),
    errMany: rmsError(covMany, ref.cov),
    pixelMask,
    samples,
    strata: s.kind === 'regular' || s.kind === 'jittered' ? Math.round(Math.sqrt(pat.length)) : 0,
    hits: samples.filter((x) => x.hit).length,
    covPicked: covMany[idx] ?? 0,
    refPicked: ref.cov[idx] ?? 0,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
});
