// The "Triangles with edge functions" model: parameters, both triangles' pixels, the shared-edge check, the probe's values.
import { bool, choice, int, type ParamValues } from '../../services/params';
import { barycentric, edgeFunctions, rasterizeTriangle, type Pixel, type TriangleEdges } from '../../core';

export const W = 16;
export const H = 12;
export const EDGE_VIEWS = ['none', 'AB', 'BC', 'CA'] as const;

export const params = {
  ax: int(2, 0, W - 1, 'ax'),
  ay: int(2, 0, H - 1, 'ay'),
  bx: int(12, 0, W - 1, 'bx'),
  by: int(6, 0, H - 1, 'by'),
  cx: int(5, 0, W - 1, 'cx'),
  cy: int(10, 0, H - 1, 'cy'),
  // The neighbour (B, A, D) shares the edge AB.
  pair: bool(true, 'pair'),
  dx: int(9, 0, W - 1, 'dx'),
  dy: int(0, 0, H - 1, 'dy'),
  edge: choice(EDGE_VIEWS, 'AB', 'edge'),
  px: int(7, 0, W - 1, 'px'),
  py: int(4, 0, H - 1, 'py'),
} as const;
export type Params = ParamValues<typeof params>;

export interface TriangleModel {
  first: TriangleEdges;
  second: TriangleEdges | null;
  pixels1: Pixel[];
  pixels2: Pixel[];
  /** Pixels both triangles set (the fill rule makes this empty). */
  twice: Pixel[];
  /** Samples exactly on the shared edge AB, strictly between A and B, and which triangle sets each (0: neither). */
  onShared: { p: Pixel; owner: 1 | 2 | 0 }[];
}

const key = (p: Pixel): string => `${p[0]},${p[1]}`;

export function triangleModel(p: Params): TriangleModel {
  const A = [p.ax, p.ay];
  const B = [p.bx, p.by];
  const C = [p.cx, p.cy];
  const D = [p.dx, p.dy];
  const first = edgeFunctions(A, B, C);
  const pixels1 = rasterizeTriangle(A, B, C);
  const second = p.pair ? edgeFunctions(B, A, D) : null;
  const pixels2 = p.pair ? rasterizeTriangle(B, A, D) : [];
  const in1 = new Set(pixels1.map(key));
  const in2 = new Set(pixels2.map(key));
  const twice = pixels2.filter((q) => in1.has(q.join(',')));
  const onShared: TriangleModel['onShared'] = [];
  const [e] = first.edges;
  for (let x = Math.min(p.ax, p.bx); x <= Math.max(p.ax, p.bx); x++) {
    for (let y = Math.min(p.ay, p.by); y <= Math.max(p.ay, p.by); y++) {
      if (e.A * x + e.B * y + e.C !== 0 || (x === p.ax && y === p.ay) || (x === p.bx && y === p.by)) continue;
      const k = `${x},${y}`;
      onShared.push({ p: [x, y], owner: in1.has(k) ? 1 : in2.has(k) ? 2 : 0 });
    }
  }
  return { first, second, pixels1, pixels2, twice, onShared };
}

/** Edge values, barycentric weights (null for a degenerate triangle) and inside verdict of the probe sample. */
export function probe(
  t: TriangleEdges,
  p: Params,
): { e: [number, number, number]; bary: [number, number, number] | null } {
  const e = t.edges.map((f) => f.A * p.px + f.B * p.py + f.C + 0) as [number, number, number];
  const bary =
    t.winding === 'degenerate' ? null : barycentric([p.ax, p.ay], [p.bx, p.by], [p.cx, p.cy], [p.px, p.py]);
  return { e, bary };
}
