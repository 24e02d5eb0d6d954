// The core API (../shared/CORE_API.md): pure TypeScript, no DOM, no canvas, no globals.
export { requireFinite, requireInt, requireFiniteVec } from './errors';
export * from './raster';
