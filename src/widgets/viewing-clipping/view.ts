// The "clipping" widget: Cohen-Sutherland and Sutherland-Hodgman in 2D step by step, then Sutherland-Hodgman against the near plane in clip space.
import { fmt, fmtVec } from '../../services/i18n';
import {
  outcodeBits,
  type ClipEdge,
  type CohenSutherlandStep,
  type HodgmanCase,
  type NearCase,
} from '../../core';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/viewing.css';
import { msg } from './messages';
import {
  csAction,
  handlesOf,
  model,
  params,
  pt,
  WINDOW,
  type Action,
  type Mode,
  type Picture,
  type State,
  type View,
} from './model';
import { Plot2D } from '../kit/plot2d';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];
type Pl = Plot2D;

const WINDOW_POLY: [number, number][] = [
  [WINDOW.xmin, WINDOW.ymin],
  [WINDOW.xmax, WINDOW.ymin],
  [WINDOW.xmax, WINDOW.ymax],
  [WINDOW.xmin, WINDOW.ymax],
];

/** The near-plane side view: the plane z = −n, the frustum's edges, the eye, the triangle and what was emitted. */
function drawNear(pl: Pl, s: State, pic: Extract<Picture, { mode: 'near' }>): void {
  pl.line([-s.nearN, -4], [-s.nearN, 4], 'accent', 2.5);
  pl.text([-s.nearN, 3.4], 'z = −n', 'accent');
  pl.line([0, 0], [-10, Math.tan(Math.PI / 6) * 10], 'muted', 1, true);
  pl.line([0, 0], [-10, -Math.tan(Math.PI / 6) * 10], 'muted', 1, true);
  pl.dot([0, 0], 'fg', 5);
  pl.text([0, 0], 'e', 'fg');
  pl.polygon(s.tri, 'muted', false, true);
  if (pic.emitted.length >= 3) pl.polygon(pic.emitted, 'good', true);
  for (const e of pic.emitted) pl.dot(e, 'good', 4);
  if (pic.current !== null) pl.line(pic.current[0], pic.current[1], 'accent2', 3);
}

function drawPicture(pl: Pl, s: State, pic: Picture): void {
  if (pic.mode !== 'near') pl.polygon(WINDOW_POLY, 'fg', false);
  if (pic.mode === 'line') {
    pl.line([s.ax, s.ay], [s.bx, s.by], 'muted', 1.5, true);
    const st = pic.step;
    if (st === undefined) return;
    if (pic.seg !== null) pl.line(pic.seg[0], pic.seg[1], pic.accepted ? 'good' : 'accent', 3);
    pl.text(st.p0, outcodeBits(st.code0), 'fg');
    pl.text(st.p1, outcodeBits(st.code1), 'fg');
    if (pic.dot !== null) pl.dot(pic.dot, 'accent', 5);
  } else if (pic.mode === 'polygon') {
    const st = pic.step;
    if (st === undefined || pic.edgeLine === null) return;
    pl.polygon(st.input, 'muted', false, true);
    pl.polygon(st.output, 'good', true);
    pl.line(pic.edgeLine[0], pic.edgeLine[1], 'accent', 2.5);
    for (const c of st.cases) for (const e of c.emitted) pl.dot(e, 'good', 4);
  } else drawNear(pl, s, pic);
}

/** The plot with its handles, the stepper and the result: the figure column. */
function figure(io: IO) {
  const plot = new Plot2D(msg.t('plotLabel'), msg.t('handleHelp'), -8, 8, -5, 5);
  plot.onHandleMove = (id, x, y) => io.dispatch({ type: 'move', id, x, y });
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }), 0);
  const result = h('p', { class: 'status', 'data-result': '' });
  const el = h(
    'div',
    { class: 'widget-figure' },
    plot.el,
    stepper.el,
    result,
    h('p', { class: 'hint' }, msg.t('handleHelp')),
  );
  function frame(s: State): void {
    plot.canvas.setAttribute('aria-label', msg.t(s.mode === 'near' ? 'sideLabel' : 'plotLabel'));
    if (s.mode === 'near') plot.setRange(-10, 4, -4, 4);
    else plot.setRange(-8, 8, -5, 5);
    plot.setHandles(handlesOf(s).map((hd) => ({ ...hd, ink: 'accent2' as const })));
  }
  function render(v: View, s: State): void {
    stepper.setCount(v.count, v.k);
    frame(s);
    plot.draw = (pl) => drawPicture(pl, s, v.picture);
    plot.redraw();
    result.textContent = v.result;
  }
  function fail(s: State): void {
    frame(s);
    plot.draw = () => {};
    plot.redraw();
  }
  return { el, render, fail, destroy: () => (stepper.destroy(), plot.destroy()) };
}

/** The fields, the note and the three clippers' tables (one shown): the side column. */
function side(io: IO) {
  const note = h('p', { class: 'note' });
  const csTable = new DataTable<CohenSutherlandStep>(
    [
      { header: () => msg.t('step'), cell: (_r, i) => String(i + 1), numeric: true },
      { header: () => msg.t('p0'), cell: (r) => pt(r.p0) },
      { header: () => msg.t('p1'), cell: (r) => pt(r.p1) },
      { header: () => msg.t('code0'), cell: (r) => outcodeBits(r.code0) },
      { header: () => msg.t('code1'), cell: (r) => outcodeBits(r.code1) },
      { header: () => msg.t('action'), cell: (r) => csAction(r) },
    ],
    msg.t('line'),
  );
  const shTable = new DataTable<HodgmanCase & { edge: ClipEdge }>(
    [
      { header: () => msg.t('edge'), cell: (r) => msg.t(`e_${r.edge}` as Key) },
      { header: () => msg.t('s'), cell: (r) => pt(r.s) },
      { header: () => msg.t('p'), cell: (r) => pt(r.p) },
      { header: () => msg.t('kind'), cell: (r) => msg.t(`k_${r.kind}` as Key) },
      { header: () => msg.t('out'), cell: (r) => r.emitted.map(pt).join(' ') || '—' },
    ],
    msg.t('polygon'),
  );
  const nearTable = new DataTable<NearCase>(
    [
      { header: () => msg.t('step'), cell: (_r, i) => String(i + 1), numeric: true },
      // The edge S → P on two lines, each end's distance to the plane beside it.
      {
        header: () => `${msg.t('s')} → ${msg.t('p')} (x, y, z, w)`,
        vector: true,
        cell: (r) => `${fmtVec(r.s)}\n${fmtVec(r.p)}`,
      },
      { header: () => msg.t('dist'), vector: true, cell: (r) => `${fmt(r.ds, 2)}\n${fmt(r.dp, 2)}` },
      { header: () => msg.t('kind'), cell: (r) => msg.t(`k_${r.kind}` as Key) },
      {
        header: () => msg.t('out'),
        vector: true,
        cell: (r) => r.emitted.map((q) => fmtVec(q)).join('\n') || '—',
      },
    ],
    msg.t('near'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) =>
      io.dispatch({ type: 'set', key, value: key === 'mode' ? (value as Mode) : Number(value) }),
    (_k, c) => msg.t(c as Key),
  );
  const el = h('div', { class: 'widget-side' }, controls.el, note, csTable.el, shTable.el, nearTable.el);
  function render(v: View, s: State): void {
    controls.set(s);
    csTable.el.hidden = s.mode !== 'line';
    shTable.el.hidden = s.mode !== 'polygon';
    nearTable.el.hidden = s.mode !== 'near';
    const t = v.trace;
    if (t.mode === 'line') csTable.render(t.steps, v.k);
    else if (t.mode === 'polygon') shTable.render(v.shRows);
    else nearTable.render(t.steps, v.k);
    note.textContent = v.note;
  }
  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body side-wide');
}

export const viewingClipping = defineModelWidget({ model, liveLabel: () => msg.t('plotLabel'), view });
