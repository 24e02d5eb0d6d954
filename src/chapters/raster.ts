// The rasterisation chapter's widgets (loaded lazily).
import { rasterImages } from '../widgets/raster-images/view';
import { rasterBresenham } from '../widgets/raster-bresenham/view';
import { rasterScanline } from '../widgets/raster-scanline/view';
import { rasterLines } from '../widgets/raster-lines/view';
import { rasterTriangles } from '../widgets/raster-triangles/view';
import { rasterGouraud } from '../widgets/raster-gouraud/view';
import { rasterAntialias } from '../widgets/raster-antialias/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  images: rasterImages,
  lines: rasterLines,
  bresenham: rasterBresenham,
  antialias: rasterAntialias,
  scanline: rasterScanline,
  gouraud: rasterGouraud,
  triangles: rasterTriangles,
};
