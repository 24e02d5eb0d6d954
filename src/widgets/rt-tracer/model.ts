// The "Ray tracer" model: the parameter table and the scene spec and trace options it gives the workers.
import { radToDeg } from '../../core';
import { bool, choice, int, num, type ParamValues } from '../../services/params';
import type { TraceOptions } from '../../render/raytracer';
import type { SceneSpec } from '../../render/rtjob';

export const TRIS = ['0', '1000', '10000', '100000', '300000'] as const;
export const params = {
  res: int(120, 48, 400, 'res'),
  tris: choice(TRIS, '1000', 'tris'),
  accel: choice(['brute', 'bvh', 'kd'] as const, 'bvh', 'accel'),
  shadows: bool(true, 'shadows'),
  offset: num(0.0001, 0, 0.01, 'offset', 0.0001),
  reflection: bool(true, 'reflection'),
  kr: num(1, 0, 1, 'kr', 0.05),
  depth: int(4, 0, 8, 'depth'),
  refraction: bool(true, 'refraction'),
  ior: num(1.5, 1, 2.5, 'ior', 0.01),
  fresnel: choice(['off', 'schlick', 'exact'] as const, 'schlick', 'fresnel'),
  light: choice(['point', 'area'] as const, 'point', 'light'),
  lightSize: num(0.8, 0.1, 2, 'lightSize', 0.05),
  lightSamples: int(3, 1, 8, 'lightSamples'),
  spp: choice(['1', '4', '9'] as const, '1', 'spp'),
  // The pixel whose ray tree is shown (image coordinates, y down).
  tx: int(60, 0, 399, 'tx'),
  ty: int(70, 0, 399, 'ty'),
} as const;
export type Params = ParamValues<typeof params>;

/** Keys that only change which ray tree is shown, not the picture. */
export const VIEW_ONLY = new Set<keyof Params>(['tx', 'ty']);

export function specOf(p: Params): SceneSpec {
  return {
    preset: 'classic',
    triangles: Number(p.tris),
    areaLight: p.light === 'area',
    lightSize: p.lightSize,
  };
}

export function optionsOf(p: Params): TraceOptions {
  return {
    accel: p.accel,
    strategy: 'sah',
    shadows: p.shadows,
    shadowOffset: p.offset,
    lightSamples: p.light === 'area' ? p.lightSamples : 1,
    reflection: p.reflection,
    reflectScale: p.kr,
    refraction: p.refraction,
    ior: p.ior,
    maxDepth: p.depth,
    fresnel: p.fresnel,
    spp: Number(p.spp),
  };
}

/** Snell's law numbers for the glass: critical angle and Schlick's R0 (entering from air). */
export function snellNumbers(ior: number): { critical: number; r0: number } {
  return { critical: radToDeg(Math.asin(1 / ior)), r0: ((1 - ior) / (1 + ior)) ** 2 };
}
