// The "tracking and latency" widget: the head from above at time t with the direction the shown image was
// rendered for, the error over time for the three predictors with their peaks, the latency sum and the lag
// ω·latency with numbers, the prediction at t, and the sensors with the gyroscope watch-out.
import { degToRad, type Predictor } from '../../core';
import { inkOf, type Ink } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { Chart } from '../kit/chart';
import { twoColumns } from '../kit/columns';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { controlsWithReset, pictureSurface, panel } from '../kit/vr';
import { msg } from './messages';
import { DURATION, model, params, STEPS, type Action, type State, type Trace, type View } from './model';
import '../kit/view3d.css';
import '../kit/vr.css';
import './style.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

const INK: Record<Predictor, Ink> = { none: 'accent2', omega: 'accent', 'omega-alpha': 'good' };

function headFigure() {
  let shown: View | null = null;
  const surface = pictureSurface(msg.t('headLabel'), 'vr-head', 'head-latency.png', () => draw());
  function draw(): void {
    const v = shown;
    if (v === null) return;
    const w = Math.max(200, Math.min(360, surface.width(300)));
    const hh = Math.round(w * 0.8);
    const f = surface.frame(w, hh, { style: 'both' });
    if (f === null) return;
    const g = f.ctx;
    g.fillStyle = f.palette.bg;
    g.fillRect(0, 0, w, hh);
    const cx = w / 2;
    const cy = hh * 0.78;
    const R = hh * 0.62;
    // Yaw 0 looks up the canvas; positive yaw turns left (counter-clockwise seen from above).
    const dir = (deg: number): [number, number] => {
      const a = degToRad(deg);
      return [cx - Math.sin(a) * R, cy - Math.cos(a) * R];
    };
    const ray = (deg: number, colour: string, width: number): void => {
      const [x, y] = dir(deg);
      g.strokeStyle = colour;
      g.lineWidth = width;
      g.beginPath();
      g.moveTo(cx, cy);
      g.lineTo(x, y);
      g.stroke();
    };
    // The error wedge between the head and the image.
    const a0 = -Math.PI / 2 - degToRad(v.now.head);
    const a1 = -Math.PI / 2 - degToRad(v.now.shown);
    g.fillStyle = inkOf(f.palette, 'accent2');
    g.globalAlpha = 0.2;
    g.beginPath();
    g.moveTo(cx, cy);
    g.arc(cx, cy, R * 0.8, Math.min(a0, a1), Math.max(a0, a1));
    g.closePath();
    g.fill();
    g.globalAlpha = 1;
    ray(v.now.shown, inkOf(f.palette, 'accent2'), 3);
    ray(v.now.head, f.palette.fg, 3);
    g.fillStyle = f.palette.fg;
    g.beginPath();
    g.arc(cx, cy, 16, 0, 2 * Math.PI);
    g.fill();
    g.font = '13px system-ui, sans-serif';
    const [hx, hy] = dir(v.now.head);
    g.fillText(msg.t('head', { a: fmt(v.now.head, 1) }), hx + 4, hy);
    const [sx, sy] = dir(v.now.shown);
    g.fillStyle = inkOf(f.palette, 'accent2');
    g.fillText(msg.t('shown', { a: fmt(v.now.shown, 1) }), sx + 4, sy + 16);
    g.fillStyle = f.palette.fg;
    g.fillText(msg.t('error', { e: fmt(v.now.error, 2) }), 8, hh - 8);
  }
  return {
    el: surface.el,
    render(v: View) {
      shown = v;
      draw();
    },
    fail() {
      shown = null;
    },
    destroy: () => surface.destroy(),
  };
}

function figure(io: IO) {
  const head = headFigure();
  const chart = new Chart({
    label: msg.t('chartLabel'),
    xTitle: msg.t('chartX'),
    yTitle: msg.t('chartY'),
    png: () => 'latency-error.png',
  });
  const stepper = new Stepper(STEPS + 1, (k) => io.dispatch({ type: 'seek', to: k }));
  const legend = h('p', { class: 'vr-legend' });
  const el = h(
    'div',
    { class: 'widget-figure vr-figure' },
    h('figure', {}, head.el, h('figcaption', {}, msg.t('headCaption'))),
    stepper.el,
    h('figure', {}, chart.el, legend),
  );
  function render(v: View, s: State): void {
    head.render(v);
    stepper.setCount(STEPS + 1, s.k);
    const top = Math.max(0.5, ...v.traces.map((t) => t.peak)) * 1.1;
    chart.setRange(0, DURATION, -top, top);
    chart.draw = (c) => {
      c.hline(0, 'muted');
      for (const t of v.traces)
        c.series(t.t, t.error, INK[t.predictor], t.predictor === s.pred ? 3 : 1.5, t.predictor !== s.pred);
      const ch = v.chosen;
      const i = Math.round((ch.peakAt / DURATION) * (ch.t.length - 1));
      c.dot(ch.peakAt, ch.error[i] ?? 0, INK[ch.predictor], 5);
      c.vline(v.now.t, 'fg');
    };
    chart.redraw();
    legend.textContent = v.traces
      .map((t) => `${msg.t(`pred.${t.predictor}`)}: ${fmt(t.peak, 2)}°`)
      .join(' · ');
  }
  return {
    el,
    render,
    fail() {
      head.fail();
      chart.draw = () => {};
      chart.redraw();
    },
    destroy() {
      stepper.destroy();
      head.destroy();
      chart.destroy();
    },
  };
}

function side(io: IO) {
  const { controls, el: controlsEl } = controlsWithReset(params, io, (k) => msg.t(k as Key), 'keyed');
  const fLat = new Formula('', true, msg.t('latencyTitle'));
  const fLag = new Formula('', true, msg.t('latencyTitle'));
  const lagText = h('p', {});
  const fPred = new Formula('', true, msg.t('predictTitle'));
  const nowText = h('p', {});
  const peaks = new DataTable<Trace>(
    [
      { header: () => msg.t('predictor'), cell: (r) => msg.t(`pred.${r.predictor}`) },
      { header: () => msg.t('peak'), cell: (r) => fmt(r.peak, 2), numeric: true },
      { header: () => msg.t('at'), cell: (r) => fmt(r.peakAt, 3), numeric: true },
    ],
    msg.t('peaksTitle'),
  );
  const judder = h('p', { class: 'hint' });
  const accel = h('li', {});
  const el = h(
    'div',
    { class: 'widget-side' },
    controlsEl,
    panel(msg.t('latencyTitle'), fLat.el, fLag.el, lagText),
    panel(msg.t('predictTitle'), fPred.el, nowText),
    panel(msg.t('peaksTitle'), peaks.el, judder),
    panel(
      msg.t('sensorsTitle'),
      h('ul', {}, accel, h('li', {}, msg.t('gyro')), h('li', {}, msg.t('optical'))),
      watchOut(msg.t('gyroWatch')),
    ),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fLat.set(v.texLatency);
      fLag.set(v.texLag);
      lagText.textContent = msg.t('lagText', { w: fmt(v.omegaPeak, 1), lag: fmt(v.lagPeak, 2) });
      fPred.set(v.texPredict);
      nowText.textContent = msg.t('nowText', {
        t: fmt(v.now.t, 3),
        s: fmt(v.now.sample, 4),
        h: fmt(v.now.head, 2),
        b: fmt(v.now.shown, 2),
        e: fmt(v.now.error, 2),
      });
      peaks.render(v.traces, v.traces.indexOf(v.chosen));
      judder.textContent = msg.t('judder', { fps: s.fps, ms: fmt(1000 / s.fps, 1) });
      accel.textContent = msg.t('accel', {
        b: fmt(s.bias, 2),
        x: fmt(v.drift.integrated, 3),
        c: fmt(v.drift.closed, 3),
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

export const vrLatency = defineModelWidget({ model, liveLabel: () => msg.t('chartLabel'), view });
