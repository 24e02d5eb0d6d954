// The "clipping" model: the window, the line, the polygon and the near-plane triangle; the traces of the three
// clippers; the state (the parameters and the step shown), its actions and derive (tables, picture, sentences).
import { vec4 } from 'gl-matrix';
import { choice, custom, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import {
  OUT_BOTTOM,
  OUT_LEFT,
  OUT_RIGHT,
  OUT_TOP,
  type ClipEdge,
  cohenSutherlandSteps,
  nearClipSteps,
  perspective,
  sutherlandHodgmanSteps,
  type ClipRect,
  type CohenSutherlandStep,
  type HodgmanCase,
  type HodgmanStep,
  type NearCase,
} from '../../core';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const MODES = ['line', 'polygon', 'near'] as const;
export type Mode = (typeof MODES)[number];
export const WINDOW: ClipRect = { xmin: -3, xmax: 3, ymin: -2, ymax: 2 };
export type P2 = [number, number];

/** Points as "x,y;x,y;…": 3 to 12 of them, each coordinate finite with |v| <= 20. */
export function parsePoints(text: string): P2[] | undefined {
  const parts = text.split(';');
  if (parts.length < 3 || parts.length > 12) return undefined;
  const out: P2[] = [];
  for (const part of parts) {
    const m = /^(-?\d{1,2}(?:\.\d{1,3})?),(-?\d{1,2}(?:\.\d{1,3})?)$/.exec(part);
    if (m === null) return undefined;
    const x = Number(m[1]);
    const y = Number(m[2]);
    if (Math.abs(x) > 20 || Math.abs(y) > 20) return undefined;
    out.push([x, y]);
  }
  return out;
}

export const formatPoints = (ps: readonly P2[]): string => ps.map(([x, y]) => `${x},${y}`).join(';');

const points = <K extends string>(def: P2[], label: K) =>
  custom<P2[], K>(def, label, {
    parse(text) {
      const v = parsePoints(text);
      return v === undefined ? { ok: false, reason: 'not a point list' } : { ok: true, value: v };
    },
    format: formatPoints,
    equals: (a, b) => formatPoints(a) === formatPoints(b),
  });

export const params = {
  mode: choice(MODES, 'line', 'mode'),
  ax: num(-5, -8, 8, 'ax', 0.1),
  ay: num(-1, -6, 6, 'ay', 0.1),
  bx: num(4.5, -8, 8, 'bx', 0.1),
  by: num(3.2, -6, 6, 'by', 0.1),
  nearN: num(1, 0.2, 5, 'nearZ', 0.1),
  poly: points(
    [
      [-4.5, -1],
      [0.5, -3.5],
      [4.5, 0.5],
      [1.5, 3.5],
      [-2, 2.8],
    ],
    'poly',
  ),
  /** The triangle of the near-plane view, as (z, y) points in camera space. */
  tri: points(
    [
      [-6, -1.5],
      [2, 0.5],
      [-3, 2.5],
    ],
    'poly',
  ),
} as const;

export type Params = ParamValues<typeof params>;

export type Trace =
  | { mode: 'line'; steps: CohenSutherlandStep[] }
  | { mode: 'polygon'; steps: HodgmanStep[] }
  | { mode: 'near'; steps: NearCase[]; P: Float64Array | Float32Array };

export function trace(p: Params): Trace {
  if (p.mode === 'line')
    return { mode: 'line', steps: [...cohenSutherlandSteps([p.ax, p.ay], [p.bx, p.by], WINDOW)] };
  if (p.mode === 'polygon') return { mode: 'polygon', steps: [...sutherlandHodgmanSteps(p.poly, WINDOW)] };
  const P = perspective(Math.PI / 3, 1, p.nearN, 10) as Float64Array;
  return { mode: 'near', steps: [...nearClipSteps(p.tri.map(([z, y]) => toClip(P, z, y)))], P };
}

// Float64 scratch (vec4.create() is Float32: the side view would lose digits on the way back from clip space).
const camScratch: vec4 = new Float64Array(4);
const clipScratch: vec4 = new Float64Array(4);

/** Camera-space (0, y, z, 1) → clip space with P. */
export function toClip(P: ArrayLike<number>, z: number, y: number): [number, number, number, number] {
  vec4.set(camScratch, 0, y, z, 1);
  vec4.transformMat4(clipScratch, camScratch, P as Float32Array);
  return [clipScratch[0] ?? 0, clipScratch[1] ?? 0, clipScratch[2] ?? 0, clipScratch[3] ?? 0];
}

/** Clip space → camera-space (z, y) for the side view (w = −z for the perspective matrix). */
export function fromClip(P: ArrayLike<number>, c: readonly number[]): P2 {
  return [-(c[3] ?? 0), (c[1] ?? 0) / (P[5] ?? 1)];
}

const r1 = (v: number): number => Math.round(v * 10) / 10;

/** Moving handle `id` ('a', 'b', 'v3' for polygon vertex 3, 't1' for triangle vertex 1) to (x, y). */
export function moveHandle(p: Params, id: string, x: number, y: number): Params {
  const cx = (v: number, lim: number): number => Math.max(-lim, Math.min(lim, r1(v)));
  if (id === 'a') return { ...p, ax: cx(x, 8), ay: cx(y, 6) };
  if (id === 'b') return { ...p, bx: cx(x, 8), by: cx(y, 6) };
  const k = Number(id.slice(1));
  if (id.startsWith('v'))
    return { ...p, poly: p.poly.map<P2>((q, i) => (i === k ? [cx(x, 8), cx(y, 6)] : q)) };
  if (id.startsWith('t'))
    return {
      ...p,
      tri: p.tri.map<P2>((q, i) => (i === k ? [Math.max(-10, Math.min(3, r1(x))), cx(y, 5)] : q)),
    };
  return p;
}

/** The parameters and the step shown (the stepper's cursor, not in the link). */
export interface State extends Params {
  k: number;
}

export type Action =
  | { type: 'set'; key: keyof Params; value: number | string }
  | { type: 'move'; id: string; x: number; y: number }
  | { type: 'seek'; to: number };

function traceLength(p: Params): number {
  try {
    return trace(p).steps.length;
  } catch {
    return 1;
  }
}

const clampK = (k: number, n: number): number =>
  Number.isFinite(k) ? Math.max(0, Math.min(Math.max(1, n) - 1, Math.round(k))) : 0;

/** A new input shows the finished result; a new algorithm starts at its first step. */
export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'seek': {
      const k = clampK(a.to, traceLength(s));
      return k === s.k ? s : { ...s, k };
    }
    case 'set': {
      const v = (params[a.key] as { coerce(v: unknown): unknown }).coerce(a.value);
      if (params[a.key].equals(v as never, s[a.key] as never)) return s;
      const next: State = { ...s, [a.key]: v };
      return { ...next, k: a.key === 'mode' ? 0 : traceLength(next) - 1 };
    }
    case 'move': {
      const next = moveHandle(s, a.id, a.x, a.y);
      if (next === s) return s;
      return { ...next, k: traceLength(next) - 1 };
    }
  }
}

type Key = Parameters<typeof msg.t>[0];
export const pt = (p: readonly number[]): string => `(${p.map((v) => fmt(v, 2)).join(', ')})`;
const EDGE_BIT: Record<number, ClipEdge> = {
  [OUT_LEFT]: 'left',
  [OUT_RIGHT]: 'right',
  [OUT_BOTTOM]: 'bottom',
  [OUT_TOP]: 'top',
};

export function csAction(s: CohenSutherlandStep): string {
  if (s.action === 'accept') return msg.t('accept');
  if (s.action === 'reject') return msg.t('reject');
  return msg.t('clip', { which: s.which ?? 0, edge: msg.t(`e_${EDGE_BIT[s.edge ?? 1] ?? 'left'}` as Key) });
}

/** The clip edge as a long line in the plot. */
const EDGE_LINE: Record<ClipEdge, [P2, P2]> = {
  left: [
    [WINDOW.xmin, -5],
    [WINDOW.xmin, 5],
  ],
  right: [
    [WINDOW.xmax, -5],
    [WINDOW.xmax, 5],
  ],
  bottom: [
    [-8, WINDOW.ymin],
    [8, WINDOW.ymin],
  ],
  top: [
    [-8, WINDOW.ymax],
    [8, WINDOW.ymax],
  ],
};

/** What the plot shows for the step. */
export type Picture =
  | {
      mode: 'line';
      step: CohenSutherlandStep | undefined;
      /** The part kept so far (null after a reject) and whether it is final. */
      seg: [readonly number[], readonly number[]] | null;
      accepted: boolean;
      /** The end point just moved onto an edge. */
      dot: readonly number[] | null;
    }
  | { mode: 'polygon'; step: HodgmanStep | undefined; edgeLine: [P2, P2] | null }
  | { mode: 'near'; emitted: P2[]; current: [P2, P2] | null };

export interface Handle {
  id: string;
  x: number;
  y: number;
  label: string;
}

export interface View {
  trace: Trace;
  k: number;
  count: number;
  picture: Picture;
  handles: Handle[];
  /** The Hodgman table's rows for the step (its cases with their edge). */
  shRows: (HodgmanCase & { edge: ClipEdge })[];
  result: string;
  note: string;
  say: string;
}

function linePicture(
  t: Extract<Trace, { mode: 'line' }>,
  k: number,
): { picture: Picture; what: string; result: string } {
  const s = t.steps[k];
  if (s === undefined)
    return {
      picture: { mode: 'line', step: s, seg: null, accepted: false, dot: null },
      what: '',
      result: '',
    };
  const a = s.next0 ?? s.p0;
  const b = s.next1 ?? s.p1;
  return {
    picture: {
      mode: 'line',
      step: s,
      seg: s.action === 'reject' ? null : [a, b],
      accepted: s.action === 'accept',
      dot: s.action === 'clip' ? (s.which === 0 ? a : b) : null,
    },
    what: csAction(s),
    result:
      s.action === 'reject' ? msg.t('rejected') : s.action === 'accept' ? `${pt(s.p0)} – ${pt(s.p1)}` : '',
  };
}

export function handlesOf(p: Params): Handle[] {
  if (p.mode === 'line')
    return [
      { id: 'a', x: p.ax, y: p.ay, label: msg.t('endA', { x: fmt(p.ax), y: fmt(p.ay) }) },
      { id: 'b', x: p.bx, y: p.by, label: msg.t('endB', { x: fmt(p.bx), y: fmt(p.by) }) },
    ];
  const pts = p.mode === 'polygon' ? p.poly : p.tri;
  const id = p.mode === 'polygon' ? 'v' : 't';
  return pts.map(([x, y], i) => ({
    id: `${id}${i}`,
    x,
    y,
    label: msg.t('vertex', { i: i + 1, x: fmt(x), y: fmt(y) }),
  }));
}

export function derive(s: State): View {
  const t = trace(s);
  const k = clampK(s.k, t.steps.length);
  let picture: Picture;
  let what = '';
  let result = '';
  let shRows: View['shRows'] = [];
  if (t.mode === 'line') {
    ({ picture, what, result } = linePicture(t, k));
  } else if (t.mode === 'polygon') {
    const st = t.steps[k];
    picture = { mode: 'polygon', step: st, edgeLine: st === undefined ? null : EDGE_LINE[st.edge] };
    if (st !== undefined) {
      shRows = st.cases.map((c) => ({ ...c, edge: st.edge }));
      what = `${msg.t('edge')} ${msg.t(`e_${st.edge}` as Key)}: ${msg.t('result', { n: st.output.length })}`;
      result = st.output.length === 0 ? msg.t('rejected') : msg.t('result', { n: st.output.length });
    }
  } else {
    const { P } = t;
    const emitted = t.steps
      .slice(0, k + 1)
      .flatMap((c) => c.emitted)
      .map((c) => fromClip(P, c));
    const c = t.steps[k];
    picture = {
      mode: 'near',
      emitted,
      current: c === undefined ? null : [fromClip(P, c.s), fromClip(P, c.p)],
    };
    if (c !== undefined) what = msg.t(`k_${c.kind}` as Key);
    const all = t.steps.flatMap((st) => st.emitted);
    result = all.length === 0 ? msg.t('rejected') : msg.t('result', { n: all.length });
  }
  return {
    trace: t,
    k,
    count: Math.max(1, t.steps.length),
    picture,
    handles: handlesOf(s),
    shRows,
    result,
    note:
      s.mode === 'line'
        ? msg.t('codesNote', { xmin: WINDOW.xmin, xmax: WINDOW.xmax, ymin: WINDOW.ymin, ymax: WINDOW.ymax })
        : s.mode === 'polygon'
          ? msg.t('shNote')
          : msg.t('nearNote', { n: fmt(s.nearN) }),
    say: msg.t('say', { mode: msg.t(s.mode), k: k + 1, n: t.steps.length, what }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, k: 0 }),
  reduce,
  toParams: ({ k: _k, ...p }) => p,
  derive,
  presenter: {
    step: (s, d) => ({ type: 'seek', to: s.k + d }),
    reset: () => ({ type: 'seek', to: 0 }),
    start: () => ({ type: 'seek', to: 0 }),
  },
};
