// The core API (../shared/CORE_API.md): pure TypeScript, no DOM, no canvas, no globals.
export { requireFinite, requireInt, requireFiniteVec } from './errors';
export * from './raytrace/intersect';
export * from './raytrace/bvh';
export * from './raytrace/optics';
export { mulberry32 } from './raytrace/prng';
export type { Vec3 } from './raytrace/vec';
