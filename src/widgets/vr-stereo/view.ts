// The "two cameras" widget: the eyes and their frusta from above (drag the right eye for the IPD, the screen
// plane for the convergence), both eyes' images side by side with the shared window in each, the vertical
// parallax at the window's corners, the objects' horizontal parallax and both eyes' matrices.
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { renderEyePair, VR_OBJECTS } from '../../render/stereo';
import { SOFTWARE_FRAME, type Palette } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { resizingColumn, twoColumns } from '../kit/columns';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { Plot2D } from '../kit/plot2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { controlsWithReset, pictureSurface, panel } from '../kit/vr';
import { msg } from './messages';
import {
  ASPECT,
  model,
  params,
  stereoParams,
  TOP_DEPTH,
  type Action,
  type CornerRow,
  type ObjectRow,
  type State,
  type View,
} from './model';
import '../kit/view3d.css';
import '../kit/viewing.css';
import '../kit/vr.css';
import './style.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

const OBJECT_KEY: Record<ObjectRow['id'], Key> = {
  near: 'near',
  screen: 'screenObj',
  far: 'far',
  farthest: 'farthest',
};

function drawTop(top: Plot2D, v: View, s: State): void {
  const eyes = [
    { e: v.left, ink: 'accent2' as const, name: msg.t('leftEye') },
    { e: v.right, ink: 'accent' as const, name: msg.t('rightEye') },
  ];
  for (const { e, ink } of eyes) {
    top.line(e.at, e.edges[0], ink, 2);
    top.line(e.at, e.edges[1], ink, 2);
    // The line of sight: to the convergence point (toe-in) or straight ahead (parallel).
    top.line(e.at, s.mode === 'toe-in' ? [0, s.conv] : [e.at[0], TOP_DEPTH], ink, 1, true);
  }
  top.line([-v.halfWidth, s.conv], [v.halfWidth, s.conv], 'fg', 3);
  top.text([-v.halfWidth - 1.1, s.conv], msg.t('screen'), 'fg');
  for (const o of VR_OBJECTS) {
    top.dot([o.centre[0], -o.centre[2]], 'good', 5);
    top.text([o.centre[0], -o.centre[2]], msg.t(OBJECT_KEY[o.id]), 'fg');
  }
  for (const { e, ink } of eyes) top.dot(e.at, ink, 3);
}

/** The eye pair: both images of the scene, each with its own window (solid) and the other eye's (dashed). */
function eyePair() {
  let shown: { v: View; s: State } | null = null;
  let fbL: Framebuffer | null = null;
  let fbR: Framebuffer | null = null;
  const surface = pictureSurface(msg.t('imagesLabel'), 'vr-pair', 'stereo-pair.png', () => draw());
  function quad(
    g: CanvasRenderingContext2D,
    pts: Array<[number, number] | null>,
    x0: number,
    w: number,
    hh: number,
    colour: string,
    dashed: boolean,
  ): void {
    g.strokeStyle = colour;
    g.lineWidth = 2;
    g.setLineDash(dashed ? [6, 4] : []);
    g.beginPath();
    let first = true;
    for (const p of pts) {
      if (p === null) continue;
      const x = x0 + ((p[0] + 1) / 2) * w;
      const y = ((1 - p[1]) / 2) * hh;
      if (first) g.moveTo(x, y);
      else g.lineTo(x, y);
      first = false;
    }
    g.closePath();
    g.stroke();
    g.setLineDash([]);
  }
  function draw(): void {
    if (shown === null) return;
    const cssW = Math.max(240, surface.width(480));
    const half = cssW / 2;
    const cssH = Math.round(half / ASPECT);
    const f = surface.frame(cssW, cssH, { ...SOFTWARE_FRAME, style: 'none' });
    if (f === null) return;
    const W = Math.floor(surface.canvas.width / 2);
    const H = surface.canvas.height;
    if (fbL === null || fbL.width !== W || fbL.height !== H) {
      fbL = new Framebuffer(W, H);
      fbR = new Framebuffer(W, H);
    }
    if (fbR === null) return;
    renderEyePair(fbL, fbR, stereoParams(shown.s));
    present(f.ctx, fbL, 0, 0);
    present(f.ctx, fbR, W, 0);
    const pal: Palette = f.palette;
    const { left, right } = shown.v;
    // Inks that read on the light sky in every theme: the picture's own colours, not the page's.
    quad(f.ctx, left.window, 0, half, cssH, '#b3261e', false);
    quad(f.ctx, right.window, 0, half, cssH, '#0b57d0', true);
    quad(f.ctx, right.window, half, half, cssH, '#0b57d0', false);
    quad(f.ctx, left.window, half, half, cssH, '#b3261e', true);
    f.ctx.fillStyle = pal.bg;
    f.ctx.fillRect(half - 1, 0, 2, cssH);
  }
  return {
    el: surface.el,
    render(v: View, s: State) {
      shown = { v, s };
      draw();
    },
    fail() {
      shown = null;
    },
    destroy: () => surface.destroy(),
  };
}

function figure(io: IO) {
  const top = new Plot2D(msg.t('topLabel', { d: TOP_DEPTH }), msg.t('handleHelp'), -4, 4, -0.5, 7.6);
  top.onHandleMove = (id, x, y) => io.dispatch(id === 'eye' ? { type: 'eye', x } : { type: 'screen', d: y });
  const pair = eyePair();
  const el = h(
    'div',
    { class: 'widget-figure vr-figure' },
    h('figure', {}, top.el, h('figcaption', {}, msg.t('topCaption'))),
    h('figure', {}, pair.el, h('figcaption', {}, msg.t('imagesCaption'))),
  );
  const topPart = {
    render(v: View, s: State): void {
      top.draw = () => drawTop(top, v, s);
      top.setHandles([
        {
          id: 'eye',
          x: s.ipd / 2000,
          y: 0,
          label: msg.t('eyeHandle', { x: fmt(s.ipd / 2000, 4) }),
          step: 0.005,
          ink: 'accent',
        },
        {
          id: 'screen',
          x: 0,
          y: s.conv,
          label: msg.t('screenHandle', { d: fmt(s.conv, 2) }),
          step: 0.05,
          ink: 'fg',
        },
      ]);
      top.redraw();
    },
    fail(): void {
      top.draw = () => {};
      top.redraw();
    },
    destroy: () => top.destroy(),
  };
  return resizingColumn(
    el,
    [topPart, pair],
    () => io.state(),
    (s) => model.derive(s),
  );
}

function side(io: IO) {
  const px = (x: number): string => fmt(x, 1);
  const corners = new DataTable<CornerRow>(
    [
      { header: () => msg.t('corner'), cell: (r) => msg.t(r.corner) },
      { header: () => msg.t('yLeft'), cell: (r) => px(r.yLeft), numeric: true },
      { header: () => msg.t('yRight'), cell: (r) => px(r.yRight), numeric: true },
      { header: () => msg.t('vertical'), cell: (r) => px(r.vertical), numeric: true },
    ],
    msg.t('cornersTitle'),
  );
  const objects = new DataTable<ObjectRow>(
    [
      { header: () => msg.t('object'), cell: (r) => `${msg.t(OBJECT_KEY[r.id])}, ${fmt(r.distance, 2)} m` },
      { header: () => msg.t('measured'), cell: (r) => px(r.horizontal), numeric: true },
      { header: () => msg.t('formulaMm'), cell: (r) => fmt(r.formulaMm, 1), numeric: true },
      { header: () => msg.t('formulaPx'), cell: (r) => px(r.formulaPx), numeric: true },
    ],
    msg.t('objectsTitle'),
  );
  const maxText = h('p', { class: 'vr-max' });
  const modeText = h('p', {});
  const pL = new Formula('', true, `${msg.t('matricesTitle')}: P_L`);
  const pR = new Formula('', true, `${msg.t('matricesTitle')}: P_R`);
  const vL = new Formula('', true, `${msg.t('matricesTitle')}: V_L`);
  const vR = new Formula('', true, `${msg.t('matricesTitle')}: V_R`);
  const { controls, el: controlsEl } = controlsWithReset(
    params,
    io,
    (k) => msg.t(k as Key),
    (_k, c) => msg.t(c as Key),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    controlsEl,
    panel(msg.t('cornersTitle'), corners.el, maxText, modeText),
    panel(msg.t('objectsTitle'), objects.el, h('p', { class: 'hint' }, ...rich(msg.t('parallaxNote')))),
    panel(msg.t('matricesTitle'), pL.el, pR.el, vL.el, vR.el, h('p', { class: 'note' }, msg.t('convention'))),
    h('p', { class: 'note' }, msg.t('note')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      corners.render(v.corners);
      objects.render(v.objects);
      maxText.textContent = msg.t('maxVertical', { v: fmt(v.maxVertical, 1) });
      modeText.textContent =
        s.mode === 'toe-in' ? msg.t('toeIn', { a: fmt(v.toeInDeg, 2) }) : msg.t('noVertical');
      pL.set(v.left.texProjection);
      pR.set(v.right.texProjection);
      vL.set(v.left.texView);
      vR.set(v.right.texView);
    },
    fail(s: State) {
      controls.set(s);
      corners.render([]);
      objects.render([]);
      maxText.textContent = '';
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const vrStereo = defineModelWidget({ model, liveLabel: () => msg.t('imagesLabel'), view });
