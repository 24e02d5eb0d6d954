import { describe, expect, it } from 'vitest';
import { subscriptText } from '../../src/widgets/kit/dom';

describe('subscripted labels', () => {
  it('reads "n_y" and "k_{ambient}" as their base and subscript, and leaves other text alone', () => {
    expect(subscriptText('Axis n_y')).toBe('Axis ny');
    expect(subscriptText('k_{ambient} (colour)')).toBe('kambient (colour)');
    expect(subscriptText('Shininess n_s')).toBe('Shininess ns');
    expect(subscriptText('a _ b, x^2')).toBe('a _ b, x^2');
    expect(subscriptText('nz of M1')).toBe('nz of M1');
  });
});
