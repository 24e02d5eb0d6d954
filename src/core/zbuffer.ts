// The z-buffer as the lecture states it, fragment by fragment: both depth conventions (the summary's "larger z
// is nearer, start at −∞" and OpenGL's NDC depth "smaller is nearer, start at 1"), a trace for the widget and
// the quiz, and the plain result.
import { requireFinite, requireInt } from './errors';
import { barycentric, rasterizeTriangle } from './raster/triangle';

/**
 * 'summary': the stored value is the camera-space z = −distance (the camera looks down −z), so larger is
 * nearer; the buffer starts at −∞ and a fragment passes when its z is larger. 'opengl': the stored value is
 * the depth (distance − near) / (far − near) in [0, 1] (an orthographic view's NDC z mapped to [0, 1]), so
 * smaller is nearer; the buffer starts at 1 and a fragment passes when its depth is smaller (GL_LESS).
 */
export type DepthConvention = 'summary' | 'opengl';

/** A vertex on the pixel grid: x, y in pixels (y up) and its distance from the eye along the view axis. */
export type DepthVertex = readonly [x: number, y: number, distance: number];

/** A triangle seen orthographically: its distance is affine over the screen, so it is interpolated linearly. */
export interface DepthTriangle {
  a: DepthVertex;
  b: DepthVertex;
  c: DepthVertex;
}

/** The eye distances the view keeps (every fragment must lie strictly between them). */
export interface DepthRange {
  near: number;
  far: number;
}

/** One fragment of the z-buffer loop: the incoming value, the stored one, the test and its outcome. */
export interface ZStep {
  /** Position of this fragment in the whole trace (0-based). */
  index: number;
  /** The triangle it belongs to (its index in the list, drawn in list order). */
  tri: number;
  x: number;
  y: number;
  distance: number;
  /** The value the fragment would store, in the convention's form. */
  incoming: number;
  /** The value in the depth buffer before the test. */
  stored: number;
  /** The depth test's outcome: passed means colour and depth are written. */
  pass: boolean;
}

export interface ZBufferResult {
  width: number;
  height: number;
  /** Per pixel (row-major from y = 0, x fastest) the triangle that owns it, −1 where none. */
  owner: Int32Array;
  /** Per pixel the stored value in the convention's form (the clear value where nothing was drawn). */
  depth: Float64Array;
}

/** The value the depth buffer starts at: −∞ in the summary's form, 1 for OpenGL's depth. */
export function depthClearValue(convention: DepthConvention): number {
  return convention === 'summary' ? Number.NEGATIVE_INFINITY : 1;
}

/** The value stored for an eye distance: −distance (summary) or (distance − near)/(far − near) (OpenGL). */
export function storedDepth(distance: number, convention: DepthConvention, range: DepthRange): number {
  requireFinite('distance', distance);
  if (convention === 'summary') return 0 - distance;
  return (distance - range.near) / (range.far - range.near);
}

/** The depth test: strictly nearer passes (an equal value fails, so the first drawn keeps a tie). */
export function depthPasses(incoming: number, stored: number, convention: DepthConvention): boolean {
  return convention === 'summary' ? incoming > stored : incoming < stored;
}

function checkRange(range: DepthRange): void {
  requireFinite('range.near', range.near);
  requireFinite('range.far', range.far);
  if (!(range.near < range.far)) {
    throw new RangeError(`near must be less than far, got near ${range.near} and far ${range.far}`);
  }
}

function checkGrid(width: number, height: number): void {
  requireInt('width', width);
  requireInt('height', height);
  if (width < 1 || height < 1 || width > 4096 || height > 4096) {
    throw new RangeError(`the grid must be 1 to 4096 pixels per side, got ${width} × ${height}`);
  }
}

/**
 * The fragments of one triangle inside the grid, in the rasteriser's order (by y, then x), with their eye
 * distance interpolated by barycentric weights. A degenerate triangle has none.
 */
export function triangleFragments(
  t: DepthTriangle,
  width: number,
  height: number,
  range: DepthRange,
): Array<{ x: number; y: number; distance: number }> {
  for (const [name, v] of [
    ['a', t.a],
    ['b', t.b],
    ['c', t.c],
  ] as const) {
    requireFinite(`${name}.distance`, v[2]);
    if (!(v[2] > range.near && v[2] < range.far)) {
      throw new RangeError(
        `every distance must lie between near ${range.near} and far ${range.far}, got ${v[2]} at ${name}`,
      );
    }
  }
  const pixels = rasterizeTriangle(t.a, t.b, t.c);
  const out: Array<{ x: number; y: number; distance: number }> = [];
  for (const [x, y] of pixels) {
    if (x < 0 || y < 0 || x >= width || y >= height) continue;
    const [wa, wb, wc] = barycentric(t.a, t.b, t.c, [x, y]);
    out.push({ x, y, distance: wa * t.a[2] + wb * t.b[2] + wc * t.c[2] });
  }
  return out;
}

/**
 * The z-buffer loop: triangles in list order, each one's fragments in rasteriser order; yields every
 * fragment with the stored value before its test. Fresh objects each step.
 */
export function* zBufferSteps(
  triangles: readonly DepthTriangle[],
  width: number,
  height: number,
  convention: DepthConvention,
  range: DepthRange,
): Generator<ZStep> {
  checkGrid(width, height);
  checkRange(range);
  const depth = new Float64Array(width * height).fill(depthClearValue(convention));
  let index = 0;
  for (let tri = 0; tri < triangles.length; tri++) {
    const t = triangles[tri];
    if (t === undefined) continue;
    for (const f of triangleFragments(t, width, height, range)) {
      const p = f.y * width + f.x;
      const incoming = storedDepth(f.distance, convention, range);
      const stored = depth[p] ?? 0;
      const pass = depthPasses(incoming, stored, convention);
      if (pass) depth[p] = incoming;
      yield { index: index++, tri, x: f.x, y: f.y, distance: f.distance, incoming, stored, pass };
    }
  }
}

/** The buffers after the first `count` steps of a trace (all of them by default). */
export function zBufferAfter(
  steps: readonly ZStep[],
  width: number,
  height: number,
  convention: DepthConvention,
  count = steps.length,
): ZBufferResult {
  checkGrid(width, height);
  const owner = new Int32Array(width * height).fill(-1);
  const depth = new Float64Array(width * height).fill(depthClearValue(convention));
  const n = Math.max(0, Math.min(count, steps.length));
  for (let i = 0; i < n; i++) {
    const s = steps[i];
    if (s === undefined || !s.pass) continue;
    const p = s.y * width + s.x;
    owner[p] = s.tri;
    depth[p] = s.incoming;
  }
  return { width, height, owner, depth };
}

/** The z-buffer's picture: which triangle owns each pixel, and the depth buffer at the end. */
export function zBuffer(
  triangles: readonly DepthTriangle[],
  width: number,
  height: number,
  convention: DepthConvention,
  range: DepthRange,
): ZBufferResult {
  return zBufferAfter(
    [...zBufferSteps(triangles, width, height, convention, range)],
    width,
    height,
    convention,
  );
}
