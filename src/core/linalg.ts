// Small linear-algebra helpers shared by the core's maths modules: validated reads of gl-matrix values and row-wise matrix builders.
import type { mat3, mat4, ReadonlyMat3, ReadonlyMat4, ReadonlyVec3, vec3 } from 'gl-matrix';
import { requireFinite } from './errors';

/** A plain 3-component tuple: what the core computes with after validating a gl-matrix vec3. */
export type Vec3Tuple = [number, number, number];

/**
 * Reads a vector of exactly `n` finite components into a plain array, or throws a RangeError naming `name`.
 * gl-matrix values may be tuples or typed arrays; reading them once keeps the index checks in one place.
 */
export function readVec(name: string, v: ArrayLike<number>, n: number): number[] {
  if (v === null || typeof v !== 'object' || v.length !== n) {
    throw new RangeError(`${name} must have exactly ${n} components, got ${describeLength(v)}`);
  }
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    out.push(requireFinite(`${name}[${i}]`, v[i] ?? Number.NaN));
  }
  return out;
}

function describeLength(v: unknown): string {
  if (v !== null && typeof v === 'object' && 'length' in v) return `${String(v.length)}`;
  return String(v);
}

/** Reads a validated vec3 as a tuple. */
export function readVec3(name: string, v: ReadonlyVec3): Vec3Tuple {
  const a = readVec(name, v, 3);
  return [a[0] ?? 0, a[1] ?? 0, a[2] ?? 0];
}

/** Reads a validated mat3 (9 finite numbers, column-major). */
export function readMat3(name: string, m: ReadonlyMat3): number[] {
  return readVec(name, m, 9);
}

/** Reads a validated mat4 (16 finite numbers, column-major). */
export function readMat4(name: string, m: ReadonlyMat4): number[] {
  return readVec(name, m, 16);
}

/**
 * Builds a mat3 from its entries written row by row, as the lecture prints matrices; stored column-major.
 * Float64Array keeps the values the UI shows free of float32 rounding (cos 90° stays 6e-17, not -4e-8), and
 * -0 becomes 0 so a table never prints "-0".
 */
export function mat3FromRows(rows: readonly (readonly number[])[]): mat3 {
  const out = new Float64Array(9);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) out[c * 3 + r] = (rows[r]?.[c] ?? 0) + 0;
  }
  return out;
}

/** Builds a mat4 from its entries written row by row; stored column-major in a Float64Array. */
export function mat4FromRows(rows: readonly (readonly number[])[]): mat4 {
  const out = new Float64Array(16);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) out[c * 4 + r] = (rows[r]?.[c] ?? 0) + 0;
  }
  return out;
}

/** The product a * b of two n x n column-major matrices, as a new Float64Array. */
export function multiplyN(a: readonly number[], b: readonly number[], n: number): Float64Array {
  const out = new Float64Array(n * n);
  for (let c = 0; c < n; c++) {
    for (let r = 0; r < n; r++) {
      let sum = 0;
      for (let k = 0; k < n; k++) sum += (a[k * n + r] ?? 0) * (b[c * n + k] ?? 0);
      out[c * n + r] = sum;
    }
  }
  return out;
}

/** The identity matrix of size n, column-major. */
export function identityN(n: number): Float64Array {
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; i++) out[i * n + i] = 1;
  return out;
}

export function dot3(a: Vec3Tuple, b: Vec3Tuple): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross3(a: Vec3Tuple, b: Vec3Tuple): Vec3Tuple {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function length3(a: Vec3Tuple): number {
  return Math.hypot(a[0], a[1], a[2]);
}

/** a / |a|; a zero (or vanishingly short) vector throws a RangeError naming `name`. */
export function normalize3(name: string, a: Vec3Tuple): Vec3Tuple {
  const len = length3(a);
  if (!(len > 1e-300)) throw new RangeError(`${name} must be a non-zero vector, got (${a.join(', ')})`);
  return [a[0] / len, a[1] / len, a[2] / len];
}

/** A fresh gl-matrix vec3 (Float64Array) holding `a`, with -0 turned into 0 (-0 + 0 is +0). */
export function toVec3(a: Vec3Tuple): vec3 {
  return Float64Array.from(a, (x) => x + 0);
}
