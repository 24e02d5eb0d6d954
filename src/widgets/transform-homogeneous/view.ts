// The "Homogeneous coordinates" widget: (x, y) → (x, y, 1), a 3×3 matrix acting on it, x ↦ A·x + t read off the
// matrix, why translation needs the third coordinate, and (x², y²) failing to be a matrix (its diagonals bend).
import '../kit/transform.css';
import './style.css';
import { withAlpha, type View2D } from '../../render/scene2d';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { MatrixEditor } from '../kit/editors';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { axisLabels, modelScene, niceStep, type ScenePalette } from '../kit/scene-canvas';
import { msg } from './messages';
import {
  MATRIX_KEYS,
  model,
  params,
  PRESET_NAMES,
  type Action,
  type Curve,
  type PresetName,
  type State,
  type View,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];
type IO = ViewIO<State, Action>;

function polylines(view: View2D, curves: readonly Curve[], c: ReturnType<typeof withAlpha>, w: number): void {
  for (const k of curves) view.polyline(k.xs, k.ys, k.xs.length, c, k.axis ? w + 1 : w);
}

/** Draws one state: the grid and the diagonals before and after, the F three ways, p, f(p) and the candidate. */
function drawScene(view: View2D, pal: ScenePalette, v: View): void {
  const b = v.box;
  view.fit(b.xmin, b.xmax, b.ymin, b.ymax);
  view.clear(pal.bg);
  view.grid(1, withAlpha(pal.line, 0.45), withAlpha(pal.muted, 0.7), 1);
  const before = withAlpha(pal.muted, 0.7);
  for (const d of v.diagonalsBefore) {
    const n = d.xs.length - 1;
    view.dashed(d.xs[0] ?? 0, d.ys[0] ?? 0, d.xs[n] ?? 0, d.ys[n] ?? 0, before, 1.5, 6);
  }
  view.fillPolygon(v.fBefore.xs, v.fBefore.ys, v.fBefore.xs.length, withAlpha(pal.muted, 0.18));
  view.outline(v.fBefore.xs, v.fBefore.ys, v.fBefore.xs.length, before, 1.5);
  polylines(view, v.grid, withAlpha(pal.accent, 0.45), 1.5);
  polylines(view, v.diagonals, withAlpha(pal.fg, 0.8), 2);
  if (v.fLinear !== null) {
    // A alone: the same shape hung on the origin, dashed.
    const { xs, ys } = v.fLinear;
    const c = withAlpha(pal.accent2, 0.9);
    for (let i = 0; i < xs.length; i += 2)
      view.line(xs[i] ?? 0, ys[i] ?? 0, xs[i + 1] ?? 0, ys[i + 1] ?? 0, c, 2);
  }
  view.fillPolygon(v.fAfter.xs, v.fAfter.ys, v.fAfter.xs.length, withAlpha(pal.accent, 0.85));
  view.outline(v.fAfter.xs, v.fAfter.ys, v.fAfter.xs.length, pal.fg, 1.5);
  // The origin and where it goes: the translation t.
  view.arrow(0, 0, v.origin[0], v.origin[1], pal.accent2, 3, 12);
  view.dot(0, 0, 5, pal.accent2);
  if (!v.affine) {
    // A ring where the only candidate matrix would put p.
    view.dot(v.candidate[0], v.candidate[1], 13, pal.bad);
    view.dot(v.candidate[0], v.candidate[1], 9, pal.bg);
  }
  const { px, py } = v.p;
  view.dashed(px, py, v.image[0], v.image[1], pal.fg, 2, 5);
  view.dot(px, py, 6, pal.fg);
  view.dot(v.image[0], v.image[1], 7, pal.good);
}

/** The plane with the handle of p (dragged, moved by keys, or placed by a press on the canvas). */
function figure(io: IO) {
  const { scene, show } = modelScene<View>(msg.t('canvasLabel'), drawScene, {
    labels: (c, v, pal, dpr) => axisLabels(c, v, pal, dpr, niceStep(v.scale, dpr)),
    png: () => 'homogeneous.png',
    handleHelp: msg.t('dragHint'),
    onHandleMove: (_id, x, y) => io.dispatch({ type: 'point', x, y }),
    onCanvasDrag: (phase, x, y) => {
      if (phase !== 'up') io.dispatch({ type: 'point', x, y });
    },
  });
  const legend = h('p', { class: 'hint legend' });
  const fHom = new Formula('', true, msg.t('homTitle'));
  const fRead = new Formula('', true, msg.t('readOff'));
  const el = h(
    'div',
    { class: 'widget-figure' },
    scene.el,
    legend,
    h('p', { class: 'hint' }, msg.t('dragHint')),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('homTitle') },
      h('h3', {}, msg.t('homTitle')),
      fHom.el,
      fRead.el,
    ),
  );
  return {
    el,
    render(v: View): void {
      show(v);
      legend.textContent = v.legend;
      fHom.set(v.texHom);
      fRead.set(v.texRead);
      scene.setHandles([{ id: 'p', x: v.p.px, y: v.p.py, label: v.handleLabel, step: 0.1 }]);
      scene.render();
    },
    destroy: () => scene.destroy(),
  };
}

/** The point, the map, the lecture's examples and the matrix with the shear's watch-out. */
function inputs(io: IO) {
  const p0 = io.state().p;
  const sub = { px: params.px, py: params.py, map: params.map, linear: params.linear } as const;
  const controls = new ParamControls(
    sub,
    (k) => msg.t(k as MsgKey),
    { px: p0.px, py: p0.py, map: p0.map, linear: p0.linear },
    (key, value) => {
      const p = io.state().p;
      if (key === 'px') io.dispatch({ type: 'point', x: Number(value), y: p.py });
      else if (key === 'py') io.dispatch({ type: 'point', x: p.px, y: Number(value) });
      else if (key === 'map') io.dispatch({ type: 'map', map: value === 'square' ? 'square' : 'affine' });
      else if (key === 'linear') io.dispatch({ type: 'linear', on: value === true });
    },
    (_k, c) => msg.t(`map_${c}` as MsgKey),
  );
  const presetSel = h(
    'select',
    { 'aria-label': msg.t('preset') },
    ...PRESET_NAMES.map((n) => h('option', { value: n }, msg.t(`p_${n}`))),
  );
  const presetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('loadPreset'));
  presetBtn.addEventListener('click', () =>
    io.dispatch({ type: 'preset', name: presetSel.value as PresetName }),
  );
  const editor = new MatrixEditor(
    msg.t('matrix'),
    2,
    3,
    MATRIX_KEYS.map((k) => p0[k]),
    (values) => io.dispatch({ type: 'matrix', values }),
    (i, j) => `M ${msg.t('cell', { r: i + 1, c: j + 1 })}`,
    MATRIX_KEYS.map((k) => params[k]),
  );
  const shear = watchOut(msg.t('shearWatch'));
  const matrixPanel = h(
    'div',
    { class: 'panel' },
    editor.el,
    h('p', { class: 'hint' }, msg.t('lastRow')),
    h('div', { class: 'button-row' }, presetSel, presetBtn),
    shear,
  );
  return {
    nodes: [controls.el, matrixPanel],
    set(s: State, v: View | null): void {
      const p = s.p;
      controls.set({ px: p.px, py: p.py, map: p.map, linear: p.linear });
      editor.set(MATRIX_KEYS.map((k) => p[k]));
      matrixPanel.hidden = p.map !== 'affine';
      if (v?.preset != null) presetSel.value = v.preset;
      shear.classList.toggle('emphasis', v?.preset === 'shearX');
    },
  };
}

/** The side column: the inputs, why the third coordinate, why (x², y²) is no matrix. */
function side(io: IO) {
  const fields = inputs(io);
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
  const el = h(
    'div',
    { class: 'widget-side' },
    ...fields.nodes,
    whyPanel,
    squarePanel,
    h('p', { class: 'note' }, msg.t('convention')),
  );
  return {
    el,
    render(v: View, s: State): void {
      fields.set(s, v);
      whyPanel.hidden = !v.affine;
      fSquare.set(v.texSquare);
      linText.textContent = v.linearity;
      squarePanel.classList.toggle('emphasis', !v.affine);
    },
    fail: (s: State) => fields.set(s, null),
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body tf-widget');
}

export const transformHomogeneous = defineModelWidget({ model, liveLabel: () => msg.t('homTitle'), view });
