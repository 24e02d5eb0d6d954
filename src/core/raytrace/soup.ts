// The triangle soup's shared pieces: input checks, the one ray-triangle test the BVH, the k-d tree and the brute force all use, and the brute force itself.
import { PARALLEL_EPS } from './vec';

/** The nearest hit of a ray: its parameter t and the index of the triangle in the soup. */
export interface Hit {
  t: number;
  triangle: number;
}

/** Work counters for the widget: what a BVH saves over brute force (n triangle tests per ray). */
export interface TraversalStats {
  rays: number;
  /** Nodes whose box was tested against a ray. */
  nodeVisits: number;
  /** Ray-triangle tests done in leaves. */
  triangleTests: number;
}

// ------------------------------------------------------------------------------- the triangle test
// One triangle is 10 floats: the vertices A, B, C as given (float32, so the copy is exact) and the parallel
// threshold PARALLEL_EPS·|B-A|·|C-A| (times |d| per ray). 40 bytes instead of 80 for precomputed edges in
// double: the test is memory-bound, and B - A of two floats is computed in double the same way every time.
// The BVH and the brute force both fill this with prepareTriangle and test it with hitTriangle, so they
// compute bit-identical t for every triangle.
export const TRI_WORDS = 10;

export function prepareTriangle(positions: Float32Array, i: number, out: Float32Array, o: number): void {
  const p = i * 9;
  for (let k = 0; k < 9; k++) out[o + k] = positions[p + k]!; // typed-array reads inside the checked length
  const e1x = positions[p + 3]! - positions[p]!;
  const e1y = positions[p + 4]! - positions[p + 1]!;
  const e1z = positions[p + 5]! - positions[p + 2]!;
  const e2x = positions[p + 6]! - positions[p]!;
  const e2y = positions[p + 7]! - positions[p + 1]!;
  const e2z = positions[p + 8]! - positions[p + 2]!;
  out[o + 9] =
    PARALLEL_EPS *
    Math.sqrt(e1x * e1x + e1y * e1y + e1z * e1z) *
    Math.sqrt(e2x * e2x + e2y * e2y + e2z * e2z);
}

/**
 * Möller-Trumbore: the same system as Cramer's rule on [d, A-B, A-C] (beta = u, gamma = v), solved with
 * the edges E1 = B - A, E2 = C - A. Both windings hit. Returns t > 0, or NaN for no hit (NaN fails every
 * comparison, so the caller needs no extra branch). dLen = |d|.
 */
export function hitTriangle(
  tri: Float32Array,
  o: number,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  dLen: number,
): number {
  const ax = tri[o]!;
  const ay = tri[o + 1]!;
  const az = tri[o + 2]!;
  const e1x = tri[o + 3]! - ax;
  const e1y = tri[o + 4]! - ay;
  const e1z = tri[o + 5]! - az;
  const e2x = tri[o + 6]! - ax;
  const e2y = tri[o + 7]! - ay;
  const e2z = tri[o + 8]! - az;
  const px = dy * e2z - dz * e2y;
  const py = dz * e2x - dx * e2z;
  const pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  const thr = tri[o + 9]! * dLen;
  if (det < thr && det > -thr) return NaN; // parallel, or a degenerate triangle
  const inv = 1 / det;
  const tx = ox - ax;
  const ty = oy - ay;
  const tz = oz - az;
  const u = (tx * px + ty * py + tz * pz) * inv;
  if (u < 0 || u > 1) return NaN;
  const qx = ty * e1z - tz * e1y;
  const qy = tz * e1x - tx * e1z;
  const qz = tx * e1y - ty * e1x;
  const v = (dx * qx + dy * qy + dz * qz) * inv;
  if (v < 0 || u + v > 1) return NaN;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  return t > 0 ? t : NaN;
}

export function checkRay(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  tMax: number,
): void {
  // One test for the common case: a sum of finite numbers is finite (x - x is 0), NaN or ±Infinity in
  // any term makes it NaN. Only then (or on an overflowing sum) are the components looked at one by one.
  const sum = ox + oy + oz + dx + dy + dz;
  if (
    sum - sum !== 0 &&
    !(
      Number.isFinite(ox) &&
      Number.isFinite(oy) &&
      Number.isFinite(oz) &&
      Number.isFinite(dx) &&
      Number.isFinite(dy) &&
      Number.isFinite(dz)
    )
  ) {
    throw new RangeError(
      `the ray needs a finite origin and direction, got (${ox}, ${oy}, ${oz}) + t (${dx}, ${dy}, ${dz})`,
    );
  }
  if (dx === 0 && dy === 0 && dz === 0) throw new RangeError('the ray direction must not be the zero vector');
  if (tMax !== tMax) throw new RangeError('tMax must be a number (Infinity for no limit), got NaN');
}

export function checkPositions(positions: Float32Array): void {
  if (!(positions instanceof Float32Array)) throw new RangeError('positions must be a Float32Array');
  if (positions.length % 9 !== 0) {
    throw new RangeError(
      `positions needs 9 floats per triangle (ax ay az bx by bz cx cy cz), got length ${positions.length}`,
    );
  }
}

const bruteTri = new Float32Array(TRI_WORDS);

/**
 * The nearest hit with 0 < t < tMax by testing every triangle: the reference the BVH must equal (same
 * triangle test; on equal t the lower triangle index wins, in both). Writes hit only when it returns true.
 */
export function intersectBruteForce(
  positions: Float32Array,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  tMax: number,
  hit: Hit,
): boolean {
  checkPositions(positions);
  checkRay(ox, oy, oz, dx, dy, dz, tMax);
  const n = positions.length / 9;
  const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
  let best = tMax;
  let bestTri = -1;
  for (let i = 0; i < n; i++) {
    // A quick rejection first: the start of hitTriangle's own arithmetic, in the same order, so that
    // its u and v are bit for bit the numbers hitTriangle would compute and reject. Only triangles whose
    // plane the ray meets inside them go on to the full test (with the parallel threshold and its two
    // square roots): about a tenth of the cost per triangle.
    const p = i * 9;
    const ax = positions[p]!;
    const ay = positions[p + 1]!;
    const az = positions[p + 2]!;
    const e1x = positions[p + 3]! - ax;
    const e1y = positions[p + 4]! - ay;
    const e1z = positions[p + 5]! - az;
    const e2x = positions[p + 6]! - ax;
    const e2y = positions[p + 7]! - ay;
    const e2z = positions[p + 8]! - az;
    const px = dy * e2z - dz * e2y;
    const py = dz * e2x - dx * e2z;
    const pz = dx * e2y - dy * e2x;
    const inv = 1 / (e1x * px + e1y * py + e1z * pz);
    const tx = ox - ax;
    const ty = oy - ay;
    const tz = oz - az;
    const u = (tx * px + ty * py + tz * pz) * inv;
    if (u < 0 || u > 1) continue;
    const v = (dx * (ty * e1z - tz * e1y) + dy * (tz * e1x - tx * e1z) + dz * (tx * e1y - ty * e1x)) * inv;
    if (v < 0 || u + v > 1) continue;
    prepareTriangle(positions, i, bruteTri, 0);
    const t = hitTriangle(bruteTri, 0, ox, oy, oz, dx, dy, dz, dLen);
    if (t < best) {
      best = t;
      bestTri = i;
    }
  }
  if (bestTri < 0) return false;
  hit.t = best;
  hit.triangle = bestTri;
  return true;
}
