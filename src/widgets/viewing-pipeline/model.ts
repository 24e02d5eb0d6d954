// The "pipeline stage by stage" model: one triangle through model, world, camera, clip, clipping, NDC and screen coordinates.
import { mat4 } from 'gl-matrix';
import { num, type ParamValues } from '../../services/params';
import { clipPolygonNear, degToRad, lookAt, ndcToViewport, perspective, transformPoint4 } from '../../core';

export const STAGES = ['model', 'world', 'camera', 'clip', 'clipping', 'ndc', 'screen', 'raster'] as const;
export type Stage = (typeof STAGES)[number];
export const IMG_W = 320;
export const IMG_H = 240;
export const EYE: [number, number, number] = [0, 1, 4];

export const params = {
  rot: num(30, -180, 180, 'rot', 1),
  tz: num(0, -8, 3.5, 'tz', 0.1),
} as const;
export type Params = ParamValues<typeof params>;

/** The triangle in model coordinates (a right triangle standing in the xy plane). */
export const TRIANGLE: [number, number, number][] = [
  [-1, -0.5, 0],
  [1.5, -0.5, 0],
  [-0.5, 1.5, 0],
];

export interface Spaces {
  M: mat4;
  V: mat4;
  P: mat4;
  model: number[][];
  world: number[][];
  camera: number[][];
  clip: number[][];
  /** The polygon after near-plane clipping (clip coordinates). */
  clipped: number[][];
  /** NDC and screen of each original vertex, null where it lies behind the near plane. */
  ndc: (number[] | null)[];
  screen: (number[] | null)[];
  clippedScreen: number[][];
}

export function spaces(p: Params): Spaces {
  const M = mat4.create();
  mat4.translate(M, M, [0, 0, p.tz]);
  mat4.rotateY(M, M, degToRad(p.rot));
  const V = lookAt(EYE, [0, 0, 0], [0, 1, 0]).view;
  const P = perspective(Math.PI / 3, IMG_W / IMG_H, 1, 20);
  const world = TRIANGLE.map((q) => [...transformPoint4(M, q)]);
  const camera = world.map((q) => [...transformPoint4(V, q)]);
  const clip = camera.map((q) => [...transformPoint4(P, q)]);
  const clipped = clipPolygonNear(clip.map((c) => [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, c[3] ?? 0]));
  const div = (c: number[]): number[] => [
    (c[0] ?? 0) / (c[3] ?? 1),
    (c[1] ?? 0) / (c[3] ?? 1),
    (c[2] ?? 0) / (c[3] ?? 1),
  ];
  const inFront = (c: number[]): boolean => (c[2] ?? 0) + (c[3] ?? 0) >= 0 && (c[3] ?? 0) > 0;
  const ndc = clip.map((c) => (inFront(c) ? div(c) : null));
  const screen = ndc.map((n) => (n === null ? null : [...ndcToViewport(n, IMG_W, IMG_H)]));
  const clippedScreen = clipped.map((c) => [...ndcToViewport(div(c), IMG_W, IMG_H)]);
  return {
    M,
    V,
    P,
    model: TRIANGLE.map((q) => [...q, 1]),
    world,
    camera,
    clip,
    clipped,
    ndc,
    screen,
    clippedScreen,
  };
}
