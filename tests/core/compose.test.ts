import type { ReadonlyMat3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  compose2Steps,
  compose3Steps,
  mat3Rows,
  rotate2,
  rotate3,
  translate2,
  translate3,
} from '../../src/core';

const rows = (m: ReadonlyMat3): number[][] =>
  mat3Rows(m).map((r) => r.map((v) => Math.round(v * 1e12) / 1e12 + 0));

describe('composition trace', () => {
  it('T(3, 0)·R(90°) read right to left: I, then R, then T·R (worked by hand)', () => {
    const steps = [...compose2Steps([translate2(3, 0), rotate2(Math.PI / 2)], 'object')];
    expect(steps.map((s) => s.added)).toEqual([-1, 1, 0]);
    expect(steps.map((s) => s.factors)).toEqual([[], [1], [0, 1]]);
    expect(rows(steps[1]?.product ?? new Float64Array(9))).toEqual([
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(rows(steps[2]?.product ?? new Float64Array(9))).toEqual([
      [0, -1, 3],
      [1, 0, 0],
      [0, 0, 1],
    ]);
  });

  it('the same product read left to right moves the axes: I, then T, then T·R', () => {
    const steps = [...compose2Steps([translate2(3, 0), rotate2(Math.PI / 2)], 'axes')];
    expect(steps.map((s) => s.added)).toEqual([-1, 0, 1]);
    expect(rows(steps[1]?.product ?? new Float64Array(9))).toEqual([
      [1, 0, 3],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(rows(steps[2]?.product ?? new Float64Array(9))).toEqual([
      [0, -1, 3],
      [1, 0, 0],
      [0, 0, 1],
    ]);
  });

  it('works for 4×4 too, and an empty product is the identity', () => {
    const s3 = [...compose3Steps([translate3(1, 2, 3), rotate3('z', Math.PI)], 'object')];
    expect(s3).toHaveLength(3);
    expect(Array.from(s3[2]?.product ?? []).map((v) => Math.round(v) + 0)).toEqual([
      -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1,
    ]);
    expect([...compose2Steps([], 'object')].map((s) => Array.from(s.product))).toEqual([
      [1, 0, 0, 0, 1, 0, 0, 0, 1],
    ]);
  });
});
