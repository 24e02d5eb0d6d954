// The pure model of a composition widget (2D and 3D): the stack model, the core's composition trace and the view model the shell shows.
import type { ComposeStep, Reading } from '../../core';
import { fmt } from '../../services/i18n';
import { texMatrix } from '../../services/tex';
import { composeMsg } from './compose-messages';
import { stackModel, type StackModelAction, type StackSpec } from './opstack-model';
import type { WidgetModel } from './runtime';
import type { ParamTable, ParamValues } from '../../services/params';

/** What the shell needs of a matrix type (mat3 for 2D, mat4 for 3D): core and gl-matrix functions, no hand-written maths. */
export interface MatrixKind<M> {
  /** The composition trace of the core (compose2Steps, compose3Steps). */
  steps: (ms: readonly M[], read: Reading) => Iterable<ComposeStep<M>>;
  /** The matrix row by row, as the lecture writes it (mat3Rows, mat4Rows). */
  rows: (m: M) => number[][];
  /** det of the linear part (gl-matrix's determinant: the last row of an affine matrix is 0 … 0 1). */
  determinant: (m: M) => number;
  /** The foot (0, 0) and the top (0, 2) of the F after m, as x, y[, z]. */
  point: (m: M, x: number, y: number) => number[];
  /** A scratch matrix and out = a · b (gl-matrix, out first). */
  create: () => M;
  multiply: (out: M, a: M, b: M) => M;
}

/** The strings each composition widget words its own way (the rest is the shell's, kit/compose-messages.ts). */
export type ComposeKey = 'convention' | 'readAxesNote' | 'singular' | 'canvasLabel' | 'say';
type ComposeT = (key: ComposeKey, vars?: Record<string, string | number>) => string;
/** Any string of the shell: the widget's own (ComposeKey) or the kit's. */
export type ShellT = (
  key: ComposeKey | Parameters<typeof composeMsg.t>[0],
  vars?: Record<string, string | number>,
) => string;

/** The state of a composition widget: the link's values (stack, reading) and the step shown. */
export interface ComposeState<T extends ParamTable> {
  p: ParamValues<T>;
  cur: number;
}

/** What the view shell (kit/compose-view.ts) needs of a widget's model. */
export interface ComposeShell<T extends ParamTable, Op, Kind extends string, Preset extends string, M, F> {
  model: WidgetModel<T, ComposeState<T>, StackModelAction<Op, Kind, Preset>, ComposeView<Op, M, F>>;
  matrix: MatrixKind<M>;
  opAt: (op: Op, t: number) => M;
  t: ShellT;
  label: (key: string) => string;
  kinds: readonly Kind[];
  presets: readonly Preset[];
}

/** What a composition widget adds to the shared model: its operations, its matrix type and its words. */
interface ComposeSpec<Op, Kind extends string, Preset extends string, M, F> {
  stack: StackSpec<Op, Kind, Preset>;
  matrix: MatrixKind<M>;
  /** The operation's matrix from the core (angles in degrees converted there). */
  opMatrix: (op: Op) => M;
  /** The operation a fraction t of the way from the identity (t = 1: opMatrix), from core builders. */
  opAt: (op: Op, t: number) => M;
  opTex: (op: Op) => string;
  opText: (op: Op) => string;
  t: ComposeT;
  /** The widget's other strings by key: the operation kinds as `k_<kind>`, the presets as `p_<name>`. */
  label: (key: string) => string;
  kinds: readonly Kind[];
  /** What the figure needs beyond the trace (2D: the box that holds every step), or nothing. */
  figure: (steps: readonly ComposeStep<M>[], read: Reading) => F;
}

export interface ComposeItem {
  title: string;
  tex: string;
  label: string;
}

export interface ComposeCell {
  text: string;
  label: string;
}

/** Everything the shell writes for one state. */
export interface ComposeView<Op, M, F> {
  ops: readonly Op[];
  read: Reading;
  items: ComposeItem[];
  steps: ComposeStep<M>[];
  cur: number;
  step: ComposeStep<M>;
  /** The step before (the start of a forward animation) and the operation this step added. */
  prev: ComposeStep<M> | undefined;
  added: Op | undefined;
  productTex: string;
  cells: ComposeCell[][];
  detText: string;
  singular: boolean;
  stepText: string;
  stepTex: string;
  say: string;
  full: boolean;
  readNote: string;
  fig: F;
}

const OWN: readonly string[] = [
  'convention',
  'readAxesNote',
  'singular',
  'canvasLabel',
  'say',
] satisfies ComposeKey[];
const isOwn = (key: string): key is ComposeKey => OWN.includes(key);

/** The role of M(i+1) in a product of k factors: the last one acts first. */
function roleOf(i: number, k: number): string {
  if (k === 1 || i === k - 1) return composeMsg.t('actsFirst');
  if (i === 0) return composeMsg.t('actsLast');
  return composeMsg.t('actsBetween', { n: k - i });
}

/** The model of a composition widget: stackModel's link form and reducer, the cursor, and derive. */
export function composeModel<Op, Kind extends string, Preset extends string, M, F>(
  spec: ComposeSpec<Op, Kind, Preset, M, F>,
) {
  const sm = stackModel(spec.stack);
  type State = ReturnType<typeof sm.defaultsState>;
  type Action = StackModelAction<Op, Kind, Preset>;
  const { opTex, opText } = spec;
  const t: ShellT = (key, vars) => (isOwn(key) ? spec.t(key, vars) : composeMsg.t(key, vars));

  function productTex(ops: readonly Op[], final: M): string {
    const tex = texMatrix(spec.matrix.rows(final));
    if (ops.length === 0) return `M = I = ${tex}`;
    const names = ops.map((_, i) => `M_{${i + 1}}`).join('\\,');
    return `\\begin{aligned} M &= ${names} \\\\ &= ${ops.map(opTex).join('\\cdot ')} \\\\ &= ${tex} \\end{aligned}`;
  }

  function stepWords(s: ComposeStep<M>, ops: readonly Op[], read: Reading): { text: string; tex: string } {
    const tex = texMatrix(spec.matrix.rows(s.product));
    if (s.count === 0) return { text: t('stepNone'), tex: `M^{(0)} = I = ${tex}` };
    const op = ops[s.added];
    const opName = op === undefined ? '' : `M${s.added + 1} = ${opText(op)}`;
    const names = s.factors.map((i) => `M_{${i + 1}}`).join('\\,');
    return {
      text: t(read === 'axes' ? 'stepAxes' : 'stepObject', { i: s.count, k: ops.length, op: opName }),
      tex: `M^{(${s.count})} = ${names} = ${tex}`,
    };
  }

  function derive(s: State): ComposeView<Op, M, F> {
    const { stack: ops, read } = s.p;
    const k = ops.length;
    const mats = ops.map(spec.opMatrix);
    const steps = [...spec.matrix.steps(mats, read)];
    const cur = Math.max(0, Math.min(steps.length - 1, s.cur));
    const step = steps[cur];
    const final = steps[steps.length - 1];
    if (step === undefined || final === undefined) throw new RangeError('the composition has no steps');
    const det = spec.matrix.determinant(final.product);
    const words = stepWords(step, ops, read);
    const [x0 = 0, y0 = 0, z0 = 0] = spec.matrix.point(step.product, 0, 0);
    const [x1 = 0, y1 = 0, z1 = 0] = spec.matrix.point(step.product, 0, 2);
    const n = (v: number): string => fmt(v, 2);
    return {
      ops,
      read,
      items: ops.map((op, i) => ({
        title: `M${i + 1} = ${opText(op)} · ${roleOf(i, k)}`,
        tex: `M_{${i + 1}} = ${opTex(op)} = ${texMatrix(spec.matrix.rows(mats[i] as M))}`,
        label: t('itemLabel', { i: i + 1, name: opText(op), role: roleOf(i, k) }),
      })),
      steps,
      cur,
      step,
      prev: steps[cur - 1],
      added: step.added >= 0 ? ops[step.added] : undefined,
      productTex: productTex(ops, final.product),
      cells: spec.matrix
        .rows(final.product)
        .map((r, ri) =>
          r.map((v, ci) => ({ text: fmt(v), label: `${t('cell', { r: ri + 1, c: ci + 1 })}: ${fmt(v)}` })),
        ),
      detText: t('det', { d: fmt(det) }),
      singular: Math.abs(det) < 1e-9,
      stepText: words.text,
      stepTex: words.tex,
      say: t('say', { step: words.text, x0: n(x0), y0: n(y0), z0: n(z0), x1: n(x1), y1: n(y1), z1: n(z1) }),
      full: k >= spec.stack.maxOps,
      readNote: t(read === 'axes' ? 'readAxesNote' : 'readObjectNote'),
      fig: spec.figure(steps, read),
    };
  }

  const model: WidgetModel<typeof sm.params, State, Action, ComposeView<Op, M, F>> = {
    params: sm.params,
    init: sm.init,
    reduce: sm.reduce,
    toParams: (s) => s.p,
    derive,
    presenter: {
      step: (s, d) => ({ type: 'seek', to: s.cur + d }),
      reset: () => ({ type: 'seek', to: 0 }),
      start: () => ({ type: 'seek', to: 0 }),
    },
  };
  /** What the view shell needs of the model (kit/compose-view.ts). */
  const shell: ComposeShell<typeof sm.params, Op, Kind, Preset, M, F> = {
    model,
    matrix: spec.matrix,
    opAt: spec.opAt,
    t,
    label: spec.label,
    kinds: spec.kinds,
    presets: sm.presetNames,
  };
  return { ...sm, derive, model, shell };
}
