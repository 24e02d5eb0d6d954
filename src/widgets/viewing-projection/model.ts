// The "projections" model: fov, aspect, near, far and a point; both projection matrices and the point's coordinates in every space.
import { choice, num, type ParamValues } from '../../services/params';
import {
  clipToNdc,
  degToRad,
  insideNdc,
  ndcToViewport,
  ortho,
  perspective,
  transformPoint4,
} from '../../core';

export const PROJECTIONS = ['perspective', 'orthographic'] as const;
export type Projection = (typeof PROJECTIONS)[number];
/** The scene's centre lies this far in front of the camera; the orthographic box matches the frustum there. */
export const SCENE_DIST = 5;
export const SCREEN_W = 640;
export const SCREEN_H = 480;

export const params = {
  proj: choice(PROJECTIONS, 'perspective', 'proj'),
  fov: num(50, 5, 170, 'fov', 1),
  aspect: num(1.33, 0.25, 4, 'aspect', 0.01),
  near: num(3.5, 0.1, 20, 'near', 0.1),
  far: num(7.5, 0.2, 50, 'far', 0.1),
  px: num(1, -10, 10, 'px', 0.01),
  py: num(0.5, -10, 10, 'py', 0.01),
  pz: num(-4, -30, 10, 'pz', 0.01),
} as const;

export type Params = ParamValues<typeof params>;

/** The projection matrix of the chosen kind (throws the core's RangeError for near >= far). */
export function projectionMatrix(p: Params, kind: Projection): Float64Array | Float32Array {
  const fovY = degToRad(p.fov);
  if (kind === 'perspective') return perspective(fovY, p.aspect, p.near, p.far) as Float64Array;
  const t = SCENE_DIST * Math.tan(fovY / 2);
  const r = t * p.aspect;
  return ortho(-r, r, -t, t, p.near, p.far) as Float64Array;
}

export function rowsOf(m: ArrayLike<number>): number[][] {
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r] ?? 0));
}

export interface PointSpaces {
  camera: [number, number, number, number];
  clip: [number, number, number, number];
  /** null when w <= 0 (behind the camera: no divide). */
  ndc: [number, number, number] | null;
  screen: [number, number, number] | null;
  inside: boolean;
}

/** The point (camera space) through clip, NDC and screen for the given projection. */
export function pointSpaces(p: Params, kind: Projection): PointSpaces {
  const P = projectionMatrix(p, kind);
  const c = transformPoint4(P, [p.px, p.py, p.pz]);
  const clip: [number, number, number, number] = [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, c[3] ?? 0];
  if (!(clip[3] > 0)) return { camera: [p.px, p.py, p.pz, 1], clip, ndc: null, screen: null, inside: false };
  const n = clipToNdc(clip);
  const ndc: [number, number, number] = [n[0] ?? 0, n[1] ?? 0, n[2] ?? 0];
  const s = ndcToViewport(ndc, SCREEN_W, SCREEN_H);
  return {
    camera: [p.px, p.py, p.pz, 1],
    clip,
    ndc,
    screen: [s[0] ?? 0, s[1] ?? 0, s[2] ?? 0],
    inside: insideNdc(ndc),
  };
}

/** The eight corners of the view volume in camera space: near face then far face (bl, br, tr, tl). */
export function volumeCorners(p: Params, kind: Projection): [number, number, number][] {
  const fovY = degToRad(p.fov);
  const out: [number, number, number][] = [];
  for (const d of [p.near, p.far]) {
    const t = kind === 'perspective' ? d * Math.tan(fovY / 2) : SCENE_DIST * Math.tan(fovY / 2);
    const r = t * p.aspect;
    out.push([-r, -t, -d], [r, -t, -d], [r, t, -d], [-r, t, -d]);
  }
  return out;
}
