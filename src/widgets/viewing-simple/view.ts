// The "simple projections" widget: a side view of the eye, the planes z = 0 and z = 1, a cube and a dragged point
// with its projection rays; both images; the summary's two matrices with the point's numbers.
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { Plot2D } from '../kit/plot2d';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/viewing.css';
import { msg } from './messages';
import { model, params, type Action, type Params, type Show, type View } from './model';

type IO = ViewIO<Params, Action>;
type Key = Parameters<typeof msg.t>[0];
type P3 = readonly number[];

const FACE = [0, 1, 2, 3];

/** The side view (world x = z, world y = y): planes, eye, the cube's silhouette, the point and its rays. */
function drawSide(pl: Plot2D, v: View, s: Params): void {
  const [x0, x1] = [-2.5, 8.5];
  pl.line([0, -3.2], [0, 3.2], 'accent', 2.5);
  pl.text([0, 2.7], 'z = 0', 'accent');
  pl.line([1, -3.2], [1, 3.2], 'good', 2.5);
  pl.text([1, 2.2], 'z = 1', 'good');
  pl.line([x0, 0], [x1, 0], 'muted', 1);
  const h = s.size / 2;
  pl.polygon(
    [
      [s.depth, -h],
      [s.depth + s.size, -h],
      [s.depth + s.size, h],
      [s.depth, h],
    ],
    'muted',
    true,
  );
  const [, py, pz] = v.point;
  if (v.show !== 'z1') {
    pl.line([pz, py], [0, py], 'accent', 1.5, true);
    pl.dot([0, py], 'accent', 5);
  }
  if (v.show !== 'z0') {
    // The ray through the eye: from the origin to p, or on to the plane z = 1 when p lies nearer than it.
    const far = pz >= 1 || pz <= 0 ? [pz, py] : [1, py / pz];
    if (v.pointCase !== 'eye') pl.line([0, 0], far, 'good', 1.5, true);
    if (v.pointCase === 'behind' && v.onZ1 !== null) pl.line([0, 0], [1, v.onZ1[1] ?? 0], 'good', 1.5, true);
    if (v.onZ1 !== null) pl.dot([1, v.onZ1[1] ?? 0], 'good', 5);
    // The rays to the cube's top front and top back edges: the back one meets z = 1 lower (smaller).
    for (const k of [3, 7]) {
      const c = v.cube[k] ?? [0, 0, 1];
      pl.line([0, 0], [c[2] ?? 1, c[1] ?? 0], 'muted', 1, true);
    }
  }
  pl.dot([0, 0], 'fg', 5);
  pl.text([0, -0.2], 'e', 'fg');
  pl.text([pz, py], 'p', 'fg');
}

/** One image: the cube's front and back faces, their joining edges and the point's image (when it has one). */
function drawImage(pl: Plot2D, faces: readonly P3[], point: P3 | null, ink: 'accent' | 'good'): void {
  const front = FACE.map((i) => faces[i] ?? [0, 0]);
  const back = FACE.map((i) => faces[i + 4] ?? [0, 0]);
  pl.polygon(back, 'muted', false, true);
  pl.polygon(front, ink, true);
  for (const i of FACE) pl.line(front[i] ?? [0, 0], back[i] ?? [0, 0], 'muted', 1);
  if (point !== null) {
    pl.dot(point, 'accent2', 5);
    pl.text(point, "p'", 'fg');
  }
}

/**
 * One symmetric window for both images (never less than ±0.5), so that their sizes compare: the image on z = 1
 * is the one on z = 0 shrunk by 1/z.
 */
function fit(pls: readonly Plot2D[], pts: readonly P3[]): void {
  let m = 0.5;
  for (const p of pts) m = Math.max(m, Math.abs(p[0] ?? 0), Math.abs(p[1] ?? 0));
  const r = Math.min(6, m * 1.25);
  for (const pl of pls) pl.setRange(-r, r, -r, r);
}

/** The side view with the point's handle and the two images: the figure column. */
function figure(io: IO) {
  const side = new Plot2D(
    msg.t('sideLabel'),
    msg.t('handleHelp'),
    -2.5,
    8.5,
    -3.2,
    3.2,
    'projection-side.png',
  );
  side.onHandleMove = (_id, z, y) => io.dispatch({ type: 'move', z, y });
  const img0 = new Plot2D(msg.t('imgZ0Label'), '', -1, 1, -1, 1, 'image-z0.png');
  const img1 = new Plot2D(msg.t('imgZ1Label'), '', -1, 1, -1, 1, 'image-z1.png');
  const ratio0 = h('p', { class: 'status', 'data-ratio': 'z0' });
  const ratio1 = h('p', { class: 'status', 'data-ratio': 'z1' });
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('figure', { class: 'view3d-figure' }, side.el, h('figcaption', {}, msg.t('side'))),
    h(
      'div',
      { class: 'viewing-pair' },
      h('figure', {}, img0.el, h('figcaption', {}, msg.t('imgZ0')), ratio0),
      h('figure', {}, img1.el, h('figcaption', {}, msg.t('imgZ1')), ratio1),
    ),
    h('p', { class: 'hint' }, msg.t('handleHelp')),
  );
  function handle(s: Params): void {
    const label = msg.t('handle', { z: fmt(s.pz), y: fmt(s.py) });
    side.setHandles([{ id: 'p', x: s.pz, y: s.py, label, ink: 'accent2', step: 0.05 }]);
  }
  function render(v: View, s: Params): void {
    handle(s);
    side.draw = (pl) => drawSide(pl, v, s);
    side.redraw();
    fit([img0, img1], v.onZ1 === null ? [...v.cubeZ0, v.onZ0] : [...v.cubeZ0, v.onZ0, v.onZ1]);
    img0.draw = (pl) => drawImage(pl, v.cubeZ0, v.onZ0, 'accent');
    img0.redraw();
    img1.draw = (pl) => drawImage(pl, v.cubeZ1, v.onZ1, 'good');
    img1.redraw();
    img0.el.classList.toggle('selected', v.show === 'z0');
    img1.el.classList.toggle('selected', v.show === 'z1');
    ratio0.textContent = msg.t('ratio', { r: fmt(v.ratioZ0, 2) });
    ratio1.textContent = msg.t('ratio', { r: fmt(v.ratioZ1, 2) });
  }
  function fail(s: Params): void {
    handle(s);
    for (const pl of [side, img0, img1]) {
      pl.draw = () => {};
      pl.redraw();
    }
  }
  const destroy = (): void => {
    side.destroy();
    img0.destroy();
    img1.destroy();
  };
  return { el, render, fail, destroy };
}

/** The fields, both matrices with the point's numbers, where the point lies and the notes: the side column. */
function side(io: IO) {
  const f0 = new Formula('', true, msg.t('formulaZ0'));
  const f1 = new Formula('', true, msg.t('formulaZ1'));
  const status = h('p', { class: 'status', 'data-case': '' });
  const size = h('p', { class: 'note' });
  const panel = (title: Key, f: Formula): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(title) }, h('h3', {}, msg.t(title)), f.el);
  const p0 = panel('formulaZ0', f0);
  const p1 = panel('formulaZ1', f1);
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) =>
      io.dispatch({ type: 'set', key, value: key === 'show' ? (value as Show) : Number(value) }),
    (_k, c) => msg.t(c as Key),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    p0,
    p1,
    status,
    size,
    h('p', { class: 'note' }, msg.t('noFrustum')),
    watchOut(msg.t('direction')),
  );
  function render(v: View, s: Params): void {
    controls.set(s);
    f0.set(v.texZ0);
    f1.set(v.texZ1);
    p0.classList.toggle('selected', v.show === 'z0');
    p1.classList.toggle('selected', v.show === 'z1');
    status.textContent = v.status;
    status.dataset.case = v.pointCase;
    size.textContent = msg.t('size3', { front: fmt(s.depth), back: fmt(s.depth + s.size) });
  }
  return { el, render, fail: (s: Params) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body viewing-two');
}

export const viewingSimple = defineModelWidget({ model, liveLabel: () => msg.t('sideLabel'), view });
