// Degrees and radians: the worked values, and the two directions undo each other.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { degToRad, radToDeg } from '../../src/core';

describe('degToRad and radToDeg', () => {
  it('give the known values: 180° = π, 90° = π/2, −45° = −π/4, 1 rad ≈ 57.2958°', () => {
    expect(degToRad(180)).toBe(Math.PI);
    expect(degToRad(90)).toBe(Math.PI / 2);
    expect(degToRad(-45)).toBe(-Math.PI / 4);
    expect(radToDeg(Math.PI)).toBe(180);
    expect(radToDeg(1)).toBeCloseTo(57.29577951308232, 12);
  });

  it('undo each other', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (d) => {
        expect(radToDeg(degToRad(d))).toBeCloseTo(d, 6);
      }),
      { seed: 180 },
    );
  });
});
