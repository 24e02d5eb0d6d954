// The clipping widget's reducer and derive: the step cursor in the state, a new input shows the result, a new
// algorithm starts at its first step; the pictures follow the traces.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce, trace, WINDOW } from '../../src/widgets/viewing-clipping/model';

const s0 = model.init(defaults(params));

describe('viewing-clipping reducer', () => {
  it('seek clamps into the trace; the same step gives the same state', () => {
    const n = trace(s0).steps.length;
    expect(reduce(s0, { type: 'seek', to: 99 }).k).toBe(n - 1);
    expect(reduce(s0, { type: 'seek', to: -4 })).toBe(s0);
  });

  it('a moved end point shows the finished result; a new algorithm starts at step 1', () => {
    const moved = reduce(s0, { type: 'move', id: 'a', x: -6.04, y: 0.5 });
    expect([moved.ax, moved.ay]).toEqual([-6, 0.5]);
    expect(moved.k).toBe(trace(moved).steps.length - 1);
    const poly = reduce(moved, { type: 'set', key: 'mode', value: 'polygon' });
    expect(poly.k).toBe(0);
    expect(reduce(poly, { type: 'set', key: 'mode', value: 'polygon' })).toBe(poly);
    expect(reduce(poly, { type: 'set', key: 'mode', value: 'nonsense' }).mode).toBe('line');
  });

  it('presenter keys step and reset; the link carries the inputs but not the step', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    const a = reduce(s0, p.step(s0, 1));
    expect(a.k).toBe(1);
    expect(reduce(a, p.reset(a)).k).toBe(0);
    const q = encodeParams(params, model.toParams(reduce(a, { type: 'set', key: 'bx', value: 2 })));
    expect(q).toBe('bx=2');
    expect(model.init(decodeParams(params, q).values).k).toBe(0);
  });
});

describe('viewing-clipping derive', () => {
  it('a line inside the window is accepted at once, drawn whole', () => {
    const v = derive({ ...s0, ax: -1, ay: -1, bx: 2, by: 1 });
    expect(v.count).toBe(1);
    expect(v.picture).toMatchObject({
      mode: 'line',
      accepted: true,
      seg: [
        [-1, -1],
        [2, 1],
      ],
    });
    expect(v.result).toContain('(−1, −1)');
  });

  it('a line left of the window is rejected and nothing is drawn', () => {
    const v = derive({ ...s0, ax: -6, ay: 0, bx: -4, by: 1 });
    expect(v.picture).toMatchObject({ mode: 'line', seg: null });
    expect(v.result).not.toBe('');
  });

  it('polygon: the step against the left edge draws the line x = xmin and lists the cases', () => {
    const v = derive({ ...s0, mode: 'polygon', k: 0 });
    if (v.picture.mode !== 'polygon') throw new Error('not the polygon picture');
    expect(v.picture.edgeLine?.[0][0]).toBe(WINDOW.xmin);
    expect(v.shRows.length).toBe(s0.poly.length);
    const edge = v.picture.step?.edge;
    expect(v.shRows.every((r) => r.edge === edge)).toBe(true);
  });

  it('near: every emitted point of the clipped triangle lies at z ≤ −n in the side view', () => {
    const s = { ...s0, mode: 'near' as const };
    const v = derive({ ...s, k: trace(s).steps.length - 1 });
    if (v.picture.mode !== 'near') throw new Error('not the near picture');
    expect(v.picture.emitted.length).toBeGreaterThanOrEqual(3);
    for (const [z] of v.picture.emitted) expect(z).toBeLessThanOrEqual(-s.nearN + 1e-9);
  });
});
