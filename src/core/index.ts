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
export * from './raster/columns';
export * from './raster/gouraud';
