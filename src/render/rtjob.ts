// The messages between the page and the ray-tracing workers, and the scene spec both sides build the same scene from.
import type { RayNode, SceneDesc, TraceOptions } from './raytracer';
import { classicScene, meshScene } from './rtscenes';

/** A small description of a scene: the worker builds the scene (and its mesh) itself, so no big buffer is sent. */
export interface SceneSpec {
  preset: 'classic' | 'mesh';
  triangles: number;
  areaLight: boolean;
  lightSize: number;
}

export function buildScene(s: SceneSpec): SceneDesc {
  return s.preset === 'mesh' ? meshScene(s.triangles) : classicScene(s.triangles, s.areaLight, s.lightSize);
}

export interface RenderRequest {
  type: 'render';
  job: number;
  spec: SceneSpec;
  opts: TraceOptions;
  w: number;
  h: number;
  /** This worker's bands: rows [b·band, (b+1)·band) for each b. */
  bands: number[];
  band: number;
  /** Coarse pass block sizes, then 1 (e.g. [4, 1]). */
  steps: number[];
  /** The image's bytes when the page is cross-origin isolated (else rows travel as transferred buffers). */
  shared: SharedArrayBuffer | null;
}

export interface TreeRequest {
  type: 'tree';
  job: number;
  spec: SceneSpec;
  opts: TraceOptions;
  w: number;
  h: number;
  x: number;
  y: number;
}

export type ToWorker = RenderRequest | TreeRequest | { type: 'cancel'; job: number };

export interface WorkerStats {
  rays: number;
  shadowRays: number;
  meshRays: number;
  nodeVisits: number;
  triangleTests: number;
}

export type FromWorker =
  | { type: 'rows'; job: number; y0: number; y1: number; step: number; pixels: ArrayBuffer | null }
  | {
      type: 'done';
      job: number;
      stats: WorkerStats;
      buildMs: number;
      depth: number;
      nodes: number;
      triangles: number;
      ms: number;
    }
  | { type: 'tree'; job: number; nodes: RayNode[] }
  | { type: 'error'; job: number; message: string };
