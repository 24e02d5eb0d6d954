// Texture parametrisation: planar, cylindrical and spherical mappings (a point → (u, v)) and their inverses,
// the own (u, v) of five primitives (plane, cube, cylinder, sphere, torus), ray–shape intersections (what a
// texture point's projector meets on the object), and the stretch of a mapping (the singular values of its
// Jacobian on the surface).
//
// Conventions (object space, every shape inside [−1, 1]³, y is the axis):
//   planar       u = (x + 1)/2,                v = (y + 1)/2               (projected along z)
//   cylindrical  u = ½ + atan2(x, z)/(2π),     v = (y + 1)/2
//   spherical    u = ½ + atan2(x, z)/(2π),     v = ½ + asin(y/|p|)/π
// The angle φ = atan2(x, z) is 0 towards +z (the front), so u = ½ faces the viewer and u grows to the right
// seen from outside; the seam (u jumps from 1 to 0) is the half-plane x = 0, z < 0 (the back). On the y axis
// (the poles) u is undefined.
//   planarInverse(u, v) = (2u − 1, 2v − 1, 0); cylindricalInverse(u, v) = (sin φ, 2v − 1, cos φ) with
//   φ = 2π(u − ½); sphericalInverse(u, v) = (cos θ sin φ, sin θ, cos θ cos φ) with θ = π(v − ½).
import type { Vec3Tuple } from './linalg';

export type { Vec3Tuple } from './linalg';

export const SHAPES = ['plane', 'cube', 'cylinder', 'sphere', 'torus'] as const;
export type Shape = (typeof SHAPES)[number];
export const MAPPINGS = ['planar', 'cylindrical', 'spherical', 'own'] as const;
export type Mapping = (typeof MAPPINGS)[number];
export type UV = [number, number];

/** The torus: the tube's centre circle of radius R in the plane y = 0, the tube's radius r. */
export const TORUS_R = 0.7;
export const TORUS_TUBE = 0.3;

const TAU = 2 * Math.PI;
/** Below this distance from the y axis the angle φ (and so u of the cylindrical and spherical maps) is undefined. */
export const AXIS_EPS = 1e-9;

function requireUV(u: number, v: number): void {
  if (!Number.isFinite(u) || !Number.isFinite(v))
    throw new RangeError(`(u, v) must be finite numbers, got (${String(u)}, ${String(v)})`);
}

function requirePoint(p: readonly number[]): void {
  if (p.length !== 3 || !p.every(Number.isFinite))
    throw new RangeError('a point needs three finite coordinates');
}

/** u of the cylindrical and spherical maps: ½ + atan2(x, z)/(2π), in [0, 1]. */
export function azimuthU(x: number, z: number): number {
  return 0.5 + Math.atan2(x, z) / TAU;
}

export function planarMap(p: Vec3Tuple): UV {
  requirePoint(p);
  return [(p[0] + 1) / 2, (p[1] + 1) / 2];
}

export function cylindricalMap(p: Vec3Tuple): UV {
  requirePoint(p);
  return [azimuthU(p[0], p[2]), (p[1] + 1) / 2];
}

/** The origin has no direction: a RangeError. */
export function sphericalMap(p: Vec3Tuple): UV {
  requirePoint(p);
  const r = Math.hypot(p[0], p[1], p[2]);
  if (!(r > 0)) throw new RangeError('the spherical map is undefined at the origin');
  return [azimuthU(p[0], p[2]), 0.5 + Math.asin(Math.max(-1, Math.min(1, p[1] / r))) / Math.PI];
}

export function planarInverse(u: number, v: number): Vec3Tuple {
  requireUV(u, v);
  return [2 * u - 1, 2 * v - 1, 0];
}

export function cylindricalInverse(u: number, v: number): Vec3Tuple {
  requireUV(u, v);
  const phi = TAU * (u - 0.5);
  return [Math.sin(phi), 2 * v - 1, Math.cos(phi)];
}

export function sphericalInverse(u: number, v: number): Vec3Tuple {
  requireUV(u, v);
  const phi = TAU * (u - 0.5);
  const th = Math.PI * (v - 0.5);
  return [Math.cos(th) * Math.sin(phi), Math.sin(th), Math.cos(th) * Math.cos(phi)];
}

// ---------------------------------------------------------------------------------------------------------
// The primitives' own (u, v): charts

/**
 * The cube's faces: outward normal n and in-plane axes a (u grows along a) and b (v grows along b), with
 * a × b = n, so that a face seen from outside has u to the right and v up.
 */
const CUBE_FACES: ReadonlyArray<{ n: Vec3Tuple; a: Vec3Tuple; b: Vec3Tuple }> = [
  { n: [0, 0, 1], a: [1, 0, 0], b: [0, 1, 0] },
  { n: [1, 0, 0], a: [0, 0, -1], b: [0, 1, 0] },
  { n: [0, 0, -1], a: [-1, 0, 0], b: [0, 1, 0] },
  { n: [-1, 0, 0], a: [0, 0, 1], b: [0, 1, 0] },
  { n: [0, 1, 0], a: [1, 0, 0], b: [0, 0, -1] },
  { n: [0, -1, 0], a: [1, 0, 0], b: [0, 0, 1] },
];

type Face = (typeof CUBE_FACES)[number];
const FRONT: Face = { n: [0, 0, 1], a: [1, 0, 0], b: [0, 1, 0] };
const cubeFace = (k: number): Face => CUBE_FACES[k] ?? FRONT;

/** How many charts a shape's own (u, v) has: the cube one per face, the cylinder its side and two caps. */
export function chartCount(shape: Shape): number {
  return shape === 'cube' ? 6 : shape === 'cylinder' ? 3 : 1;
}

const dot = (a: readonly number[], b: readonly number[]): number =>
  (a[0] ?? 0) * (b[0] ?? 0) + (a[1] ?? 0) * (b[1] ?? 0) + (a[2] ?? 0) * (b[2] ?? 0);

/**
 * The point of chart `chart` of the shape at its own (u, v), or null where the chart has none (a cylinder
 * cap outside its disc). plane: z = 0, (2u − 1, 2v − 1, 0); cube: face k at n + (2u − 1) a + (2v − 1) b;
 * cylinder: 0 the side (the cylindrical inverse), 1 the top cap (x, z) = (2u − 1, 1 − 2v), 2 the bottom cap
 * (x, z) = (2u − 1, 2v − 1); sphere: the spherical inverse; torus: φ = 2π(u − ½) around the axis, ψ = 2πv
 * around the tube from its outer equator upwards.
 */
export function chartPoint(shape: Shape, chart: number, u: number, v: number): Vec3Tuple | null {
  requireUV(u, v);
  switch (shape) {
    case 'plane':
      return planarInverse(u, v);
    case 'sphere':
      return sphericalInverse(u, v);
    case 'cube': {
      const f = CUBE_FACES[chart];
      if (f === undefined) throw new RangeError(`the cube's chart is 0…5, got ${String(chart)}`);
      const s = 2 * u - 1;
      const t = 2 * v - 1;
      return [0, 1, 2].map((k) => (f.n[k] ?? 0) + s * (f.a[k] ?? 0) + t * (f.b[k] ?? 0)) as Vec3Tuple;
    }
    case 'cylinder': {
      if (chart === 0) return cylindricalInverse(u, v);
      const x = 2 * u - 1;
      const z = chart === 1 ? 1 - 2 * v : 2 * v - 1;
      if (x * x + z * z > 1 + 1e-12) return null;
      if (chart === 1) return [x, 1, z];
      if (chart === 2) return [x, -1, z];
      throw new RangeError(`the cylinder's chart is 0 (side), 1 (top) or 2 (bottom), got ${String(chart)}`);
    }
    case 'torus': {
      const phi = TAU * (u - 0.5);
      const psi = TAU * v;
      const rho = TORUS_R + TORUS_TUBE * Math.cos(psi);
      return [rho * Math.sin(phi), TORUS_TUBE * Math.sin(psi), rho * Math.cos(phi)];
    }
  }
}

/** Which chart a surface point belongs to (the cube's face of the largest coordinate, the cylinder's nearer part). */
export function chartOf(shape: Shape, p: Vec3Tuple): number {
  requirePoint(p);
  if (shape === 'cube') {
    let best = 0;
    let bestD = -Infinity;
    CUBE_FACES.forEach((f, k) => {
      const d = dot(f.n, p);
      if (d > bestD + 1e-12) {
        bestD = d;
        best = k;
      }
    });
    return best;
  }
  if (shape === 'cylinder') {
    const rho = Math.hypot(p[0], p[2]);
    if (Math.abs(1 - Math.abs(p[1])) < Math.abs(1 - rho)) return p[1] > 0 ? 1 : 2;
    return 0;
  }
  return 0;
}

/** The shape's own (u, v) of a surface point (the inverse of chartPoint on the point's chart). */
export function ownMap(shape: Shape, p: Vec3Tuple): UV {
  const chart = chartOf(shape, p);
  switch (shape) {
    case 'plane':
      return planarMap(p);
    case 'sphere':
      return sphericalMap(p);
    case 'cube': {
      const f = cubeFace(chart);
      return [(dot(f.a, p) + 1) / 2, (dot(f.b, p) + 1) / 2];
    }
    case 'cylinder':
      if (chart === 0) return cylindricalMap(p);
      return chart === 1 ? [(p[0] + 1) / 2, (1 - p[2]) / 2] : [(p[0] + 1) / 2, (p[2] + 1) / 2];
    case 'torus': {
      const rho = Math.hypot(p[0], p[2]);
      const psi = Math.atan2(p[1], rho - TORUS_R);
      return [azimuthU(p[0], p[2]), (psi < 0 ? psi + TAU : psi) / TAU];
    }
  }
}

/** Every point of the shape whose own (u, v) is the given one (the cube: one per face; the cylinder: up to 3). */
export function ownInverse(shape: Shape, u: number, v: number): Vec3Tuple[] {
  const out: Vec3Tuple[] = [];
  for (let c = 0; c < chartCount(shape); c++) {
    const p = chartPoint(shape, c, u, v);
    if (p !== null) out.push(p);
  }
  return out;
}

/** The (u, v) a mapping gives a surface point of the shape. */
export function mapPoint(shape: Shape, mapping: Mapping, p: Vec3Tuple): UV {
  switch (mapping) {
    case 'planar':
      return planarMap(p);
    case 'cylindrical':
      return cylindricalMap(p);
    case 'spherical':
      return sphericalMap(p);
    case 'own':
      return ownMap(shape, p);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Ray–shape intersections

export interface ShapeHit {
  t: number;
  p: Vec3Tuple;
}

const HIT_EPS = 1e-9;

function quadraticRoots(a: number, b: number, c: number): number[] {
  if (Math.abs(a) < 1e-300) return Math.abs(b) < 1e-300 ? [] : [-c / b];
  const disc = b * b - 4 * a * c;
  if (disc < 0) return [];
  const s = Math.sqrt(disc);
  // The stable form: no cancellation in the smaller root.
  const q = -0.5 * (b + (b >= 0 ? s : -s));
  const r1 = q / a;
  const r2 = q !== 0 ? c / q : r1;
  return r1 < r2 ? [r1, r2] : [r2, r1];
}

const at = (o: Vec3Tuple, d: Vec3Tuple, t: number): Vec3Tuple => [
  o[0] + t * d[0],
  o[1] + t * d[1],
  o[2] + t * d[2],
];

function rawHits(shape: Shape, o: Vec3Tuple, d: Vec3Tuple): number[] {
  switch (shape) {
    case 'plane': {
      if (Math.abs(d[2]) < 1e-15) return [];
      const t = -o[2] / d[2];
      const p = at(o, d, t);
      return Math.abs(p[0]) <= 1 + 1e-12 && Math.abs(p[1]) <= 1 + 1e-12 ? [t] : [];
    }
    case 'sphere':
      return quadraticRoots(dot(d, d), 2 * dot(o, d), dot(o, o) - 1);
    case 'cube': {
      let t0 = -Infinity;
      let t1 = Infinity;
      for (let k = 0; k < 3; k++) {
        const ok = o[k] ?? 0;
        const dk = d[k] ?? 0;
        if (Math.abs(dk) < 1e-15) {
          if (Math.abs(ok) > 1) return [];
          continue;
        }
        const a = (-1 - ok) / dk;
        const b = (1 - ok) / dk;
        t0 = Math.max(t0, Math.min(a, b));
        t1 = Math.min(t1, Math.max(a, b));
      }
      return t0 <= t1 ? [t0, t1] : [];
    }
    case 'cylinder': {
      const ts = quadraticRoots(
        d[0] * d[0] + d[2] * d[2],
        2 * (o[0] * d[0] + o[2] * d[2]),
        o[0] ** 2 + o[2] ** 2 - 1,
      );
      const side = ts.filter((t) => Math.abs(at(o, d, t)[1]) <= 1 + 1e-12);
      const caps: number[] = [];
      if (Math.abs(d[1]) > 1e-15) {
        for (const y of [1, -1]) {
          const t = (y - o[1]) / d[1];
          const p = at(o, d, t);
          if (p[0] * p[0] + p[2] * p[2] <= 1 + 1e-12) caps.push(t);
        }
      }
      return [...side, ...caps];
    }
    case 'torus':
      return torusHits(o, d);
  }
}

/** The implicit torus (ρ − R)² + y² − r² along the ray. */
function torusF(o: Vec3Tuple, d: Vec3Tuple, t: number): number {
  const x = o[0] + t * d[0];
  const y = o[1] + t * d[1];
  const z = o[2] + t * d[2];
  const q = Math.hypot(x, z) - TORUS_R;
  return q * q + y * y - TORUS_TUBE * TORUS_TUBE;
}

/**
 * The torus by sampling its implicit function inside its bounding sphere (radius R + r) and bisecting every
 * sign change: a ray that only grazes the tube (two roots closer than a step) is missed.
 */
function torusHits(o: Vec3Tuple, d: Vec3Tuple): number[] {
  const span = quadraticRoots(dot(d, d), 2 * dot(o, d), dot(o, o) - (TORUS_R + TORUS_TUBE) ** 2);
  if (span.length < 2) return [];
  const [a = 0, b = 0] = span;
  const N = 2048;
  const out: number[] = [];
  let t0 = a;
  let f0 = torusF(o, d, t0);
  for (let k = 1; k <= N; k++) {
    const t1 = a + ((b - a) * k) / N;
    const f1 = torusF(o, d, t1);
    if (f0 === 0) out.push(t0);
    else if (f0 * f1 < 0) {
      let lo = t0;
      let hi = t1;
      let flo = f0;
      for (let i = 0; i < 80; i++) {
        const mid = 0.5 * (lo + hi);
        const fm = torusF(o, d, mid);
        if (fm === 0 || mid === lo || mid === hi) {
          lo = hi = mid;
          break;
        }
        if (flo * fm < 0) hi = mid;
        else {
          lo = mid;
          flo = fm;
        }
      }
      out.push(0.5 * (lo + hi));
    }
    t0 = t1;
    f0 = f1;
  }
  return out;
}

/**
 * Every point where the ray o + t d (t > 0) meets the shape's surface, nearest first (a hit on an edge is
 * counted once). d need not have unit length; a zero or non-finite d throws a RangeError.
 */
export function intersectShape(shape: Shape, o: Vec3Tuple, d: Vec3Tuple): ShapeHit[] {
  requirePoint(o);
  requirePoint(d);
  if (!(dot(d, d) > 0)) throw new RangeError('the ray needs a direction other than zero');
  const ts = rawHits(shape, o, d)
    .filter((t) => t > HIT_EPS)
    .sort((x, y) => x - y);
  const scale = Math.sqrt(dot(d, d));
  const out: ShapeHit[] = [];
  for (const t of ts) {
    const last = out[out.length - 1];
    if (last !== undefined && (t - last.t) * scale < 1e-9) continue;
    out.push({ t, p: at(o, d, t) });
  }
  return out;
}

/**
 * Texture → object: every point of the shape that the mapping sends to (u, v). Planar: where the line
 * (2u − 1, 2v − 1, z) meets the shape; cylindrical: the ray from (0, 2v − 1, 0) in the direction φ; spherical:
 * the ray from the origin towards sphericalInverse(u, v); own: the shape's charts (ownInverse).
 */
export function unmapPoints(shape: Shape, mapping: Mapping, u: number, v: number): Vec3Tuple[] {
  requireUV(u, v);
  switch (mapping) {
    case 'planar':
      return intersectShape(shape, [2 * u - 1, 2 * v - 1, -4], [0, 0, 1]).map((h) => h.p);
    case 'cylindrical': {
      const [x, , z] = cylindricalInverse(u, v);
      return intersectShape(shape, [0, 2 * v - 1, 0], [x, 0, z]).map((h) => h.p);
    }
    case 'spherical':
      return intersectShape(shape, [0, 0, 0], sphericalInverse(u, v)).map((h) => h.p);
    case 'own':
      return ownInverse(shape, u, v);
  }
}

/** The outward unit normal of the shape at a surface point. */
export function shapeNormal(shape: Shape, p: Vec3Tuple): Vec3Tuple {
  requirePoint(p);
  switch (shape) {
    case 'plane':
      return [0, 0, 1];
    case 'cube':
      return [...(CUBE_FACES[chartOf('cube', p)]?.n ?? [0, 0, 1])] as Vec3Tuple;
    case 'cylinder': {
      const c = chartOf('cylinder', p);
      if (c === 1) return [0, 1, 0];
      if (c === 2) return [0, -1, 0];
      const r = Math.hypot(p[0], p[2]) || 1;
      return [p[0] / r, 0, p[2] / r];
    }
    case 'sphere': {
      const r = Math.hypot(p[0], p[1], p[2]) || 1;
      return [p[0] / r, p[1] / r, p[2] / r];
    }
    case 'torus': {
      const rho = Math.hypot(p[0], p[2]) || 1;
      const cx = (TORUS_R * p[0]) / rho;
      const cz = (TORUS_R * p[2]) / rho;
      const n: Vec3Tuple = [p[0] - cx, p[1], p[2] - cz];
      const l = Math.hypot(...n) || 1;
      return [n[0] / l, n[1] / l, n[2] / l];
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Stretch

/** ∇u and ∇v of the mapping at p (3D gradients), Infinity components where u is undefined (on the axis). */
function gradients(shape: Shape, mapping: Mapping, p: Vec3Tuple): [Vec3Tuple, Vec3Tuple] {
  const [x, y, z] = p;
  const rho2 = x * x + z * z;
  const azimuth = (): Vec3Tuple =>
    rho2 < AXIS_EPS * AXIS_EPS ? [Infinity, 0, Infinity] : [z / (TAU * rho2), 0, -x / (TAU * rho2)];
  switch (mapping) {
    case 'planar':
      return [
        [0.5, 0, 0],
        [0, 0.5, 0],
      ];
    case 'cylindrical':
      return [azimuth(), [0, 0.5, 0]];
    case 'spherical': {
      // v = ½ + asin(y/r)/π: ∇v = (r² e_y − y p) / (π r² ρ).
      const r2 = rho2 + y * y;
      const rho = Math.sqrt(rho2);
      if (rho < AXIS_EPS) return [azimuth(), [Infinity, Infinity, Infinity]];
      const k = 1 / (Math.PI * r2 * rho);
      return [azimuth(), [-y * x * k, (r2 - y * y) * k, -y * z * k]];
    }
    case 'own':
      return ownGradients(shape, p, azimuth);
  }
}

function ownGradients(shape: Shape, p: Vec3Tuple, azimuth: () => Vec3Tuple): [Vec3Tuple, Vec3Tuple] {
  switch (shape) {
    case 'plane':
      return gradients(shape, 'planar', p);
    case 'sphere':
      return gradients(shape, 'spherical', p);
    case 'cube': {
      const f = cubeFace(chartOf('cube', p));
      return [f.a.map((c) => c / 2) as Vec3Tuple, f.b.map((c) => c / 2) as Vec3Tuple];
    }
    case 'cylinder': {
      const c = chartOf('cylinder', p);
      if (c === 0) return gradients(shape, 'cylindrical', p);
      return [
        [0.5, 0, 0],
        [0, 0, c === 1 ? -0.5 : 0.5],
      ];
    }
    case 'torus': {
      // ψ = atan2(y, ρ − R): ∇ψ = ((ρ − R) e_y − y ∇ρ) / ((ρ − R)² + y²), ∇ρ = (x, 0, z)/ρ.
      const rho = Math.hypot(p[0], p[2]);
      const q = rho - TORUS_R;
      const den = TAU * (q * q + p[1] * p[1]);
      return [azimuth(), [(-p[1] * p[0]) / (rho * den), q / den, (-p[1] * p[2]) / (rho * den)]];
    }
  }
}

export interface Stretch {
  /** The Jacobian ∂(u, v)/∂(s, t) in an orthonormal tangent frame (s, t) at the point: rows u, v. */
  jacobian: [[number, number], [number, number]];
  /** Its singular values, σ₁ ≥ σ₂: how far (u, v) moves at most and at least for a unit step on the surface. */
  sigmaMax: number;
  sigmaMin: number;
  /** |det J| = σ₁σ₂: texture area per unit surface area. */
  area: number;
}

/**
 * The stretch of the mapping at a surface point of the shape: the Jacobian of (u, v) restricted to the
 * surface's tangent plane and its singular values. σ₁ → ∞ where u is undefined (the poles): there a whole
 * row of the texture shrinks to a point; σ₂ = 0 where the surface runs along the projection (planar on a
 * cube's side faces): one texel is smeared along it. At a pole the result is σ₁ = ∞.
 */
export function mappingStretch(shape: Shape, mapping: Mapping, p: Vec3Tuple): Stretch {
  requirePoint(p);
  const n = shapeNormal(shape, p);
  // A tangent frame: s ⟂ n from the axis least aligned with n, t = n × s.
  const ax: Vec3Tuple = Math.abs(n[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const sRaw: Vec3Tuple = [
    ax[1] * n[2] - ax[2] * n[1],
    ax[2] * n[0] - ax[0] * n[2],
    ax[0] * n[1] - ax[1] * n[0],
  ];
  const sl = Math.hypot(...sRaw);
  const s: Vec3Tuple = [sRaw[0] / sl, sRaw[1] / sl, sRaw[2] / sl];
  const t: Vec3Tuple = [n[1] * s[2] - n[2] * s[1], n[2] * s[0] - n[0] * s[2], n[0] * s[1] - n[1] * s[0]];
  const [gu, gv] = gradients(shape, mapping, p);
  if (![...gu, ...gv].every(Number.isFinite))
    return {
      jacobian: [
        [Infinity, Infinity],
        [Infinity, Infinity],
      ],
      sigmaMax: Infinity,
      sigmaMin: 0,
      area: Infinity,
    };
  const a = dot(gu, s);
  const b = dot(gu, t);
  const c = dot(gv, s);
  const d = dot(gv, t);
  const [sigmaMax, sigmaMin] = singularValues2(a, b, c, d);
  return {
    jacobian: [
      [a, b],
      [c, d],
    ],
    sigmaMax,
    sigmaMin,
    area: Math.abs(a * d - b * c),
  };
}

/** The singular values of [[a, b], [c, d]], larger first: √((S ± √(S² − 4D²))/2), S = a² + b² + c² + d², D = det. */
export function singularValues2(a: number, b: number, c: number, d: number): [number, number] {
  const S = a * a + b * b + c * c + d * d;
  const D = a * d - b * c;
  const root = Math.sqrt(Math.max(0, S * S - 4 * D * D));
  const big = Math.sqrt((S + root) / 2);
  // σ₁σ₂ = |D|: the smaller from the product avoids the cancellation in S − root.
  return [big, big > 0 ? Math.abs(D) / big : 0];
}

/**
 * The seam of the mapping on the shape as points: where u jumps from 1 to 0 (cylindrical, spherical: the
 * half-plane x = 0, z < 0, sampled by n rays from the origin within it), or the borders of the own charts
 * (own: the edges of the unit square mapped by every chart). Planar mapping has no seam.
 */
export function seamPoints(shape: Shape, mapping: Mapping, n = 96): Vec3Tuple[] {
  const out: Vec3Tuple[] = [];
  if (mapping === 'planar') return out;
  if (mapping === 'own') {
    for (let k = 0; k <= n; k++) {
      const s = k / n;
      for (const [u, v] of [
        [0, s],
        [1, s],
        [s, 0],
        [s, 1],
      ] as const) {
        for (let c = 0; c < chartCount(shape); c++) {
          const p = chartPoint(shape, c, u, v);
          if (p !== null) out.push(p);
        }
      }
    }
    return out;
  }
  for (let k = 1; k < n; k++) {
    const a = -Math.PI / 2 + (Math.PI * k) / n;
    for (const h of intersectShape(shape, [0, 0, 0], [0, Math.sin(a), -Math.cos(a)])) out.push(h.p);
  }
  return out;
}

/** The singular points of the cylindrical and spherical maps on the shape: where the y axis meets it. */
export function polePoints(shape: Shape, mapping: Mapping): Vec3Tuple[] {
  if (mapping !== 'cylindrical' && mapping !== 'spherical' && !(mapping === 'own' && shape === 'sphere'))
    return [];
  return [
    ...intersectShape(shape, [0, 0, 0], [0, 1, 0]),
    ...intersectShape(shape, [0, 0, 0], [0, -1, 0]),
  ].map((h) => h.p);
}
