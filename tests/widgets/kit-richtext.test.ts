// The label mark-up of kit/richtext: what a screen reader gets (plain), and that a bare "_" stays text.
import { describe, expect, it } from 'vitest';
import { plain } from '../../src/widgets/kit/richtext';

describe('kit/richtext plain', () => {
  it('drops the _{…} and ^{…} marks and keeps their text, nested too', () => {
    expect(plain('Shininess n_{s}')).toBe('Shininess ns');
    expect(plain('L_{ambient} = k_{ambient} · I_{ambient}')).toBe('Lambient = kambient · Iambient');
    expect(plain('max(0, r·v)^{n_{s}}')).toBe('max(0, r·v)ns');
  });

  it('leaves text without marks alone, a bare _ included', () => {
    expect(plain('x_inters {y}')).toBe('x_inters {y}');
    expect(plain('')).toBe('');
  });
});
