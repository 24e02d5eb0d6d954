import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyMat3ToPoint, compose2, compose2Steps, mat3Rows } from '../../src/core';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  defaultsState,
  derive,
  init,
  model,
  opAt,
  formatStack,
  MAX_OPS,
  opMatrix,
  params,
  parseStack,
  PRESETS,
  reduce,
  type Op,
  type State,
} from '../../src/widgets/transform-compose/model';

const num4 = (lo: number, hi: number): fc.Arbitrary<number> =>
  fc.integer({ min: lo * 1e4, max: hi * 1e4 }).map((v) => v / 1e4);
const opArb: fc.Arbitrary<Op> = fc.oneof(
  fc.record({ k: fc.constant('T' as const), x: num4(-10, 10), y: num4(-10, 10) }),
  fc.record({ k: fc.constant('S' as const), x: num4(-5, 5), y: num4(-5, 5) }),
  fc.record({ k: fc.constant('R' as const), deg: num4(-360, 360) }),
  fc.record({ k: fc.constant('M' as const), axis: fc.constantFrom('x' as const, 'y' as const) }),
  fc.record({
    k: fc.constant('H' as const),
    dir: fc.constantFrom('x' as const, 'y' as const),
    n: num4(-5, 5),
  }),
);
const stackArb = fc.array(opArb, { maxLength: MAX_OPS });

function stack(text: string): Op[] {
  const r = parseStack(text);
  if (!r.ok) throw new Error(r.reason);
  return r.value;
}
function withStack(text: string): State {
  return init({ ...defaultsState().p, stack: stack(text) });
}
function close(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-9): void {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs((a[i] ?? 0) - (b[i] ?? 0))).toBeLessThan(eps);
}

describe('the stack text form', () => {
  it('round-trips every stack (and -0 is written as 0)', () => {
    fc.assert(
      fc.property(stackArb, (ops) => {
        const text = formatStack(ops);
        const back = parseStack(text);
        expect(back.ok).toBe(true);
        if (back.ok) expect(formatStack(back.value)).toBe(text);
        if (back.ok)
          back.value.forEach((op, i) =>
            expect(mat3Rows(opMatrix(op))).toEqual(mat3Rows(opMatrix(ops[i] as Op))),
          );
      }),
      { seed: 21 },
    );
  });

  it('reads the lecture-style example', () => {
    expect(stack('T(2,1);R(45);S(1,2)')).toEqual([
      { k: 'T', x: 2, y: 1 },
      { k: 'R', deg: 45 },
      { k: 'S', x: 1, y: 2 },
    ]);
    expect(stack('')).toEqual([]);
    expect(stack('Mx;Hy(-0.5)')).toEqual([
      { k: 'M', axis: 'x' },
      { k: 'H', dir: 'y', n: -0.5 },
    ]);
  });

  it('is strict: rejects junk, spaces, exponents, out-of-range values and too many operations', () => {
    for (const bad of [
      'T(2,1);',
      ';',
      'T(2, 1)',
      'T(1e2,0)',
      'R(45',
      'X(1)',
      'T(11,0)',
      'S(0,6)',
      'R(400)',
      'Hx(9)',
      'Mz',
      'R(1.23456)',
      'T(2,1)R(3)',
      'r(3)',
      '<script>',
      'R(0x10)',
      'R(NaN)',
      'R(Infinity)',
    ]) {
      expect(parseStack(bad).ok, bad).toBe(false);
    }
    expect(
      parseStack(
        Array(MAX_OPS + 1)
          .fill('Mx')
          .join(';'),
      ).ok,
    ).toBe(false);
    expect(parseStack(Array(MAX_OPS).fill('Mx').join(';')).ok).toBe(true);
  });

  it('travels through the URL codec: a link reproduces the stack, a hostile one falls back with a notice', () => {
    const s = withStack('T(3,0);R(90);Hx(0.5)');
    const q = encodeParams(params, s.p);
    expect(q).toBe('stack=T%283%2C0%29%3BR%2890%29%3BHx%280.5%29');
    expect(formatStack(decodeParams(params, q).values.stack)).toBe('T(3,0);R(90);Hx(0.5)');
    // The empty stack differs from the default, so it is written (as an empty value) and read back.
    const empty = encodeParams(params, withStack('').p);
    expect(decodeParams(params, empty).values.stack).toEqual([]);
    const hostile = decodeParams(params, 'stack=T(1,1);alert(1)&read=sideways');
    expect(hostile.values).toEqual(defaultsState().p);
    expect(hostile.notices.map((n) => n.kind)).toEqual(['bad', 'bad']);
  });
});

describe('stack actions', () => {
  it('add multiplies from the left (the new operation acts last), up to MAX_OPS', () => {
    let s = withStack('R(90)');
    s = reduce(s, { type: 'add', kind: 'T' });
    expect(formatStack(s.p.stack)).toBe('T(2,1);R(90)');
    for (let i = 0; i < 20; i++) s = reduce(s, { type: 'add', kind: 'Mx' });
    expect(s.p.stack).toHaveLength(MAX_OPS);
  });

  it('move takes one operation to a new place and keeps the others in order', () => {
    fc.assert(
      fc.property(
        stackArb.filter((o) => o.length > 0),
        fc.nat(),
        fc.nat(),
        (ops, a, b) => {
          const from = a % ops.length;
          const to = b % ops.length;
          const s = reduce(init({ ...defaultsState().p, stack: ops }), { type: 'move', from, to });
          const moved = s.p.stack;
          expect(moved).toHaveLength(ops.length);
          expect(moved[to]).toEqual(ops[from]);
          const rest = ops.filter((_, i) => i !== from);
          expect(moved.filter((_, i) => i !== to)).toEqual(rest);
        },
      ),
      { seed: 22 },
    );
  });

  it('remove drops exactly one; out-of-range indices change nothing', () => {
    const s = withStack('T(1,0);R(10);S(2,2)');
    expect(formatStack(reduce(s, { type: 'remove', index: 1 }).p.stack)).toBe('T(1,0);S(2,2)');
    expect(reduce(s, { type: 'remove', index: 3 })).toBe(s);
    expect(reduce(s, { type: 'move', from: 5, to: 0 })).toBe(s);
  });

  it('edit clamps to the link limits and turns NaN into 0', () => {
    const s = reduce(withStack('T(1,0)'), { type: 'edit', index: 0, op: { k: 'T', x: 99, y: NaN } });
    expect(s.p.stack[0]).toEqual({ k: 'T', x: 10, y: 0 });
  });

  it('reordering changes the product as the maths says: T·R ≠ R·T', () => {
    const tr = withStack(PRESETS.tr);
    const rt = reduce(tr, { type: 'move', from: 1, to: 0 });
    expect(formatStack(rt.p.stack)).toBe(PRESETS.rt);
    const m1 = compose2(...tr.p.stack.map(opMatrix));
    const m2 = compose2(...rt.p.stack.map(opMatrix));
    // Written out by hand: T(3,0)·R(90°) and R(90°)·T(3,0).
    close(Float64Array.from(mat3Rows(m1).flat()), [0, -1, 3, 1, 0, 0, 0, 0, 1]);
    close(Float64Array.from(mat3Rows(m2).flat()), [0, -1, 0, 1, 0, 3, 0, 0, 1]);
  });
});

describe('presets', () => {
  const image = (text: string, x: number, y: number): number[] =>
    Array.from(applyMat3ToPoint(compose2(...stack(text).map(opMatrix)), [x, y]));

  it('rotation about a pivot keeps the pivot and turns a point about it', () => {
    close(image(PRESETS.pivot, 2, 1), [2, 1]);
    // (3, 1) is one to the right of the pivot; 60° about (2, 1) takes it to (2 + cos 60°, 1 + sin 60°).
    close(image(PRESETS.pivot, 3, 1), [2.5, 1 + Math.sqrt(3) / 2]);
  });

  it('scaling about a corner keeps the corner', () => {
    close(image(PRESETS.corner, 1.2, 2), [1.2, 2]);
    close(image(PRESETS.corner, 0, 0), [1.2 - 1.5 * 1.2, 2 - 1.5 * 2]);
  });

  it('reflection across the line through (0, 1) at 30° keeps the line and mirrors across it', () => {
    const d = [Math.cos(Math.PI / 6), Math.sin(Math.PI / 6)];
    close(image(PRESETS.line, 2 * (d[0] ?? 0), 1 + 2 * (d[1] ?? 0)), [2 * (d[0] ?? 0), 1 + 2 * (d[1] ?? 0)]);
    // A point one unit off the line along its normal goes one unit to the other side.
    const nrm = [-(d[1] ?? 0), d[0] ?? 0];
    close(image(PRESETS.line, nrm[0] ?? 0, 1 + (nrm[1] ?? 0)), [-(nrm[0] ?? 0), 1 - (nrm[1] ?? 0)]);
  });
});

describe('the composition trace', () => {
  it('both readings end in the whole product; the object reading adds factors from the right', () => {
    fc.assert(
      fc.property(stackArb, (ops) => {
        const ms = ops.map(opMatrix);
        const obj = [...compose2Steps(ms, 'object')];
        const axes = [...compose2Steps(ms, 'axes')];
        expect(obj).toHaveLength(ops.length + 1);
        const whole = compose2(...ms);
        close(obj[ops.length]?.product ?? [], whole, 1e-6);
        close(axes[ops.length]?.product ?? [], whole, 1e-6);
        obj.forEach((s, j) => {
          close(s.product, compose2(...ms.slice(ops.length - j)), 1e-9);
          expect(s.added).toBe(j === 0 ? -1 : ops.length - j);
        });
        axes.forEach((s, j) => close(s.product, compose2(...ms.slice(0, j)), 1e-9));
      }),
      { seed: 23 },
    );
  });
});

describe('the runtime model: cursor, presenter, link, derive', () => {
  it('a link opens on step 0; seek clamps into 0 … k; every stack change shows the whole product', () => {
    let s = init(decodeParams(params, 'stack=T(3,0);R(90)').values);
    // Opened on the identity: → applies the first factor (it used to open on the last step, where → did nothing).
    expect(s.cur).toBe(0);
    const pres = model.presenter;
    expect(pres && reduce(s, pres.step(s, 1)).cur).toBe(1);
    s = reduce(s, { type: 'seek', to: 2 });
    expect(s.cur).toBe(2);
    s = reduce(s, { type: 'seek', to: 0 });
    expect(s.cur).toBe(0);
    expect(reduce(s, { type: 'seek', to: 0 })).toBe(s);
    expect(reduce(s, { type: 'seek', to: 99 }).cur).toBe(2);
    expect(reduce(s, { type: 'seek', to: -3 }).cur).toBe(0);
    expect(reduce(s, { type: 'seek', to: NaN }).cur).toBe(0);
    expect(reduce(s, { type: 'add', kind: 'Mx' }).cur).toBe(3);
    expect(reduce(s, { type: 'read', read: 'axes' }).cur).toBe(2);
    expect(reduce(s, { type: 'read', read: 'object' })).toBe(s);
    expect(reduce(s, { type: 'clear' }).cur).toBe(0);
    // The cursor is not in the link: the link of a state round-trips to the same stack and reading.
    const back = init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(formatStack(back.p.stack)).toBe('T(3,0);R(90)');
    expect(back.p.read).toBe(s.p.read);
  });

  it('the presenter steps through the trace and resets to the identity', () => {
    const pres = model.presenter;
    if (pres === undefined) throw new Error('no presenter');
    let s = withStack('T(3,0);R(90)');
    s = reduce(s, pres.reset(s));
    expect(s.cur).toBe(0);
    s = reduce(s, pres.step(s, 1));
    s = reduce(s, pres.step(s, 1));
    s = reduce(s, pres.step(s, 1));
    expect(s.cur).toBe(2);
    expect(reduce(s, pres.step(s, -1)).cur).toBe(1);
  });

  it('derive: T(3,0)·R(90°) step by step, worked by hand', () => {
    let s = withStack('T(3,0);R(90)');
    s = reduce(s, { type: 'seek', to: 1 });
    const v = derive(s);
    // One factor acts (object reading): R(90°), which takes the F's top (0, 2) to (−2, 0).
    expect(v.cur).toBe(1);
    expect(v.added).toEqual({ k: 'R', deg: 90 });
    expect(v.stepText).toContain('M2');
    expect(v.say).toMatch(/\(-2|\(−2/);
    // The whole product's cells row by row: [[0, −1, 3], [1, 0, 0], [0, 0, 1]].
    expect(v.cells.map((r) => r.map((c) => Number(c.text.replace('−', '-'))))).toEqual([
      [0, -1, 3],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(v.singular).toBe(false);
    expect(derive(withStack('S(0,1)')).singular).toBe(true);
    expect(v.items).toHaveLength(2);
    expect(v.full).toBe(false);
  });

  it('the box holds every step: T(10,0) reaches x = 10 + the F width', () => {
    const v = derive(withStack('T(10,0)'));
    expect(v.fig.xmax).toBeGreaterThanOrEqual(10 + 1.2);
    expect(v.fig.xmin).toBeLessThanOrEqual(-4);
  });

  it('the step animation grows each operation from the identity (t = 0) to itself (t = 1)', () => {
    fc.assert(
      fc.property(opArb, (op) => {
        close(opAt(op, 0), [1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-12);
        close(opAt(op, 1), opMatrix(op), 1e-9);
      }),
      { seed: 24 },
    );
    // Halfway through a mirror the F is flat: the flip goes through the axis.
    expect(mat3Rows(opAt({ k: 'M', axis: 'x' }, 0.5))[1]?.[1]).toBe(0);
  });
});

describe('the summary’s numeric examples as presets (issue 18.15)', () => {
  it('translation by (2, 0), scaling by 2 and the shear in x by 0.5 as 3×3 matrices', () => {
    const cells = (name: 'lecT' | 'lecS' | 'lecH'): number[][] =>
      derive(reduce(defaultsState(), { type: 'preset', name })).cells.map((r) =>
        r.map((c) => Number(c.text.replace('−', '-'))),
      );
    expect(cells('lecT')).toEqual([
      [1, 0, 2],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(cells('lecS')).toEqual([
      [2, 0, 0],
      [0, 2, 0],
      [0, 0, 1],
    ]);
    // The full homogeneous shear, not the summary's 2×3 form: the y column is (0.5, 1, 0).
    expect(cells('lecH')).toEqual([
      [1, 0.5, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
  });
});
