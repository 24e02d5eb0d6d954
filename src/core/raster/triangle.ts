// Triangle rasterisation with edge functions and the fill rule, plus the per-sample trace and barycentric weights.
import { orientSign, requireCoord, type Pixel } from './exact';

/** A 2D point: a gl-matrix vec2 or any [x, y]-like. */
export type RasterPoint = ArrayLike<number>;

/**
 * Where an edge's interior lies, y up: 'left' = towards +x, 'right' = towards -x; for a horizontal edge
 * 'bottom' = towards +y, 'top' = towards -y. The fill rule owns 'left' and 'bottom' edges: a sample
 * exactly on them is inside.
 */
export type EdgeKind = 'left' | 'right' | 'bottom' | 'top';

/** One edge function E(x, y) = A·x + B·y + C, signed so that E > 0 on the interior side. */
export interface EdgeFunction {
  name: 'AB' | 'BC' | 'CA';
  from: [number, number];
  to: [number, number];
  A: number;
  B: number;
  C: number;
  kind: EdgeKind;
  /** A sample with E == 0 on this edge counts as inside (left and bottom edges). */
  owned: boolean;
}

export interface TriangleEdges {
  /** Orientation of a, b, c with y up ('degenerate': collinear, covers nothing). */
  winding: 'ccw' | 'cw' | 'degenerate';
  /** (b - a) × (c - a): twice the signed area, positive counter-clockwise. */
  area2: number;
  /** E_AB, E_BC, E_CA; for a clockwise triangle all three are negated so that the interior is positive. */
  edges: [EdgeFunction, EdgeFunction, EdgeFunction];
}

/** How one edge judges one sample. */
export type EdgeVerdict = 'inside' | 'outside' | 'on-edge-owned' | 'on-edge-not-owned';

/** One sample of the bounding box, with the reason for its verdict. */
export interface TriangleSample {
  x: number;
  y: number;
  /** E_AB, E_BC, E_CA at the sample (float values for display; the verdicts use exact signs). */
  e: [number, number, number];
  verdicts: [EdgeVerdict, EdgeVerdict, EdgeVerdict];
  inside: boolean;
  /**
   * 'interior': all three E > 0. 'outside': some E < 0. 'tie-owned': on an edge (E == 0), every such edge
   * owned. 'tie-not-owned': on an edge the rule does not own. 'degenerate': a zero-area triangle.
   */
  reason: 'interior' | 'outside' | 'tie-owned' | 'tie-not-owned' | 'degenerate';
  /** The edge (0 = AB, 1 = BC, 2 = CA) that decided an 'outside' or tie verdict, else null. */
  edge: number | null;
}

function readPoint(name: string, p: RasterPoint): [number, number] {
  if (p === null || typeof p !== 'object' || p.length < 2) {
    throw new RangeError(`${name} must be a point [x, y]`);
  }
  return [requireCoord(`${name}[0]`, p[0] ?? NaN), requireCoord(`${name}[1]`, p[1] ?? NaN)];
}

function edgeFunction(
  name: EdgeFunction['name'],
  p: [number, number],
  q: [number, number],
  s: number,
): EdgeFunction {
  // E(x, y) = (q - p) × ((x, y) - p), times s so that the interior is positive.
  const A = s * (p[1] - q[1]) + 0;
  const B = s * (q[0] - p[0]) + 0;
  const C = -(A * p[0] + B * p[1]) + 0;
  const kind: EdgeKind = A > 0 ? 'left' : A < 0 ? 'right' : B > 0 ? 'bottom' : 'top';
  return { name, from: p, to: q, A, B, C, kind, owned: kind === 'left' || kind === 'bottom' };
}

/** The three edge functions and the fill rule's ownership of each edge, for the widget. */
export function edgeFunctions(a: RasterPoint, b: RasterPoint, c: RasterPoint): TriangleEdges {
  const pa = readPoint('a', a);
  const pb = readPoint('b', b);
  const pc = readPoint('c', c);
  const o = orientSign(pa[0], pa[1], pb[0], pb[1], pc[0], pc[1]);
  const s = o < 0 ? -1 : 1;
  return {
    winding: o > 0 ? 'ccw' : o < 0 ? 'cw' : 'degenerate',
    area2: (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]),
    edges: [edgeFunction('AB', pa, pb, s), edgeFunction('BC', pb, pc, s), edgeFunction('CA', pc, pa, s)],
  };
}

/** Barycentric weights [α, β, γ] of p (p = α·a + β·b + γ·c, α + β + γ = 1); RangeError for a degenerate triangle. */
export function barycentric(
  a: RasterPoint,
  b: RasterPoint,
  c: RasterPoint,
  p: RasterPoint,
): [number, number, number] {
  const pa = readPoint('a', a);
  const pb = readPoint('b', b);
  const pc = readPoint('c', c);
  const pp = readPoint('p', p);
  if (orientSign(pa[0], pa[1], pb[0], pb[1], pc[0], pc[1]) === 0) {
    throw new RangeError('barycentric weights need a triangle with non-zero area; a, b, c are collinear');
  }
  const area2 = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
  // Each weight is the area of the sub-triangle opposite its vertex over the whole area.
  const alpha = ((pb[0] - pp[0]) * (pc[1] - pp[1]) - (pb[1] - pp[1]) * (pc[0] - pp[0])) / area2;
  const beta = ((pc[0] - pp[0]) * (pa[1] - pp[1]) - (pc[1] - pp[1]) * (pa[0] - pp[0])) / area2;
  return [alpha, beta, 1 - alpha - beta];
}

/** Edge verdict from the exact sign of the edge function (interior positive). */
function verdictOf(sign: number, owned: boolean): EdgeVerdict {
  return sign > 0 ? 'inside' : sign < 0 ? 'outside' : owned ? 'on-edge-owned' : 'on-edge-not-owned';
}

/** The exact sign of E_{p→q} at (x, y), interior positive (s = the triangle's orientation). */
function edgeSign(p: [number, number], q: [number, number], s: number, x: number, y: number): number {
  return s * orientSign(p[0], p[1], q[0], q[1], x, y);
}

/**
 * rasterizeTriangle as in CORE_API: the pixels whose centre passes all three edge tests, a sample on an
 * edge inside only if the edge is owned (interior towards +x, or a horizontal edge with interior towards
 * +y). Either winding; a degenerate triangle covers nothing. Sorted by y, then x. Equal as a set to
 * scanlineFill([a, b, c]) (tested).
 */
export function rasterizeTriangle(a: RasterPoint, b: RasterPoint, c: RasterPoint): Pixel[] {
  const info = edgeFunctions(a, b, c);
  if (info.winding === 'degenerate') return [];
  const s = info.winding === 'ccw' ? 1 : -1;
  const [eAB, eBC, eCA] = info.edges;
  const pa = eAB.from;
  const pb = eBC.from;
  const pc = eCA.from;
  // Min-inclusive, max-exclusive: the samples that can be inside lie in [ceil(min), ceil(max) - 1].
  const x0 = Math.ceil(Math.min(pa[0], pb[0], pc[0]));
  const x1 = Math.ceil(Math.max(pa[0], pb[0], pc[0])) - 1;
  const y0 = Math.ceil(Math.min(pa[1], pb[1], pc[1]));
  const y1 = Math.ceil(Math.max(pa[1], pb[1], pc[1])) - 1;
  const out: Pixel[] = [];
  for (let y = y0; y <= y1; y++) {
    for (let x = x0; x <= x1; x++) {
      if (
        passes(edgeSign(pa, pb, s, x, y), eAB.owned) &&
        passes(edgeSign(pb, pc, s, x, y), eBC.owned) &&
        passes(edgeSign(pc, pa, s, x, y), eCA.owned)
      ) {
        out.push([x, y]);
      }
    }
  }
  return out;
}

function passes(sign: number, owned: boolean): boolean {
  return sign > 0 || (sign === 0 && owned);
}

/**
 * Every integer sample of the closed bounding box [ceil(min x), floor(max x)] × [ceil(min y), floor(max y)]
 * (the max boundary too, so that the widget can show why those samples are out), row by row from the
 * bottom, with the three edge values and the verdict.
 */
export function triangleSamples(a: RasterPoint, b: RasterPoint, c: RasterPoint): TriangleSample[] {
  const info = edgeFunctions(a, b, c);
  const s = info.winding === 'cw' ? -1 : 1;
  const [eAB, eBC, eCA] = info.edges;
  const fns = [eAB, eBC, eCA] as const;
  const xs = [eAB.from[0], eBC.from[0], eCA.from[0]];
  const ys = [eAB.from[1], eBC.from[1], eCA.from[1]];
  const out: TriangleSample[] = [];
  for (let y = Math.ceil(Math.min(...ys)); y <= Math.floor(Math.max(...ys)); y++) {
    for (let x = Math.ceil(Math.min(...xs)); x <= Math.floor(Math.max(...xs)); x++) {
      const e = fns.map((f) => f.A * x + f.B * y + f.C + 0) as [number, number, number];
      const verdicts = fns.map((f) => verdictOf(edgeSign(f.from, f.to, s, x, y), f.owned)) as [
        EdgeVerdict,
        EdgeVerdict,
        EdgeVerdict,
      ];
      let reason: TriangleSample['reason'];
      let edge: number | null = null;
      if (info.winding === 'degenerate') {
        reason = 'degenerate';
      } else if (verdicts.includes('outside')) {
        reason = 'outside';
        edge = verdicts.indexOf('outside');
      } else if (verdicts.includes('on-edge-not-owned')) {
        reason = 'tie-not-owned';
        edge = verdicts.indexOf('on-edge-not-owned');
      } else if (verdicts.includes('on-edge-owned')) {
        reason = 'tie-owned';
        edge = verdicts.indexOf('on-edge-owned');
      } else {
        reason = 'interior';
      }
      out.push({ x, y, e, verdicts, inside: reason === 'interior' || reason === 'tie-owned', reason, edge });
    }
  }
  return out;
}
