// The messages between the page and the ray-tracing workers, and the scene spec both sides build the same scene from.
import { degToRad } from '../core';
import type { RayNode, SceneDesc, TraceOptions, V3 } from './raytracer';
import { classicScene, meshScene } from './rtscenes';

/** An orbit around the scene's target: angles in degrees, the distance in scene units. */
export interface Orbit {
  /** Around the vertical axis; 0 looks along −z. */
  yaw: number;
  /** Above the horizon (−89 … 89). */
  pitch: number;
  dist: number;
}

/** A small description of a scene: the worker builds the scene (and its mesh) itself, so no big buffer is sent. */
export interface SceneSpec {
  preset: 'classic' | 'mesh';
  triangles: number;
  areaLight: boolean;
  lightSize: number;
  /** Moves the preset's camera on its orbit (the mesh and its tree stay). */
  orbit?: Orbit;
}

/** The preset's camera, or the orbit's: the eye at dist from the target, yaw and pitch in degrees. */
export function cameraOf(s: SceneSpec, scene: SceneDesc): SceneDesc['camera'] {
  const o = s.orbit;
  if (o === undefined) return scene.camera;
  const { target } = scene.camera;
  const yaw = degToRad(o.yaw);
  const pitch = degToRad(Math.max(-89, Math.min(89, o.pitch)));
  const eye: V3 = [
    target[0] + o.dist * Math.sin(yaw) * Math.cos(pitch),
    target[1] + o.dist * Math.sin(pitch),
    target[2] + o.dist * Math.cos(yaw) * Math.cos(pitch),
  ];
  return { ...scene.camera, eye };
}

/** The orbit that gives the preset's own camera (the starting point of a drag). */
export function orbitOf(camera: SceneDesc['camera']): Orbit {
  const dx = camera.eye[0] - camera.target[0];
  const dy = camera.eye[1] - camera.target[1];
  const dz = camera.eye[2] - camera.target[2];
  const dist = Math.hypot(dx, dy, dz);
  return {
    yaw: (Math.atan2(dx, dz) * 180) / Math.PI,
    pitch: (Math.asin(dy / dist) * 180) / Math.PI,
    dist,
  };
}

export function buildScene(s: SceneSpec): SceneDesc {
  const scene =
    s.preset === 'mesh' ? meshScene(s.triangles) : classicScene(s.triangles, s.areaLight, s.lightSize);
  return { ...scene, camera: cameraOf(s, scene) };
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
  /** Block sizes of the passes before 'done', the last one the finest (e.g. [8, 1]; [8] while dragging). */
  steps: number[];
  /** Samples per pixel to accumulate after 'done' while nothing changes (1: none). */
  samples: number;
  /** The image's bytes when the page is cross-origin isolated (else rows travel as transferred buffers). */
  shared: SharedArrayBuffer | null;
  /**
   * Int32 [0]: the page's current job number, shared when cross-origin isolated, so that a worker sees a
   * cancel in the middle of a band; without it, the worker lets messages in every few milliseconds.
   */
  generation: SharedArrayBuffer | null;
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
  | {
      type: 'rows';
      job: number;
      y0: number;
      y1: number;
      step: number;
      pass: number;
      pixels: ArrayBuffer | null;
    }
  | {
      type: 'done';
      job: number;
      stats: WorkerStats;
      /** The build time of the worker's tree (built for this job or an earlier one with the same scene). */
      buildMs: number;
      depth: number;
      nodes: number;
      triangles: number;
      /** Tracing time of this worker, without the build. */
      ms: number;
    }
  /** A worker finished accumulation pass `pass` (the image then has pass + 1 samples per pixel). */
  | { type: 'pass'; job: number; pass: number }
  | { type: 'tree'; job: number; nodes: RayNode[] }
  | { type: 'error'; job: number; message: string };
