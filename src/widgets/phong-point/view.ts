// The "Phong at one point" widget: drag l and v around a surface point, read each term with its live numbers.
import '../kit/shading.css';
import './style.css';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { present } from '../../render/present';
import { DragHandle } from '../../render/surface';
import { ColourField } from '../kit/colourfield';
import { twoColumns } from '../kit/columns';
import { ParamControls } from '../kit/controls';
import { h, uid } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { setAttrs, svg } from '../kit/svg';
import { msg } from './messages';
import {
  angleOf,
  DIAGRAM,
  model,
  params,
  PLOT,
  plotX,
  plotY,
  textRgb,
  type Action,
  type Params,
  type View,
} from './model';

const { W, H, OX, OY, R } = DIAGRAM;

/** An arrow from the surface point along (x, y) (diagram units, y up): its shaft and head. */
function arrow(
  cls: string,
  label: string,
): { g: SVGGElement; set: (x: number, y: number, len?: number) => void } {
  const line = svg('line', { class: `ph-shaft ${cls}` });
  const head = svg('polygon', { class: `ph-head ${cls}` });
  const text = svg('text', { class: `ph-label ${cls}` }, label);
  const g = svg('g', {}, line, head, text);
  return {
    g,
    set(x, y, len = R) {
      const ex = OX + x * len;
      const ey = OY - y * len;
      // The head: a triangle 12 units long at the tip, along the arrow.
      const bx = ex - x * 12;
      const by = ey + y * 12;
      const px = y * 6;
      const py = x * 6;
      setAttrs(line, { x1: OX, y1: OY, x2: bx, y2: by });
      setAttrs(head, { points: `${ex},${ey} ${bx + px},${by + py} ${bx - px},${by - py}` });
      setAttrs(text, { x: OX + x * (len + 16) - 5, y: OY - y * (len + 16) + 6 });
    },
  };
}

/** The surface point with n, l, r, v and the two handles that turn l and v (drag or arrow keys). */
function diagram(io: ViewIO<Params, Action>, helpId: string) {
  const arrows = {
    n: arrow('ph-n', 'n'),
    l: arrow('ph-l', 'l'),
    r: arrow('ph-r', 'r'),
    v: arrow('ph-v', 'v'),
  };
  const pic = svg(
    'svg',
    { viewBox: `0 0 ${W} ${H}`, class: 'ph-diagram', role: 'img', 'aria-label': msg.t('diagram') },
    svg('rect', { x: 0, y: OY, width: W, height: H - OY, class: 'ph-behind' }),
    svg('line', { x1: 20, y1: OY, x2: W - 20, y2: OY, class: 'ph-surface' }),
    svg('text', { x: 24, y: OY - 8, class: 'ph-small' }, msg.t('surface')),
    svg('text', { x: 24, y: H - 12, class: 'ph-small' }, msg.t('behind')),
    svg('circle', { cx: OX, cy: OY, r: R, class: 'ph-circle' }),
    arrows.n.g,
    arrows.r.g,
    arrows.l.g,
    arrows.v.g,
    svg('circle', { cx: OX, cy: OY, r: 4, class: 'ph-point' }),
  );
  const stage = h('div', { class: 'ph-stage' }, pic);
  const fromDrag = (fx: number, fy: number): number => angleOf(fx * W - OX, OY - fy * H);
  // The handle input (pointer capture, keys) is the figure surface's DragHandle; the turn is an action.
  const turn = (type: 'light' | 'viewer', className: string): DragHandle =>
    new DragHandle(stage, {
      label: '',
      describedBy: helpId,
      className,
      onDrag: (fx, fy) => io.dispatch({ type, deg: fromDrag(fx, fy) }),
      onKey: (dx, dy, big) => {
        const now = type === 'light' ? io.state().light : io.state().viewer;
        io.dispatch({ type, deg: now + (dx !== 0 ? dx : -dy) * (big ? 10 : 1) });
      },
    });
  const lightHandle = turn('light', 'ph-handle-l');
  const viewerHandle = turn('viewer', 'ph-handle-v');

  function render(v: View): void {
    arrows.n.set(0, 1);
    arrows.l.set(v.l[0], v.l[1]);
    arrows.v.set(v.v[0], v.v[1]);
    arrows.r.set(v.t.r[0], v.t.r[1]);
    arrows.r.g.classList.toggle('ph-off', v.behind);
    lightHandle.place(v.lightAt[0], v.lightAt[1]);
    viewerHandle.place(v.viewerAt[0], v.viewerAt[1]);
    lightHandle.setLabel(v.lightLabel);
    viewerHandle.setLabel(v.viewerLabel);
  }
  return { el: stage, render };
}

/** "max(0, r·v)" with the exponent n_s raised, in SVG (no <sup> there: shifted tspans). */
function specularLegend(): SVGTextElement {
  return svg(
    'text',
    { x: 160, y: 14, class: 'ph-small ph-plot-s-text' },
    'max(0, r·v)',
    svg('tspan', { dy: -5, class: 'ph-script' }, 'n'),
    svg('tspan', { dy: 3, class: 'ph-script ph-script-2' }, 's'),
  );
}

/** The viewer-dependence plot: the diffuse and specular factors over the viewer angle −90° … 90°. */
function viewerPlot() {
  const diffLine = svg('polyline', { class: 'ph-plot-d' });
  const specLine = svg('polyline', { class: 'ph-plot-s' });
  const nowLine = svg('line', { class: 'ph-plot-now' });
  const ticks = [-90, -45, 0, 45, 90].map((d) =>
    svg('text', { x: plotX(d), y: PLOT.H - 8, class: 'ph-small ph-mid' }, `${d}°`),
  );
  const el = svg(
    'svg',
    { viewBox: `0 0 ${PLOT.W} ${PLOT.H}`, class: 'ph-plot', role: 'img', 'aria-label': msg.t('plotLabel') },
    svg('line', { x1: 40, y1: plotY(0), x2: PLOT.W - 20, y2: plotY(0), class: 'ph-axis' }),
    svg('line', { x1: 40, y1: plotY(0), x2: 40, y2: plotY(1), class: 'ph-axis' }),
    svg('text', { x: 34, y: plotY(1) + 4, class: 'ph-small ph-end' }, '1'),
    svg('text', { x: 34, y: plotY(0) + 4, class: 'ph-small ph-end' }, '0'),
    ...ticks,
    diffLine,
    specLine,
    nowLine,
    svg('text', { x: 48, y: 14, class: 'ph-small ph-plot-d-text' }, 'max(0, n·l)'),
    specularLegend(),
  );
  function render(v: View): void {
    setAttrs(diffLine, { points: v.plotDiffuse });
    setAttrs(specLine, { points: v.plotSpecular });
    setAttrs(nowLine, { x1: v.nowX, x2: v.nowX, y1: plotY(0), y2: plotY(1.05) });
    nowLine.classList.toggle('ph-off', !v.nowShown);
  }
  return { el, render };
}

/** The diagram, its help and the viewer plot: the figure column. */
function figure(io: ViewIO<Params, Action>) {
  const helpId = uid('help');
  const dia = diagram(io, helpId);
  const plot = viewerPlot();
  const el = h(
    'div',
    { class: 'widget-figure' },
    dia.el,
    h('p', { class: 'hint', id: helpId }, msg.t('handleHelp')),
    h('h3', {}, msg.t('plotTitle')),
    plot.el,
    h('p', { class: 'note' }, msg.t('plotNote')),
  );
  return {
    el,
    render(v: View): void {
      dia.render(v);
      plot.render(v);
    },
  };
}

/** The four terms as colour swatches (one framebuffer pixel each, shown enlarged) with their numbers. */
function swatches() {
  const fb = new Framebuffer(4, 1);
  const canvas = h('canvas', {
    width: 4,
    height: 1,
    class: 'ph-swatch-canvas',
    role: 'img',
    'aria-label': msg.t('terms'),
  });
  const items = (['ambient', 'diffuse', 'specular', 'sum'] as const).map((k) => {
    const val = h('span', { class: 'ph-swatch-val' });
    return { val, el: h('div', { class: 'ph-swatch-item' }, h('span', {}, msg.t(k)), val) };
  });
  const list = h('div', { class: 'ph-swatches' }, ...items.map((s) => s.el));
  function render(v: View): void {
    v.swatches.forEach((c, i) => {
      fb.set(i, 0, packColor(c.r, c.g, c.b));
      const item = items[i];
      if (item !== undefined) item.val.textContent = textRgb(c);
    });
    const ctx = canvas.getContext('2d');
    if (ctx !== null) present(ctx, fb);
    canvas.setAttribute('aria-label', v.swatchLabel);
  }
  return { els: [canvas, list], render };
}

/** The terms with their formulas, the watch-outs and the controls: the side column. */
function side(io: ViewIO<Params, Action>) {
  const sw = swatches();
  const f = {
    dots: new Formula('', true, msg.t('terms')),
    a: new Formula('', true, msg.t('ambient')),
    d: new Formula('', true, msg.t('diffuse')),
    s: new Formula('', true, msg.t('specular')),
    sum: new Formula('', true, msg.t('sum')),
  };
  const p0 = io.state();
  const colours = (['ka', 'kd', 'ks'] as const).map((k) => ({
    key: k,
    field: new ColourField(msg.t(k), p0[k], (c) => io.dispatch({ type: 'set', p: { [k]: c } })),
  }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p0,
    (key, value) => io.dispatch({ type: 'set', p: { [key]: Number(value) } }),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));
  const el = h(
    'div',
    { class: 'widget-side' },
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('terms') },
      h('h3', {}, msg.t('terms')),
      ...sw.els,
      ...Object.values(f).map((x) => x.el),
    ),
    watchOut(msg.t('watchAmbient')),
    watchOut(msg.t('watchR')),
    controls.el,
    h('div', { class: 'controls' }, ...colours.map((c) => c.field.el)),
    h('div', { class: 'button-row' }, resetBtn),
    h('p', { class: 'note' }, msg.t('note'), ' ', msg.t('presenter')),
  );

  function render(v: View, p: Params): void {
    controls.set(p);
    for (const c of colours) c.field.set(p[c.key]);
    sw.render(v);
    f.dots.set(v.texDots);
    f.a.set(v.texAmbient);
    f.d.set(v.texDiffuse);
    f.s.set(v.texSpecular);
    f.sum.set(v.texSum);
  }
  return { el, render, fail: (p: Params) => controls.set(p) };
}

function view(host: HTMLElement, io: ViewIO<Params, Action>): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const phongPoint = defineModelWidget({ model, liveLabel: () => msg.t('terms'), view });
