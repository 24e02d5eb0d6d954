// Numbers as text and TeX across many decades (the formulas and sentences of the tone-mapping and
// depth-precision widgets), by hand.
import { describe, expect, it } from 'vitest';
import { sig, superscript, texNum, texSig } from '../../src/services/tex';

describe('numbers across many decades', () => {
  it('keeps plain decimals between 0.001 and 10⁴ and a power of ten outside', () => {
    expect(sig(0.0414)).toBe('0.0414');
    expect(sig(12.34)).toBe('12.3');
    expect(sig(-2)).toBe('−2');
    expect(sig(0)).toBe('0');
    expect(sig(0.000414)).toBe('4.14·10⁻⁴');
    expect(sig(5.96e-8)).toBe('5.96·10⁻⁸');
    expect(sig(120000)).toBe('1.20·10⁵');
    // A mantissa that rounds up to 10 moves into the exponent.
    expect(sig(9.999e-5)).toBe('1.00·10⁻⁴');
  });

  it('writes the same as TeX', () => {
    expect(texSig(5.96e-8)).toBe('{5.96\\cdot 10^{-8}}');
    expect(texSig(-0.5)).toBe('{-0.5}');
    expect(texNum(-0.0001)).toBe('{0}');
  });

  it('writes exponents in superscript digits', () => {
    expect(superscript(-12)).toBe('⁻¹²');
    expect(superscript(5)).toBe('⁵');
  });
});
