// The Torrance-Sparrow widget: D, F and G plotted over the angle, and a Cook-Torrance sphere beside a matched Phong sphere.
import { fmt } from '../../services/i18n';
import { degToRad, f0FromIor, radToDeg } from '../../core';
import {
  matchedPhongKs,
  matchedShininess,
  renderMicrofacetSphere,
  sphereToPixel,
} from '../../render/spheres';
import { ColourField, hexToRgb } from '../kit/colourfield';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { SphereFigure } from '../kit/spherefigure';
import { points, setAttrs, svg } from '../kit/svg';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { curves, factorsAt, newCurves, params, reduce, type Action, type Params } from './model';

const SIZE = 240;
const VIEW = { extent: 1.08 };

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

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('factors'));
  const data = newCurves();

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

  const kdField = new ColourField(msg.t('kd'), p.kd, (hex) => dispatch({ type: 'set', p: { kd: hex } }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) =>
      dispatch({ type: 'set', p: { [key]: typeof value === 'boolean' ? value : Number(value) } }),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => dispatch({ type: 'reset' }));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'sf-row ts-spheres' }, ct.el, ph.el),
        h('p', { class: 'note' }, msg.t('matched')),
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
    message.el,
    live.el,
  );

  function dispatch(a: Action): void {
    const next = reduce(p, a);
    for (const key of Object.keys(params) as (keyof Params)[]) {
      (next as Record<string, unknown>)[key] = params[key].coerce(next[key] as never);
    }
    p = next;
    ctx.setParams(p);
    controls.set(p);
    kdField.set(p.kd);
    draw();
  }

  function draw(): void {
    const ok = message.guard(() => {
      const kd = hexToRgb(p.kd);
      if (kd === undefined) throw new RangeError('kd is not a colour rrggbb');
      const white = { r: 1, g: 1, b: 1 };
      const mat = { kd, ks: white, ka: kd, ia: 0.08, il: p.il, roughness: p.m, ior: p.ior };
      const light = {
        kind: 'directional' as const,
        x: Math.sin(degToRad(p.light)),
        y: 0,
        z: Math.cos(degToRad(p.light)),
      };
      renderMicrofacetSphere(ct.fb, VIEW, light, mat, 'cook-torrance', p.specOnly);
      renderMicrofacetSphere(ph.fb, VIEW, light, mat, 'phong', p.specOnly);
      ct.present();
      ph.present();
      curves(p, data);
      return factorsAt(p);
    });
    if (ok === undefined) {
      for (const f of [ct, ph]) {
        f.fb.clear(0);
        f.present();
      }
      return;
    }
    const f = ok;
    const ns = matchedShininess(p.m);
    const ks = matchedPhongKs(p.m, p.ior);
    const f0 = f0FromIor(p.ior);
    ph.setCaption(msg.t('phong', { ns: fmt(ns, 1), ks: fmt(ks, 3) }));
    const labelVars = { light: p.light, m: fmt(p.m, 2), ior: fmt(p.ior, 2) };
    ct.setLabel(msg.t('sphereLabel', { model: msg.t('ct'), ...labelVars }));
    ph.setLabel(
      msg.t('sphereLabel', { model: msg.t('phong', { ns: fmt(ns, 1), ks: fmt(ks, 3) }), ...labelVars }),
    );
    const [px, py] = sphereToPixel(ct.fb, VIEW, Math.sin(degToRad(p.probe)), 0);
    const [lx] = sphereToPixel(ct.fb, VIEW, Math.sin(degToRad(p.light)) * 1.06, 0);
    for (const m of probeMarks) {
      setAttrs(m.c, { cx: px + 0.5, cy: py + 0.5 });
      // The light's direction, drawn as a tick above the sphere at its projected x.
      setAttrs(m.light, { d: `M${lx + 0.5} 4L${lx + 0.5} 18M${lx - 5.5} 12L${lx + 0.5} 18L${lx + 6.5} 12` });
    }

    plotD.set(msg.t('plotDLabel', { d0: fmt(data.D[0] ?? 0, 2) }), data.D[0] ?? 1, [data.D], f.alphaDeg);
    plotF.set(
      msg.t('plotFLabel', { f0: fmt(f0, 3) }),
      1,
      [data.Fexact, data.Fschlick],
      radToDeg(Math.acos(Math.min(1, f.vh))),
    );
    plotG.set(msg.t('plotGLabel'), 1, [data.G], p.probe);

    formula.set(
      `\\begin{aligned}f_s &= \\frac{D\\,F\\,G}{4\\,(n\\cdot l)(n\\cdot v)},\\quad D = \\frac{e^{-\\tan^2\\alpha/m^2}}{\\pi m^2\\cos^4\\alpha}\\\\ G &= \\min\\Big(1, \\frac{2(n\\cdot h)(n\\cdot v)}{v\\cdot h}, \\frac{2(n\\cdot h)(n\\cdot l)}{v\\cdot h}\\Big)\\end{aligned}`,
    );
    values.set(
      `\\begin{aligned}\\alpha &= ${texNum(f.alphaDeg, 1)}^\\circ,\\ n\\cdot l = ${texNum(f.nl)},\\ n\\cdot v = ${texNum(f.nv)},\\ v\\cdot h = ${texNum(f.vh)}\\\\ D &= ${texNum(f.D)},\\quad F = ${texNum(f.F, 4)},\\quad G = ${texNum(f.G)}\\\\ f_s &= ${texNum(f.brdf, 4)},\\quad \\pi f_s (n\\cdot l) = ${texNum(f.ct, 4)}\\ \\text{vs. Phong}\\ ${texNum(f.phong, 4)}\\end{aligned}`,
    );
    f0Note.textContent = msg.t('f0Note', { f0: fmt(f0, 4) });
    live.say(
      msg.t('say', {
        m: fmt(p.m, 2),
        ior: fmt(p.ior, 2),
        light: p.light,
        D: fmt(f.D),
        F: fmt(f.F),
        G: fmt(f.G),
        ct: fmt(f.ct),
        ph: fmt(f.phong),
      }),
    );
  }

  draw();
  return {
    step: (d) => dispatch({ type: 'light', delta: 5 * d }),
    reset: () => dispatch({ type: 'reset' }),
    destroy: () => live.destroy(),
  };
}

export const torrance = defineWidget({ params, mount });
