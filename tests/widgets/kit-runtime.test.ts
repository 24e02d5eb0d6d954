// The runtime's loop without a DOM: link sync only on parameter changes, a guarded derive, queued re-entrant actions.
import { describe, expect, it } from 'vitest';
import { int } from '../../src/services/params';
import { cycle, coerceParams, Store, type Derived, type WidgetModel } from '../../src/widgets/kit/runtime';

const params = { n: int(2, 0, 10, 'n') } as const;
interface S {
  n: number;
  hover: number;
}
type A = { type: 'n'; n: number } | { type: 'hover'; at: number } | { type: 'boom' };

const model: WidgetModel<typeof params, S, A, { square: number }> = {
  params,
  init: (v) => ({ n: v.n, hover: -1 }),
  reduce(s, a) {
    if (a.type === 'boom') throw new Error('reducer bug');
    if (a.type === 'hover') return a.at === s.hover ? s : { ...s, hover: a.at };
    const n = params.n.coerce(a.n);
    return n === s.n ? s : { ...s, n };
  },
  toParams: (s) => ({ n: s.n }),
  derive(s) {
    if (s.n === 7) throw new RangeError('seven is refused');
    return { square: s.n * s.n };
  },
};

function harness(n = 2) {
  const links: number[] = [];
  const updates: Derived<{ square: number }>[] = [];
  const store = new Store(
    model,
    { n },
    (v) => links.push(v.n),
    (d) => updates.push(d),
  );
  return { store, links, updates };
}

describe('widget runtime store', () => {
  it('coerces the link values before init', () => {
    expect(coerceParams(params, { n: 99 })).toEqual({ n: 10 });
    expect(coerceParams(params, { n: Number.NaN })).toEqual({ n: 2 });
    expect(harness(99).store.state.n).toBe(10);
  });

  it('writes the link only when a parameter changed, redraws on every state change', () => {
    const { store, links, updates } = harness();
    store.update();
    store.dispatch({ type: 'hover', at: 3 });
    store.dispatch({ type: 'n', n: 4 });
    store.dispatch({ type: 'n', n: 4 }); // same state: nothing at all
    expect(links).toEqual([4]);
    expect(updates.map((u) => (u.ok ? u.vm.square : 'fail'))).toEqual([4, 4, 16]);
  });

  it('a RangeError from derive becomes a failed update, not a throw; a later good state recovers', () => {
    const { store, updates } = harness();
    store.dispatch({ type: 'n', n: 7 });
    const last = updates[updates.length - 1];
    expect(last?.ok).toBe(false);
    if (last !== undefined && !last.ok) expect(String(last.problem)).toContain('seven');
    store.dispatch({ type: 'n', n: 3 });
    expect(updates[updates.length - 1]).toEqual({ ok: true, vm: { square: 9 } });
  });

  it('a throwing reducer keeps the state and reports the problem', () => {
    const { store, updates } = harness();
    expect(() => store.dispatch({ type: 'boom' })).not.toThrow();
    expect(store.state.n).toBe(2);
    expect(updates[updates.length - 1]?.ok).toBe(false);
  });

  it('an action dispatched during an update is applied after it', () => {
    const seen: number[] = [];
    const store: Store<typeof params, S, A, { square: number }> = new Store(
      model,
      { n: 2 },
      () => undefined,
      (d) => {
        if (d.ok) seen.push(d.vm.square);
        if (d.ok && d.vm.square === 4) store.dispatch({ type: 'n', n: 5 });
      },
    );
    store.update();
    expect(seen).toEqual([4, 25]);
    expect(store.state.n).toBe(5);
  });
});

describe('cycle', () => {
  it('steps through a list and wraps at both ends; an entry not in it stands before the first', () => {
    const L = ['a', 'b', 'c'] as const;
    expect(cycle(L, 'a', 1)).toBe('b');
    expect(cycle(L, 'c', 1)).toBe('a');
    expect(cycle(L, 'a', -1)).toBe('c');
    expect(cycle(L, 'b', 7)).toBe('c');
    expect(cycle(L, null, 1)).toBe('a');
    expect(cycle(L, null, -1)).toBe('b');
  });
});
