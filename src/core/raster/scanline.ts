// Polygon scanline fill as the lecture teaches it (edge table, active edge table, x_inters += 1/m), with exact pixels.
import { orientSign, requireCoord } from './exact';

/** A polygon as a closed list of vertices [x, y] (y up); the last vertex connects back to the first. */
export type Polygon = ReadonlyArray<readonly [number, number]>;

/** The pixels x0..x1 (inclusive) on scanline y. */
export interface Span {
  y: number;
  x0: number;
  x1: number;
}

/** An exact rational num/den, reduced, den > 0. */
export interface Fraction {
  num: number;
  den: number;
}

/** One row of the lecture's edge table (ET). */
export interface EdgeTableEntry {
  /** The edge from vertex id to vertex id + 1 (the last one back to vertex 0). */
  id: number;
  /** Vertex letters, A for vertex 0: 'AB', 'BC', …; past Z the letters get a number, A1, B1, …. */
  name: string;
  y_lower: number;
  x_lower: number;
  y_upper: number;
  x_upper: number;
  /** 1/m = (x_upper - x_lower) / (y_upper - y_lower); 0 for a vertical edge. */
  invM: number;
  /** 1/m as an exact fraction when the vertices are integers (see EdgeTable.integerVertices), else null. */
  invMExact: Fraction | null;
  /** ceil(y_lower): the scanline at which the edge enters the AET. */
  firstScanline: number;
  /** The last integer y < y_upper: the edge's last scanline in the AET (below firstScanline if it meets none). */
  lastScanline: number;
  /** False when no integer scanline y satisfies y_lower <= y < y_upper: the edge never enters the AET. */
  crossesScanline: boolean;
  /** The lecture's "Next": the next edge (id) in the same ET bucket, i.e. entering at the same scanline. */
  next: number | null;
}

/** A horizontal edge: listed, then ignored (1/m would be infinite, and it never crosses a scanline). */
export interface HorizontalEdge {
  id: number;
  name: string;
  y: number;
  x0: number;
  x1: number;
}

/** The edge table, sorted by y_lower then x_lower (then id), and the range of scanlines. */
export interface EdgeTable {
  vertexCount: number;
  /** All vertex coordinates are integers of magnitude <= 2^25: 1/m and x are also given as exact fractions. */
  integerVertices: boolean;
  edges: EdgeTableEntry[];
  horizontal: HorizontalEdge[];
  /** The first scanline, ceil(min y), and the last, the largest integer below max y (yEnd < yStart: none). */
  yStart: number;
  yEnd: number;
}

/** One row of the active edge table (AET) on one scanline. */
export interface AetRow {
  edge: number;
  name: string;
  /** The lecture's incremental value: set on entry, then x_inters += 1/m per scanline (it may drift). */
  x_inters: number;
  /** The intersection computed afresh from the lower end point on this scanline. */
  x: number;
  /** x as an exact fraction when the vertices are integers, else null. */
  xExact: Fraction | null;
  /** ceil(x), decided exactly: the first pixel at or right of this intersection. */
  xCeil: number;
  y_upper: number;
  invM: number;
  /** The next row's edge id (the AET is a list sorted by x_inters), null for the last. */
  next: number | null;
}

/** Two intersections that bound an inside interval (even-odd rule), and the pixels between them. */
export interface ScanlinePair {
  leftEdge: number;
  rightEdge: number;
  x_left: number;
  x_right: number;
  /** Pixels x with x_left <= x < x_right: from ceil(x_left) to ceil(x_right) - 1 (empty when x1 < x0). */
  x0: number;
  x1: number;
  empty: boolean;
}

/** One scanline of the algorithm. */
export interface ScanlineStep {
  index: number;
  y: number;
  /** Edge ids that entered the AET on this scanline (their firstScanline is y). */
  entered: number[];
  /** Edge ids taken out of the AET on this scanline (y_upper <= y). */
  removed: number[];
  /** The AET, sorted by x_inters. */
  aet: AetRow[];
  /** The intersections paired left to right; the pairing uses the exact order (xCeil, then x). */
  pairs: ScanlinePair[];
  /** The row's pixels: the non-empty pairs, touching ones merged; these are scanlineFill's spans for y. */
  spans: Span[];
  /** Edges still waiting in the ET (they enter on a later scanline). */
  etRemaining: number[];
}

const EXACT_INT = 2 ** 25;

function vertexName(i: number): string {
  const letter = String.fromCharCode(65 + (i % 26));
  const round = Math.floor(i / 26);
  return round === 0 ? letter : `${letter}${round}`;
}

function gcd(a: number, b: number): number {
  a = Math.abs(a);
  b = Math.abs(b);
  while (b !== 0) [a, b] = [b, a % b];
  return a;
}

function fraction(num: number, den: number): Fraction {
  const g = gcd(num, den) || 1;
  const s = den < 0 ? -1 : 1;
  // + 0 turns -0 into 0 so that equal fractions compare equal.
  return { num: (s * num) / g + 0, den: (s * den) / g };
}

function readPolygon(polygon: Polygon): { xs: number[]; ys: number[] } {
  const n = Array.isArray(polygon) ? polygon.length : 0;
  if (n < 3) throw new RangeError(`a polygon needs at least 3 vertices [x, y], got ${n}`);
  const xs: number[] = [];
  const ys: number[] = [];
  for (let i = 0; i < n; i++) {
    const v = polygon[i];
    xs.push(requireCoord(`polygon[${i}][0]`, v?.[0] ?? NaN));
    ys.push(requireCoord(`polygon[${i}][1]`, v?.[1] ?? NaN));
  }
  return { xs, ys };
}

/**
 * ceil of the edge's intersection x with scanline y, exactly: the smallest integer X with x <= X, where
 * x <= X holds iff the sample (X, y) lies on or to the right of the upward edge lower → upper.
 */
function ceilCrossing(xl: number, yl: number, xu: number, yu: number, y: number, estimate: number): number {
  let c = Math.ceil(estimate);
  while (orientSign(xl, yl, xu, yu, c - 1, y) <= 0) c--;
  while (orientSign(xl, yl, xu, yu, c, y) > 0) c++;
  // + 0: no -0 in pixel coordinates (Math.ceil(-0.5) is -0).
  return c + 0;
}

/** The intersection from the lower end point (t in [0, 1) along the edge; no accumulation). */
function crossingX(xl: number, yl: number, xu: number, yu: number, y: number): number {
  return xl + ((y - yl) / (yu - yl)) * (xu - xl);
}

/** The edge table of a polygon (RangeError for fewer than 3 vertices or a bad coordinate). */
export function scanlineEdgeTable(polygon: Polygon): EdgeTable {
  const { xs, ys } = readPolygon(polygon);
  const n = xs.length;
  const integerVertices = xs.every(isExactInt) && ys.every(isExactInt);
  const edges: EdgeTableEntry[] = [];
  const horizontal: HorizontalEdge[] = [];
  let yMin = Infinity;
  let yMax = -Infinity;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const xa = xs[i] ?? 0;
    const ya = ys[i] ?? 0;
    const xb = xs[j] ?? 0;
    const yb = ys[j] ?? 0;
    yMin = Math.min(yMin, ya);
    yMax = Math.max(yMax, ya);
    const name = vertexName(i) + vertexName(j);
    if (ya === yb) {
      horizontal.push({ id: i, name, y: ya, x0: xa, x1: xb });
      continue;
    }
    const lowerIsA = ya < yb;
    const x_lower = lowerIsA ? xa : xb;
    const y_lower = lowerIsA ? ya : yb;
    const x_upper = lowerIsA ? xb : xa;
    const y_upper = lowerIsA ? yb : ya;
    const firstScanline = Math.ceil(y_lower) + 0;
    const lastScanline = Math.ceil(y_upper) - 1;
    edges.push({
      id: i,
      name,
      y_lower,
      x_lower,
      y_upper,
      x_upper,
      // + 0: a vertical edge has 1/m = 0, never -0.
      invM: (x_upper - x_lower) / (y_upper - y_lower) + 0,
      invMExact: integerVertices ? fraction(x_upper - x_lower, y_upper - y_lower) : null,
      firstScanline,
      lastScanline,
      crossesScanline: firstScanline <= lastScanline,
      next: null,
    });
  }
  edges.sort((p, q) => p.y_lower - q.y_lower || p.x_lower - q.x_lower || p.id - q.id);
  // Link each bucket (edges entering on the same scanline) as the lecture's "Next" column does.
  const crossing = edges.filter((e) => e.crossesScanline);
  for (let k = 0; k + 1 < crossing.length; k++) {
    const e = crossing[k];
    const f = crossing[k + 1];
    if (e !== undefined && f !== undefined && e.firstScanline === f.firstScanline) e.next = f.id;
  }
  return {
    vertexCount: n,
    integerVertices,
    edges,
    horizontal,
    yStart: Math.ceil(yMin) + 0,
    yEnd: Math.ceil(yMax) - 1,
  };
}

function isExactInt(v: number): boolean {
  return Number.isInteger(v) && Math.abs(v) <= EXACT_INT;
}

function mergeInto(spans: Span[], y: number, x0: number, x1: number): void {
  if (x1 < x0) return;
  const last = spans[spans.length - 1];
  // Sorted input: a span can only touch or overlap the previous one on the same row.
  if (last !== undefined && last.y === y && last.x1 + 1 >= x0) {
    last.x1 = Math.max(last.x1, x1);
  } else {
    spans.push({ y, x0, x1 });
  }
}

/** The algorithm one scanline at a time (from yStart up to yEnd), for the widget, the quiz and the tests. */
export function* scanlineSteps(polygon: Polygon): Generator<ScanlineStep> {
  const et = scanlineEdgeTable(polygon);
  const xInters = new Map<number, number>();
  let active: EdgeTableEntry[] = [];
  let waiting = et.edges.filter((e) => e.crossesScanline);
  let index = 0;
  for (let y = et.yStart; y <= et.yEnd; y++, index++) {
    const removed = active.filter((e) => e.y_upper <= y).map((e) => e.id);
    active = active.filter((e) => e.y_upper > y);
    for (const e of active) xInters.set(e.id, (xInters.get(e.id) ?? 0) + e.invM);
    const entering = waiting.filter((e) => e.firstScanline === y);
    waiting = waiting.filter((e) => e.firstScanline > y);
    for (const e of entering) {
      xInters.set(e.id, crossingX(e.x_lower, e.y_lower, e.x_upper, e.y_upper, y));
      active.push(e);
    }
    const rows: AetRow[] = active.map((e) => {
      const x = crossingX(e.x_lower, e.y_lower, e.x_upper, e.y_upper, y);
      const dy = e.y_upper - e.y_lower;
      return {
        edge: e.id,
        name: e.name,
        x_inters: xInters.get(e.id) ?? x,
        x,
        xExact: et.integerVertices
          ? fraction(e.x_lower * dy + (y - e.y_lower) * (e.x_upper - e.x_lower), dy)
          : null,
        xCeil: ceilCrossing(e.x_lower, e.y_lower, e.x_upper, e.y_upper, y, x),
        y_upper: e.y_upper,
        invM: e.invM,
        next: null,
      };
    });
    rows.sort((p, q) => p.x_inters - q.x_inters || p.x - q.x || p.edge - q.edge);
    rows.forEach((r, k) => {
      r.next = rows[k + 1]?.edge ?? null;
    });
    // Pair in the exact order: which pixels are set depends on the ceilings only, never on drift.
    const exact = [...rows].sort((p, q) => p.xCeil - q.xCeil || p.x - q.x || p.edge - q.edge);
    const pairs: ScanlinePair[] = [];
    const spans: Span[] = [];
    for (let k = 0; k + 1 < exact.length; k += 2) {
      const l = exact[k];
      const r = exact[k + 1];
      if (l === undefined || r === undefined) break;
      const x0 = l.xCeil;
      const x1 = r.xCeil - 1;
      pairs.push({ leftEdge: l.edge, rightEdge: r.edge, x_left: l.x, x_right: r.x, x0, x1, empty: x1 < x0 });
      mergeInto(spans, y, x0, x1);
    }
    yield {
      index,
      y,
      entered: entering.map((e) => e.id),
      removed,
      aet: rows,
      pairs,
      spans,
      etRemaining: waiting.map((e) => e.id),
    };
  }
}

/**
 * scanlineFill as in CORE_API: even-odd rule, integer scanlines, edges active for y_lower <= y < y_upper,
 * pixels x_left <= x < x_right, spans sorted by y then x0, merged where they touch. Equal to the spans of
 * scanlineSteps (tested); this is the lean loop without the trace's objects.
 */
export function scanlineFill(polygon: Polygon): Span[] {
  const et = scanlineEdgeTable(polygon);
  const edges = et.edges.filter((e) => e.crossesScanline);
  const spans: Span[] = [];
  const active: EdgeTableEntry[] = [];
  const ceils: number[] = [];
  let next = 0;
  for (let y = et.yStart; y <= et.yEnd; y++) {
    // Drop the edges that ended (y_upper <= y), then add the ones whose bucket is this scanline.
    let keep = 0;
    for (const e of active) if (e.y_upper > y) active[keep++] = e;
    active.length = keep;
    for (let e = edges[next]; e !== undefined && e.firstScanline <= y; e = edges[++next]) active.push(e);
    ceils.length = 0;
    for (const e of active) {
      ceils.push(
        ceilCrossing(
          e.x_lower,
          e.y_lower,
          e.x_upper,
          e.y_upper,
          y,
          crossingX(e.x_lower, e.y_lower, e.x_upper, e.y_upper, y),
        ),
      );
    }
    ceils.sort((p, q) => p - q);
    for (let k = 0; k + 1 < ceils.length; k += 2) mergeInto(spans, y, ceils[k] ?? 0, (ceils[k + 1] ?? 0) - 1);
  }
  return spans;
}
