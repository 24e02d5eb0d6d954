// "Save as PNG" for a canvas that is not on a figure surface yet: the surface's own button (render/surface.ts).
export { savePngButton } from '../../render/surface';
