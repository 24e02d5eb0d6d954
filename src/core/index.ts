// The core API (../shared/CORE_API.md): pure TypeScript, no DOM, no canvas, no globals.
export { requireFinite, requireInt, requireFiniteVec } from './errors';
export { pixelAddress, pixelAtByte } from './image';
export type { PixelAddress } from './image';
export * from './colour';
export * from './transform';
export * from './viewing';
export * from './shading';
export * from './texture';
export * from './raster';
export * from './raytrace/intersect';
export { buildBVH } from './raytrace/bvh';
export type { BVH, BVHNodeInfo, BVHOptions } from './raytrace/bvh';
export { intersectBruteForce } from './raytrace/soup';
export type { Hit, TraversalStats } from './raytrace/soup';
export { buildKdTree } from './raytrace/kdtree';
export type { KdTree, KdTreeOptions } from './raytrace/kdtree';
export * from './raytrace/optics';
export { mulberry32 } from './raytrace/prng';
