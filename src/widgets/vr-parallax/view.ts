// The "parallax and the screen" widget: a top view (depth to the right, stretched sideways) with the two lines
// of sight to a draggable object and where they meet the screen; the parallax against the distance with the
// comfort range; the formula with numbers and the vergence against the accommodation.
import { fmt } from '../../services/i18n';
import { Chart } from '../kit/chart';
import { twoColumns } from '../kit/columns';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { Plot2D } from '../kit/plot2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { controlsWithReset, panel } from '../kit/vr';
import { msg } from './messages';
import { model, params, type Action, type State, type View } from './model';
import '../kit/view3d.css';
import '../kit/viewing.css';
import '../kit/vr.css';
import './style.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

/** Sideways stretch of the top view: 63 mm beside metres of depth would be invisible at true scale. */
const STRETCH = 10;
const DEPTH_MAX = 6.2;

/** Lateral world x (mm) → the top view's y (stretched; the left eye, at negative x, drawn on top). */
const lat = (xMm: number): number => (-xMm / 1000) * STRETCH;

function drawTop(top: Plot2D, v: View, s: State): void {
  const eyeL: [number, number] = [0, lat(-s.ipd / 2)];
  const eyeR: [number, number] = [0, lat(s.ipd / 2)];
  const obj: [number, number] = [Math.min(s.dobj, DEPTH_MAX), 0];
  const near = Math.max(0, v.comfort.near);
  const far = Math.min(DEPTH_MAX + 1, v.comfort.far);
  top.polygon(
    [
      [near, -0.95],
      [far, -0.95],
      [far, 0.95],
      [near, 0.95],
    ],
    'good',
    true,
  );
  top.line([s.ds, -0.95], [s.ds, 0.95], 'fg', 3);
  top.text([s.ds, 0.95], msg.t('screen'), 'fg');
  const hitL: [number, number] = [s.ds, lat(v.xLeft)];
  const hitR: [number, number] = [s.ds, lat(v.xRight)];
  for (const [eye, hit, ink] of [
    [eyeL, hitL, 'accent2'],
    [eyeR, hitR, 'accent'],
  ] as const) {
    // Solid to the object, dashed from the object on to the screen when the object is in front of it.
    top.line(eye, obj, ink, 2);
    if (s.dobj < s.ds) top.line(obj, hit, ink, 1.5, true);
    top.dot(hit, ink, 5);
    top.dot(eye, ink, 5);
  }
  top.text(eyeL, msg.t('leftEye'), 'accent2');
  top.text(eyeR, msg.t('rightEye'), 'accent');
  top.dot(obj, 'fg', 6);
  top.text(obj, s.dobj > DEPTH_MAX ? `${msg.t('object')} → ${fmt(s.dobj, 1)} m` : msg.t('object'), 'fg');
}

function figure(io: IO) {
  const top = new Plot2D(msg.t('topLabel'), msg.t('handleHelp'), -0.3, DEPTH_MAX + 0.6, -1.1, 1.1);
  top.onHandleMove = (id, x) =>
    io.dispatch(id === 'object' ? { type: 'object', d: x } : { type: 'screen', d: x });
  const chart = new Chart({
    label: msg.t('chartLabel'),
    xTitle: msg.t('chartX'),
    yTitle: msg.t('chartY'),
    png: () => 'screen-parallax.png',
    handleHelp: msg.t('handleHelp'),
    onHandleMove: (_id, x) => io.dispatch({ type: 'object', d: x }),
  });
  const el = h(
    'div',
    { class: 'widget-figure vr-figure' },
    h('figure', {}, top.el, h('figcaption', {}, msg.t('topCaption'))),
    h('figure', {}, chart.el),
  );
  function render(v: View, s: State): void {
    top.draw = () => drawTop(top, v, s);
    top.setHandles([
      {
        id: 'object',
        x: Math.min(s.dobj, DEPTH_MAX),
        y: 0,
        label: msg.t('objectHandle', { d: fmt(s.dobj, 2) }),
        step: 0.05,
        ink: 'fg',
      },
      {
        id: 'screen',
        x: s.ds,
        y: -0.95,
        label: msg.t('screenHandle', { d: fmt(s.ds, 2) }),
        step: 0.05,
        ink: 'fg',
      },
    ]);
    top.redraw();
    const lo = Math.max(-4 * s.ipd, -250);
    chart.setRange(0, 12, lo, Math.max(10, s.ipd * 1.2));
    chart.draw = (c) => {
      c.vband(v.comfort.near, Math.min(12, v.comfort.far), 'good', 0.18);
      c.hline(0, 'muted');
      c.hline(s.ipd, 'muted');
      c.text(9, s.ipd, 'IPD', 'muted');
      c.vline(s.ds, 'fg');
      c.series(v.curveD, v.curveP, 'accent', 2.5);
      c.dot(s.dobj, v.p, 'accent2', 6);
    };
    chart.setHandles([
      {
        id: 'object',
        x: s.dobj,
        y: Math.max(lo, v.p),
        label: msg.t('objectHandle', { d: fmt(s.dobj, 2) }),
        step: 0.05,
        ink: 'accent2',
      },
    ]);
    chart.redraw();
  }
  function fail(): void {
    top.draw = () => {};
    top.redraw();
    chart.draw = () => {};
    chart.redraw();
  }
  return {
    el,
    render,
    fail,
    destroy() {
      top.destroy();
      chart.destroy();
    },
  };
}

function side(io: IO) {
  const { controls, el: controlsEl } = controlsWithReset(params, io, (k) => msg.t(k as Key));
  const fP = new Formula('', true, msg.t('parallaxTitle'));
  const signText = h('p', { class: 'vr-sign' });
  const comfortText = h('p', {});
  const fV = new Formula('', true, msg.t('vaTitle'));
  const vaText = h('p', {});
  const el = h(
    'div',
    { class: 'widget-side' },
    controlsEl,
    panel(msg.t('parallaxTitle'), fP.el, signText),
    panel(msg.t('comfortTitle'), comfortText),
    panel(msg.t('vaTitle'), fV.el, vaText),
    watchOut(msg.t('vaNote')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fP.set(v.texParallax);
      signText.textContent = msg.t('signText', { sign: msg.t(v.sign), p: fmt(v.p, 1) });
      comfortText.textContent = msg.t('comfortText', {
        limit: fmt(s.limit, 1),
        near: fmt(v.comfort.near, 2),
        far: Number.isFinite(v.comfort.far) ? fmt(v.comfort.far, 2) : msg.t('far'),
        state: msg.t(v.comfortable ? 'inside' : 'outside'),
      });
      fV.set(v.texVergence);
      vaText.textContent = msg.t('vaText', {
        vo: fmt(v.dioptreObject, 2),
        d: fmt(s.dobj, 2),
        vs: fmt(v.dioptreScreen, 2),
        ds: fmt(s.ds, 2),
        c: fmt(v.conflict, 2),
      });
    },
    fail(s: State) {
      controls.set(s);
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const vrParallax = defineModelWidget({ model, liveLabel: () => msg.t('chartLabel'), view });
