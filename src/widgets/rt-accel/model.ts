// The "Acceleration" model: parameters, the trace options of a mesh-only render, the camera projection for drawing boxes, and the O(n) vs O(log n) measurement.
import { bool, choice, int, type ParamValues } from '../../services/params';
import { buildBVH, type Hit } from '../../core';
import { torusWithTriangles } from '../../render/soupmeshes';
import { DEFAULT_OPTIONS, type SceneDesc, type TraceOptions } from '../../render/raytracer';
import type { SceneSpec } from '../../render/rtjob';

export const ACCELS = ['brute', 'bvh', 'kd'] as const;
export const STRATEGIES = ['sah', 'median'] as const;
export const TRIS = ['250', '1000', '4000', '16000'] as const;

export const params = {
  accel: choice(ACCELS, 'bvh', 'accel'),
  strategy: choice(STRATEGIES, 'sah', 'strategy'),
  tris: choice(TRIS, '4000', 'tris'),
  res: int(96, 32, 160, 'res'),
  boxes: bool(true, 'boxes'),
  level: int(2, 0, 24, 'level'),
} as const;
export type Params = ParamValues<typeof params>;

export function specOf(p: Params): SceneSpec {
  return { preset: 'mesh', triangles: Number(p.tris), areaLight: false, lightSize: 0 };
}

/** Camera rays only and no shadows, so that every counted ray is one pixel. */
export function optionsOf(p: Params): TraceOptions {
  return {
    ...DEFAULT_OPTIONS,
    accel: p.accel,
    strategy: p.strategy,
    shadows: false,
    reflection: false,
    refraction: false,
    spp: 1,
    maxDepth: 0,
    // One ray at a time, so that the counters are per ray (packets share node visits between rays).
    packets: false,
  };
}

/** Projects world points into a w × h image of the scene's camera (y down); null behind the eye. */
export function projector(
  scene: SceneDesc,
  w: number,
  h: number,
): (x: number, y: number, z: number) => [number, number] | null {
  const { eye, target, up, fovY } = scene.camera;
  const nrm = (a: number[]): number[] => {
    const l = Math.hypot(a[0]!, a[1]!, a[2]!);
    return a.map((v) => v / l);
  };
  const cross = (a: number[], b: number[]): number[] => [
    a[1]! * b[2]! - a[2]! * b[1]!,
    a[2]! * b[0]! - a[0]! * b[2]!,
    a[0]! * b[1]! - a[1]! * b[0]!,
  ];
  const W = nrm([eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]]);
  const U = nrm(cross(up, W));
  const V = cross(W, U);
  const t = Math.tan((fovY * Math.PI) / 360);
  const aspect = w / h;
  return (x, y, z) => {
    const dx = x - eye[0];
    const dy = y - eye[1];
    const dz = z - eye[2];
    const zc = -(dx * W[0]! + dy * W[1]! + dz * W[2]!);
    if (!(zc > 1e-6)) return null;
    const xc = (dx * U[0]! + dy * U[1]! + dz * U[2]!) / zc;
    const yc = (dx * V[0]! + dy * V[1]! + dz * V[2]!) / zc;
    return [((xc / (t * aspect) + 1) / 2) * w, ((1 - yc / t) / 2) * h];
  };
}

export interface ScalingPoint {
  n: number;
  brute: number;
  bvh: number;
  nodes: number;
}

/**
 * Triangle tests and node visits per ray, measured with the core BVH on tori of growing size (an 16×16 fan of
 * rays at the torus); brute force needs n tests per ray by construction.
 */
export function measureScaling(
  counts: readonly number[] = [100, 400, 1600, 6400, 25600],
  rays = 16,
): ScalingPoint[] {
  const hit: Hit = { t: 0, triangle: -1 };
  return counts.map((n) => {
    const mesh = torusWithTriangles(n, 1, 0.4);
    const bvh = buildBVH(mesh);
    for (let j = 0; j < rays; j++) {
      for (let i = 0; i < rays; i++) {
        const dx = -0.7 + (1.4 * (i + 0.5)) / rays;
        const dy = -0.7 + (1.4 * (j + 0.5)) / rays;
        bvh.intersect(0, 2.4, 3.2, dx, dy - 0.6, -1, Infinity, hit);
      }
    }
    const r = bvh.stats.rays || 1;
    // The BVH's work per ray is its node visits plus its triangle tests (the log n is in the visits).
    return {
      n: mesh.length / 9,
      brute: mesh.length / 9,
      bvh: (bvh.stats.triangleTests + bvh.stats.nodeVisits) / r,
      nodes: bvh.stats.nodeVisits / r,
    };
  });
}

/** The median of a list of times (the middle one of three); NaN for none. */
export function median(xs: readonly number[]): number {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/** One render of "Compare all": first an untimed warm-up per method, then three timed renders. */
export interface CompareRun<C> {
  config: C;
  /** 0: the warm-up; 1…3: the timed renders. */
  round: number;
}

/** The runs of a comparison, method by method: warm-up, then three timed renders. */
export function comparePlan<C>(configs: readonly C[], timed = 3): CompareRun<C>[] {
  return configs.flatMap((config) => Array.from({ length: timed + 1 }, (_, round) => ({ config, round })));
}

/** Side of the warm-up image: small, so that it costs little, but every worker gets rows. */
export const WARM_SIDE = 16;

/** How many pixels of two RGBA images differ (0 means the same picture). */
export function differingPixels(a: Uint8ClampedArray, b: Uint8ClampedArray): number {
  if (a.length !== b.length) return Math.max(a.length, b.length) / 4;
  let n = 0;
  for (let k = 0; k < a.length; k += 4)
    if (a[k] !== b[k] || a[k + 1] !== b[k + 1] || a[k + 2] !== b[k + 2]) n++;
  return n;
}
