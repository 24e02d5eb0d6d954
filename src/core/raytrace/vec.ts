// Small plain-number 3-vector helpers for the ray-tracing module: validated reads of gl-matrix vec3 inputs and tuple arithmetic.
import type { vec3 } from 'gl-matrix';

/**
 * "Parallel" threshold shared by every ray test: a determinant below this fraction of the product of the
 * vector lengths involved means they are (numerically) linearly dependent, at any scene scale. 1e-9 keeps
 * the rounding error of a grazing hit far below the BVH's box padding, so BVH and brute force agree.
 */
export const PARALLEL_EPS = 1e-9;

/** A 3-vector as a plain tuple of doubles (a valid gl-matrix vec3, but without Float32 rounding). */
export type Vec3 = [number, number, number];

/** Reads a vec3 input into a double tuple; throws a RangeError on a missing or non-finite component. */
export function read3(name: string, v: vec3): Vec3 {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  if (v.length !== 3 || x === undefined || y === undefined || z === undefined) {
    throw new RangeError(`${name} must be a 3-vector, got length ${String(v.length)}`);
  }
  if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
    throw new RangeError(`${name} must have finite components, got (${x}, ${y}, ${z})`);
  }
  return [x, y, z];
}

/** Like read3, and also rejects the zero vector (a direction or a normal must have a length). */
export function readDir3(name: string, v: vec3): Vec3 {
  const r = read3(name, v);
  if (r[0] === 0 && r[1] === 0 && r[2] === 0) {
    throw new RangeError(`${name} must not be the zero vector`);
  }
  return r;
}

export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);
export const normalize = (a: Vec3): Vec3 => scale(a, 1 / length(a));
/** The point on the ray o + t d. */
export const along = (o: Vec3, d: Vec3, t: number): Vec3 => [
  o[0] + t * d[0],
  o[1] + t * d[1],
  o[2] + t * d[2],
];
