// The rasterisation part of the core: lines, polygon scanline fill, triangles, and their step traces.
export { type Pixel, orientSign, MAX_COORD } from './exact';
export {
  bresenhamPseudoCode,
  BRESENHAM_LINE,
  type BresenhamSetup,
  type LineStep,
  bresenhamSetup,
  bresenhamSteps,
  bresenhamLine,
  bruteForceLine,
  type WuPixel,
  wuLine,
} from './bresenham';
export {
  type Polygon,
  type Span,
  type Fraction,
  type EdgeTableEntry,
  type HorizontalEdge,
  type EdgeTable,
  type AetRow,
  type ScanlinePair,
  type ScanlineStep,
  scanlineEdgeTable,
  scanlineSteps,
  scanlineFill,
} from './scanline';
export {
  type RasterPoint,
  type EdgeKind,
  type EdgeFunction,
  type TriangleEdges,
  type EdgeVerdict,
  type TriangleSample,
  edgeFunctions,
  barycentric,
  rasterizeTriangle,
  triangleSamples,
} from './triangle';
