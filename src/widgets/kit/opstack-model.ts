// The pure side of an operation-stack editor (the 2D and 3D composition widgets): link numbers, stack parsing and the list actions.
import { choice, custom, defaults, type ParamValues } from '../../services/params';

/** A number as the link writes it: at most four decimals, no exponent, no "-0". */
export function formatNum(v: number): string {
  const r = Math.round(v * 1e4) / 1e4;
  return String(r === 0 ? 0 : r);
}

/** The link's number syntax: up to three integer digits and four decimals, an optional minus. */
export const LINK_NUM = '-?\\d{1,3}(?:\\.\\d{1,4})?';

type Parsed<T> = { ok: true; value: T } | { ok: false; reason: string };

export function inRange(v: number, [lo, hi]: readonly [number, number]): boolean {
  return v >= lo && v <= hi;
}

/** v clamped into [lo, hi]; NaN and ±∞ become 0 (an edit can never leave the link's limits). */
export function clampTo(v: number, [lo, hi]: readonly [number, number]): number {
  return Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : 0;
}

/**
 * Parses "op;op;…" with a parser for one operation; "" is the empty stack. The text is bounded before it is
 * split, so a hostile link costs nothing.
 */
export function parseStackWith<Op>(
  text: string,
  parseOp: (part: string) => { ok: true; op: Op } | { ok: false; reason: string },
  maxOps: number,
  maxLen = 400,
): Parsed<Op[]> {
  if (text === '') return { ok: true, value: [] };
  if (text.length > maxLen) return { ok: false, reason: 'too long' };
  const parts = text.split(';');
  if (parts.length > maxOps) return { ok: false, reason: `at most ${maxOps} operations` };
  const out: Op[] = [];
  for (const p of parts) {
    const r = parseOp(p);
    if (!r.ok) return r;
    out.push(r.op);
  }
  return { ok: true, value: out };
}

type StackAction<Op> =
  | { type: 'add'; op: Op }
  | { type: 'remove'; index: number }
  | { type: 'move'; from: number; to: number }
  | { type: 'edit'; index: number; op: Op };

/**
 * The stack after one list action, or the same array when nothing changes (the widget compares by identity).
 * A new factor goes on the left: it acts last, after everything already in the stack.
 */
export function stackAfter<Op>(
  ops: readonly Op[],
  a: StackAction<Op>,
  maxOps: number,
  coerce: (op: Op) => Op,
): readonly Op[] {
  switch (a.type) {
    case 'add':
      return ops.length >= maxOps ? ops : [a.op, ...ops];
    case 'remove':
      return a.index < 0 || a.index >= ops.length ? ops : ops.filter((_, i) => i !== a.index);
    case 'move': {
      const { from } = a;
      const to = Math.max(0, Math.min(ops.length - 1, a.to));
      if (from < 0 || from >= ops.length || from === to) return ops;
      const next = ops.slice();
      const [op] = next.splice(from, 1);
      if (op === undefined) return ops;
      next.splice(to, 0, op);
      return next;
    }
    case 'edit': {
      if (a.index < 0 || a.index >= ops.length) return ops;
      const next = ops.slice();
      next[a.index] = coerce(a.op);
      return next;
    }
  }
}

/** What a composition widget tells stackModel about its operations. */
export interface StackSpec<Op, Kind extends string, Preset extends string> {
  parseOp: (part: string) => { ok: true; op: Op } | { ok: false; reason: string };
  formatOp: (op: Op) => string;
  /** A fresh operation of a kind, with values that show something. */
  newOp: (kind: Kind) => Op;
  /** An edited operation brought into the link's limits. */
  coerceOp: (op: Op) => Op;
  maxOps: number;
  presets: Readonly<Record<Preset, string>>;
  defaultStack: string;
  /**
   * The step a link opens on: 'start' (the identity, so → walks the product from its first factor) or 'end'
   * (the whole product; the default). Every change of the stack shows the whole product either way.
   */
  openAt?: 'start' | 'end';
}

/** The two readings of a product: the object moving in fixed axes, or the axes moving. */
export type Reading = 'object' | 'axes';

export type StackModelAction<Op, Kind, Preset> =
  | { type: 'add'; kind: Kind }
  | { type: 'remove'; index: number }
  | { type: 'move'; from: number; to: number }
  | { type: 'edit'; index: number; op: Op }
  | { type: 'preset'; name: Preset }
  | { type: 'clear' }
  | { type: 'read'; read: Reading }
  /** The step shown: 0 is the identity, k the whole product. */
  | { type: 'seek'; to: number };

/**
 * The model of a composition widget from its operations: the stack's strict text form for the link, the
 * parameter table (stack and reading), and the pure reducer. The 2D and 3D widgets differ only in `spec`.
 */
export function stackModel<Op, Kind extends string, Preset extends string>(
  spec: StackSpec<Op, Kind, Preset>,
) {
  const parseStack = (text: string): Parsed<Op[]> => parseStackWith(text, spec.parseOp, spec.maxOps);
  const formatStack = (ops: readonly Op[]): string => ops.map(spec.formatOp).join(';');
  const opsOf = (text: string): Op[] => {
    const r = parseStack(text);
    return r.ok ? r.value : [];
  };
  const params = {
    stack: custom<Op[], 'stack'>(opsOf(spec.defaultStack), 'stack', {
      parse: parseStack,
      format: formatStack,
      equals: (a, b) => formatStack(a) === formatStack(b),
    }),
    read: choice(['object', 'axes'] as const, 'object', 'reading'),
  } as const;
  /** The link's parameters and the step shown (0 … k; after every change the whole product, k). */
  type State = { p: ParamValues<typeof params>; cur: number };
  const whole = (p: ParamValues<typeof params>): State => ({ p, cur: p.stack.length });
  const reduce = (s: State, a: StackModelAction<Op, Kind, Preset>): State => {
    const ops = s.p.stack;
    const list = (next: readonly Op[]): State => (next === ops ? s : whole({ ...s.p, stack: next.slice() }));
    switch (a.type) {
      case 'add':
        return list(stackAfter(ops, { type: 'add', op: spec.newOp(a.kind) }, spec.maxOps, spec.coerceOp));
      case 'remove':
      case 'move':
      case 'edit':
        return list(stackAfter(ops, a, spec.maxOps, spec.coerceOp));
      case 'preset':
        return whole({ ...s.p, stack: opsOf(spec.presets[a.name]) });
      case 'clear':
        return whole({ ...s.p, stack: [] });
      case 'read':
        return a.read === s.p.read ? s : whole({ ...s.p, read: a.read });
      case 'seek': {
        const cur = Number.isFinite(a.to) ? Math.max(0, Math.min(ops.length, Math.round(a.to))) : 0;
        return cur === s.cur ? s : { p: s.p, cur };
      }
    }
  };
  /** The state for a link's values: on the identity or on the whole product (`openAt`). */
  const init = (values: ParamValues<typeof params>): State => {
    const s = whole({ ...values, stack: values.stack.slice() });
    return spec.openAt === 'start' ? { p: s.p, cur: 0 } : s;
  };
  const defaultsState = (): State => init(defaults(params));
  const presetNames = Object.keys(spec.presets) as Preset[];
  return { parseStack, formatStack, params, reduce, init, defaultsState, presetNames };
}
