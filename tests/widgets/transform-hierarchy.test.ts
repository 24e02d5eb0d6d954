import { describe, expect, it } from 'vitest';
import { setLang } from '../../src/services/i18n';
import { applyMat3ToPoint } from '../../src/core';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  armNodes,
  chainTo,
  defaultsState,
  derive,
  LENGTHS,
  model,
  params,
  reduce,
  subtree,
  world,
} from '../../src/widgets/transform-hierarchy/model';

const round = (v: ArrayLike<number>): number[] => Array.from(v).map((x) => Math.round(x * 1e9) / 1e9);

describe('hierarchy model', () => {
  it('a straight arm along x: the hand sits at base + (upper + fore, 0.6)', () => {
    const p = { ...defaultsState().p, bx: 1, th1: 0, th2: 0, th3: 0 };
    const w = world(p);
    expect(round(applyMat3ToPoint(w[3] ?? new Float64Array(9), [0, 0]))).toEqual([
      1 + LENGTHS.upper + LENGTHS.fore,
      0.6,
    ]);
  });

  it('turning the shoulder by 90° moves the elbow to straight above it, and the children along', () => {
    const p = { ...defaultsState().p, bx: 0, th1: 90, th2: 0, th3: 0 };
    const w = world(p);
    expect(round(applyMat3ToPoint(w[2] ?? new Float64Array(9), [0, 0]))).toEqual([0, 0.6 + LENGTHS.upper]);
    expect(round(applyMat3ToPoint(w[3] ?? new Float64Array(9), [0, 0]))).toEqual([
      0,
      0.6 + LENGTHS.upper + LENGTHS.fore,
    ]);
    // The children's local matrices did not change.
    const before = armNodes({ ...p, th1: 0 });
    const after = armNodes(p);
    expect(Array.from(after[2]?.local ?? [])).toEqual(Array.from(before[2]?.local ?? []));
  });

  it('the chain of a finger runs from the root; the hand’s subtree holds both fingers', () => {
    expect(chainTo(defaultsState().p, 'fingerL')).toEqual([0, 1, 2, 3, 4]);
    expect([...subtree(armNodes(defaultsState().p), 3)].sort()).toEqual([3, 4, 5]);
    expect([...subtree(armNodes(defaultsState().p), 4)]).toEqual([4]);
  });

  it('selection and angles travel in the link; a bad node name falls back', () => {
    const s = reduce(reduce(defaultsState(), { type: 'select', id: 'hand' }), {
      type: 'set',
      key: 'th1',
      value: 999,
    });
    expect(s.p.th1).toBe(180);
    expect(decodeParams(params, encodeParams(params, s.p)).values).toEqual(s.p);
    expect(decodeParams(params, 'sel=__proto__').values.sel).toBe('fore');
  });

  it('an action that changes nothing returns the same state', () => {
    const s = defaultsState();
    expect(reduce(s, { type: 'select', id: s.p.sel })).toBe(s);
    expect(reduce(s, { type: 'set', key: 'th2', value: s.p.th2 })).toBe(s);
  });

  it('derive, by hand: a straight arm with the hand selected — its origin, its chain, who moves with it', () => {
    const s = reduce(
      { p: { ...defaultsState().p, bx: 0, th1: 0, th2: 0, th3: 0 } },
      { type: 'select', id: 'hand' },
    );
    const v = derive(s);
    // The wrist at (3 + 2.4, 0.6); the hand's frame is the world's, shifted there.
    expect(v.frame.o.map((x) => Math.round(x * 1e9) / 1e9)).toEqual([5.4, 0.6]);
    expect(v.frame.x.map((x) => Math.round(x * 1e9) / 1e9)).toEqual([6.4, 0.6]);
    expect(v.parts.map((p) => p.role)).toEqual(['stays', 'stays', 'stays', 'selected', 'moves', 'moves']);
    // The palm's corner (0.7, 0.38) in the hand's frame is at (6.1, 0.98) in the world.
    const hand = v.parts[3];
    expect(Math.round((hand?.xs[2] ?? 0) * 1e9) / 1e9).toBe(6.1);
    expect(Math.round((hand?.ys[2] ?? 0) * 1e9) / 1e9).toBe(0.98);
    expect(v.texChain.split('\\begin{bmatrix}')).toHaveLength(4 + 1 + 1);
    // The chain in words, its subscripts marked _{…} (the live region reads them as "M Base", #21.6).
    setLang('en');
    expect(derive(s).say).toContain('W = M_{Base}·M_{Upper arm}·M_{Forearm}·M_{Hand}.');
  });

  it('the link round-trips through init', () => {
    const s = reduce(reduce(defaultsState(), { type: 'select', id: 'fingerR' }), {
      type: 'set',
      key: 'grip',
      value: 40,
    });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });
});
