// Clipping: Cohen-Sutherland for lines and Sutherland-Hodgman for polygons in 2D (with step traces), and a flat, allocation-free Sutherland-Hodgman against one plane in homogeneous clip space.
import { requireFinite } from './errors';

/** An axis-aligned clip window [xmin, xmax] x [ymin, ymax] (y up, as the lecture's figures). */
export interface ClipRect {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

type P2 = readonly [number, number];

/** The outcode bits in the lecture's order: top, bottom, right, left (bit 3 … bit 0). */
export const OUT_LEFT = 1;
export const OUT_RIGHT = 2;
export const OUT_BOTTOM = 4;
export const OUT_TOP = 8;

function readRect(r: ClipRect): ClipRect {
  for (const k of ['xmin', 'xmax', 'ymin', 'ymax'] as const) requireFinite(k, r[k]);
  if (!(r.xmin < r.xmax) || !(r.ymin < r.ymax))
    throw new RangeError('the clip window needs xmin < xmax and ymin < ymax');
  return r;
}

/** The 4-bit outcode of a point: which of the four half planes outside the window it lies in. */
export function outcode(x: number, y: number, r: ClipRect): number {
  let c = 0;
  if (x < r.xmin) c |= OUT_LEFT;
  else if (x > r.xmax) c |= OUT_RIGHT;
  if (y < r.ymin) c |= OUT_BOTTOM;
  else if (y > r.ymax) c |= OUT_TOP;
  return c;
}

/** The outcode as the lecture writes it: four bits top, bottom, right, left. */
export function outcodeBits(c: number): string {
  return c.toString(2).padStart(4, '0');
}

/** One step of Cohen-Sutherland. */
export interface CohenSutherlandStep {
  /** The current segment and the end points' outcodes. */
  p0: [number, number];
  p1: [number, number];
  code0: number;
  code1: number;
  /**
   * 'accept': both codes 0 (trivially inside); 'reject': code0 & code1 != 0 (both beyond one edge);
   * 'clip': the end point `which` moved onto the window edge `edge` (a bit of its code).
   */
  action: 'accept' | 'reject' | 'clip';
  which?: 0 | 1;
  edge?: number;
  /** The segment after this step (for 'clip'). */
  next0?: [number, number];
  next1?: [number, number];
}

/**
 * Cohen-Sutherland line clipping, step by step: compute both outcodes; accept when both are 0, reject when
 * their AND is not 0, otherwise move an outside end point (the first one with a non-zero code) onto the edge
 * of its highest set bit (top, bottom, right, left) and repeat. Ends with an 'accept' or a 'reject' step.
 */
export function* cohenSutherlandSteps(a: P2, b: P2, rect: ClipRect): Generator<CohenSutherlandStep> {
  const r = readRect(rect);
  let x0 = requireFinite('x0', a[0]);
  let y0 = requireFinite('y0', a[1]);
  let x1 = requireFinite('x1', b[0]);
  let y1 = requireFinite('y1', b[1]);
  // At most 4 clips per end point: each clip clears a bit for good.
  for (let guard = 0; guard < 10; guard++) {
    const c0 = outcode(x0, y0, r);
    const c1 = outcode(x1, y1, r);
    const base = { p0: [x0, y0] as [number, number], p1: [x1, y1] as [number, number], code0: c0, code1: c1 };
    if ((c0 | c1) === 0) {
      yield { ...base, action: 'accept' };
      return;
    }
    if ((c0 & c1) !== 0) {
      yield { ...base, action: 'reject' };
      return;
    }
    const which: 0 | 1 = c0 !== 0 ? 0 : 1;
    const c = which === 0 ? c0 : c1;
    let x: number;
    let y: number;
    let edge: number;
    // Intersections from the original end points of the current segment (both lie on the line).
    if (c & OUT_TOP) {
      edge = OUT_TOP;
      y = r.ymax;
      x = x0 + ((x1 - x0) * (r.ymax - y0)) / (y1 - y0);
    } else if (c & OUT_BOTTOM) {
      edge = OUT_BOTTOM;
      y = r.ymin;
      x = x0 + ((x1 - x0) * (r.ymin - y0)) / (y1 - y0);
    } else if (c & OUT_RIGHT) {
      edge = OUT_RIGHT;
      x = r.xmax;
      y = y0 + ((y1 - y0) * (r.xmax - x0)) / (x1 - x0);
    } else {
      edge = OUT_LEFT;
      x = r.xmin;
      y = y0 + ((y1 - y0) * (r.xmin - x0)) / (x1 - x0);
    }
    if (which === 0) {
      x0 = x;
      y0 = y;
    } else {
      x1 = x;
      y1 = y;
    }
    yield { ...base, action: 'clip', which, edge, next0: [x0, y0], next1: [x1, y1] };
  }
  throw new RangeError('Cohen-Sutherland did not converge (non-finite intersection)');
}

/** The visible part of the segment a–b inside the window, or null when nothing is visible. */
export function cohenSutherland(a: P2, b: P2, rect: ClipRect): [[number, number], [number, number]] | null {
  let last: CohenSutherlandStep | undefined;
  for (const s of cohenSutherlandSteps(a, b, rect)) last = s;
  if (last === undefined || last.action !== 'accept') return null;
  return [last.p0, last.p1];
}

/** The clip edges of a window in the order Sutherland-Hodgman visits them: left, right, bottom, top. */
export type ClipEdge = 'left' | 'right' | 'bottom' | 'top';
const CLIP_EDGES: readonly ClipEdge[] = ['left', 'right', 'bottom', 'top'];

function signedDistance(edge: ClipEdge, p: P2, r: ClipRect): number {
  switch (edge) {
    case 'left':
      return p[0] - r.xmin;
    case 'right':
      return r.xmax - p[0];
    case 'bottom':
      return p[1] - r.ymin;
    case 'top':
      return r.ymax - p[1];
  }
}

/** What one polygon edge s -> p contributes against one clip edge (the lecture's four cases). */
export interface HodgmanCase {
  s: [number, number];
  p: [number, number];
  /** 'in-in' emits p; 'in-out' emits the intersection; 'out-out' nothing; 'out-in' the intersection and p. */
  kind: 'in-in' | 'in-out' | 'out-out' | 'out-in';
  emitted: [number, number][];
}

/** One pass of Sutherland-Hodgman: the polygon clipped against one window edge. */
export interface HodgmanStep {
  edge: ClipEdge;
  input: [number, number][];
  cases: HodgmanCase[];
  output: [number, number][];
}

/** The point where s–p crosses the edge, interpolated from the inside end so shared edges agree exactly. */
function intersectEdge(s: P2, ds: number, p: P2, dp: number): [number, number] {
  if (ds >= 0) {
    const t = ds / (ds - dp);
    return [s[0] + t * (p[0] - s[0]), s[1] + t * (p[1] - s[1])];
  }
  const t = dp / (dp - ds);
  return [p[0] + t * (s[0] - p[0]), p[1] + t * (s[1] - p[1])];
}

/**
 * Sutherland-Hodgman polygon clipping against the window, one pass per edge (left, right, bottom, top).
 * A vertex on an edge counts as inside. Any polygon of >= 3 vertices (a concave one may come out with
 * degenerate connecting edges along the window, as the algorithm does); an empty result ends the passes.
 */
export function* sutherlandHodgmanSteps(polygon: readonly P2[], rect: ClipRect): Generator<HodgmanStep> {
  const r = readRect(rect);
  if (polygon.length < 3) throw new RangeError('a polygon needs at least 3 vertices');
  let poly: [number, number][] = polygon.map((p, i) => [
    requireFinite(`polygon[${i}].x`, p[0]),
    requireFinite(`polygon[${i}].y`, p[1]),
  ]);
  for (const edge of CLIP_EDGES) {
    const input = poly;
    const output: [number, number][] = [];
    const cases: HodgmanCase[] = [];
    for (let i = 0; i < input.length; i++) {
      const s = input[(i + input.length - 1) % input.length] ?? [0, 0];
      const p = input[i] ?? [0, 0];
      const ds = signedDistance(edge, s, r);
      const dp = signedDistance(edge, p, r);
      const emitted: [number, number][] = [];
      let kind: HodgmanCase['kind'];
      if (ds >= 0 && dp >= 0) {
        kind = 'in-in';
        emitted.push([p[0], p[1]]);
      } else if (ds >= 0) {
        kind = 'in-out';
        emitted.push(intersectEdge(s, ds, p, dp));
      } else if (dp >= 0) {
        kind = 'out-in';
        emitted.push(intersectEdge(s, ds, p, dp), [p[0], p[1]]);
      } else kind = 'out-out';
      output.push(...emitted);
      cases.push({ s: [s[0], s[1]], p: [p[0], p[1]], kind, emitted });
    }
    yield { edge, input, cases, output };
    poly = output;
    if (poly.length === 0) return;
  }
}

/** The polygon clipped to the window (possibly empty). */
export function sutherlandHodgman(polygon: readonly P2[], rect: ClipRect): [number, number][] {
  let out: [number, number][] = [];
  for (const s of sutherlandHodgmanSteps(polygon, rect)) out = s.output;
  return out;
}

// ---------------------------------------------------------------------------------------------------------
// Homogeneous clip space

/**
 * A clip plane in homogeneous clip space: a point (x, y, z, w) is inside when a·x + b·y + c·z + d·w >= 0.
 * The near plane of the OpenGL view volume is z >= -w, i.e. (0, 0, 1, 1).
 */
type ClipPlane = readonly [number, number, number, number];
export const NEAR_PLANE: ClipPlane = [0, 0, 1, 1];

/**
 * Sutherland-Hodgman against one plane in homogeneous clip space, on flat arrays: `src` holds `count`
 * vertices of `stride` floats, each starting x, y, z, w followed by attributes (colours, normals, …) that are
 * interpolated with the same parameter, linear in clip space as they must be before the divide. Writes the
 * clipped polygon to `dst` (it must not alias src; it needs room for count + 1 vertices when the polygon is
 * convex, 2·count in general, as every crossing adds one) and returns its
 * vertex count (0 when nothing is inside, a polygon of >= 3 otherwise, or fewer when the input was).
 * Intersections are computed from the inside end point, so two triangles sharing an edge get the same new
 * vertex. Allocates nothing.
 */
export function clipPolygonPlane(
  src: ArrayLike<number>,
  count: number,
  stride: number,
  plane: ClipPlane,
  dst: { [i: number]: number; length: number },
): number {
  const [a, b, c, d] = plane;
  let n = 0;
  if (count === 0) return 0;
  let so = (count - 1) * stride;
  let ds = a * (src[so] ?? 0) + b * (src[so + 1] ?? 0) + c * (src[so + 2] ?? 0) + d * (src[so + 3] ?? 0);
  for (let i = 0; i < count; i++) {
    const po = i * stride;
    const dp = a * (src[po] ?? 0) + b * (src[po + 1] ?? 0) + c * (src[po + 2] ?? 0) + d * (src[po + 3] ?? 0);
    if (ds >= 0 !== dp >= 0) {
      // Crossing: from the inside end towards the outside one.
      const io = ds >= 0 ? so : po;
      const oo = ds >= 0 ? po : so;
      const di = ds >= 0 ? ds : dp;
      const dout = ds >= 0 ? dp : ds;
      const t = di / (di - dout);
      const q = n * stride;
      for (let k = 0; k < stride; k++) {
        const vi = src[io + k] ?? 0;
        dst[q + k] = vi + t * ((src[oo + k] ?? 0) - vi);
      }
      n++;
    }
    if (dp >= 0) {
      const q = n * stride;
      for (let k = 0; k < stride; k++) dst[q + k] = src[po + k] ?? 0;
      n++;
    }
    so = po;
    ds = dp;
  }
  return n;
}

/** A readable (allocating) near-plane clipper for the widgets and tests: vertices are [x, y, z, w]. */
export function clipPolygonNear(
  polygon: ReadonlyArray<readonly [number, number, number, number]>,
): [number, number, number, number][] {
  const src = new Float64Array(polygon.length * 4);
  polygon.forEach((p, i) => {
    for (let k = 0; k < 4; k++) src[i * 4 + k] = requireFinite(`polygon[${i}][${k}]`, p[k] ?? NaN);
  });
  const dst = new Float64Array(polygon.length * 2 * 4);
  const n = clipPolygonPlane(src, polygon.length, 4, NEAR_PLANE, dst);
  const out: [number, number, number, number][] = [];
  for (let i = 0; i < n; i++)
    out.push([dst[i * 4] ?? 0, dst[i * 4 + 1] ?? 0, dst[i * 4 + 2] ?? 0, dst[i * 4 + 3] ?? 0]);
  return out;
}

/** One polygon edge s → p against the near plane, with the signed distances d = z + w of its ends. */
export interface NearCase {
  s: [number, number, number, number];
  p: [number, number, number, number];
  ds: number;
  dp: number;
  kind: HodgmanCase['kind'];
  emitted: [number, number, number, number][];
}

/**
 * Sutherland-Hodgman against the near plane z >= -w in clip space, one case per polygon edge (the same
 * arithmetic as clipPolygonPlane: crossings interpolated from the inside end). The emitted vertices, in
 * order, are clipPolygonNear's result.
 */
export function* nearClipSteps(
  polygon: ReadonlyArray<readonly [number, number, number, number]>,
): Generator<NearCase> {
  const q = polygon.map(
    (p, i) => p.map((c, k) => requireFinite(`polygon[${i}][${k}]`, c)) as [number, number, number, number],
  );
  const d = (v: readonly number[]): number => (v[2] ?? 0) + (v[3] ?? 0);
  for (let i = 0; i < q.length; i++) {
    const s = q[(i + q.length - 1) % q.length] ?? [0, 0, 0, 0];
    const p = q[i] ?? [0, 0, 0, 0];
    const ds = d(s);
    const dp = d(p);
    const emitted: [number, number, number, number][] = [];
    let kind: HodgmanCase['kind'];
    const cross = (): [number, number, number, number] => {
      const [inV, outV, di, dout] = ds >= 0 ? [s, p, ds, dp] : [p, s, dp, ds];
      const t = di / (di - dout);
      return inV.map((v, k) => v + t * ((outV[k] ?? 0) - v)) as [number, number, number, number];
    };
    if (ds >= 0 && dp >= 0) {
      kind = 'in-in';
      emitted.push([...p]);
    } else if (ds >= 0) {
      kind = 'in-out';
      emitted.push(cross());
    } else if (dp >= 0) {
      kind = 'out-in';
      emitted.push(cross(), [...p]);
    } else kind = 'out-out';
    yield { s: [...s], p: [...p], ds, dp, kind, emitted };
  }
}
