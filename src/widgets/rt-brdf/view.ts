// The "BRDF" widget: the plane of incidence with the light's and the viewer's handles and the chosen BRDF's lobe;
// f_s with numbers, the reflected light, the reciprocity check and what f_s means.
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { Plot2D } from '../kit/plot2d';
import { rich } from '../kit/richtext';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { dirOf, KINDS, model, params, type Action, type Params, type View } from './model';

type IO = ViewIO<Params, Action>;
type Key = Parameters<typeof msg.t>[0];

const R = 1.05;
/** The lobe's outline, reused every frame: the origin, then one point per sampled direction. */
const LOBE: number[][] = [];

/** Surface, normal, both directions and the lobe scaled so that its peak reaches R. */
function drawPlot(pl: Plot2D, v: View, s: Params): void {
  pl.line([-1.3, 0], [1.3, 0], 'fg', 2);
  pl.line([0, 0], [0, 1.15], 'muted', 1, true);
  pl.text([0, 1.1], 'n', 'fg');
  const k = v.peak > 0 ? R / v.peak : 0;
  const count = v.lobe.length;
  LOBE.length = count + 1;
  LOBE[0] = [0, 0];
  for (let i = 0; i < count; i++) {
    const d = dirOf(-90 + (180 * i) / (count - 1));
    const r = (v.lobe[i] ?? 0) * k;
    const pt = LOBE[i + 1] ?? [0, 0];
    pt[0] = d[0] * r;
    pt[1] = d[1] * r;
    LOBE[i + 1] = pt;
  }
  pl.polygon(LOBE, 'good', true);
  const l = dirOf(s.light);
  const w = dirOf(s.viewer);
  pl.line([0, 0], [l[0] * R, l[1] * R], 'accent2', 2.5);
  pl.text([l[0] * R, l[1] * R], 'l', 'fg');
  pl.line([0, 0], [w[0] * R, w[1] * R], 'accent', 2.5);
  pl.text([w[0] * R, w[1] * R], 'v', 'fg');
}

/** The plot with the two handles: the figure column. */
function figure(io: IO) {
  const plot = new Plot2D(msg.t('plotLabel'), msg.t('handleHelp'), -1.35, 1.35, -0.15, 1.3, 'brdf.png');
  plot.onHandleMove = (id, x, y) =>
    io.dispatch({ type: 'drag', id: id === 'light' ? 'light' : 'viewer', x, y });
  const scale = h('p', { class: 'status', 'data-peak': '' });
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('figure', { class: 'view3d-figure' }, plot.el, h('figcaption', {}, msg.t('plot'))),
    scale,
    h('p', { class: 'hint' }, msg.t('handleHelp')),
  );
  function handles(s: Params): void {
    const l = dirOf(s.light);
    const w = dirOf(s.viewer);
    plot.setHandles([
      {
        id: 'light',
        x: l[0] * R,
        y: l[1] * R,
        label: msg.t('hLight', { a: s.light }),
        ink: 'accent2',
        step: 0.02,
      },
      {
        id: 'viewer',
        x: w[0] * R,
        y: w[1] * R,
        label: msg.t('hViewer', { a: s.viewer }),
        ink: 'accent',
        step: 0.02,
      },
    ]);
  }
  function render(v: View, s: Params): void {
    handles(s);
    plot.draw = (pl) => drawPlot(pl, v, s);
    plot.redraw();
    scale.textContent = msg.t('scale', { p: fmt(v.peak, 4) });
  }
  function fail(s: Params): void {
    handles(s);
    plot.draw = () => {};
    plot.redraw();
    scale.textContent = '';
  }
  return { el, render, fail, destroy: () => plot.destroy() };
}

/** The fields, the formulas with numbers, the reciprocity check and the notes: the side column. */
function side(io: IO) {
  const f = new Formula('', true, msg.t('formula'));
  const out = new Formula('', true, msg.t('outFormula'));
  const rec = h('p', { class: 'status', 'data-reciprocal': '' });
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value: key === 'kind' ? String(value) : Number(value) }),
    (_k, c) => msg.t(c as (typeof KINDS)[number]),
  );
  const panel = (title: Key, ...body: (HTMLElement | string)[]): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(title) }, h('h3', {}, msg.t(title)), ...body);
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    panel('formula', f.el, rec),
    panel('outFormula', out.el),
    panel('meaning', h('p', {}, ...rich(msg.t('meaningText')))),
    h('p', { class: 'note' }, ...rich(msg.t('units'))),
  );
  function render(v: View, s: Params): void {
    controls.set(s);
    f.set(v.texF);
    out.set(v.texOut);
    rec.textContent = msg.t(v.reciprocal ? 'reciprocal' : 'notReciprocal');
    rec.dataset.reciprocal = String(v.reciprocal);
  }
  return { el, render, fail: (s: Params) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rtBrdf = defineModelWidget({ model, liveLabel: () => msg.t('plotLabel'), view });
