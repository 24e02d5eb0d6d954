// The "projections" widget: the orthographic and the perspective view volume from outside, their matrices and a point through clip, NDC and screen.
import { lookAt } from '../../core';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { DataTable } from '../kit/table';
import { View3D } from '../kit/view3d';
import { redrawOnResize, twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { drawScene } from '../../render/viewscene';
import '../kit/viewing.css';
import { msg } from './messages';
import {
  EYE,
  insideVolume,
  model,
  params,
  pointLabel,
  SCENE_DIST,
  toWorld,
  type Action,
  type Params,
  type Projection,
  type Row,
  type View,
} from './model';

type IO = ViewIO<Params, Action>;

const VIEW = lookAt(EYE, [0, 0, 0], [0, 1, 0]).view;
const EDGES = [
  [0, 1],
  [1, 2],
  [2, 3],
  [3, 0],
  [4, 5],
  [5, 6],
  [6, 7],
  [7, 4],
  [0, 4],
  [1, 5],
  [2, 6],
  [3, 7],
] as const;

/** The world view with the volume and the point's handle, and the two projections' images: the figure column. */
function figure(io: IO) {
  const world = new View3D({
    label: msg.t('worldLabel'),
    handleHelp: msg.t('handleHelp'),
    dist: 20,
    yaw: 1.05,
    pitch: 0.45,
    center: [0, 0, 1],
  });
  const persV = new View3D({ label: msg.t('persLabel'), handleHelp: '', fixed: true });
  const orthoV = new View3D({ label: msg.t('orthoLabel'), handleHelp: '', fixed: true });
  world.onHandleMove = (_id, pos) => io.dispatch({ type: 'point', pos });
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('figure', { class: 'view3d-figure' }, world.el, h('figcaption', {}, msg.t('world'))),
    h(
      'div',
      { class: 'viewing-pair' },
      h('figure', {}, persV.el, h('figcaption', {}, msg.t('persImg'))),
      h('figure', {}, orthoV.el, h('figcaption', {}, msg.t('orthoImg'))),
    ),
    h('p', { class: 'hint' }, msg.t('handleHelp')),
  );

  function handle(s: Params): void {
    world.setHandles([
      { id: 'point', pos: toWorld([s.px, s.py, s.pz]), label: pointLabel(s), ink: 'accent2' },
    ]);
  }

  function render(v: View, s: Params): void {
    handle(s);
    const { P, corners } = v;
    world.draw = (fb, c, o) => {
      drawScene(fb, c, (x, y, z) => insideVolume(P, x, y, z));
      for (const [a, b] of EDGES) o.line(corners[a] ?? EYE, corners[b] ?? EYE, 'accent', false, 2);
      if (s.proj === 'perspective')
        for (let k = 0; k < 4; k++) o.line(EYE, corners[k] ?? EYE, 'accent', true, 1);
      o.dot(EYE, 'fg', 4);
      o.label(EYE, 'e', 'fg');
      o.arrow(EYE, [0, 0, SCENE_DIST - 1.2], 'w', '−z');
      o.label(corners[2] ?? EYE, 'n', 'accent');
      o.label(corners[6] ?? EYE, 'f', 'accent');
      o.line(EYE, v.pointWorld, v.inside ? 'good' : 'accent2', true, 1);
    };
    world.redraw();
    persV.setCamera({ view: VIEW, projection: v.persp });
    persV.draw = (fb, c) => drawScene(fb, c);
    persV.redraw();
    orthoV.setCamera({ view: VIEW, projection: v.orthoM });
    orthoV.draw = (fb, c) => drawScene(fb, c);
    orthoV.redraw();
    persV.el.classList.toggle('selected', s.proj === 'perspective');
    orthoV.el.classList.toggle('selected', s.proj === 'orthographic');
  }

  function fail(s: Params): void {
    handle(s);
    world.draw = (fb, c) => drawScene(fb, c);
    world.redraw();
    for (const v of [persV, orthoV]) {
      v.draw = () => {};
      v.redraw();
    }
  }

  // The views size themselves to their width: redraw on a resize.
  const stop = redrawOnResize(
    () => io.state(),
    (s) => model.derive(s),
    render,
    fail,
  );
  const destroy = (): void => {
    stop();
    world.destroy();
    persV.destroy();
    orthoV.destroy();
  };
  return { el, render, fail, destroy };
}

/** The fields, the matrix, the point's coordinates and the notes: the side column. */
function side(io: IO) {
  const matrix = new Formula('', true, msg.t('matrix'));
  const status = h('p', { class: 'status', 'data-status': '' });
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('space'), cell: (r) => r.space },
      { header: () => msg.t('value'), cell: (r) => r.value, numeric: true },
    ],
    msg.t('coords'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) =>
      io.dispatch({ type: 'set', key, value: key === 'proj' ? (value as Projection) : Number(value) }),
    (_k, c) => msg.t(c as Projection),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('section', { class: 'panel', 'aria-label': msg.t('matrix') }, h('h3', {}, msg.t('matrix')), matrix.el),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('coords') },
      h('h3', {}, msg.t('coords')),
      table.el,
      status,
    ),
    h('p', { class: 'note' }, msg.t('convention'), ' ', msg.t('orthoBox')),
    watchOut(msg.t('watch')),
  );
  function render(v: View, s: Params): void {
    controls.set(s);
    matrix.set(v.tex);
    table.render(v.rows);
    status.textContent = v.statusText;
    status.dataset.status = v.status;
  }
  return { el, render, fail: (s: Params) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body viewing-two');
}

export const viewingProjection = defineModelWidget({ model, liveLabel: () => msg.t('worldLabel'), view });
