// The transparency widget's model: defaults, the drawing order as scene indices, clamping, the link, the
// presenter's strategy steps and a message for an opacity outside (0, 1).
import { describe, expect, it } from 'vitest';
import { transparentIndex } from '../../src/render/transparency';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/visibility-transparency/model';

const start = model.init(defaults(params));

describe('visibility-transparency model', () => {
  it('defaults: sorted, interpenetrating scene, α 0.5, A, B, C drawn in that order', () => {
    const v = derive(start);
    expect(v.strategy).toBe('sorted');
    expect(v.layout).toBe('pierce');
    expect(v.alpha).toBe(0.5);
    expect(v.order).toEqual([transparentIndex(0), transparentIndex(1), transparentIndex(2)]);
    expect(v.tex).toContain('\\alpha');
  });

  it('the order choice names the scene objects; CBA draws C first', () => {
    const v = derive(reduce(start, { type: 'set', values: { order: 'CBA' } }));
    expect(v.order).toEqual([transparentIndex(2), transparentIndex(1), transparentIndex(0)]);
  });

  it('clamps layers and α into their ranges; the same state comes back unchanged', () => {
    const s = reduce(start, { type: 'set', values: { layers: 40, alpha: 3 } });
    expect(s.layers).toBe(8);
    expect(s.alpha).toBe(0.95);
    expect(reduce(s, { type: 'set', values: { layers: 8 } })).toBe(s);
  });

  it('an opacity of 0 or 1 (a hand-made state) is a message, not a picture', () => {
    expect(() => derive({ ...start, alpha: 1 })).toThrow(RangeError);
    expect(() => derive({ ...start, alpha: 0 })).toThrow(RangeError);
  });

  it('the link round-trips; a bad value falls back to the default', () => {
    const s = reduce(start, {
      type: 'set',
      values: { strategy: 'wboit', view: 'top', layers: 5, order: 'BCA' },
    });
    const back = decodeParams(params, encodeParams(params, s));
    expect(back.values).toEqual(s);
    expect(decodeParams(params, 'strategy=magic').values.strategy).toBe('sorted');
  });

  it('presenter → steps through the strategies and wraps', () => {
    const p = model.presenter!;
    let s = start;
    const seen: string[] = [];
    for (let k = 0; k < 5; k++) {
      s = reduce(s, p.step(s, 1));
      seen.push(s.strategy);
    }
    expect(seen).toEqual(['unsorted', 'peeling', 'wboit', 'painter', 'sorted']);
  });
});
