// The depth-precision widget's model: actions, clamping and the link; the count and the curves it derives
// against the core; bad input (far not beyond near) becomes a RangeError for the message, never NaN.
import { beforeAll, describe, expect, it } from 'vitest';
import { DEPTH_FORMATS, depthFight, depthStep } from '../../src/core';
import { setLang } from '../../src/services/i18n';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  IMG_H,
  IMG_W,
  model,
  params,
  reduce,
  type State,
} from '../../src/widgets/visibility-depth/model';

const start = model.init(defaults(params));

beforeAll(() => setLang('en'));

describe('the depth-precision reducer', () => {
  it('sets a value, clamps it into the table, and returns the same state when nothing changes', () => {
    const s = reduce(start, { type: 'set', values: { near: 0.01 } });
    expect(s.near).toBe(0.01);
    expect(reduce(s, { type: 'set', values: { near: 0.01 } })).toBe(s);
    expect(reduce(start, { type: 'set', values: { near: 0 } }).near).toBe(0.001);
    expect(reduce(start, { type: 'set', values: { far: 1e9 } }).far).toBe(100000);
    expect(reduce(start, { type: 'set', values: { tilt: Number.NaN } }).tilt).toBe(0);
  });

  it('steps through the four formats both ways (the presenter keys) and resets', () => {
    let s: State = start;
    const seen: string[] = [];
    for (let i = 0; i < 4; i++) {
      s = reduce(s, model.presenter!.step(s, 1));
      seen.push(s.format);
    }
    expect(seen).toEqual(['float32', 'float32rev', 'unorm16', 'unorm24']);
    expect(reduce(start, { type: 'format', by: -1 }).format).toBe('unorm16');
    const moved = reduce(start, { type: 'set', values: { near: 1, sep: 0.1 } });
    expect(reduce(moved, model.presenter!.reset(moved))).toEqual(start);
  });

  it('round-trips through the link', () => {
    const s = reduce(start, {
      type: 'set',
      values: {
        format: 'float32rev',
        near: 0.005,
        far: 20000,
        dist: 123.4,
        sep: 0.00025,
        tilt: -1.5,
        mark: true,
      },
    });
    const { values } = decodeParams(params, encodeParams(params, model.toParams(s)));
    expect(model.init(values)).toEqual(s);
  });
});

describe('what derive shows', () => {
  it('counts the core’s fighting pixels for the state, in words', () => {
    const s = reduce(start, { type: 'set', values: { format: 'unorm16' } });
    const v = derive(s);
    const ref = depthFight({
      range: { near: s.near, far: s.far },
      format: 'unorm16',
      dist: s.dist,
      sep: s.sep,
      tilt: 0,
      width: IMG_W,
      height: IMG_H,
    });
    expect(v.image.fights).toBe(ref.fights);
    expect(v.countText).toContain(`${ref.fights} of ${ref.overlap}`);
    expect(v.say).toContain('16-bit fixed point');
  });

  it('fights more with a tinier near and with 16 bits than the default; none with reversed-Z', () => {
    const base = derive(start).image.fights;
    expect(base).toBeGreaterThan(0);
    expect(derive(reduce(start, { type: 'set', values: { near: 0.001 } })).image.fights).toBeGreaterThan(
      base,
    );
    expect(
      derive(reduce(start, { type: 'set', values: { format: 'unorm16' } })).image.fights,
    ).toBeGreaterThan(base);
    expect(derive(reduce(start, { type: 'set', values: { format: 'float32rev' } })).image.fights).toBe(0);
  });

  it('samples every format’s step over [near, far] as the core gives it, and the marker’s numbers', () => {
    const v = derive(start);
    expect(v.ds[0]).toBeCloseTo(start.near, 12);
    expect(v.ds[v.ds.length - 1]).toBe(start.far);
    for (const f of DEPTH_FORMATS) {
      const i = 57;
      expect(v.steps[f][i]).toBe(depthStep(v.ds[i]!, { near: start.near, far: start.far }, f));
    }
    const m = v.marker!;
    expect(m.d).toBe(start.dist);
    expect(m.step).toBeCloseTo(m.approx, 6);
    expect(v.texStep).toContain('\\Delta d');
    expect(v.texStored).toContain('2^{24}-1');
    expect(derive(reduce(start, { type: 'set', values: { format: 'float32' } })).texStored).toContain(
      '\\operatorname{fl}_{32}',
    );
  });

  it('says when the wall’s distance is clipped, and refuses far ≤ near with a RangeError', () => {
    const clipped = derive(reduce(start, { type: 'set', values: { far: 10 } }));
    expect(clipped.marker).toBeNull();
    expect(clipped.verdict).toContain('outside');
    const bad = reduce(start, { type: 'set', values: { near: 10, far: 5 } });
    expect(() => derive(bad)).toThrow(RangeError);
  });

  it('never puts NaN into a formula or a sentence', () => {
    for (const format of DEPTH_FORMATS)
      for (const near of [0.001, 1, 10])
        for (const far of [11, 1000, 100000]) {
          const v = derive(reduce(start, { type: 'set', values: { format, near, far } }));
          for (const t of [v.texDepth, v.texStored, v.texStep, v.say]) expect(t).not.toMatch(/NaN/);
        }
  });
});
