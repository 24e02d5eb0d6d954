// Ray-object intersections as the lecture derives them (sphere, triangle by Cramer's rule, plane, disc, polygon), each with a detail record for the widgets.
import type { vec3 } from 'gl-matrix';
import { requireFinite } from '../errors';
import { type Vec3, PARALLEL_EPS, read3, readDir3, sub, dot, cross, length, along } from './vec';

function readTMin(tMin: number): number {
  return requireFinite('tMin', tMin);
}

// ---------------------------------------------------------------------------------------------- sphere

/** Everything the sphere widget shows: the quadratic a t² + b t + c = 0 and which root counts. */
export interface SphereDetail {
  /** a = d·d (the lecture's a = 1 holds for a unit-length d). */
  a: number;
  /** b = 2 d·(e - center). */
  b: number;
  /** c = (e - center)·(e - center) - r². */
  c: number;
  /** b² - 4ac: negative means the ray's line misses the sphere, zero means it touches it. */
  discriminant: number;
  /** The real roots, ascending: none, one (tangent) or two. */
  roots: number[];
  /** The root that counts: the smallest one > tMin, or null. */
  t: number | null;
  /** Which root that is: 'near' (the ray enters), 'far' (the origin is inside), 'tangent', or null. */
  which: 'near' | 'far' | 'tangent' | null;
  /** The hit point o + t d, or null. */
  point: Vec3 | null;
}

/** The sphere intersection step by step (o + t d with |p - center| = radius); see intersectSphere. */
export function sphereDetail(o: vec3, d: vec3, center: vec3, radius: number, tMin = 0): SphereDetail {
  const e = read3('o', o);
  const dd = readDir3('d', d);
  const m = read3('center', center);
  requireFinite('radius', radius);
  if (radius < 0) throw new RangeError(`radius must be >= 0, got ${radius}`);
  readTMin(tMin);
  const em = sub(e, m);
  const a = dot(dd, dd);
  const b = 2 * dot(dd, em);
  const c = dot(em, em) - radius * radius;
  const discriminant = b * b - 4 * a * c;
  let roots: number[] = [];
  if (discriminant === 0) {
    roots = [-b / (2 * a)];
  } else if (discriminant > 0) {
    // Same roots as (-b ± √disc) / 2a, computed without subtracting nearly equal numbers
    // (q = -(b + sign(b)·√disc)/2, t = q/a and c/q), so a far-away sphere does not lose its near root.
    const sq = Math.sqrt(discriminant);
    const q = -0.5 * (b + (b >= 0 ? sq : -sq));
    const t0 = q / a;
    const t1 = q === 0 ? -t0 : c / q;
    roots = t0 <= t1 ? [t0, t1] : [t1, t0];
  }
  let t: number | null = null;
  let which: SphereDetail['which'] = null;
  for (let i = 0; i < roots.length; i++) {
    const r = roots[i] as number;
    if (r > tMin) {
      t = r;
      which = roots.length === 1 ? 'tangent' : i === 0 ? 'near' : 'far';
      break;
    }
  }
  return { a, b, c, discriminant, roots, t, which, point: t === null ? null : along(e, dd, t) };
}

/** The smallest t > tMin with |o + t d - center| = radius, or null; d need not be unit length. */
export function intersectSphere(o: vec3, d: vec3, center: vec3, radius: number, tMin = 0): number | null {
  return sphereDetail(o, d, center, radius, tMin).t;
}

// -------------------------------------------------------------------------------------------- triangle

/** Everything the triangle widget shows: the system [d, A-B, A-C](t, beta, gamma) = A - e and Cramer's rule. */
export interface TriangleDetail {
  /** The 3×3 matrix as rows (row i holds the i-th components of d, A-B, A-C), as written on the slide. */
  matrix: [Vec3, Vec3, Vec3];
  /** The right-hand side A - e. */
  rhs: Vec3;
  /** det of the matrix; |det| tiny (relative to |d|·|A-B|·|A-C|) means parallel or degenerate: no hit. */
  det: number;
  /** det with column 1 (d) replaced by the right-hand side: t = detT / det. */
  detT: number;
  /** det with column 2 (A-B) replaced: beta = detBeta / det. */
  detBeta: number;
  /** det with column 3 (A-C) replaced: gamma = detGamma / det. */
  detGamma: number;
  parallel: boolean;
  /** null when parallel. */
  t: number | null;
  beta: number | null;
  gamma: number | null;
  /** alpha = 1 - beta - gamma, the weight of A; null when parallel. */
  alpha: number | null;
  /** The inside tests, each false when parallel. */
  tests: { betaNonNegative: boolean; gammaNonNegative: boolean; sumAtMostOne: boolean; tAfterTMin: boolean };
  hit: boolean;
  /** e + t d when hit, else null. */
  point: Vec3 | null;
}

/** det of the 3×3 matrix with columns c0, c1, c2 (the scalar triple product c0 · (c1 × c2)). */
function det3(c0: Vec3, c1: Vec3, c2: Vec3): number {
  return dot(c0, cross(c1, c2));
}

/** The triangle intersection step by step by Cramer's rule; see intersectTriangle. */
export function triangleDetail(o: vec3, d: vec3, a: vec3, b: vec3, c: vec3, tMin = 0): TriangleDetail {
  const e = read3('o', o);
  const dd = readDir3('d', d);
  const A = read3('a', a);
  const B = read3('b', b);
  const C = read3('c', c);
  readTMin(tMin);
  const ab = sub(A, B);
  const ac = sub(A, C);
  const rhs = sub(A, e);
  const matrix: [Vec3, Vec3, Vec3] = [
    [dd[0], ab[0], ac[0]],
    [dd[1], ab[1], ac[1]],
    [dd[2], ab[2], ac[2]],
  ];
  const det = det3(dd, ab, ac);
  const detT = det3(rhs, ab, ac);
  const detBeta = det3(dd, rhs, ac);
  const detGamma = det3(dd, ab, rhs);
  const parallel = !(Math.abs(det) > PARALLEL_EPS * length(dd) * length(ab) * length(ac));
  if (parallel) {
    const no = { betaNonNegative: false, gammaNonNegative: false, sumAtMostOne: false, tAfterTMin: false };
    return {
      matrix,
      rhs,
      det,
      detT,
      detBeta,
      detGamma,
      parallel,
      t: null,
      beta: null,
      gamma: null,
      alpha: null,
      tests: no,
      hit: false,
      point: null,
    };
  }
  const t = detT / det;
  const beta = detBeta / det;
  const gamma = detGamma / det;
  const tests = {
    betaNonNegative: beta >= 0,
    gammaNonNegative: gamma >= 0,
    sumAtMostOne: beta + gamma <= 1,
    tAfterTMin: t > tMin,
  };
  const hit = tests.betaNonNegative && tests.gammaNonNegative && tests.sumAtMostOne && tests.tAfterTMin;
  return {
    matrix,
    rhs,
    det,
    detT,
    detBeta,
    detGamma,
    parallel,
    t,
    beta,
    gamma,
    alpha: 1 - beta - gamma,
    tests,
    hit,
    point: hit ? along(e, dd, t) : null,
  };
}

/**
 * Cramer's rule on [d, A-B, A-C](t, beta, gamma) = A - o: a hit needs beta >= 0, gamma >= 0,
 * beta + gamma <= 1 and t > tMin; parallel (|det| tiny) is no hit. Both windings hit.
 */
export function intersectTriangle(
  o: vec3,
  d: vec3,
  a: vec3,
  b: vec3,
  c: vec3,
  tMin = 0,
): { t: number; beta: number; gamma: number } | null {
  const r = triangleDetail(o, d, a, b, c, tMin);
  return r.hit ? { t: r.t as number, beta: r.beta as number, gamma: r.gamma as number } : null;
}

// ----------------------------------------------------------------------------------------------- plane

/** The plane step of the polygon test: p = e + ((p1 - e)·n / (d·n)) d. */
export interface PlaneDetail {
  /** (p1 - e)·n */
  numerator: number;
  /** d·n; (relatively) tiny means the ray runs parallel to the plane: no hit. */
  denominator: number;
  parallel: boolean;
  /** numerator / denominator, null when parallel (it may be <= tMin: then hit is false). */
  t: number | null;
  hit: boolean;
  point: Vec3 | null;
}

function planeStep(e: Vec3, dd: Vec3, p1: Vec3, n: Vec3, tMin: number): PlaneDetail {
  const numerator = dot(sub(p1, e), n);
  const denominator = dot(dd, n);
  const parallel = !(Math.abs(denominator) > PARALLEL_EPS * length(dd) * length(n));
  if (parallel) return { numerator, denominator, parallel, t: null, hit: false, point: null };
  const t = numerator / denominator;
  const hit = t > tMin;
  return { numerator, denominator, parallel, t, hit, point: hit ? along(e, dd, t) : null };
}

/** The plane intersection step by step; see intersectPlane. */
export function planeDetail(o: vec3, d: vec3, point: vec3, normal: vec3, tMin = 0): PlaneDetail {
  return planeStep(
    read3('o', o),
    readDir3('d', d),
    read3('point', point),
    readDir3('normal', normal),
    readTMin(tMin),
  );
}

/** The t > tMin where o + t d meets the plane through `point` with `normal`, or null (also when parallel). */
export function intersectPlane(o: vec3, d: vec3, point: vec3, normal: vec3, tMin = 0): number | null {
  const r = planeDetail(o, d, point, normal, tMin);
  return r.hit ? r.t : null;
}

// ------------------------------------------------------------------------------------------------ disc

/** The disc: plane hit, then the lecture's inside test |p - center| <= r. */
export interface DiscDetail {
  plane: PlaneDetail;
  /** |p - center|, null without a plane hit. */
  distance: number | null;
  inside: boolean;
  hit: boolean;
  /** t when hit, else null. */
  t: number | null;
}

/** The disc (center, normal, radius) step by step; see intersectDisc. */
export function discDetail(
  o: vec3,
  d: vec3,
  center: vec3,
  normal: vec3,
  radius: number,
  tMin = 0,
): DiscDetail {
  const m = read3('center', center);
  requireFinite('radius', radius);
  if (radius < 0) throw new RangeError(`radius must be >= 0, got ${radius}`);
  const plane = planeStep(read3('o', o), readDir3('d', d), m, readDir3('normal', normal), readTMin(tMin));
  if (plane.point === null) return { plane, distance: null, inside: false, hit: false, t: null };
  const distance = length(sub(plane.point, m));
  const inside = distance <= radius;
  return { plane, distance, inside, hit: inside, t: inside ? plane.t : null };
}

/** The t > tMin where the ray meets the disc, or null. */
export function intersectDisc(
  o: vec3,
  d: vec3,
  center: vec3,
  normal: vec3,
  radius: number,
  tMin = 0,
): number | null {
  return discDetail(o, d, center, normal, radius, tMin).t;
}

// --------------------------------------------------------------------------------------------- polygon

/** A planar polygon: plane hit, then the point-in-polygon test in the plane. */
export interface PolygonDetail {
  /** The polygon's normal (Newell's method, so any vertex order and concave polygons work), unit length. */
  normal: Vec3;
  plane: PlaneDetail;
  /** The axis dropped for the 2D inside test: the one where the normal is largest (0 = x, 1 = y, 2 = z). */
  droppedAxis: 0 | 1 | 2;
  /** How many polygon edges a ray from p in the plane crosses (even-odd rule: odd = inside); null without a plane hit. */
  crossings: number | null;
  inside: boolean;
  hit: boolean;
  t: number | null;
}

/** The polygon intersection step by step: vertices in order, at least 3, coplanar (the plane is fitted by Newell). */
export function polygonDetail(o: vec3, d: vec3, vertices: readonly vec3[], tMin = 0): PolygonDetail {
  if (vertices.length < 3)
    throw new RangeError(`a polygon needs at least 3 vertices, got ${vertices.length}`);
  const vs = vertices.map((v, i) => read3(`vertices[${i}]`, v));
  // Newell's normal: the sum over edges, robust for concave polygons and nearly collinear first vertices.
  const n: Vec3 = [0, 0, 0];
  for (let i = 0; i < vs.length; i++) {
    const p = vs[i] as Vec3;
    const q = vs[(i + 1) % vs.length] as Vec3;
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  const nl = length(n);
  if (!(nl > 0)) throw new RangeError('the polygon is degenerate: its vertices span no plane');
  const normal: Vec3 = [n[0] / nl, n[1] / nl, n[2] / nl];
  const ax = Math.abs(normal[0]);
  const ay = Math.abs(normal[1]);
  const az = Math.abs(normal[2]);
  const droppedAxis: 0 | 1 | 2 = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  const plane = planeStep(read3('o', o), readDir3('d', d), vs[0] as Vec3, normal, readTMin(tMin));
  if (plane.point === null)
    return { normal, plane, droppedAxis, crossings: null, inside: false, hit: false, t: null };
  // Project onto the coordinate plane that keeps the most area, then count crossings of a ray towards +u.
  const iu = droppedAxis === 0 ? 1 : 0;
  const iv = droppedAxis === 2 ? 1 : 2;
  const pu = plane.point[iu];
  const pv = plane.point[iv];
  let crossings = 0;
  for (let i = 0; i < vs.length; i++) {
    const p = vs[i] as Vec3;
    const q = vs[(i + 1) % vs.length] as Vec3;
    // Half-open in v (p below, q at or above, or the reverse) so a vertex on the test ray is counted once.
    if (p[iv] > pv !== q[iv] > pv) {
      const uCross = p[iu] + ((pv - p[iv]) * (q[iu] - p[iu])) / (q[iv] - p[iv]);
      if (uCross > pu) crossings++;
    }
  }
  const inside = crossings % 2 === 1;
  return { normal, plane, droppedAxis, crossings, inside, hit: inside, t: inside ? plane.t : null };
}

/** The t > tMin where the ray meets the planar polygon, or null. */
export function intersectPolygon(o: vec3, d: vec3, vertices: readonly vec3[], tMin = 0): number | null {
  return polygonDetail(o, d, vertices, tMin).t;
}

// ------------------------------------------------------------------------------------------ line (2D)

/** The 2D ray e + t d against the segment P + s (Q − P): the lecture's "set the vectors equal, solve". */
export interface SegmentDetail {
  /** The 2×2 system's matrix [d, P − Q] (rows), unknowns (t, s). */
  matrix: [[number, number], [number, number]];
  /** Its right-hand side P − e. */
  rhs: [number, number];
  det: number;
  /** det with the first column replaced by the right-hand side (Cramer's rule for t). */
  detT: number;
  /** det with the second column replaced (for s). */
  detS: number;
  /** |det| tiny: ray and line are parallel, no single crossing. */
  parallel: boolean;
  t: number | null;
  s: number | null;
  /** s within [0, 1]: the crossing lies on the segment. */
  onSegment: boolean;
  /** t > tMin and on the segment. */
  hit: boolean;
  /** e + t d when hit, else null. */
  point: [number, number] | null;
}

function read2(name: string, v: ArrayLike<number>): [number, number] {
  if (v.length !== 2) throw new RangeError(`${name} must be a 2-vector, got length ${v.length}`);
  return [requireFinite(`${name}[0]`, v[0] ?? NaN), requireFinite(`${name}[1]`, v[1] ?? NaN)];
}

/**
 * A 2D ray against a line segment: e + t d = P + s (Q − P), i.e. [d, P − Q] (t, s)ᵀ = P − e, solved by
 * Cramer's rule; a hit needs t > tMin and 0 ≤ s ≤ 1. A zero d or P = Q is a RangeError.
 */
export function segmentDetail(
  e: ArrayLike<number>,
  d: ArrayLike<number>,
  p: ArrayLike<number>,
  q: ArrayLike<number>,
  tMin = 0,
): SegmentDetail {
  const [ex, ey] = read2('e', e);
  const [dx, dy] = read2('d', d);
  const [px, py] = read2('p', p);
  const [qx, qy] = read2('q', q);
  readTMin(tMin);
  if (dx === 0 && dy === 0) throw new RangeError('d must not be the zero vector');
  const ux = px - qx;
  const uy = py - qy;
  if (ux === 0 && uy === 0) throw new RangeError('the segment needs two different end points');
  const rx = px - ex;
  const ry = py - ey;
  const det = dx * uy - dy * ux;
  const detT = rx * uy - ry * ux;
  const detS = dx * ry - dy * rx;
  const parallel = !(Math.abs(det) > PARALLEL_EPS * Math.hypot(dx, dy) * Math.hypot(ux, uy));
  const matrix: SegmentDetail['matrix'] = [
    [dx, ux],
    [dy, uy],
  ];
  const rhs: [number, number] = [rx, ry];
  const t = parallel ? null : detT / det;
  const s = parallel ? null : detS / det;
  const onSegment = s !== null && s >= 0 && s <= 1;
  const hit = onSegment && t !== null && t > tMin;
  const point: [number, number] | null = hit ? [ex + t * dx, ey + t * dy] : null;
  return { matrix, rhs, det, detT, detS, parallel, t, s, onSegment, hit, point };
}
