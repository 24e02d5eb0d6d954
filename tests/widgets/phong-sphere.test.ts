// The "three terms on a sphere" model: light moves and orbits stay in range; the predicted highlight is the half vector.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults } from '../../src/services/params';
import { phongTerms } from '../../src/core';
import { EXTENT, highlightNormal, materialOf, params, reduce } from '../../src/widgets/phong-sphere/model';

const base = defaults(params);

describe('phong-sphere model', () => {
  it('moving the light clamps to the view and rounds to 0.01', () => {
    const p = reduce(base, { type: 'moveLight', x: 9, y: -0.123456 });
    expect(p.lx).toBe(EXTENT);
    expect(p.ly).toBe(-0.12);
    expect(reduce(base, { type: 'moveLight', x: NaN, y: 0 }).lx).toBe(0);
  });

  it('orbiting by 90° turns (x, y) into (−y, x); four quarter turns come back', () => {
    const p = reduce({ ...base, lx: 1, ly: 0.5 }, { type: 'orbit', deg: 90 });
    expect(p.lx).toBeCloseTo(-0.5, 12);
    expect(p.ly).toBeCloseTo(1, 12);
    let q = { ...base, lx: 0.8, ly: 0.3 };
    for (let k = 0; k < 4; k++) q = reduce(q, { type: 'orbit', deg: 90 });
    expect(q.lx).toBeCloseTo(0.8, 12);
    expect(q.ly).toBeCloseTo(0.3, 12);
  });

  it('at the predicted highlight normal h the mirror direction r equals v = (0, 0, 1)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.05, max: 2, noNaN: true }),
        (x, y, z) => {
          const h = highlightNormal(x, y, z);
          expect(h).toBeDefined();
          if (h === undefined) return;
          const t = phongTerms({
            ...materialOf(base),
            normal: h,
            toLight: [x, y, z],
            toViewer: [0, 0, 1],
            ambient: { r: 0, g: 0, b: 0 },
            light: { r: 1, g: 1, b: 1 },
          });
          expect(t.rDotV).toBeCloseTo(1, 9);
        },
      ),
      { seed: 5 },
    );
    expect(highlightNormal(0, 0, -1)).toBeUndefined();
  });

  it('a bad colour in the link falls back to the default, and materialOf takes the state’s colours', () => {
    const bad = decodeParams(params, 'kd=zz');
    expect(bad.values.kd).toEqual(params.kd.default);
    expect(bad.notices.map((n) => n.kind)).toEqual(['bad']);
    expect(materialOf(base).kd).toEqual(params.kd.default);
  });
});
