// The label mark-up of kit/richtext: what a screen reader gets (plain), and that a bare "_" stays text.
import { describe, expect, it } from 'vitest';
import { plain, spoken } from '../../src/widgets/kit/richtext';
import { bracedText } from '../../src/quiz/subscripts';
import { braced } from '../../src/widgets/kit/dom';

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

describe('kit/richtext spoken and kit/dom braced', () => {
  it('reads a subscript after a space (live regions, aria-labels, select options)', () => {
    expect(spoken('Probe: E_{AB} = 20, E_{BC} = 20')).toBe('Probe: E AB = 20, E BC = 20');
    expect(spoken('L_{d} = 0.5; k = 2^{EV}')).toBe('L d = 0.5; k = 2EV');
    expect(spoken('Reinhard extended (L_{white})')).toBe('Reinhard extended (L white)');
  });

  it('braces bare subscripts and leaves braced ones alone', () => {
    expect(braced('Axis n_y')).toBe('Axis n_{y}');
    expect(braced('k_{ambient} (colour), n_s')).toBe('k_{ambient} (colour), n_{s}');
    expect(braced('a _ b, GL_LESS')).toBe('a _ b, GL_{LESS}');
  });
});

describe('quiz/subscripts bracedText (the parts kit/richtext draws)', () => {
  it('reads only braced marks, nested ones from the outside in; a bare mark or an open brace stays text', () => {
    expect(bracedText('k_{ambient} · I')).toEqual(['k', { sub: ['ambient'] }, ' · I']);
    expect(bracedText('max(0, r·v)^{n_{s}}')).toEqual(['max(0, r·v)', { sup: ['n', { sub: ['s'] }] }]);
    expect(bracedText('GL_LESS, x_inters')).toEqual(['GL_LESS, x_inters']);
    expect(bracedText('a_{b')).toEqual(['a_{b']);
    expect(bracedText('')).toEqual([]);
  });
});
