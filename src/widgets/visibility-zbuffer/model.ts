// The "z-buffer step by step" model: three triangles on a 16 × 12 grid (movable, their depth shiftable), the
// core's fragment trace stepped pixel by pixel or triangle by triangle, and both depth conventions.
import {
  depthClearValue,
  zBufferAfter,
  zBufferSteps,
  type DepthConvention,
  type DepthTriangle,
  type DepthVertex,
  type ZStep,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { stepParam } from '../kit/seek';
import { msg } from './messages';

export const W = 16;
export const H = 12;
export const RANGE = { near: 0, far: 10 } as const;
/** More fragments than three triangles can have on a 16 × 12 grid. */
const MAX_FRAME = 3 * W * H;

const SCENES = ['overlap', 'pierce', 'nearfirst'] as const;
export type Scene = (typeof SCENES)[number];
const CONVENTIONS = ['summary', 'opengl'] as const satisfies readonly DepthConvention[];
const UNITS = ['pixel', 'triangle'] as const;

/** The presets' triangles (x, y on the grid, y up; eye distance between near 0 and far 10). */
const PRESETS: Record<Scene, readonly DepthTriangle[]> = {
  // Far, middle and near, drawn far first: every later fragment passes.
  overlap: [
    { a: [1, 1, 7], b: [12, 1, 7], c: [3, 10, 7] },
    { a: [5, 0, 5], b: [15, 3, 5], c: [8, 11, 5] },
    { a: [2, 4, 3], b: [11, 6, 4], c: [4, 11, 3] },
  ],
  // Two tilted triangles that pierce each other, and a small one beside them.
  pierce: [
    { a: [1, 1, 2], b: [14, 3, 8], c: [3, 10, 2] },
    { a: [2, 3, 8], b: [15, 6, 2], c: [6, 11, 8] },
    { a: [10, 0, 5], b: [15, 0, 5], c: [14, 5, 5] },
  ],
  // The overlap scene drawn near first: the later, farther fragments fail the test.
  nearfirst: [
    { a: [2, 4, 3], b: [11, 6, 4], c: [4, 11, 3] },
    { a: [5, 0, 5], b: [15, 3, 5], c: [8, 11, 5] },
    { a: [1, 1, 7], b: [12, 1, 7], c: [3, 10, 7] },
  ],
};

const shift = (label: 'dx' | 'dy', k: 0 | 1 | 2) =>
  int(0, label === 'dx' ? -W + 1 : -H + 1, label === 'dx' ? W - 1 : H - 1, `${label}${k}` as const);

export const params = {
  scene: choice(SCENES, 'overlap', 'scene'),
  conv: choice(CONVENTIONS, 'summary', 'conv'),
  unit: choice(UNITS, 'pixel', 'unit'),
  // The number of fragments processed: 0 is the cleared buffer.
  s: stepParam('step', MAX_FRAME, 4),
  dx0: shift('dx', 0),
  dy0: shift('dy', 0),
  dz0: num(0, -1.5, 1.5, 'dz0', 0.5),
  dx1: shift('dx', 1),
  dy1: shift('dy', 1),
  dz1: num(0, -1.5, 1.5, 'dz1', 0.5),
  dx2: shift('dx', 2),
  dy2: shift('dy', 2),
  dz2: num(0, -1.5, 1.5, 'dz2', 0.5),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'seek'; to: number }
  | { type: 'step'; by: 1 | -1 }
  | { type: 'move'; tri: 0 | 1 | 2; x: number; y: number };

const K = [0, 1, 2] as const;
const dxOf = (s: State, k: 0 | 1 | 2): number => (k === 0 ? s.dx0 : k === 1 ? s.dx1 : s.dx2);
const dyOf = (s: State, k: 0 | 1 | 2): number => (k === 0 ? s.dy0 : k === 1 ? s.dy1 : s.dy2);
const dzOf = (s: State, k: 0 | 1 | 2): number => (k === 0 ? s.dz0 : k === 1 ? s.dz1 : s.dz2);

/** The three triangles of a state: the preset moved by (dx, dy) and its distances shifted by dz. */
export function triangles(s: State): DepthTriangle[] {
  return K.map((k) => {
    const t = PRESETS[s.scene][k] as DepthTriangle;
    const mv = (v: DepthVertex): DepthVertex => [v[0] + dxOf(s, k), v[1] + dyOf(s, k), v[2] + dzOf(s, k)];
    return { a: mv(t.a), b: mv(t.b), c: mv(t.c) };
  });
}

let cache: { key: string; steps: ZStep[]; starts: number[] } | null = null;

/** The trace of a state and where each triangle's fragments start in it (kept while the scene stays). */
function traceOf(s: State): { steps: ZStep[]; starts: number[] } {
  const tris = triangles(s);
  const key = `${s.conv}/${JSON.stringify(tris)}`;
  if (cache?.key === key) return cache;
  const steps = [...zBufferSteps(tris, W, H, s.conv, RANGE)];
  // starts[k]: fragments processed before triangle k; starts[3] = all.
  const starts = K.map((k) => steps.findIndex((st) => st.tri >= k)).map((i) => (i < 0 ? steps.length : i));
  starts.push(steps.length);
  cache = { key, steps, starts };
  return cache;
}

function clampS(s: State, v: number): number {
  try {
    return Math.max(0, Math.min(Math.round(v), traceOf(s).steps.length));
  } catch {
    return 0;
  }
}

function coerce(s: State): State {
  // Each spec coerces its own value: the table's keys only.
  const out = coerceParams(params, s);
  return { ...out, s: clampS(out, out.s) };
}

const same = (a: State, b: State): boolean => sameParams(params, a, b);

/** The frame the stepper shows for a state, in its unit: fragments, or triangles completed. */
function frameOf(s: State): number {
  if (s.unit === 'pixel') return s.s;
  const { starts } = traceOf(s);
  // The last triangle boundary at or before s.
  let f = 0;
  for (let k = 1; k <= 3; k++) if ((starts[k] ?? 0) <= s.s) f = k;
  return f;
}

function seekFrame(s: State, frame: number): number {
  if (s.unit === 'pixel') return frame;
  const { starts } = traceOf(s);
  const k = Math.max(0, Math.min(3, Math.round(frame)));
  return k === 0 ? 0 : (starts[k] ?? 0);
}

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set': {
      // A new scene starts from its preset and the cleared buffer.
      const sceneChanged = a.values.scene !== undefined && a.values.scene !== s.scene;
      next = coerce(
        sceneChanged
          ? {
              ...s,
              ...a.values,
              s: 0,
              dx0: 0,
              dy0: 0,
              dz0: 0,
              dx1: 0,
              dy1: 0,
              dz1: 0,
              dx2: 0,
              dy2: 0,
              dz2: 0,
            }
          : { ...s, ...a.values },
      );
      // A triangle moved or reshaped: the fragments counted so far keep their number, clamped.
      break;
    }
    case 'seek':
      next = coerce({ ...s, s: seekFrame(s, a.to) });
      break;
    case 'step':
      next = coerce({ ...s, s: seekFrame(s, frameOf(s) + a.by) });
      break;
    case 'move': {
      const t = PRESETS[s.scene][a.tri] as DepthTriangle;
      const dx = Math.round(a.x - t.a[0]);
      const dy = Math.round(a.y - t.a[1]);
      next = coerce({ ...s, [`dx${a.tri}`]: dx, [`dy${a.tri}`]: dy });
      break;
    }
  }
  return same(next, s) ? s : next;
}

/** One cell of the depth buffer as the view shows it. */
export interface Cell {
  x: number;
  y: number;
  owner: number;
  depth: number;
  /** The number as text ("−∞", "−5.5", "0.55"). */
  text: string;
  /** 0 (far or empty) … 1 (near): the grey level, the same in both conventions. */
  grey: number;
}

export interface View {
  triangles: DepthTriangle[];
  steps: ZStep[];
  frame: number;
  count: number;
  current: ZStep | undefined;
  cells: Cell[];
  /** Fragments so far, passed, failed. */
  tally: { done: number; total: number; passed: number; failed: number };
  clear: number;
  clearText: string;
  texTest: string;
  texStore: string;
  say: string;
}

/** A stored value as text: "−∞" for the summary's clear value, else 2 decimals at most. */
function depthText(v: number): string {
  if (v === Number.NEGATIVE_INFINITY) return '−∞';
  if (v === Number.POSITIVE_INFINITY) return '∞';
  return fmt(v, 2);
}

const texDepth = (v: number): string =>
  v === Number.NEGATIVE_INFINITY ? '-\\infty' : v === Number.POSITIVE_INFINITY ? '\\infty' : texNum(v, 3);

/** Grey level from the eye distance: near white, far dark (both conventions map to the same distance). */
function greyOf(depth: number, conv: DepthConvention): number {
  if (depth === depthClearValue(conv)) return 0;
  const d = conv === 'summary' ? -depth : RANGE.near + depth * (RANGE.far - RANGE.near);
  return Math.max(0.15, Math.min(1, 1 - (d - RANGE.near) / (RANGE.far - RANGE.near)));
}

export function derive(s: State): View {
  const tris = triangles(s);
  const { steps, starts } = traceOf(s);
  const done = Math.min(s.s, steps.length);
  const buf = zBufferAfter(steps, W, H, s.conv, done);
  const cells: Cell[] = [];
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const p = y * W + x;
      const depth = buf.depth[p] ?? 0;
      cells.push({
        x,
        y,
        owner: buf.owner[p] ?? -1,
        depth,
        text: depthText(depth),
        grey: greyOf(depth, s.conv),
      });
    }
  }
  let passed = 0;
  for (let i = 0; i < done; i++) if (steps[i]?.pass === true) passed++;
  const current = done >= 1 ? steps[done - 1] : undefined;
  const rel = s.conv === 'summary' ? '>' : '<';
  const texTest =
    current === undefined
      ? s.conv === 'summary'
        ? `z_{\\text{buf}}(x, y) = -\\infty,\\quad \\text{${msg.t('texNew')}} z > z_{\\text{buf}}`
        : `d_{\\text{buf}}(x, y) = 1,\\quad \\text{${msg.t('texNew')}} d < d_{\\text{buf}}`
      : `${s.conv === 'summary' ? 'z' : 'd'}_{\\text{in}} = ${texDepth(current.incoming)} \\;${current.pass ? rel : `\\not${rel}`}\\; ${s.conv === 'summary' ? 'z' : 'd'}_{\\text{buf}} = ${texDepth(current.stored)} \\;\\Rightarrow\\; \\text{${current.pass ? msg.t('passed') : msg.t('failed')}}`;
  const texStore =
    current === undefined
      ? s.conv === 'summary'
        ? `z = -\\,\\text{dist}`
        : `d = \\frac{\\text{dist} - n}{f - n} = \\frac{\\text{dist} - ${RANGE.near}}{${RANGE.far} - ${RANGE.near}}`
      : s.conv === 'summary'
        ? `z = -\\,\\text{dist} = -${texNum(current.distance, 3)} = ${texDepth(current.incoming)}`
        : `d = \\frac{${texNum(current.distance, 3)} - ${RANGE.near}}{${RANGE.far} - ${RANGE.near}} = ${texDepth(current.incoming)}`;
  const count = s.unit === 'pixel' ? steps.length + 1 : 4;
  const frame = frameOf(s);
  let say: string;
  if (current === undefined)
    say = msg.t('sayClear', { v: depthText(depthClearValue(s.conv)), n: steps.length });
  else if (s.unit === 'triangle' && frame >= 1 && (starts[frame] ?? -1) === done)
    say = msg.t('sayTriangle', { k: frame, passed, failed: done - passed });
  else
    say = msg.t(current.pass ? 'sayPass' : 'sayFail', {
      i: done,
      n: steps.length,
      x: current.x,
      y: current.y,
      k: current.tri + 1,
      z: depthText(current.incoming),
      b: depthText(current.stored),
    });
  return {
    triangles: tris,
    steps,
    frame,
    count,
    current,
    cells,
    tally: { done, total: steps.length, passed, failed: done - passed },
    clear: depthClearValue(s.conv),
    clearText: depthText(depthClearValue(s.conv)),
    texTest,
    texStore,
    say,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'step', by: d }),
    reset: () => ({ type: 'seek', to: 0 }),
    start: () => ({ type: 'seek', to: 0 }),
  },
};
