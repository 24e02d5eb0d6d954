// The Torrance-Sparrow widget: D, F and G plotted over the angle, and a Cook-Torrance sphere beside a matched Phong sphere.
import { fmt } from '../../services/i18n';
import type { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { ColourField } from '../kit/colourfield';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { SphereFigure } from '../kit/spherefigure';
import { points, setAttrs, svg } from '../kit/svg';
import { msg } from './messages';
import { model, params, SIZE, type Action, type State, type View } from './model';
import './torrance.css';

function show(f: SphereFigure, fb: Framebuffer): void {
  const ctx = f.canvas.getContext('2d');
  if (ctx !== null) present(ctx, fb);
}

/** A small line chart over 0°…90°: up to two curves and a marker line; y from 0 to a settable top. */
class AnglePlot {
  readonly el: HTMLElement;
  private readonly svgEl: SVGSVGElement;
  private readonly lines: SVGPolylineElement[];
  private readonly marker: SVGLineElement;
  private readonly topText: SVGTextElement;
  private readonly xs = new Float64Array(91);
  private readonly ys = new Float64Array(91);
  static readonly W = 300;
  static readonly H = 150;

  constructor(title: string, curveClasses: string[], legend: string[]) {
    const W = AnglePlot.W;
    const H = AnglePlot.H;
    this.lines = curveClasses.map((c) => svg('polyline', { class: `ts-curve ${c}` }));
    this.marker = svg('line', { class: 'ts-marker' });
    this.topText = svg('text', { x: 34, y: 24, class: 'ph-small ph-end' }, '1');
    const ticks = [0, 30, 60, 90].map((d) =>
      svg('text', { x: this.x(d), y: H - 6, class: 'ph-small ph-mid' }, `${d}°`),
    );
    const leg = legend.map((t, i) =>
      svg('text', { x: 48 + i * 90, y: 12, class: `ph-small ${curveClasses[i] ?? ''}-text` }, t),
    );
    this.svgEl = svg(
      'svg',
      { viewBox: `0 0 ${W} ${H}`, class: 'ts-plot', role: 'img' },
      svg('line', { x1: 40, y1: this.y(0), x2: W - 10, y2: this.y(0), class: 'ph-axis' }),
      svg('line', { x1: 40, y1: this.y(0), x2: 40, y2: this.y(1), class: 'ph-axis' }),
      svg('text', { x: 34, y: this.y(0) + 4, class: 'ph-small ph-end' }, '0'),
      this.topText,
      ...ticks,
      ...leg,
      ...this.lines,
      this.marker,
    );
    this.el = h('figure', { class: 'ts-plot-figure' }, h('figcaption', {}, title));
    this.el.prepend(this.svgEl);
  }

  private x(deg: number): number {
    return 40 + (deg / 90) * (AnglePlot.W - 50);
  }
  private y(v: number): number {
    return AnglePlot.H - 22 - v * (AnglePlot.H - 42);
  }

  set(label: string, top: number, curvesData: Float64Array[], markerDeg: number): void {
    this.svgEl.setAttribute('aria-label', label);
    const t = top > 0 && Number.isFinite(top) ? top : 1;
    this.topText.textContent = fmt(t, 2);
    curvesData.forEach((c, i) => {
      for (let k = 0; k <= 90; k++) {
        this.xs[k] = this.x(k);
        this.ys[k] = this.y(Math.min(1.05, (c[k] ?? 0) / t));
      }
      const line = this.lines[i];
      if (line !== undefined) setAttrs(line, { points: points(this.xs, this.ys) });
    });
    const mx = this.x(Math.max(0, Math.min(90, markerDeg)));
    setAttrs(this.marker, { x1: mx, x2: mx, y1: this.y(0), y2: this.y(1.05) });
  }
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const ct = new SphereFigure(SIZE, msg.t('ct'), msg.t('ct'), 'ts-ct');
  const ph = new SphereFigure(SIZE, msg.t('ct'), '', 'ts-phong');
  const probeMarks = [ct, ph].map((f) => {
    const c = svg('circle', { r: 6, class: 'ts-probe' });
    const light = svg('path', { class: 'ts-light' });
    f.overlay.append(c, light);
    return { c, light };
  });
  const plotD = new AnglePlot(msg.t('plotD'), ['ts-c1'], ['D(α)']);
  const plotF = new AnglePlot(msg.t('plotF'), ['ts-c1', 'ts-c2'], [msg.t('exact'), msg.t('schlick')]);
  const plotG = new AnglePlot(msg.t('plotG'), ['ts-c1'], ['G']);
  const formula = new Formula('', true, msg.t('factors'));
  const values = new Formula('', true, msg.t('factors'));
  const f0Note = h('p', { class: 'note' });
  const kdField = new ColourField(msg.t('kd'), io.state().kd, (kd) =>
    io.dispatch({ type: 'set', p: { kd } }),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) =>
      io.dispatch({ type: 'set', p: { [key]: typeof value === 'boolean' ? value : Number(value) } }),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'sf-row ts-spheres' }, ct.el, ph.el),
        h('p', { class: 'note' }, ...rich(msg.t('matched'))),
        h('div', { class: 'ts-plots' }, plotD.el, plotF.el, plotG.el),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('div', { class: 'controls' }, kdField.el),
        h('div', { class: 'button-row' }, resetBtn),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('factors') },
          h('h3', {}, msg.t('factors')),
          formula.el,
          values.el,
        ),
        f0Note,
        h('p', { class: 'note' }, msg.t('presenter')),
      ),
    ),
  );

  return {
    render(v, s) {
      controls.set(s);
      kdField.set(s.kd);
      show(ct, v.ct);
      show(ph, v.ph);
      ph.setCaption(v.phCaption);
      ct.setLabel(v.ctLabel);
      ph.setLabel(v.phLabel);
      const [px, py] = v.probe;
      const lx = v.lightX;
      for (const m of probeMarks) {
        setAttrs(m.c, { cx: px + 0.5, cy: py + 0.5 });
        // The light's direction, drawn as a tick above the sphere at its projected x.
        setAttrs(m.light, {
          d: `M${lx + 0.5} 4L${lx + 0.5} 18M${lx - 5.5} 12L${lx + 0.5} 18L${lx + 6.5} 12`,
        });
      }
      plotD.set(v.plots.D.label, v.plots.D.top, [v.curves.D], v.plots.D.marker);
      plotF.set(v.plots.F.label, 1, [v.curves.Fexact, v.curves.Fschlick], v.plots.F.marker);
      plotG.set(v.plots.G.label, 1, [v.curves.G], v.plots.G.marker);
      formula.set(v.formula);
      values.set(v.values);
      f0Note.textContent = v.f0Note;
    },
    announce: (v) => v.say,
    fail(s) {
      controls.set(s);
      for (const f of [ct, ph]) {
        f.fb.clear(0);
        f.present();
      }
    },
  };
}

export const torrance = defineModelWidget({ model, liveLabel: () => msg.t('factors'), view });
