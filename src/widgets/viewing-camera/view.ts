// The "camera" widget: drag eye, target and up in a world view; see u, v, w, the viewing matrix and the camera's image.
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { View3D, type Handle3 } from '../kit/view3d';
import { redrawOnResize, twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { drawScene } from '../../render/viewscene';
import '../kit/viewing.css';
import { msg } from './messages';
import {
  eyeOf,
  handleLabels,
  model,
  params,
  targetOf,
  upOf,
  type Action,
  type Params,
  type View,
} from './model';

type IO = ViewIO<Params, Action>;

function handles(p: Params): Handle3[] {
  const e = eyeOf(p);
  const up = upOf(p);
  const l = handleLabels(p);
  return [
    { id: 'eye', pos: e, label: l.eye, ink: 'accent2' },
    { id: 'target', pos: targetOf(p), label: l.target, ink: 'accent' },
    { id: 'up', pos: [e[0] + up[0], e[1] + up[1], e[2] + up[2]], label: msg.t('up'), ink: 'good' },
  ];
}

/** The world view with the three handles and the camera's image: the figure column. */
function figure(io: IO) {
  const world = new View3D({
    label: msg.t('worldLabel'),
    handleHelp: msg.t('handleHelp'),
    dist: 13,
    yaw: 1.2,
    pitch: 0.55,
    center: [1.5, 0.5, 2],
    png: () => 'camera-world.png',
  });
  const image = new View3D({
    label: msg.t('imageLabel'),
    handleHelp: '',
    fixed: true,
    png: () => 'camera-image.png',
  });
  world.onHandleMove = (id, pos) =>
    io.dispatch(
      id === 'eye'
        ? { type: 'eye', p: pos }
        : id === 'target'
          ? { type: 'target', p: pos }
          : { type: 'upTip', p: pos },
    );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('reset'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('figure', { class: 'view3d-figure' }, world.el, h('figcaption', {}, msg.t('world'))),
    h('figure', { class: 'view3d-figure' }, image.el, h('figcaption', {}, msg.t('image'))),
    h('div', { class: 'button-row' }, resetBtn),
    h('p', { class: 'hint' }, msg.t('handleHelp')),
  );

  /** The world with the eye, the target and the up vector; with a camera also u, v, w and its pyramid. */
  function drawWorld(s: Params, v: View | null): void {
    world.setHandles(handles(s));
    const e = eyeOf(s);
    const t = targetOf(s);
    const tip = handles(s)[2]?.pos ?? e;
    const l = handleLabels(s);
    world.draw = (fb, c, o) => {
      drawScene(fb, c);
      o.line(e, t, 'muted', true);
      o.arrow(e, tip, 'good', 't');
      if (v !== null) {
        o.arrow(e, v.tips.u, 'u', 'u');
        o.arrow(e, v.tips.v, 'v', 'v');
        o.arrow(e, v.tips.w, 'w', 'w');
        v.pyramid.forEach((q, i) => {
          o.line(e, q, 'fg', false, 1);
          o.line(q, v.pyramid[(i + 1) % 4] ?? q, 'fg', false, 1);
        });
      }
      o.label(e, 'e', 'accent2');
      o.label(t, l.target, 'accent');
    };
    world.redraw();
  }

  function render(v: View, s: Params): void {
    drawWorld(s, v);
    image.setCamera({ view: v.view, projection: v.projection });
    image.draw = (fb, c) => drawScene(fb, c);
    image.redraw();
  }

  function fail(s: Params): void {
    drawWorld(s, null);
    image.setCamera(null);
    image.draw = () => {};
    image.redraw();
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
    image.destroy();
  };
  return { el, render, fail, destroy };
}

/** The basis, the matrix, the notes and the fields: the side column. */
function side(io: IO) {
  const basisEl = h('dl', { class: 'facts' });
  const matrix = new Formula('', true, msg.t('matrix'));
  const vectors = new Formula('', true, msg.t('basis'));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value: Number(value) }),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('basis') },
      h('h3', {}, msg.t('basis')),
      vectors.el,
      basisEl,
    ),
    h('section', { class: 'panel', 'aria-label': msg.t('matrix') }, h('h3', {}, msg.t('matrix')), matrix.el),
    h('p', { class: 'note' }, msg.t('convention')),
    watchOut(msg.t('watch')),
    controls.el,
  );
  function render(v: View, s: Params): void {
    controls.set(s);
    vectors.set(v.texVectors);
    basisEl.replaceChildren(
      h('dt', {}, '‖g‖'),
      h('dd', {}, v.gLength),
      h('dt', {}, 'u'),
      h('dd', { 'data-vec': 'u' }, v.uText),
      h('dt', {}, 'v'),
      h('dd', { 'data-vec': 'v' }, v.vText),
      h('dt', {}, 'w'),
      h('dd', { 'data-vec': 'w' }, v.wText),
    );
    matrix.set(v.texMatrix);
  }
  function fail(s: Params): void {
    controls.set(s);
    vectors.set('\\text{—}');
    matrix.set('\\text{—}');
    basisEl.replaceChildren();
  }
  return { el, render, fail };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body viewing-two');
}

export const viewingCamera = defineModelWidget({ model, liveLabel: () => msg.t('worldLabel'), view });
