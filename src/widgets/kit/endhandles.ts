// The start and end handles of a line on a pixel grid, for the raster widgets that drag a line's ends.
import type { PixelGrid } from '../../render/pixelgrid';
import type { Ends } from './ends';

/** Sets the grid's two handles (`start`, `end`) at the line's ends, labelled by `label`. */
export function setEndHandles(
  grid: PixelGrid,
  e: Ends,
  label: (end: 'start' | 'end', x: number, y: number) => string,
  step?: number,
): void {
  grid.setHandles([
    { id: 'start', x: e.x0, y: e.y0, step, label: label('start', e.x0, e.y0) },
    { id: 'end', x: e.x1, y: e.y1, step, label: label('end', e.x1, e.y1) },
  ]);
}
