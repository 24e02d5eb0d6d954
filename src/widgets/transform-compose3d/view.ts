// The "Matrix composition in 3D" widget: an editable stack of 4×4 elementary matrices, their product, and the F drawn by the
// software renderer after each partial product, read right to left (the object moves) or left to right (the axes move).
import type { mat4, ReadonlyMat4 } from 'gl-matrix';
import { compose3Steps, mat4Rows, type ComposeStep } from '../../core';
import { fmt } from '../../services/i18n';
import { projectPoint, render, type Camera } from '../../render/pipeline';
import { drawLineDepth } from '../../render/lines';
import { packColor, type Framebuffer } from '../../render/framebuffer';
import { h, replace } from '../kit/dom';
import { ParamControls, SliderField } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { OpStackList, type StackFocus } from '../kit/opstack';
import { Stepper } from '../kit/stepper';
import { StepTween } from '../kit/steptween';
import { View3D, type Overlay, type V3 } from '../kit/view3d';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { axesMesh, F_DEPTH, F_OUTLINE, fMesh, type FaceTag, type TaggedMesh } from './mesh';
import {
  kindOf,
  LIMITS,
  MAX_OPS,
  OP_KINDS,
  opMatrix,
  PRESET_NAMES,
  params,
  reduce,
  shearTargets,
  type Action,
  type Op,
  type OpKind,
  type PresetName,
  type State,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];

/** The orbit camera's start (the e2e spec projects world points with the same numbers). */
export const CAMERA = { yaw: 0.6, pitch: 0.4, dist: 9.5, center: [1.2, 1.2, 0.5] as V3 };
const AXIS_LEN = 4;

// Scratch of one frame (nothing allocated per frame but the overlay's own calls).
const tweenOp = new Float64Array(16);
const tweenM = new Float64Array(16);
const NO = F_OUTLINE.length;
const ghostFront: V3[] = F_OUTLINE.map(() => [0, 0, 0]);
const ghostBack: V3[] = F_OUTLINE.map(() => [0, 0, 0]);
const p0: V3 = [0, 0, 0];
const p1: V3 = [0, 0, 0];
const p2: V3 = [0, 0, 0];
const p3: V3 = [0, 0, 0];
const LIGHT = ((): V3 => {
  const v: V3 = [0.35, 0.85, 0.55];
  const n = Math.hypot(...v);
  return [v[0] / n, v[1] / n, v[2] / n];
})();

/** The operation a fraction t of the way from the identity (t = 1: the operation itself), column-major into out. */
function opAtInto(op: Op, t: number, out: Float64Array): void {
  out.fill(0);
  out[0] = out[5] = out[10] = out[15] = 1;
  switch (op.k) {
    case 'T':
      out[12] = t * op.x;
      out[13] = t * op.y;
      out[14] = t * op.z;
      break;
    case 'S':
      out[0] = 1 + t * (op.x - 1);
      out[5] = 1 + t * (op.y - 1);
      out[10] = 1 + t * (op.z - 1);
      break;
    case 'R': {
      const a = (t * op.deg * Math.PI) / 180;
      const c = Math.cos(a);
      const s = Math.sin(a);
      // The lecture's matrices, column-major: m[col * 4 + row].
      if (op.axis === 'x') {
        out[5] = c;
        out[6] = s;
        out[9] = -s;
        out[10] = c;
      } else if (op.axis === 'y') {
        out[0] = c;
        out[2] = -s;
        out[8] = s;
        out[10] = c;
      } else {
        out[0] = c;
        out[1] = s;
        out[4] = -s;
        out[5] = c;
      }
      break;
    }
    case 'M':
      // A mirror cannot be reached by turning; the F flips through the plane instead.
      if (op.plane === 'xy') out[10] = 1 - 2 * t;
      else if (op.plane === 'yz') out[0] = 1 - 2 * t;
      else out[5] = 1 - 2 * t;
      break;
    case 'H': {
      // The named axis's column tilts towards the other two axes.
      const col = op.axis === 'x' ? 0 : op.axis === 'y' ? 4 : 8;
      const [r1, r2] = op.axis === 'x' ? [1, 2] : op.axis === 'y' ? [0, 2] : [0, 1];
      out[col + r1] = t * op.a;
      out[col + r2] = t * op.b;
      break;
    }
  }
}

/** out = a · b for column-major 4×4 (out must not alias a or b). */
function mul4(a: ArrayLike<number>, b: ArrayLike<number>, out: Float64Array): void {
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += (a[k * 4 + r] ?? 0) * (b[c * 4 + k] ?? 0);
      out[c * 4 + r] = s;
    }
  }
}

function applyInto(m: ReadonlyMat4, x: number, y: number, z: number, out: V3): V3 {
  out[0] = (m[0] ?? 0) * x + (m[4] ?? 0) * y + (m[8] ?? 0) * z + (m[12] ?? 0);
  out[1] = (m[1] ?? 0) * x + (m[5] ?? 0) * y + (m[9] ?? 0) * z + (m[13] ?? 0);
  out[2] = (m[2] ?? 0) * x + (m[6] ?? 0) * y + (m[10] ?? 0) * z + (m[14] ?? 0);
  return out;
}

function det3(m: ReadonlyMat4): number {
  const a = m[0] ?? 0,
    b = m[4] ?? 0,
    c = m[8] ?? 0;
  const d = m[1] ?? 0,
    e = m[5] ?? 0,
    f = m[9] ?? 0;
  const g = m[2] ?? 0,
    hh = m[6] ?? 0,
    i = m[10] ?? 0;
  return a * (e * i - f * hh) - b * (d * i - f * g) + c * (d * hh - e * g);
}

/** A CSS colour variable as r, g, b in [0, 1] (hex only, #rgb or #rrggbb; the themes define hex colours). */
function cssRGB(name: string, fallback: V3): V3 {
  const raw = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  // The minifier writes #aabbcc as #abc: expand it.
  const v = /^#[0-9a-f]{3}$/i.test(raw) ? `#${[...raw.slice(1)].map((c) => c + c).join('')}` : raw;
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(v);
  if (m === null) return fallback;
  return [parseInt(m[1] ?? '0', 16) / 255, parseInt(m[2] ?? '0', 16) / 255, parseInt(m[3] ?? '0', 16) / 255];
}

/** Repaints a tagged mesh's vertex colours from the theme (in place). */
function paint(tm: TaggedMesh, colours: Record<FaceTag, V3>): void {
  const c = tm.mesh.colors;
  tm.tags.forEach((t, i) => {
    const rgb = colours[t];
    c[i * 3] = rgb[0];
    c[i * 3 + 1] = rgb[1];
    c[i * 3 + 2] = rgb[2];
  });
}

/** Two-sided diffuse light plus ambient: a mirrored F keeps its faces lit. */
function shade(_p: Float32Array, n: Float32Array, c: Float32Array): void {
  let d = (n[0] ?? 0) * LIGHT[0] + (n[1] ?? 0) * LIGHT[1] + (n[2] ?? 0) * LIGHT[2];
  if (!Number.isFinite(d)) d = 1;
  const k = 0.55 + 0.45 * Math.abs(d);
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
}

/** The operation as TeX, e.g. T(2, 0, 1), R_y(45°), M_{xy}, H_x(0.5, 0). */
export function opTex(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${texNum(op.x)}, ${texNum(op.y)}, ${texNum(op.z)})`;
    case 'R':
      return `R_${op.axis}(${texNum(op.deg)}^\\circ)`;
    case 'M':
      return `M_{${op.plane}}`;
    case 'H':
      return `H_${op.axis}(${texNum(op.a)}, ${texNum(op.b)})`;
  }
}

function opText(op: Op): string {
  const name = msg.t(`k_${kindOf(op)}`);
  switch (op.k) {
    case 'T':
    case 'S':
      return `${name} (${fmt(op.x)}, ${fmt(op.y)}, ${fmt(op.z)})`;
    case 'R':
      return `${name} ${fmt(op.deg)}°`;
    case 'M':
      return name;
    case 'H': {
      const [u, v] = shearTargets(op.axis);
      return `${name} n_${u} = ${fmt(op.a)}, n_${v} = ${fmt(op.b)}`;
    }
  }
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values, stack: ctx.values.stack.slice() } };
  let mats: mat4[] = [];
  let steps: ComposeStep<mat4>[] = [];
  const fm = fMesh();
  const am = axesMesh(AXIS_LEN, 0.06);

  const message = new MessageArea();
  const live = new LiveRegion(msg.t('stepPanel'));
  const view = new View3D({
    label: msg.t('canvasLabel'),
    handleHelp: '',
    png: () => 'composition-3d.png',
    ...CAMERA,
  });
  view.draw = drawScene;
  const stepper = new Stepper(1, () => refreshStep());
  const tween = new StepTween(() => view.redraw());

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

  const productFormula = new Formula('', true, msg.t('product'));
  const cellsTable = h('table', { class: 'matrix-cells', 'data-testid': 'product-cells' });
  const detLine = h('p', { class: 'det' });
  const stepFormula = new Formula('', true, msg.t('stepPanel'));
  const stepText = h('p', { class: 'step-text' });
  const legend = h(
    'p',
    { class: 'tf3d-legend' },
    h(
      'span',
      { class: 'tf3d-key' },
      h('span', { class: 'tf3d-swatch tf3d-front', 'aria-hidden': 'true' }),
      msg.t('legendFront'),
    ),
    h(
      'span',
      { class: 'tf3d-key' },
      h('span', { class: 'tf3d-swatch tf3d-back', 'aria-hidden': 'true' }),
      msg.t('legendBack'),
    ),
    h('span', {}, msg.t('legendNote')),
  );

  host.append(
    h(
      'div',
      { class: 'widget-body tf-widget tf3d' },
      h(
        'div',
        { class: 'widget-figure' },
        view.el,
        legend,
        h('p', { class: 'hint' }, msg.t('viewHint')),
        stepper.el,
        controls.el,
        readNote,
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
          stackList.el,
          h('div', { class: 'button-row' }, kindSel, addBtn, clearBtn),
          fullNote,
          h('p', { class: 'hint' }, msg.t('addHint')),
          h('p', { class: 'hint' }, msg.t('shearHint')),
          watchOut(msg.t('watchRy')),
          h('div', { class: 'button-row' }, presetSel, presetBtn),
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('product') },
          h('h3', {}, msg.t('product')),
          productFormula.el,
          cellsTable,
          detLine,
          h('p', { class: 'note' }, msg.t('convention')),
        ),
      ),
    ),
    message.el,
    live.el,
  );

  function roleOf(i: number, k: number): string {
    if (k === 1 || i === k - 1) return msg.t('actsFirst');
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
        const names =
          op.k === 'T' ? (['f_tx', 'f_ty', 'f_tz'] as const) : (['f_sx', 'f_sy', 'f_sz'] as const);
        return (['x', 'y', 'z'] as const).map(
          (c, j) =>
            new SliderField(label(names[j] ?? 'f_tx'), lo, hi, 0.1, op[c], (v) => {
              const cur = current();
              if (cur.k === 'T' || cur.k === 'S') edit({ ...cur, [c]: v });
            }).el,
        );
      }
      case 'R': {
        const axis = op.axis;
        return [
          new SliderField(label('f_deg'), LIMITS.R[0], LIMITS.R[1], 1, op.deg, (v) =>
            edit({ k: 'R', axis, deg: v }),
          ).el,
        ];
      }
      case 'H': {
        const [u, w] = shearTargets(op.axis);
        const axis = op.axis;
        const fa = new SliderField(label(`f_n${u}`), LIMITS.H[0], LIMITS.H[1], 0.1, op.a, (v) => {
          const cur = current();
          if (cur.k === 'H') edit({ k: 'H', axis, a: v, b: cur.b });
        });
        const fb = new SliderField(label(`f_n${w}`), LIMITS.H[0], LIMITS.H[1], 0.1, op.b, (v) => {
          const cur = current();
          if (cur.k === 'H') edit({ k: 'H', axis, a: cur.a, b: v });
        });
        return [fa.el, fb.el];
      }
      case 'M':
        return [];
    }
  }

  function recompute(): void {
    const got = message.guard(() => {
      const ms = state.p.stack.map(opMatrix);
      return { ms, steps: [...compose3Steps(ms, state.p.read)] };
    });
    mats = got?.ms ?? [];
    steps = got?.steps ?? [];
    fitView();
  }

  /**
   * Moves the camera back (never nearer: the user's zoom stays) until every state of the F lies inside the
   * picture: far translations and big scalings would otherwise leave it.
   */
  function fitView(): void {
    const start = view.distance;
    for (let tries = 0; tries < 16 && !allInView(view.orbitCamera()); tries++) {
      const before = view.distance;
      view.setDistance(before * 1.15, false);
      if (view.distance === before) break; // as far as the zoom goes
    }
    if (view.distance !== start) view.redraw();
  }

  function allInView(cam: Camera): boolean {
    for (const st of steps) {
      for (let c = 0; c < 8; c++) {
        applyInto(st.product, c & 1 ? 1.2 : 0, c & 2 ? 2 : 0, c & 4 ? F_DEPTH : 0, p0);
        // On a 2×2 "screen" the picture spans -0.5 … 1.5 in both directions.
        const q = projectPoint(cam, p0, 2, 2);
        if (q === null || q[0] < -0.5 || q[0] > 1.5 || q[1] < -0.5 || q[1] > 1.5) return false;
      }
    }
    return true;
  }

  function productTex(): string {
    const ops = state.p.stack;
    const final = steps[steps.length - 1]?.product;
    if (ops.length === 0 || final === undefined) {
      const I = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
      return `M = I = ${texMatrix(mat4Rows(final ?? I))}`;
    }
    const names = ops.map((_, i) => `M_{${i + 1}}`).join('\\,');
    const sym = ops.map(opTex).join('\\cdot ');
    return `\\begin{aligned} M &= ${names} \\\\ &= ${sym} \\\\ &= ${texMatrix(mat4Rows(final))} \\end{aligned}`;
  }

  function refreshProduct(): void {
    const k = state.p.stack.length;
    stackList.items.forEach((it, i) => {
      const op = state.p.stack[i];
      const m = mats[i];
      if (op === undefined || m === undefined) return;
      it.title.textContent = `M${i + 1} = ${opText(op)} · ${roleOf(i, k)}`;
      it.formula.set(`M_{${i + 1}} = ${opTex(op)} = ${texMatrix(mat4Rows(m))}`);
      it.li.setAttribute(
        'aria-label',
        msg.t('itemLabel', { i: i + 1, name: opText(op), role: roleOf(i, k) }),
      );
    });
    productFormula.set(productTex());
    const final = steps[steps.length - 1]?.product;
    if (final !== undefined) {
      replace(
        cellsTable,
        h('caption', {}, msg.t('cellsCaption')),
        ...mat4Rows(final).map((r, ri) =>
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
      const det = det3(final);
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
      stepFormula.set(`M^{(0)} = I = ${texMatrix(mat4Rows(s.product))}`);
    } else {
      const op = state.p.stack[s.added];
      const opName = op === undefined ? '' : `M${s.added + 1} = ${opText(op)}`;
      text = msg.t(state.p.read === 'axes' ? 'stepAxes' : 'stepObject', { i: s.count, k, op: opName });
      const names = s.factors.map((i) => `M_{${i + 1}}`).join('\\,');
      stepFormula.set(`M^{(${s.count})} = ${names} = ${texMatrix(mat4Rows(s.product))}`);
    }
    stepText.textContent = text;
    const a = applyInto(s.product, 0, 0, 0, [0, 0, 0]);
    const b = applyInto(s.product, 0, 2, 0, [0, 0, 0]);
    live.say(
      msg.t('say', {
        step: text,
        x0: fmt(a[0], 2),
        y0: fmt(a[1], 2),
        z0: fmt(a[2], 2),
        x1: fmt(b[0], 2),
        y1: fmt(b[1], 2),
        z1: fmt(b[2], 2),
      }),
    );
    tween.moved(stepper.cursor);
  }

  /** The matrix of the current state: mid-animation, the previous product with the added factor partly applied. */
  function currentMatrix(): ReadonlyMat4 | undefined {
    const s = steps[stepper.cursor];
    const prev = steps[stepper.cursor - 1];
    const e = tween.progress();
    if (e === null || s === undefined || prev === undefined) return s?.product;
    const op = state.p.stack[s.added];
    if (op === undefined) return s.product;
    opAtInto(op, e, tweenOp);
    // Fixed axes: the new factor multiplies from the left; moving axes: from the right.
    if (state.p.read === 'axes') mul4(prev.product, tweenOp, tweenM);
    else mul4(tweenOp, prev.product, tweenM);
    return tweenM;
  }

  /**
   * A previous state of the F as a dashed outline drawn into the framebuffer with the depth test, so that
   * it hides behind the current F and the axes like a real object (an overlay line would show through).
   */
  function ghost(fb: Framebuffer, cam: Camera, m: ReadonlyMat4, rgba: number, width: number): void {
    for (let i = 0; i < NO; i++) {
      const q = F_OUTLINE[i];
      applyInto(m, q?.[0] ?? 0, q?.[1] ?? 0, F_DEPTH, ghostFront[i] ?? p0);
      applyInto(m, q?.[0] ?? 0, q?.[1] ?? 0, 0, ghostBack[i] ?? p0);
    }
    for (let i = 0; i < NO; i++) {
      const j = (i + 1) % NO;
      const fi = ghostFront[i],
        fj = ghostFront[j],
        bi = ghostBack[i],
        bj = ghostBack[j];
      if (fi === undefined || fj === undefined || bi === undefined || bj === undefined) continue;
      ghostEdge(fb, cam, fi, fj, rgba, width);
      ghostEdge(fb, cam, bi, bj, rgba, width);
      ghostEdge(fb, cam, fi, bi, rgba, width);
    }
  }

  function ghostEdge(fb: Framebuffer, cam: Camera, a: V3, b: V3, rgba: number, width: number): void {
    // An edge with an end behind the camera is left out (the fitted view keeps every state in front).
    const pa = projectPoint(cam, a, fb.width, fb.height);
    const pb = projectPoint(cam, b, fb.width, fb.height);
    if (pa === null || pb === null) return;
    drawLineDepth(fb, pa[0], pa[1], pa[2], pb[0], pb[1], pb[2], rgba, width, 4 * width);
  }

  function frameArrows(o: Overlay, m: ReadonlyMat4, current: boolean): void {
    applyInto(m, 0, 0, 0, p0);
    applyInto(m, 1.5, 0, 0, p1);
    applyInto(m, 0, 1.5, 0, p2);
    applyInto(m, 0, 0, 1.5, p3);
    if (current) {
      o.arrow(p0, p1, 'u', 'x′');
      o.arrow(p0, p2, 'v', 'y′');
      o.arrow(p0, p3, 'w', 'z′');
    } else {
      o.line(p0, p1, 'u', true, 1);
      o.line(p0, p2, 'v', true, 1);
      o.line(p0, p3, 'w', true, 1);
    }
  }

  function drawScene(fb: Framebuffer, cam: Camera, o: Overlay): void {
    const axisX = cssRGB('--axis-u', [0.78, 0.16, 0.16]);
    const axisY = cssRGB('--axis-v', [0.18, 0.49, 0.2]);
    const axisZ = cssRGB('--axis-w', [0.08, 0.4, 0.75]);
    const colours: Record<FaceTag, V3> = {
      front: cssRGB('--f-front', [0.89, 0.45, 0]),
      back: cssRGB('--f-back', [0.48, 0.12, 0.64]),
      side: cssRGB('--f-side', [0.75, 0.75, 0.75]),
      x: axisX,
      y: axisY,
      z: axisZ,
    };
    paint(fm, colours);
    paint(am, colours);
    const I = identity;
    message.guard(() => render(fb, am.mesh, I, cam, { cull: 'none' }));
    o.arrow([AXIS_LEN - 0.6, 0, 0], [AXIS_LEN + 0.2, 0, 0], 'u', 'x');
    o.arrow([0, AXIS_LEN - 0.6, 0], [0, AXIS_LEN + 0.2, 0], 'v', 'y');
    o.arrow([0, 0, AXIS_LEN - 0.6], [0, 0, AXIS_LEN + 0.2], 'w', 'z');
    const cur = stepper.cursor;
    const axes = state.p.read === 'axes';
    const m = currentMatrix() ?? identity;
    message.guard(() => render(fb, fm.mesh, m, cam, { cull: 'none', shade }));
    const ghostInk = cssRGB('--fg-muted', [0.25, 0.25, 0.28]);
    const ghostRGBA = packColor(ghostInk[0], ghostInk[1], ghostInk[2]);
    // About 1.5 CSS pixels wide whatever the device's pixel ratio.
    const ghostWidth = Math.max(
      1,
      Math.round((1.5 * fb.width) / Math.max(1, view.canvas.clientWidth || fb.width)),
    );
    for (let i = 0; i < cur; i++) {
      const s = steps[i];
      if (s === undefined) continue;
      ghost(fb, cam, s.product, ghostRGBA, ghostWidth);
      if (axes) frameArrows(o, s.product, false);
    }
    if (axes) frameArrows(o, m, true);
    // The number of factors of each shown state, beside the F's top; the current one first so a ghost there gives way.
    for (let i = cur; i >= 0; i--) {
      const s = steps[i];
      if (s === undefined) continue;
      const at = applyInto(i === cur ? m : s.product, -0.25, 2.3, F_DEPTH, p0);
      o.label(at, String(s.count), i === cur ? 'fg' : 'muted');
    }
  }

  function dispatch(a: Action, structural = true, focus?: StackFocus): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    message.show(null);
    recompute();
    if (structural || state.p.stack.length !== before.p.stack.length) stackList.build(state.p.stack, focus);
    controls.set(state.p);
    refreshProduct();
    // After a change the whole product is shown; stepping goes back through it.
    stepper.setCount(steps.length, steps.length - 1);
    refreshStep();
  }

  recompute();
  stackList.build(state.p.stack);
  refreshProduct();
  stepper.setCount(steps.length, steps.length - 1);
  refreshStep();

  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      tween.stop();
      stepper.destroy();
      view.destroy();
      live.destroy();
    },
  };
}

const identity = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export const transformCompose3d = defineWidget({ params, mount });
