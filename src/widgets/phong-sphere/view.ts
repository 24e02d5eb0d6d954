// The "three terms on a sphere" widget: ambient, diffuse, specular and their sum side by side, the light draggable.
import './style.css';
import { present } from '../../render/present';
import { DragHandle } from '../../render/surface';
import { ColourField } from '../kit/colourfield';
import { twoColumns } from '../kit/columns';
import { ParamControls } from '../kit/controls';
import { h, uid } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { SphereFigure } from '../kit/spherefigure';
import { setAttrs, svg } from '../kit/svg';
import { msg } from './messages';
import { EXTENT, model, params, SIZE, TERMS, type Action, type Params, type View } from './model';

/** The light's marker: a bulb with rays (point) or an arrow pointing at the sphere (directional). */
function lightMarker(): {
  g: SVGGElement;
  set: (kind: 'point' | 'directional', x: number, y: number, behind: boolean) => void;
} {
  const bulb = svg('circle', { r: 9, class: 'ps-bulb' });
  const rays = svg('path', { class: 'ps-rays' });
  const shaft = svg('line', { class: 'ps-ray-dir' });
  const head = svg('polygon', { class: 'ps-ray-head' });
  const g = svg('g', {}, rays, bulb, shaft, head);
  return {
    g,
    set(kind, x, y, behind) {
      g.classList.toggle('ps-behind', behind);
      const point = kind === 'point';
      bulb.classList.toggle('ps-hidden', !point);
      rays.classList.toggle('ps-hidden', !point);
      shaft.classList.toggle('ps-hidden', point);
      head.classList.toggle('ps-hidden', point);
      setAttrs(bulb, { cx: x, cy: y });
      let d = '';
      for (let k = 0; k < 8; k++) {
        const t = (k * Math.PI) / 4;
        d += `M${(x + 12 * Math.cos(t)).toFixed(1)} ${(y + 12 * Math.sin(t)).toFixed(1)}L${(x + 17 * Math.cos(t)).toFixed(1)} ${(y + 17 * Math.sin(t)).toFixed(1)}`;
      }
      setAttrs(rays, { d });
      // Directional: an arrow from the handle towards the sphere's centre.
      const cx = SIZE / 2;
      const cy = SIZE / 2;
      const dx = cx - x;
      const dy = cy - y;
      const len = Math.hypot(dx, dy);
      const ux = len > 1 ? dx / len : 0;
      const uy = len > 1 ? dy / len : 1;
      const ex = x + ux * 30;
      const ey = y + uy * 30;
      setAttrs(shaft, { x1: x, y1: y, x2: ex - ux * 8, y2: ey - uy * 8 });
      setAttrs(head, {
        points: `${ex},${ey} ${ex - ux * 10 - uy * 6},${ey - uy * 10 + ux * 6} ${ex - ux * 10 + uy * 6},${ey - uy * 10 - ux * 6}`,
      });
    },
  };
}

/** The four spheres with the light's markers, the draggable light on the sum, and the highlight marks. */
function spheres(io: ViewIO<Params, Action>, helpId: string) {
  const figures = TERMS.map((t) => new SphereFigure(SIZE, msg.t(t), msg.t(t), `ps-${t}`));
  const markers = figures.map((f) => {
    const m = lightMarker();
    f.overlay.append(m.g);
    return m;
  });
  const predicted = svg('path', { class: 'ps-predicted' });
  figures[2]?.overlay.append(predicted);
  const brightRing = svg('circle', { r: 6, class: 'ps-bright' });
  figures[3]?.overlay.append(brightRing);
  const sumFig = figures[3];
  if (sumFig === undefined) throw new Error('no sum figure');
  // The handle input (pointer capture, keys) is the figure surface's DragHandle; the move is an action.
  const handle = new DragHandle(sumFig.stage, {
    label: '',
    describedBy: helpId,
    onDrag: (fx, fy) =>
      io.dispatch({ type: 'moveLight', x: (fx * 2 - 1) * EXTENT, y: (1 - fy * 2) * EXTENT }),
    onKey: (dx, dy, big) =>
      io.dispatch({ type: 'nudge', dx: dx * (big ? 0.25 : 0.05), dy: dy * (big ? 0.25 : 0.05) }),
  });
  const el = h('div', { class: 'sf-row' }, ...figures.map((f) => f.el));

  function render(v: View, p: Params): void {
    figures.forEach((f, i) => {
      const fb = v.frames[i];
      const ctx = f.canvas.getContext('2d');
      if (fb !== undefined && ctx !== null) present(ctx, fb);
      f.setLabel(v.labels[i] ?? '');
    });
    for (const m of markers) m.set(p.kind, v.marker[0], v.marker[1], v.behind);
    handle.place(v.marker[0] / SIZE, v.marker[1] / SIZE);
    handle.setLabel(v.handleLabel);
    brightRing.classList.toggle('ps-hidden', v.bright === null);
    if (v.bright !== null) setAttrs(brightRing, { cx: v.bright[0], cy: v.bright[1] });
    setAttrs(predicted, { d: v.predicted ?? 'M0 0' });
  }

  // Nothing half-drawn stays on screen after bad input.
  function fail(): void {
    for (const f of figures) {
      f.fb.clear(0);
      f.present();
    }
  }
  return { el, render, fail };
}

/** The spheres, the highlight facts, the formula and the light's kind: the figure column. */
function figure(io: ViewIO<Params, Action>) {
  const helpId = uid('help');
  const sph = spheres(io, helpId);
  const bright = h('dd');
  const predicted = h('dd');
  const formula = new Formula('', true, msg.t('setup'));
  const kindNote = h('p', { class: 'note' });
  const facts = h('dl', { class: 'facts' }, h('dt', {}, msg.t('highlight')), bright);
  facts.append(h('dt', {}, msg.t('predicted')), predicted);
  const help = h('p', { class: 'hint', id: helpId }, msg.t('handleHelp'));
  const el = h('div', { class: 'widget-figure' }, sph.el, help, facts, formula.el, kindNote);
  return {
    el,
    render(v: View, p: Params): void {
      sph.render(v, p);
      bright.textContent = v.brightText;
      predicted.textContent = v.predictedText;
      kindNote.textContent = v.kindNote;
      formula.set(v.tex);
    },
    fail: sph.fail,
  };
}

/** The light and material controls, the set-up text and the watch-out: the side column. */
function side(io: ViewIO<Params, Action>) {
  const p0 = io.state();
  const colours = (['ka', 'kd', 'ks'] as const).map((k) => ({
    key: k,
    field: new ColourField(msg.t(k), p0[k], (c) => io.dispatch({ type: 'set', p: { [k]: c } })),
  }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p0,
    (key, value) => io.dispatch({ type: 'set', p: { [key]: key === 'kind' ? value : Number(value) } }),
    (_k, c) => msg.t(c === 'point' ? 'k_point' : 'k_directional'),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('div', { class: 'controls' }, ...colours.map((c) => c.field.el)),
    h('div', { class: 'button-row' }, resetBtn),
    h('p', { class: 'note' }, msg.t('setupText')),
    watchOut(msg.t('watchAmbient')),
    h('p', { class: 'note' }, msg.t('presenter')),
  );
  const set = (p: Params): void => {
    controls.set(p);
    for (const c of colours) c.field.set(p[c.key]);
  };
  return { el, render: (_v: View, p: Params) => set(p), fail: set };
}

function view(host: HTMLElement, io: ViewIO<Params, Action>): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const phongSphere = defineModelWidget({ model, liveLabel: () => msg.t('highlight'), view });
