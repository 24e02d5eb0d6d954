// The painter's algorithm: polygons sorted back to front by a depth key and painted over each other, where
// that order fails (cyclic overlap, piercing, overlapping depth ranges), and the remedy, splitting polygons
// along each other's planes (a BSP tree) so that a back-to-front order exists.
import { requireFinite } from './errors';
import type { Pixel } from './raster/exact';
import { rasterizeTriangle } from './raster/triangle';
import type { DepthTriangle, DepthVertex } from './zbuffer';

/** A convex planar polygon seen orthographically: screen x, y (pixels, y up) and eye distance per vertex. */
export type DepthPolygon = readonly DepthVertex[];

/** Which distance stands for a polygon when sorting: its farthest vertex, its nearest, or the mean. */
export type DepthKey = 'farthest' | 'nearest' | 'centroid';

/** One painting step: the polygon painted and the pixels it covers (all overwritten). */
export interface PaintStep {
  /** 0 for the first polygon painted (the farthest by the key). */
  order: number;
  polygon: number;
  key: number;
  pixels: Pixel[];
}

function checkPolygon(p: DepthPolygon, name: string): void {
  if (p.length < 3) throw new RangeError(`${name} needs at least 3 vertices, got ${p.length}`);
  p.forEach((v, i) => {
    requireFinite(`${name}[${i}].x`, v[0]);
    requireFinite(`${name}[${i}].y`, v[1]);
    requireFinite(`${name}[${i}].distance`, v[2]);
  });
}

/** The polygon's sort key: max, min or mean of its vertex distances. */
export function depthKey(p: DepthPolygon, key: DepthKey): number {
  checkPolygon(p, 'polygon');
  const d = p.map((v) => v[2]);
  if (key === 'farthest') return Math.max(...d);
  if (key === 'nearest') return Math.min(...d);
  return d.reduce((a, b) => a + b, 0) / d.length;
}

/** Indices back to front: largest key first; equal keys keep the list order (a stable sort, n log n). */
export function painterOrder(polygons: readonly DepthPolygon[], key: DepthKey): number[] {
  const keys = polygons.map((p) => depthKey(p, key));
  return polygons.map((_, i) => i).sort((i, j) => (keys[j] ?? 0) - (keys[i] ?? 0) || i - j);
}

/** The fan a0 a1 a2, a0 a2 a3, …: the triangles of a convex polygon. */
export function polygonTriangles(p: DepthPolygon): DepthTriangle[] {
  checkPolygon(p, 'polygon');
  const out: DepthTriangle[] = [];
  const a = p[0] as DepthVertex;
  for (let i = 1; i + 1 < p.length; i++) out.push({ a, b: p[i] as DepthVertex, c: p[i + 1] as DepthVertex });
  return out;
}

/** The pixels inside the grid a convex polygon covers (its fan, each pixel once by the fill rule). */
export function polygonPixels(p: DepthPolygon, width: number, height: number): Pixel[] {
  const out: Pixel[] = [];
  for (const t of polygonTriangles(p)) {
    for (const px of rasterizeTriangle(t.a, t.b, t.c)) {
      if (px[0] >= 0 && px[1] >= 0 && px[0] < width && px[1] < height) out.push(px);
    }
  }
  return out;
}

/** Painting in the given order (indices into `polygons`), each polygon's pixels overwriting what was there. */
export function* paintSteps(
  polygons: readonly DepthPolygon[],
  order: readonly number[],
  key: DepthKey,
  width: number,
  height: number,
): Generator<PaintStep> {
  for (let k = 0; k < order.length; k++) {
    const i = order[k] ?? 0;
    const p = polygons[i];
    if (p === undefined) throw new RangeError(`the order names polygon ${i}, which does not exist`);
    yield { order: k, polygon: i, key: depthKey(p, key), pixels: polygonPixels(p, width, height) };
  }
}

/** The painter's picture: per pixel (row-major from y = 0) the index of the polygon painted last, −1 none. */
export function paintOwners(
  steps: Iterable<PaintStep>,
  width: number,
  height: number,
  owners: readonly number[] = [],
): Int32Array {
  const owner = new Int32Array(width * height).fill(-1);
  for (const s of steps) {
    const id = owners[s.polygon] ?? s.polygon;
    for (const [x, y] of s.pixels) owner[y * width + x] = id;
  }
  return owner;
}

/** The plane A·x + B·y + C·d + D = 0 through a polygon (Newell's method, robust for any convex polygon). */
export function polygonPlane(p: DepthPolygon): [number, number, number, number] {
  checkPolygon(p, 'polygon');
  let A = 0;
  let B = 0;
  let C = 0;
  let cx = 0;
  let cy = 0;
  let cz = 0;
  for (let i = 0; i < p.length; i++) {
    const u = p[i] as DepthVertex;
    const v = p[(i + 1) % p.length] as DepthVertex;
    A += (u[1] - v[1]) * (u[2] + v[2]);
    B += (u[2] - v[2]) * (u[0] + v[0]);
    C += (u[0] - v[0]) * (u[1] + v[1]);
    cx += u[0];
    cy += u[1];
    cz += u[2];
  }
  const len = Math.hypot(A, B, C);
  if (len === 0) throw new RangeError('the polygon has no plane: its vertices are collinear');
  A /= len;
  B /= len;
  C /= len;
  const n = p.length;
  return [A, B, C, -(A * cx + B * cy + C * cz) / n];
}

const EPS = 1e-9;

function side(plane: readonly number[], v: DepthVertex): number {
  return (plane[0] ?? 0) * v[0] + (plane[1] ?? 0) * v[1] + (plane[2] ?? 0) * v[2] + (plane[3] ?? 0);
}

/**
 * Splits a convex polygon by a plane: the part with side ≥ 0 ('positive') and the part with side ≤ 0
 * ('negative'), either null when empty; the cut points are shared by both parts (so they tile the original).
 */
export function splitPolygon(
  p: DepthPolygon,
  plane: readonly [number, number, number, number],
): { positive: DepthVertex[] | null; negative: DepthVertex[] | null } {
  checkPolygon(p, 'polygon');
  const pos: DepthVertex[] = [];
  const neg: DepthVertex[] = [];
  for (let i = 0; i < p.length; i++) {
    const u = p[i] as DepthVertex;
    const v = p[(i + 1) % p.length] as DepthVertex;
    const su = side(plane, u);
    const sv = side(plane, v);
    if (su >= -EPS) pos.push(u);
    if (su <= EPS) neg.push(u);
    if ((su > EPS && sv < -EPS) || (su < -EPS && sv > EPS)) {
      const t = su / (su - sv);
      const cut: DepthVertex = [u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1]), u[2] + t * (v[2] - u[2])];
      pos.push(cut);
      neg.push(cut);
    }
  }
  return { positive: pos.length >= 3 ? pos : null, negative: neg.length >= 3 ? neg : null };
}

/** A polygon's place in the side of a plane: entirely on one side, in it, or across it. */
function classify(
  p: DepthPolygon,
  plane: readonly number[],
): 'positive' | 'negative' | 'coplanar' | 'spanning' {
  let pos = false;
  let neg = false;
  for (const v of p) {
    const s = side(plane, v);
    if (s > EPS) pos = true;
    else if (s < -EPS) neg = true;
  }
  return pos && neg ? 'spanning' : pos ? 'positive' : neg ? 'negative' : 'coplanar';
}

/** The result of ordering by a BSP tree: the pieces (split polygons), each piece's source, and how many cuts. */
interface BspOrder {
  pieces: DepthVertex[][];
  /** The polygon each piece came from. */
  source: number[];
  /** Piece indices back to front for the orthographic eye (looking towards larger distances). */
  order: number[];
  splits: number;
}

/**
 * Builds a BSP tree (each node's plane the first polygon's, the others split along it) and lists the pieces
 * back to front for an eye at distance −∞: at every node the side away from the eye first, then the node's
 * own polygons, then the side towards the eye.
 */
export function bspOrder(polygons: readonly DepthPolygon[]): BspOrder {
  polygons.forEach((p, i) => checkPolygon(p, `polygon ${i}`));
  const pieces: DepthVertex[][] = [];
  const source: number[] = [];
  let splits = 0;
  const add = (p: readonly DepthVertex[], src: number): number => {
    pieces.push([...p]);
    source.push(src);
    return pieces.length - 1;
  };
  const order: number[] = [];
  const build = (items: number[]): void => {
    const [first, ...rest] = items;
    if (first === undefined) return;
    const plane = polygonPlane(pieces[first] as DepthVertex[]);
    const here = [first];
    const pos: number[] = [];
    const neg: number[] = [];
    for (const i of rest) {
      const p = pieces[i] as DepthVertex[];
      const c = classify(p, plane);
      if (c === 'coplanar') here.push(i);
      else if (c === 'positive') pos.push(i);
      else if (c === 'negative') neg.push(i);
      else {
        const { positive, negative } = splitPolygon(p, plane);
        splits++;
        if (positive !== null) pos.push(add(positive, source[i] ?? i));
        if (negative !== null) neg.push(add(negative, source[i] ?? i));
      }
    }
    // As d → −∞ the side value tends to −C·∞: the eye is on the positive side when C < 0.
    const eyePositive = plane[2] < 0;
    build(eyePositive ? neg : pos);
    order.push(...here);
    build(eyePositive ? pos : neg);
  };
  build(polygons.map((p, i) => add(p, i)));
  return { pieces, source, order, splits };
}
