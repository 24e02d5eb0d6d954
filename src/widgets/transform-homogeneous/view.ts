// The "Homogeneous coordinates" widget: (x, y) → (x, y, 1), a 3×3 matrix acting on it, x ↦ A·x + t read off the
// matrix, why translation needs the third coordinate, and (x², y²) failing to be a matrix.
import '../kit/transform.css';
import { fmt } from '../../services/i18n';
import { withAlpha, type View2D } from '../../render/scene2d';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { MatrixEditor } from '../kit/editors';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { axisLabels, niceStep, SceneCanvas, type ScenePalette } from '../kit/scene-canvas';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { F_SHAPE } from '../kit/fshape';
import { msg } from './messages';
import {
  candidateOf,
  mapOf,
  MATRIX_KEYS,
  params,
  reduce,
  type Action,
  type Params,
  type State,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];

// Scratch buffers: the F's outline subdivided (so a curved map bends its edges) and one grid curve.
const SUB = 12;
const NF = F_SHAPE.length * SUB;
const fx = new Float64Array(NF);
const fy = new Float64Array(NF);
const CURVE = 49;
const cx = new Float64Array(CURVE);
const cy = new Float64Array(CURVE);
const GRID = 3;

function mapF(f: (x: number, y: number) => [number, number]): void {
  const n = F_SHAPE.length;
  for (let i = 0; i < n; i++) {
    const a = F_SHAPE[i] ?? [0, 0];
    const b = F_SHAPE[(i + 1) % n] ?? [0, 0];
    for (let k = 0; k < SUB; k++) {
      const t = k / SUB;
      const [x, y] = f(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t);
      fx[i * SUB + k] = x;
      fy[i * SUB + k] = y;
    }
  }
}

function drawGrid(
  view: View2D,
  f: (x: number, y: number) => [number, number],
  c: ReturnType<typeof withAlpha>,
  width: number,
): void {
  for (let g = -GRID; g <= GRID; g++) {
    for (const vertical of [true, false]) {
      for (let k = 0; k < CURVE; k++) {
        const s = -GRID + (2 * GRID * k) / (CURVE - 1);
        const [x, y] = vertical ? f(g, s) : f(s, g);
        cx[k] = x;
        cy[k] = y;
      }
      view.polyline(cx, cy, CURVE, c, g === 0 ? width + 1 : width);
    }
  }
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values } };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('homTitle'));
  const scene = new SceneCanvas(msg.t('canvasLabel'), drawScene, (c, v, pal, dpr) =>
    axisLabels(c, v, pal, dpr, niceStep(v.scale, dpr)),
  );

  const sub = { px: params.px, py: params.py, map: params.map, linear: params.linear } as const;
  const controls = new ParamControls(
    sub,
    (k) => msg.t(k as MsgKey),
    { px: state.p.px, py: state.p.py, map: state.p.map, linear: state.p.linear },
    (key, value) => {
      if (key === 'px') dispatch({ type: 'point', x: Number(value), y: state.p.py });
      else if (key === 'py') dispatch({ type: 'point', x: state.p.px, y: Number(value) });
      else if (key === 'map') dispatch({ type: 'map', map: value === 'square' ? 'square' : 'affine' });
      else if (key === 'linear') dispatch({ type: 'linear', on: value === true });
    },
    (_k, c) => msg.t(`map_${c}` as MsgKey),
  );
  const editor = new MatrixEditor(
    msg.t('matrix'),
    2,
    3,
    MATRIX_KEYS.map((k) => state.p[k]),
    (values) => dispatch({ type: 'matrix', values }, false),
    (i, j) => `M ${msg.t('cell', { r: i + 1, c: j + 1 })}`,
    MATRIX_KEYS.map((k) => params[k]),
  );
  const lastRow = h('p', { class: 'hint' }, msg.t('lastRow'));
  const matrixPanel = h('div', { class: 'panel' }, editor.el, lastRow);
  const legend = h('p', { class: 'hint legend' });
  const fHom = new Formula('', true, msg.t('homTitle'));
  const fRead = new Formula('', true, msg.t('readOff'));
  const whyPanel = h(
    'section',
    { class: 'panel', 'aria-label': msg.t('whyTitle') },
    h('h3', {}, msg.t('whyTitle')),
    h('p', {}, msg.t('why')),
  );
  const fSquare = new Formula('', true, msg.t('squareTitle'));
  const linText = h('p', { class: 'linearity' });
  const squarePanel = h(
    'section',
    { class: 'panel', 'aria-label': msg.t('squareTitle') },
    h('h3', {}, msg.t('squareTitle')),
    h('p', {}, msg.t('square')),
    fSquare.el,
    linText,
  );

  // The point's handle: a button over the canvas (focus, arrow keys), and dragging anywhere on the canvas.
  const handle = h('button', { type: 'button', class: 'scene-handle' });
  const box = h('div', { class: 'scene-box with-handles' }, scene.canvas, handle);

  host.append(
    h(
      'div',
      { class: 'widget-body tf-widget' },
      h(
        'div',
        { class: 'widget-figure' },
        box,
        legend,
        h('p', { class: 'hint' }, msg.t('dragHint')),
        h(
          'div',
          { class: 'button-row' },
          savePngButton(scene.canvas, () => 'homogeneous.png'),
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('homTitle') },
          h('h3', {}, msg.t('homTitle')),
          fHom.el,
          fRead.el,
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        matrixPanel,
        whyPanel,
        squarePanel,
        h('p', { class: 'note' }, msg.t('convention')),
      ),
    ),
    message.el,
    live.el,
  );

  function toWorld(e: PointerEvent): [number, number] {
    const r = scene.canvas.getBoundingClientRect();
    const dpr = scene.canvas.width / Math.max(1, r.width);
    const v = scene.view;
    return [((e.clientX - r.left) * dpr - v.ox) / v.scale, (v.oy - (e.clientY - r.top) * dpr) / v.scale];
  }
  let dragging: number | null = null;
  const down = (e: PointerEvent): void => {
    dragging = e.pointerId;
    (e.currentTarget as HTMLElement).setPointerCapture(e.pointerId);
    const [x, y] = toWorld(e);
    dispatch({ type: 'point', x, y });
    e.preventDefault();
  };
  const move = (e: PointerEvent): void => {
    if (dragging !== e.pointerId) return;
    const [x, y] = toWorld(e);
    dispatch({ type: 'point', x, y });
  };
  const up = (e: PointerEvent): void => {
    if (dragging === e.pointerId) dragging = null;
  };
  for (const el of [scene.canvas as HTMLElement, handle as HTMLElement]) {
    el.addEventListener('pointerdown', down);
    el.addEventListener('pointermove', move);
    el.addEventListener('pointerup', up);
    el.addEventListener('pointercancel', up);
  }
  handle.addEventListener('keydown', (e) => {
    const d = e.shiftKey ? 1 : 0.1;
    const moves: Record<string, [number, number]> = {
      ArrowLeft: [-d, 0],
      ArrowRight: [d, 0],
      ArrowUp: [0, d],
      ArrowDown: [0, -d],
    };
    const m = Object.hasOwn(moves, e.key) ? moves[e.key] : undefined;
    if (m === undefined) return;
    e.preventDefault();
    dispatch({ type: 'point', x: state.p.px + m[0], y: state.p.py + m[1] });
  });

  function worldBox(p: Params): { xmin: number; xmax: number; ymin: number; ymax: number } {
    const f = mapOf(p);
    let xmin = -4,
      xmax = 6,
      ymin = -3.5,
      ymax = 5;
    const pts: Array<[number, number]> = [[p.px, p.py], f(p.px, p.py), [0, 0], [1.2, 2], [0, 2], [1.2, 0]];
    for (const q of [
      [0, 0],
      [1.2, 0],
      [0, 2],
      [1.2, 2],
    ] as const)
      pts.push(f(q[0], q[1]));
    for (const [x, y] of pts) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      xmin = Math.min(xmin, x - 0.5);
      xmax = Math.max(xmax, x + 0.5);
      ymin = Math.min(ymin, y - 0.5);
      ymax = Math.max(ymax, y + 0.5);
    }
    const cap = (v: number): number => Math.max(-30, Math.min(30, v));
    return { xmin: cap(xmin), xmax: cap(xmax), ymin: cap(ymin), ymax: cap(ymax) };
  }

  function drawScene(view: View2D, pal: ScenePalette): void {
    const p = state.p;
    const b = worldBox(p);
    view.fit(b.xmin, b.xmax, b.ymin, b.ymax);
    view.clear(pal.bg);
    view.grid(1, withAlpha(pal.line, 0.45), withAlpha(pal.muted, 0.7), 1);
    const f = mapOf(p);
    const id = (x: number, y: number): [number, number] => [x, y];
    // The original F (grey) and its image (accent).
    mapF(id);
    view.fillPolygon(fx, fy, NF, withAlpha(pal.muted, 0.18));
    view.outline(fx, fy, NF, withAlpha(pal.muted, 0.7), 1.5);
    drawGrid(view, f, withAlpha(pal.accent, 0.45), 1.5);
    if (p.map === 'affine' && p.linear) {
      // A alone: the same shape hung on the origin.
      const lin = (x: number, y: number): [number, number] => [p.a11 * x + p.a12 * y, p.a21 * x + p.a22 * y];
      mapF(lin);
      const c = withAlpha(pal.accent2, 0.9);
      for (let i = 0; i < NF; i += 2) view.line(fx[i] ?? 0, fy[i] ?? 0, fx[i + 1] ?? 0, fy[i + 1] ?? 0, c, 2);
    }
    mapF(f);
    view.fillPolygon(fx, fy, NF, withAlpha(pal.accent, 0.85));
    view.outline(fx, fy, NF, pal.fg, 1.5);
    // The origin and where it goes: the translation t.
    const [ox, oy] = f(0, 0);
    view.arrow(0, 0, ox, oy, pal.accent2, 3, 12);
    view.dot(0, 0, 5, pal.accent2);
    // The point and its image; for (x², y²) also what the only candidate matrix would give.
    const [u, v] = f(p.px, p.py);
    if (p.map === 'square') {
      // A ring where the only candidate matrix would put p.
      const m = candidateOf(p);
      const mx = (m[0] ?? 0) * p.px + (m[3] ?? 0) * p.py + (m[6] ?? 0);
      const my = (m[1] ?? 0) * p.px + (m[4] ?? 0) * p.py + (m[7] ?? 0);
      view.dot(mx, my, 13, pal.bad);
      view.dot(mx, my, 9, pal.bg);
    }
    view.dashed(p.px, p.py, u, v, pal.fg, 2, 5);
    view.dot(p.px, p.py, 6, pal.fg);
    view.dot(u, v, 7, pal.good);
  }

  function placeHandle(): void {
    const v = scene.view;
    const dpr = scene.devicePixelRatio;
    handle.style.left = `${v.px(state.p.px) / dpr}px`;
    handle.style.top = `${v.py(state.p.py) / dpr}px`;
    handle.setAttribute('aria-label', msg.t('handle', { x: fmt(state.p.px, 1), y: fmt(state.p.py, 1) }));
  }

  function refresh(): void {
    const p = state.p;
    message.guard(() => {
      const f = mapOf(p);
      const [u, v] = f(p.px, p.py);
      const vec = (a: number, b: number, c?: number): string =>
        `\\begin{pmatrix}${texNum(a)}\\\\${texNum(b)}${c === undefined ? '' : `\\\\${texNum(c)}`}\\end{pmatrix}`;
      const M = [
        [p.a11, p.a12, p.t1],
        [p.a21, p.a22, p.t2],
        [0, 0, 1],
      ];
      if (p.map === 'affine') {
        fHom.set(
          `${vec(p.px, p.py)} \\mapsto ${vec(p.px, p.py, 1)},\\quad M\\,p = ${texMatrix(M)}${vec(p.px, p.py, 1)} = ${vec(u, v, 1)} \\mapsto ${vec(u, v)}`,
        );
        fRead.set(
          `x \\mapsto \\underbrace{${texMatrix([
            [p.a11, p.a12],
            [p.a21, p.a22],
          ])}}_{A}${vec(p.px, p.py)} + \\underbrace{${vec(p.t1, p.t2)}}_{t} = ${vec(u, v)}`,
        );
        live.say(
          msg.t('sayAffine', {
            x: fmt(p.px),
            y: fmt(p.py),
            u: fmt(u),
            v: fmt(v),
            t1: fmt(p.t1),
            t2: fmt(p.t2),
          }),
        );
      } else {
        fHom.set(`f${vec(p.px, p.py)} = ${vec(u, v)}\\quad (x^2,\\ y^2)`);
        fRead.set(`f(p) \\neq M\\,p \\quad \\text{${msg.t('everyMatrix')}}`);
      }
      const m = candidateOf(p);
      const mx = (m[0] ?? 0) * p.px + (m[3] ?? 0) * p.py + (m[6] ?? 0);
      const my = (m[1] ?? 0) * p.px + (m[4] ?? 0) * p.py + (m[7] ?? 0);
      const cand = [
        [m[0] ?? 0, m[3] ?? 0, m[6] ?? 0],
        [m[1] ?? 0, m[4] ?? 0, m[7] ?? 0],
        [0, 0, 1],
      ];
      const f0 = f(0, 0),
        f1 = f(1, 0),
        f2 = f(0, 1);
      const same = Math.abs(mx - u) < 1e-9 && Math.abs(my - v) < 1e-9;
      fSquare.set(
        `\\begin{aligned} & f(0,0) = (${texNum(f0[0])}, ${texNum(f0[1])}),\\ f(1,0) = (${texNum(f1[0])}, ${texNum(f1[1])}),\\ f(0,1) = (${texNum(f2[0])}, ${texNum(f2[1])}) \\\\ & \\Rightarrow M = ${texMatrix(cand)} \\\\ & M\\,p = ${vec(mx, my)} ${same ? '=' : '\\neq'} f(p) = ${vec(u, v)} \\end{aligned}`,
      );
      const [a, b] = f(2 * p.px, 2 * p.py);
      linText.textContent =
        p.map === 'square' ? msg.t('linearity', { a: fmt(a), b: fmt(b), c: fmt(2 * u), d: fmt(2 * v) }) : '';
      if (p.map === 'square')
        live.say(
          same ? msg.t('sayFits') : msg.t('saySquare', { u: fmt(u), v: fmt(v), cx: fmt(mx), cy: fmt(my) }),
        );
    });
    matrixPanel.hidden = p.map !== 'affine';
    legend.textContent = msg.t(p.map === 'affine' ? 'legendAffine' : 'legendSquare');
    whyPanel.hidden = p.map !== 'affine';
    squarePanel.classList.toggle('emphasis', p.map === 'square');
    scene.render();
    placeHandle();
  }

  function dispatch(a: Action, syncEditor = true): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    controls.set({ px: state.p.px, py: state.p.py, map: state.p.map, linear: state.p.linear });
    if (syncEditor) editor.set(MATRIX_KEYS.map((k) => state.p[k]));
    refresh();
  }

  const onResize = (): void => placeHandle();
  const ro =
    typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => requestAnimationFrame(onResize));
  ro?.observe(box);
  scene.attach();
  refresh();

  return {
    destroy: () => {
      ro?.disconnect();
      scene.destroy();
      live.destroy();
    },
  };
}

export const transformHomogeneous = defineWidget({ params, mount });
