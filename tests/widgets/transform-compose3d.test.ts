// The "Matrix composition in 3D" model: strict link form, list actions, presets against matrices worked out by hand, and the trace.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyMat4ToPoint, compose3, compose3Steps, mat4Rows } from '../../src/core';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  defaultsState,
  derive,
  init,
  model,
  opAt,
  formatStack,
  MAX_OPS,
  OP_KINDS,
  opMatrix,
  params,
  parseStack,
  PRESETS,
  reduce,
  type Op,
  type State,
} from '../../src/widgets/transform-compose3d/model';

const num4 = (lo: number, hi: number): fc.Arbitrary<number> =>
  fc.integer({ min: lo * 1e4, max: hi * 1e4 }).map((v) => v / 1e4);
const axis = fc.constantFrom('x' as const, 'y' as const, 'z' as const);
const opArb: fc.Arbitrary<Op> = fc.oneof(
  fc.record({ k: fc.constant('T' as const), x: num4(-10, 10), y: num4(-10, 10), z: num4(-10, 10) }),
  fc.record({ k: fc.constant('S' as const), x: num4(-5, 5), y: num4(-5, 5), z: num4(-5, 5) }),
  fc.record({ k: fc.constant('R' as const), axis, deg: num4(-360, 360) }),
  fc.record({
    k: fc.constant('M' as const),
    plane: fc.constantFrom('xy' as const, 'yz' as const, 'xz' as const),
  }),
  fc.record({ k: fc.constant('H' as const), axis, a: num4(-5, 5), b: num4(-5, 5) }),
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
function product(text: string): Float64Array {
  return Float64Array.from(compose3(...stack(text).map(opMatrix)));
}
function rows(text: string): number[] {
  return mat4Rows(product(text)).flat();
}
function close(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-9): void {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++)
    expect(Math.abs((a[i] ?? 0) - (b[i] ?? 0)), `entry ${i}`).toBeLessThan(eps);
}
function image(text: string, p: [number, number, number]): number[] {
  return Array.from(applyMat4ToPoint(product(text), p));
}
const I4 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

describe('the stack text form', () => {
  it('round-trips every stack (and -0 is written as 0)', () => {
    fc.assert(
      fc.property(stackArb, (ops) => {
        const text = formatStack(ops);
        const back = parseStack(text);
        expect(back.ok).toBe(true);
        if (!back.ok) return;
        expect(formatStack(back.value)).toBe(text);
        back.value.forEach((op, i) =>
          expect(mat4Rows(opMatrix(op))).toEqual(mat4Rows(opMatrix(ops[i] as Op))),
        );
      }),
      { seed: 31 },
    );
    expect(formatStack([{ k: 'T', x: -0, y: 0, z: 1 }])).toBe('T(0,0,1)');
  });

  it('reads every kind', () => {
    expect(stack('T(2,0,1);Ry(45);S(1,2,3);Mxz;Hz(0.5,-1)')).toEqual([
      { k: 'T', x: 2, y: 0, z: 1 },
      { k: 'R', axis: 'y', deg: 45 },
      { k: 'S', x: 1, y: 2, z: 3 },
      { k: 'M', plane: 'xz' },
      { k: 'H', axis: 'z', a: 0.5, b: -1 },
    ]);
    expect(stack('')).toEqual([]);
  });

  it('is strict: rejects junk, spaces, exponents, out-of-range values, hostile text and too many operations', () => {
    for (const bad of [
      'T(2,1,0);',
      ';',
      'T(2, 1, 0)',
      'T(2,1)',
      'T(1e2,0,0)',
      'Rx(45',
      'R(45)',
      'Rw(3)',
      'X(1)',
      'T(11,0,0)',
      'S(0,6,1)',
      'Rz(400)',
      'Hx(9,0)',
      'Hx(0.5)',
      'Mzz',
      'Mx',
      'Myx',
      'Rx(1.23456)',
      'T(2,1,0)Rx(3)',
      'rx(3)',
      '<script>',
      'Rx(0x10)',
      'Rx(NaN)',
      'Ry(Infinity)',
      'T(1,1,1);alert(1)',
      'Mxy;'.repeat(200),
    ]) {
      expect(parseStack(bad).ok, bad).toBe(false);
    }
    expect(
      parseStack(
        Array(MAX_OPS + 1)
          .fill('Mxy')
          .join(';'),
      ).ok,
    ).toBe(false);
    expect(parseStack(Array(MAX_OPS).fill('Mxy').join(';')).ok).toBe(true);
  });

  it('travels through the URL codec: a link reproduces the stack, a hostile one falls back with a notice', () => {
    const s = withStack('T(3,0,0);Rz(90);Hx(0.5,0)');
    const q = encodeParams(params, s.p);
    expect(q).toBe('stack=T%283%2C0%2C0%29%3BRz%2890%29%3BHx%280.5%2C0%29');
    expect(formatStack(decodeParams(params, q).values.stack)).toBe('T(3,0,0);Rz(90);Hx(0.5,0)');
    expect(decodeParams(params, encodeParams(params, withStack('').p)).values.stack).toEqual([]);
    const hostile = decodeParams(params, 'stack=T(1,1,1);alert(1)&read=sideways');
    expect(hostile.values).toEqual(defaultsState().p);
    expect(hostile.notices.map((n) => n.kind)).toEqual(['bad', 'bad']);
  });
});

describe('the elementary matrices (written out by hand)', () => {
  const c = Math.SQRT1_2;
  it('translation, scaling and the three rotations', () => {
    expect(rows('T(1,2,3)')).toEqual([1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1]);
    expect(rows('S(2,3,4)')).toEqual([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1]);
    close(rows('Rx(45)'), [1, 0, 0, 0, 0, c, -c, 0, 0, c, c, 0, 0, 0, 0, 1]);
    close(rows('Ry(45)'), [c, 0, c, 0, 0, 1, 0, 0, -c, 0, c, 0, 0, 0, 0, 1]);
    close(rows('Rz(45)'), [c, -c, 0, 0, c, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('reflections negate the coordinate across the plane', () => {
    expect(rows('Mxy')).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
    expect(rows('Myz')).toEqual([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(rows('Mxz')).toEqual([1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('the lecture’s three shears: the named axis’s column tilts', () => {
    // Hx(n_y, n_z): first column (1, n_y, n_z); Hy(n_x, n_z): second column (n_x, 1, n_z); Hz(n_x, n_y): third (n_x, n_y, 1).
    expect(rows('Hx(2,3)')).toEqual([1, 0, 0, 0, 2, 1, 0, 0, 3, 0, 1, 0, 0, 0, 0, 1]);
    expect(rows('Hy(2,3)')).toEqual([1, 2, 0, 0, 0, 1, 0, 0, 0, 3, 1, 0, 0, 0, 0, 1]);
    expect(rows('Hz(2,3)')).toEqual([1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('every kind a user can add gives a finite matrix', () => {
    let s = withStack('');
    for (const k of OP_KINDS) s = reduce(s, { type: 'add', kind: k });
    expect(s.p.stack).toHaveLength(MAX_OPS);
    s.p.stack.forEach((op) => expect(Array.from(opMatrix(op)).every(Number.isFinite)).toBe(true));
  });
});

describe('stack actions', () => {
  it('add multiplies from the left (the new operation acts last), up to MAX_OPS', () => {
    let s = withStack('Rz(90)');
    s = reduce(s, { type: 'add', kind: 'T' });
    expect(formatStack(s.p.stack)).toBe('T(2,0,1);Rz(90)');
    for (let i = 0; i < 20; i++) s = reduce(s, { type: 'add', kind: 'Mxy' });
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
          const moved = reduce(init({ ...defaultsState().p, stack: ops }), { type: 'move', from, to }).p
            .stack;
          expect(moved).toHaveLength(ops.length);
          expect(moved[to]).toEqual(ops[from]);
          expect(moved.filter((_, i) => i !== to)).toEqual(ops.filter((_, i) => i !== from));
        },
      ),
      { seed: 32 },
    );
  });

  it('remove drops exactly one; out-of-range indices change nothing; edit clamps and turns NaN into 0', () => {
    const s = withStack('T(1,0,0);Rx(10);S(2,2,2)');
    expect(formatStack(reduce(s, { type: 'remove', index: 1 }).p.stack)).toBe('T(1,0,0);S(2,2,2)');
    expect(reduce(s, { type: 'remove', index: 3 })).toBe(s);
    expect(reduce(s, { type: 'move', from: 5, to: 0 })).toBe(s);
    const e = reduce(s, { type: 'edit', index: 0, op: { k: 'T', x: 99, y: NaN, z: -Infinity } });
    expect(e.p.stack[0]).toEqual({ k: 'T', x: 10, y: 0, z: 0 });
    const h = reduce(s, { type: 'edit', index: 1, op: { k: 'H', axis: 'y', a: -7, b: 2 } });
    expect(h.p.stack[1]).toEqual({ k: 'H', axis: 'y', a: -5, b: 2 });
  });

  it('reordering changes the product as the maths says: T·R ≠ R·T', () => {
    const tr = withStack(PRESETS.tr);
    const rt = reduce(tr, { type: 'move', from: 1, to: 0 });
    expect(formatStack(rt.p.stack)).toBe(PRESETS.rt);
    // T(3,0,0)·Rz(90°): rotate, then translate; Rz(90°)·T(3,0,0): the translation is turned too, to (0, 3, 0).
    close(rows(PRESETS.tr), [0, -1, 0, 3, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    close(rows(PRESETS.rt), [0, -1, 0, 0, 1, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 1]);
  });
});

describe('presets', () => {
  it('rotation about the vertical axis through (1, 0, 1) keeps that axis and turns a point about it', () => {
    close(image(PRESETS.pivot, [1, 0, 1]), [1, 0, 1]);
    close(image(PRESETS.pivot, [1, 5, 1]), [1, 5, 1]);
    // (2, 0, 1) is one unit in +x from the axis; Ry(90°) turns +x into −z: (1, 0, 0).
    close(image(PRESETS.pivot, [2, 0, 1]), [1, 0, 0]);
  });

  it('scaling about the corner (1.2, 2, 0.4) keeps the corner', () => {
    close(image(PRESETS.corner, [1.2, 2, 0.4]), [1.2, 2, 0.4]);
    close(image(PRESETS.corner, [0, 0, 0]), [1.2 - 1.5 * 1.2, 2 - 1.5 * 2, 0.4 - 1.5 * 0.4]);
  });

  it('reflection across the plane x = y swaps x and y, and twice is the identity', () => {
    close(rows(PRESETS.plane), [0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    close(rows(`${PRESETS.plane};${PRESETS.plane}`), I4);
    for (const m of ['Mxy', 'Myz', 'Mxz']) close(rows(`${m};${m}`), I4);
  });
});

describe('the composition trace', () => {
  it('both readings end in the whole product; the object reading adds factors from the right', () => {
    fc.assert(
      fc.property(stackArb, (ops) => {
        const ms = ops.map(opMatrix);
        const k = ops.length;
        const obj = [...compose3Steps(ms, 'object')];
        const axes = [...compose3Steps(ms, 'axes')];
        expect(obj).toHaveLength(k + 1);
        const whole = compose3(...ms);
        close(obj[k]?.product ?? [], whole, 1e-6);
        close(axes[k]?.product ?? [], whole, 1e-6);
        obj.forEach((s, j) => {
          close(s.product, compose3(...ms.slice(k - j)), 1e-9);
          expect(s.added).toBe(j === 0 ? -1 : k - j);
        });
        axes.forEach((s, j) => close(s.product, compose3(...ms.slice(0, j)), 1e-9));
      }),
      { seed: 33 },
    );
  });
});

describe('the runtime model: cursor, derive, step animation', () => {
  it('seek clamps into 0 … k and a stack change shows the whole product', () => {
    let s = withStack('T(3,0,0);Rz(90)');
    expect(s.cur).toBe(2);
    s = reduce(s, { type: 'seek', to: 1 });
    expect(s.cur).toBe(1);
    expect(reduce(s, { type: 'seek', to: 7 }).cur).toBe(2);
    expect(reduce(s, { type: 'remove', index: 0 }).cur).toBe(1);
    const pres = model.presenter;
    expect(pres && reduce(s, pres.reset(s)).cur).toBe(0);
  });

  it('derive: Rz(90°) alone takes the F top (0, 2, 0) to (−2, 0, 0); the cells are T(3,0,0)·Rz(90°) by hand', () => {
    const v = derive(reduce(withStack('T(3,0,0);Rz(90)'), { type: 'seek', to: 1 }));
    expect(v.added).toEqual({ k: 'R', axis: 'z', deg: 90 });
    expect(v.say).toMatch(/\((-|−)2, 0, 0\)/);
    expect(v.cells.map((r) => r.map((c) => Number(c.text.replace('−', '-'))))).toEqual([
      [0, -1, 0, 3],
      [1, 0, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    expect(derive(withStack('S(1,1,0)')).singular).toBe(true);
    expect(derive(withStack('Mxy')).detText).toMatch(/(-|−)1/);
  });

  it('the step animation grows each operation from the identity (t = 0) to itself (t = 1)', () => {
    fc.assert(
      fc.property(opArb, (op) => {
        close(opAt(op, 0), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-12);
        close(opAt(op, 1), opMatrix(op), 1e-9);
      }),
      { seed: 25 },
    );
  });
});

describe('the summary’s numeric examples as presets (issue 18.15)', () => {
  it('translation by (3, 0, −2) and scaling by 0.5 give the summary’s matrices', () => {
    const t = derive(reduce(defaultsState(), { type: 'preset', name: 'lecT' }));
    // The summary's example, row by row.
    expect(t.cells.map((r) => r.map((c) => Number(c.text.replace('−', '-'))))).toEqual([
      [1, 0, 0, 3],
      [0, 1, 0, 0],
      [0, 0, 1, -2],
      [0, 0, 0, 1],
    ]);
    const s = derive(reduce(defaultsState(), { type: 'preset', name: 'lecS' }));
    expect(s.cells.map((r) => r.map((c) => Number(c.text)))).toEqual([
      [0.5, 0, 0, 0],
      [0, 0.5, 0, 0],
      [0, 0, 0.5, 0],
      [0, 0, 0, 1],
    ]);
    expect(PRESETS.lecT).toBe('T(3,0,-2)');
  });
});
