// Secondary rays and antialiasing: reflection, refraction (Snell), Fresnel (Schlick and exact) and supersampling patterns inside one pixel.
import type { vec3 } from 'gl-matrix';
import { requireFinite, requireInt } from '../errors';
import { type Vec3, readDir3, dot, normalize } from './vec';
import { mulberry32 } from './prng';

/**
 * The mirror direction r = d - 2 (d·n) n. The normal is normalised first (either side works: the result is
 * the same for n and -n); d keeps its length.
 */
export function reflect(d: vec3, n: vec3): Vec3 {
  const dd = readDir3('d', d);
  const nn = normalize(readDir3('n', n));
  const k = 2 * dot(dd, nn);
  return [dd[0] - k * nn[0], dd[1] - k * nn[1], dd[2] - k * nn[2]];
}

/**
 * The refracted direction (unit length) for a ray with direction d hitting a surface with normal n, where
 * eta = n1 / n2 (n1: the medium the ray comes from). Both are normalised first, and n is flipped to face
 * the incoming ray when it points along d, so either side of the surface works. Returns null on total
 * internal reflection (eta · sin θ1 > 1). Snell: n1 sin θ1 = n2 sin θ2.
 */
export function refract(d: vec3, n: vec3, eta: number): Vec3 | null {
  const dd = normalize(readDir3('d', d));
  let nn = normalize(readDir3('n', n));
  requireFinite('eta', eta);
  if (!(eta > 0)) throw new RangeError(`eta = n1/n2 must be > 0, got ${eta}`);
  let cos1 = -dot(dd, nn);
  if (cos1 < 0) {
    nn = [-nn[0], -nn[1], -nn[2]];
    cos1 = -cos1;
  }
  const sin2sq = eta * eta * Math.max(0, 1 - cos1 * cos1);
  if (sin2sq > 1) return null;
  const cos2 = Math.sqrt(1 - sin2sq);
  // t = eta d + (eta cos θ1 - cos θ2) n: the tangential part scales by eta, the normal part is -cos θ2 n.
  const k = eta * cos1 - cos2;
  return normalize([eta * dd[0] + k * nn[0], eta * dd[1] + k * nn[1], eta * dd[2] + k * nn[2]]);
}

function readFresnelArgs(cosTheta: number, n1: number, n2: number): void {
  requireFinite('cosTheta', cosTheta);
  requireFinite('n1', n1);
  requireFinite('n2', n2);
  if (cosTheta < 0 || cosTheta > 1) throw new RangeError(`cosTheta must be in [0, 1], got ${cosTheta}`);
  if (!(n1 > 0) || !(n2 > 0))
    throw new RangeError(`refractive indices must be > 0, got n1 = ${n1}, n2 = ${n2}`);
}

/**
 * Schlick's approximation of the reflected fraction: R0 + (1 - R0)(1 - cos)^5, R0 = ((n1 - n2)/(n1 + n2))².
 * cosTheta is the cosine of the angle of incidence. Going into a thinner medium (n1 > n2) the formula uses
 * the transmitted angle's cosine instead (else it is far off near the critical angle), and gives 1 beyond it.
 */
export function schlick(cosTheta: number, n1: number, n2: number): number {
  readFresnelArgs(cosTheta, n1, n2);
  const r0 = ((n1 - n2) / (n1 + n2)) ** 2;
  let c = cosTheta;
  if (n1 > n2) {
    const sin2sq = (n1 / n2) ** 2 * (1 - c * c);
    if (sin2sq >= 1) return 1;
    c = Math.sqrt(1 - sin2sq);
  }
  return r0 + (1 - r0) * (1 - c) ** 5;
}

/**
 * The Fresnel equations for unpolarised light: the mean of rs² and rp² (s- and p-polarised reflectance).
 * cosTheta is the cosine of the angle of incidence; total internal reflection gives 1.
 */
export function fresnelExact(cosTheta: number, n1: number, n2: number): number {
  readFresnelArgs(cosTheta, n1, n2);
  const cosI = cosTheta;
  const sinTsq = (n1 / n2) ** 2 * (1 - cosI * cosI);
  if (sinTsq >= 1) return 1;
  const cosT = Math.sqrt(1 - sinTsq);
  const rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
  const rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
  return (rs * rs + rp * rp) / 2;
}

/**
 * The Fresnel equations' amplitude ratios for s- and p-polarised light, r_s = (n1 cos θi − n2 cos θt) /
 * (n1 cos θi + n2 cos θt) and r_p = (n2 cos θi − n1 cos θt) / (n2 cos θi + n1 cos θt), with cos θt from
 * Snell; the reflectances are r_s², r_p², their mean is fresnelExact. Null on total internal reflection.
 */
export function fresnelAmplitudes(
  cosTheta: number,
  n1: number,
  n2: number,
): { rs: number; rp: number; cosT: number } | null {
  readFresnelArgs(cosTheta, n1, n2);
  const sinTsq = (n1 / n2) ** 2 * (1 - cosTheta * cosTheta);
  if (sinTsq >= 1) return null;
  const cosT = Math.sqrt(1 - sinTsq);
  const rs = (n1 * cosTheta - n2 * cosT) / (n1 * cosTheta + n2 * cosT);
  const rp = (n2 * cosTheta - n1 * cosT) / (n2 * cosTheta + n1 * cosT);
  return { rs, rp, cosT };
}

// ------------------------------------------------------------------------------------- sampling patterns

/** A sample position inside the pixel, both coordinates in [0, 1). */
export type Sample2 = [x: number, y: number];

export type SamplePatternKind = 'regular' | 'random' | 'jittered' | 'rotated' | 'poisson';

function readCount(name: string, n: number): number {
  requireInt(name, n);
  if (n < 1 || n > 65536) throw new RangeError(`${name} must be an integer in [1, 65536], got ${n}`);
  return n;
}

/** n × n cell centres: ((i + 0.5)/n, (j + 0.5)/n). Regular, so it aliases on regular detail. */
export function regularGrid(n: number): Sample2[] {
  readCount('n', n);
  const out: Sample2[] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) out.push([(i + 0.5) / n, (j + 0.5) / n]);
  return out;
}

/** `count` independent uniform samples: no aliasing, but clumps and gaps (noise). */
export function randomSamples(count: number, seed: number): Sample2[] {
  readCount('count', count);
  const rnd = mulberry32(seed);
  const out: Sample2[] = [];
  for (let k = 0; k < count; k++) out.push([rnd(), rnd()]);
  return out;
}

/** Jittered (stratified): the pixel split into n × n cells, one uniform sample inside each cell. */
export function jitteredSamples(n: number, seed: number): Sample2[] {
  readCount('n', n);
  const rnd = mulberry32(seed);
  const out: Sample2[] = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) out.push([(i + rnd()) / n, (j + rnd()) / n]);
  return out;
}

/**
 * Rotated grid (RGSS for n = 2): an n × n square grid turned by atan(1/n), so that each of the n² columns
 * and n² rows of the pixel holds exactly one sample; near-horizontal and near-vertical edges get n² levels.
 * Sample (i, j) sits at x = (n i + j + 0.5)/n², y = (n (n - 1 - j) + i + 0.5)/n².
 */
export function rotatedGrid(n: number): Sample2[] {
  readCount('n', n);
  const nn = n * n;
  const out: Sample2[] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) out.push([(n * i + j + 0.5) / nn, (n * (n - 1 - j) + i + 0.5) / nn]);
  }
  return out;
}

/** The default Poisson-disc distance for `count` samples: dart throwing saturates well above count. */
export function poissonDefaultDistance(count: number): number {
  return 0.7 / Math.sqrt(count);
}

/**
 * Poisson disc by dart throwing: uniform candidates, kept only when at least minDistance from every kept
 * sample. Stops at `count` samples or after 1000·count rejected darts in a row, so it may return fewer
 * when minDistance is too large for count; with the default distance it reaches count.
 */
export function poissonDisc(
  count: number,
  seed: number,
  minDistance = poissonDefaultDistance(count),
): Sample2[] {
  readCount('count', count);
  requireFinite('minDistance', minDistance);
  if (minDistance < 0) throw new RangeError(`minDistance must be >= 0, got ${minDistance}`);
  const rnd = mulberry32(seed);
  const out: Sample2[] = [];
  const d2 = minDistance * minDistance;
  let misses = 0;
  while (out.length < count && misses < 1000 * count) {
    const x = rnd();
    const y = rnd();
    let ok = true;
    for (const [sx, sy] of out) {
      if ((sx - x) ** 2 + (sy - y) ** 2 < d2) {
        ok = false;
        break;
      }
    }
    if (ok) {
      out.push([x, y]);
      misses = 0;
    } else {
      misses++;
    }
  }
  return out;
}

/**
 * One entry point for the antialiasing widget: `count` samples of the given kind. Grid-based kinds
 * (regular, jittered, rotated) need a square count (1, 4, 9, 16, ...); the seed is ignored by the
 * deterministic ones (regular, rotated).
 */
export function samplePattern(kind: SamplePatternKind, count: number, seed: number): Sample2[] {
  readCount('count', count);
  requireInt('seed', seed);
  const side = Math.round(Math.sqrt(count));
  const needSquare = kind === 'regular' || kind === 'jittered' || kind === 'rotated';
  if (needSquare && side * side !== count) {
    throw new RangeError(`the ${kind} pattern needs a square sample count (1, 4, 9, 16, ...), got ${count}`);
  }
  switch (kind) {
    case 'regular':
      return regularGrid(side);
    case 'random':
      return randomSamples(count, seed);
    case 'jittered':
      return jitteredSamples(side, seed);
    case 'rotated':
      return rotatedGrid(side);
    case 'poisson':
      return poissonDisc(count, seed);
  }
}
