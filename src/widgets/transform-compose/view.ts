// The "Matrix composition in 2D" widget: an editable stack of elementary matrices, their product, and the F after
// each partial product, read right to left (the object moves) or left to right (the axes move).
import type { mat3, ReadonlyMat3 } from 'gl-matrix';
import { F_SHAPE } from '../kit/fshape';
import { compose2Steps, mat3Rows, type ComposeStep } from '../../core';
import { fmt } from '../../services/i18n';
import { withAlpha, type View2D } from '../../render/scene2d';
import { h, replace } from '../kit/dom';
import { ParamControls, SliderField } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { OpStackList, type StackFocus } from '../kit/opstack';
import { savePngButton } from '../kit/savepng';
import { axisLabels, niceStep, SceneCanvas, type ScenePalette } from '../kit/scene-canvas';
import { Stepper } from '../kit/stepper';
import { StepTween } from '../kit/steptween';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  kindOf,
  LIMITS,
  MAX_OPS,
  OP_KINDS,
  opMatrix,
  PRESET_NAMES,
  params,
  reduce,
  type Action,
  type Op,
  type OpKind,
  type PresetName,
  type State,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];

// Scratch vertices of the transformed F (one frame allocates nothing).
const NF = F_SHAPE.length;
const fx = new Float64Array(NF);
const fy = new Float64Array(NF);

// Scratch matrices of the step animation.
const tweenOp = new Float64Array(9);
const tweenM = new Float64Array(9);

/** The operation a fraction t of the way from the identity (t = 1: the operation itself), column-major into out. */
function opAtInto(op: Op, t: number, out: Float64Array): void {
  out.fill(0);
  out[0] = 1;
  out[4] = 1;
  out[8] = 1;
  switch (op.k) {
    case 'T':
      out[6] = t * op.x;
      out[7] = t * op.y;
      break;
    case 'S':
      out[0] = 1 + t * (op.x - 1);
      out[4] = 1 + t * (op.y - 1);
      break;
    case 'R': {
      const a = (t * op.deg * Math.PI) / 180;
      out[0] = Math.cos(a);
      out[1] = Math.sin(a);
      out[3] = -Math.sin(a);
      out[4] = Math.cos(a);
      break;
    }
    case 'M':
      // A mirror cannot be reached by turning; the F flips through its axis instead.
      if (op.axis === 'x') out[4] = 1 - 2 * t;
      else out[0] = 1 - 2 * t;
      break;
    case 'H':
      if (op.dir === 'x') out[3] = t * op.n;
      else out[1] = t * op.n;
      break;
  }
}

/** out = a · b for column-major 3×3 (out must not alias a or b). */
function mul3(a: ArrayLike<number>, b: ArrayLike<number>, out: Float64Array): void {
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      out[c * 3 + r] =
        (a[r] ?? 0) * (b[c * 3] ?? 0) +
        (a[3 + r] ?? 0) * (b[c * 3 + 1] ?? 0) +
        (a[6 + r] ?? 0) * (b[c * 3 + 2] ?? 0);
    }
  }
}

function apply(m: ReadonlyMat3, x: number, y: number): [number, number] {
  return [(m[0] ?? 0) * x + (m[3] ?? 0) * y + (m[6] ?? 0), (m[1] ?? 0) * x + (m[4] ?? 0) * y + (m[7] ?? 0)];
}

function transformF(m: ReadonlyMat3): void {
  const a = m[0] ?? 0,
    b = m[1] ?? 0,
    c = m[3] ?? 0,
    d = m[4] ?? 0,
    e = m[6] ?? 0,
    f = m[7] ?? 0;
  for (let i = 0; i < NF; i++) {
    const p = F_SHAPE[i];
    const x = p?.[0] ?? 0;
    const y = p?.[1] ?? 0;
    fx[i] = a * x + c * y + e;
    fy[i] = b * x + d * y + f;
  }
}

/** The operation as TeX, e.g. T(3, 1) or R(45°). */
export function opTex(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${texNum(op.x)}, ${texNum(op.y)})`;
    case 'R':
      return `R(${texNum(op.deg)}^\\circ)`;
    case 'M':
      return `M_${op.axis}`;
    case 'H':
      return `H_${op.dir}(${texNum(op.n)})`;
  }
}

function opText(op: Op): string {
  const name = msg.t(`k_${kindOf(op)}`);
  switch (op.k) {
    case 'T':
    case 'S':
      return `${name} (${fmt(op.x)}, ${fmt(op.y)})`;
    case 'R':
      return `${name} ${fmt(op.deg)}°`;
    case 'M':
      return name;
    case 'H':
      return `${name} n = ${fmt(op.n)}`;
  }
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values, stack: ctx.values.stack.slice() } };
  let mats: mat3[] = [];
  let steps: ComposeStep<mat3>[] = [];
  let box = { xmin: -5, xmax: 5, ymin: -4, ymax: 4 };

  const message = new MessageArea();
  const live = new LiveRegion(msg.t('stepPanel'));
  const scene = new SceneCanvas(msg.t('canvasLabel'), drawScene, (c, v, pal, dpr) => {
    axisLabels(c, v, pal, dpr, niceStep(v.scale, dpr));
    ghostLabels(c, v, pal, dpr);
  });
  const stepper = new Stepper(1, () => refreshStep());
  const tween = new StepTween(() => scene.render());

  const controls = new ParamControls(
    params,
    (k) => msg.t(k as MsgKey),
    state.p,
    (key, value) => {
      if (key === 'read') dispatch({ type: 'read', read: value === 'axes' ? 'axes' : 'object' });
    },
    (_k, c) => msg.t(`read_${c}` as MsgKey),
  );
  const readNote = h('p', { class: 'note' });

  // The stack editor.
  const stackList = new OpStackList<Op>({
    label: msg.t('stack'),
    empty: msg.t('empty'),
    moveUp: (i) => msg.t('moveUp', { i: i + 1 }),
    moveDown: (i) => msg.t('moveDown', { i: i + 1 }),
    remove: (i) => msg.t('remove', { i: i + 1 }),
    itemLabel: (op, i, k) => msg.t('itemLabel', { i: i + 1, name: opText(op), role: roleOf(i, k) }),
    fields: (op, i) => fieldsFor(op, i),
    onMove: (from, to, focus) => dispatch({ type: 'move', from, to }, true, focus),
    onRemove: (index, focus) => dispatch({ type: 'remove', index }, true, focus),
  });
  const list = stackList.el;
  const kindSel = h(
    'select',
    { 'aria-label': msg.t('addKind') },
    ...OP_KINDS.map((k) => h('option', { value: k }, msg.t(`k_${k}`))),
  );
  const addBtn = h('button', { type: 'button' }, msg.t('add'));
  addBtn.addEventListener('click', () => dispatch({ type: 'add', kind: kindSel.value as OpKind }));
  const presetSel = h(
    'select',
    { 'aria-label': msg.t('preset') },
    ...PRESET_NAMES.map((p) => h('option', { value: p }, msg.t(`p_${p}`))),
  );
  const presetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('loadPreset'));
  presetBtn.addEventListener('click', () =>
    dispatch({ type: 'preset', name: presetSel.value as PresetName }),
  );
  const clearBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('clear'));
  clearBtn.addEventListener('click', () => dispatch({ type: 'clear' }));
  const fullNote = h('p', { class: 'hint', 'aria-live': 'polite' });

  // The product.
  const productFormula = new Formula('', true, msg.t('product'));
  const cellsTable = h('table', { class: 'matrix-cells', 'data-testid': 'product-cells' });
  const detLine = h('p', { class: 'det' });
  const stepFormula = new Formula('', true, msg.t('stepPanel'));
  const stepText = h('p', { class: 'step-text' });

  host.append(
    h(
      'div',
      { class: 'widget-body tf-widget' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'scene-box' }, scene.canvas),
        stepper.el,
        controls.el,
        readNote,
        h(
          'div',
          { class: 'button-row' },
          savePngButton(scene.canvas, () => 'composition-2d.png'),
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('stepPanel') },
          h('h3', {}, msg.t('stepPanel')),
          stepText,
          stepFormula.el,
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('stack') },
          h('h3', {}, msg.t('stack')),
          list,
          h('div', { class: 'button-row' }, kindSel, addBtn, clearBtn),
          fullNote,
          h('p', { class: 'hint' }, msg.t('addHint')),
          h('div', { class: 'button-row' }, presetSel, presetBtn),
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('product') },
          h('h3', {}, msg.t('product')),
          productFormula.el,
          cellsTable,
          detLine,
        ),
        h('p', { class: 'note' }, msg.t('convention')),
      ),
    ),
    message.el,
    live.el,
  );

  function roleOf(i: number, k: number): string {
    if (k === 1) return msg.t('actsFirst');
    if (i === k - 1) return msg.t('actsFirst');
    if (i === 0) return msg.t('actsLast');
    return msg.t('actsBetween', { n: k - i });
  }

  function fieldsFor(op: Op, i: number): HTMLElement[] {
    const label = (f: MsgKey): string => msg.t('fieldOf', { field: msg.t(f), i: i + 1 });
    const edit = (next: Op): void => dispatch({ type: 'edit', index: i, op: next }, false);
    const current = (): Op => state.p.stack[i] ?? op;
    switch (op.k) {
      case 'T':
      case 'S': {
        const [lo, hi] = LIMITS[op.k];
        const fxF = new SliderField(label(op.k === 'T' ? 'f_tx' : 'f_sx'), lo, hi, 0.1, op.x, (v) => {
          const c = current();
          if (c.k === 'T' || c.k === 'S') edit({ ...c, x: v });
        });
        const fyF = new SliderField(label(op.k === 'T' ? 'f_ty' : 'f_sy'), lo, hi, 0.1, op.y, (v) => {
          const c = current();
          if (c.k === 'T' || c.k === 'S') edit({ ...c, y: v });
        });
        return [fxF.el, fyF.el];
      }
      case 'R': {
        const f = new SliderField(label('f_deg'), LIMITS.R[0], LIMITS.R[1], 1, op.deg, (v) =>
          edit({ k: 'R', deg: v }),
        );
        return [f.el];
      }
      case 'H': {
        const f = new SliderField(label('f_n'), LIMITS.H[0], LIMITS.H[1], 0.1, op.n, (v) =>
          edit({ k: 'H', dir: op.dir, n: v }),
        );
        return [f.el];
      }
      case 'M':
        return [];
    }
  }

  function buildList(focus?: StackFocus): void {
    stackList.build(state.p.stack, focus);
  }

  function recompute(): void {
    const got = message.guard(() => {
      const ms = state.p.stack.map(opMatrix);
      return { ms, steps: [...compose2Steps(ms, state.p.read)] };
    });
    mats = got?.ms ?? [];
    steps = got?.steps ?? [];
    // The view shows every step whole (and at least a fixed box, so small moves do not rescale it).
    let xmin = -4,
      xmax = 5,
      ymin = -3,
      ymax = 4;
    for (const s of steps) {
      const frame: Array<[number, number]> = [
        [0, 0],
        [1, 0],
        [0, 1],
      ];
      const pts = state.p.read === 'axes' ? [...F_SHAPE, ...frame] : F_SHAPE;
      for (const p of pts) {
        const [x, y] = apply(s.product, p[0], p[1]);
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        xmin = Math.min(xmin, x);
        xmax = Math.max(xmax, x);
        ymin = Math.min(ymin, y);
        ymax = Math.max(ymax, y);
      }
    }
    const cap = (v: number): number => Math.max(-60, Math.min(60, v));
    box = { xmin: cap(xmin - 0.7), xmax: cap(xmax + 0.7), ymin: cap(ymin - 0.7), ymax: cap(ymax + 0.7) };
  }

  function productTex(): string {
    const ops = state.p.stack;
    const final = steps[steps.length - 1]?.product;
    if (ops.length === 0 || final === undefined)
      return `M = I = ${texMatrix(mat3Rows(final ?? new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1])))}`;
    const names = ops.map((_, i) => `M_{${i + 1}}`).join('\\,');
    const sym = ops.map(opTex).join('\\cdot ');
    return `\\begin{aligned} M &= ${names} \\\\ &= ${sym} \\\\ &= ${texMatrix(mat3Rows(final))} \\end{aligned}`;
  }

  function refreshProduct(): void {
    const k = state.p.stack.length;
    stackList.items.forEach((it, i) => {
      const op = state.p.stack[i];
      const m = mats[i];
      if (op === undefined || m === undefined) return;
      it.title.textContent = `M${i + 1} = ${opText(op)} · ${roleOf(i, k)}`;
      it.formula.set(`M_{${i + 1}} = ${opTex(op)} = ${texMatrix(mat3Rows(m))}`);
      it.li.setAttribute(
        'aria-label',
        msg.t('itemLabel', { i: i + 1, name: opText(op), role: roleOf(i, k) }),
      );
    });
    productFormula.set(productTex());
    const final = steps[steps.length - 1]?.product;
    if (final !== undefined) {
      const rows = mat3Rows(final);
      replace(
        cellsTable,
        h('caption', {}, msg.t('cellsCaption')),
        ...rows.map((r, ri) =>
          h(
            'tr',
            {},
            ...r.map((v, ci) =>
              h(
                'td',
                {
                  'aria-label': `${msg.t('cell', { r: ri + 1, c: ci + 1 })}: ${fmt(v)}`,
                  'data-r': ri,
                  'data-c': ci,
                },
                fmt(v),
              ),
            ),
          ),
        ),
      );
      const det = (final[0] ?? 0) * (final[4] ?? 0) - (final[3] ?? 0) * (final[1] ?? 0);
      detLine.textContent = msg.t('det', { d: fmt(det) });
      if (Math.abs(det) < 1e-9) message.show(msg.t('singular'));
    }
    fullNote.textContent = k >= MAX_OPS ? msg.t('full') : '';
    addBtn.disabled = k >= MAX_OPS;
    readNote.textContent = msg.t(state.p.read === 'axes' ? 'readAxesNote' : 'readObjectNote');
  }

  function refreshStep(): void {
    const k = state.p.stack.length;
    const s = steps[stepper.cursor];
    if (s === undefined) return;
    let text: string;
    if (s.count === 0) {
      text = msg.t('stepNone');
      stepFormula.set(`M^{(0)} = I = ${texMatrix(mat3Rows(s.product))}`);
    } else {
      const op = state.p.stack[s.added];
      const opName = op === undefined ? '' : `M${s.added + 1} = ${opText(op)}`;
      text = msg.t(state.p.read === 'axes' ? 'stepAxes' : 'stepObject', { i: s.count, k, op: opName });
      const names = s.factors.map((i) => `M_{${i + 1}}`).join('\\,');
      stepFormula.set(`M^{(${s.count})} = ${names} = ${texMatrix(mat3Rows(s.product))}`);
    }
    stepText.textContent = text;
    const [x0, y0] = apply(s.product, 0, 0);
    const [x1, y1] = apply(s.product, 0, 2);
    live.say(msg.t('say', { step: text, x0: fmt(x0, 2), y0: fmt(y0, 2), x1: fmt(x1, 2), y1: fmt(y1, 2) }));
    tween.moved(stepper.cursor);
  }

  /** The matrix of the current state: mid-animation, the previous product with the added factor partly applied. */
  function currentMatrix(): ReadonlyMat3 | undefined {
    const s = steps[stepper.cursor];
    const prev = steps[stepper.cursor - 1];
    const e = tween.progress();
    if (e === null || s === undefined || prev === undefined) return s?.product;
    const op = state.p.stack[s.added];
    if (op === undefined) return s.product;
    opAtInto(op, e, tweenOp);
    // Fixed axes: the new factor multiplies from the left; moving axes: from the right.
    if (state.p.read === 'axes') mul3(prev.product, tweenOp, tweenM);
    else mul3(tweenOp, prev.product, tweenM);
    return tweenM;
  }

  function drawFrame(
    view: View2D,
    m: ReadonlyMat3,
    pal: ScenePalette,
    alpha: number,
    gridToo: boolean,
  ): void {
    const [ox, oy] = apply(m, 0, 0);
    const [ax, ay] = apply(m, 1, 0);
    const [bx, by] = apply(m, 0, 1);
    if (gridToo) {
      const g = withAlpha(pal.accent, 0.25);
      for (let c = -8; c <= 8; c++) {
        const [p0x, p0y] = apply(m, c, -8);
        const [p1x, p1y] = apply(m, c, 8);
        view.line(p0x, p0y, p1x, p1y, g, 1);
        const [q0x, q0y] = apply(m, -8, c);
        const [q1x, q1y] = apply(m, 8, c);
        view.line(q0x, q0y, q1x, q1y, g, 1);
      }
    }
    view.arrow(ox, oy, ax, ay, withAlpha(pal.accent2, alpha), 3, 12);
    view.arrow(ox, oy, bx, by, withAlpha(pal.good, alpha), 3, 12);
  }

  function drawScene(view: View2D, pal: ScenePalette): void {
    view.fit(box.xmin, box.xmax, box.ymin, box.ymax);
    view.clear(pal.bg);
    view.grid(1, withAlpha(pal.line, 0.6), pal.muted, 1);
    const cur = stepper.cursor;
    const axes = state.p.read === 'axes';
    for (let i = 0; i <= cur; i++) {
      const s = steps[i];
      if (s === undefined) continue;
      const current = i === cur;
      const m = current ? (currentMatrix() ?? s.product) : s.product;
      if (axes) drawFrame(view, m, pal, current ? 1 : 0.35, current);
      transformF(m);
      if (current) {
        view.fillPolygon(fx, fy, NF, pal.accent);
        view.outline(fx, fy, NF, pal.fg, 2);
      } else {
        view.fillPolygon(fx, fy, NF, withAlpha(pal.muted, 0.15));
        view.outline(fx, fy, NF, withAlpha(pal.muted, 0.6), 1.5);
      }
    }
  }

  /** The number of factors of each shown state, beside the image of the F's top-left corner. */
  function ghostLabels(c: CanvasRenderingContext2D, view: View2D, pal: ScenePalette, dpr: number): void {
    c.save();
    c.font = `bold ${Math.round(13 * dpr)}px system-ui, sans-serif`;
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    const placed: Array<[number, number]> = [];
    // The current state first, so a ghost at the same place gives way to it.
    for (let i = stepper.cursor; i >= 0; i--) {
      const s = steps[i];
      if (s === undefined) continue;
      const [x, y] = apply(s.product, -0.25, 2.25);
      const px = view.px(x);
      const py = view.py(y);
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      if (placed.some(([qx, qy]) => Math.hypot(qx - px, qy - py) < 16 * dpr)) continue;
      placed.push([px, py]);
      c.fillStyle = i === stepper.cursor ? pal.css.accent : pal.css.muted;
      c.fillText(String(s.count), px, py);
    }
    c.restore();
  }

  function dispatch(a: Action, structural = true, focus?: StackFocus): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    message.show(null);
    recompute();
    if (structural || state.p.stack.length !== before.p.stack.length) buildList(focus);
    controls.set(state.p);
    refreshProduct();
    // After a change the whole product is shown; stepping goes back through it.
    stepper.setCount(steps.length, steps.length - 1);
    refreshStep();
  }

  recompute();
  buildList();
  refreshProduct();
  stepper.setCount(steps.length, steps.length - 1);
  refreshStep();
  scene.attach();

  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      tween.stop();
      stepper.destroy();
      scene.destroy();
      live.destroy();
    },
  };
}

export const transformCompose = defineWidget({ params, mount });
