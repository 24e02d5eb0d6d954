// The "Phong at one point" widget: drag l and v around a surface point, read each term with its live numbers.
import { degToRad } from '../../core';
import { fmt } from '../../services/i18n';
import type { RGB } from '../../core';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { present } from '../../render/present';
import { ColourField } from '../kit/colourfield';
import { ParamControls } from '../kit/controls';
import { h, uid } from '../kit/dom';
import { DragHandle } from '../../render/surface';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { points, setAttrs, svg } from '../kit/svg';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { angleOf, dirFromAngle, params, reduce, terms, type Action, type Params } from './model';

// Diagram geometry (SVG user units): the surface point at (OX, OY), arrows of length R.
const W = 400;
const H = 250;
const OX = 200;
const OY = 170;
const R = 130;

const texRgb = (c: RGB): string => `(${texNum(c.r, 2)},\\,${texNum(c.g, 2)},\\,${texNum(c.b, 2)})`;
const textRgb = (c: RGB): string => `(${fmt(c.r, 2)}, ${fmt(c.g, 2)}, ${fmt(c.b, 2)})`;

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

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('terms'));
  const helpId = uid('help');

  // --- the diagram
  const nArrow = arrow('ph-n', 'n');
  const lArrow = arrow('ph-l', 'l');
  const rArrow = arrow('ph-r', 'r');
  const vArrow = arrow('ph-v', 'v');
  const diagram = svg(
    'svg',
    { viewBox: `0 0 ${W} ${H}`, class: 'ph-diagram', role: 'img', 'aria-label': msg.t('diagram') },
    svg('rect', { x: 0, y: OY, width: W, height: H - OY, class: 'ph-behind' }),
    svg('line', { x1: 20, y1: OY, x2: W - 20, y2: OY, class: 'ph-surface' }),
    svg('text', { x: 24, y: OY - 8, class: 'ph-small' }, msg.t('surface')),
    svg('text', { x: 24, y: H - 12, class: 'ph-small' }, msg.t('behind')),
    svg('circle', { cx: OX, cy: OY, r: R, class: 'ph-circle' }),
    nArrow.g,
    rArrow.g,
    lArrow.g,
    vArrow.g,
    svg('circle', { cx: OX, cy: OY, r: 4, class: 'ph-point' }),
  );
  const stage = h('div', { class: 'ph-stage' });
  stage.append(diagram);
  const angleFromDrag = (fx: number, fy: number): number => angleOf(fx * W - OX, OY - fy * H);
  const lightHandle = new DragHandle(stage, {
    label: '',
    describedBy: helpId,
    className: 'ph-handle-l',
    onDrag: (fx, fy) => dispatch({ type: 'light', deg: angleFromDrag(fx, fy) }),
    onKey: (dx, dy, big) =>
      dispatch({ type: 'light', deg: p.light + (dx !== 0 ? dx : -dy) * (big ? 10 : 1) }),
  });
  const viewerHandle = new DragHandle(stage, {
    label: '',
    describedBy: helpId,
    className: 'ph-handle-v',
    onDrag: (fx, fy) => dispatch({ type: 'viewer', deg: angleFromDrag(fx, fy) }),
    onKey: (dx, dy, big) =>
      dispatch({ type: 'viewer', deg: p.viewer + (dx !== 0 ? dx : -dy) * (big ? 10 : 1) }),
  });

  // --- the viewer-dependence plot: factors over the viewer angle −90°…90°
  const PW = 400;
  const PH = 150;
  const px = (deg: number): number => 40 + ((deg + 90) / 180) * (PW - 60);
  const py = (v: number): number => PH - 25 - v * (PH - 45);
  const diffLine = svg('polyline', { class: 'ph-plot-d' });
  const specLine = svg('polyline', { class: 'ph-plot-s' });
  const nowLine = svg('line', { class: 'ph-plot-now' });
  const axisTicks: SVGElement[] = [];
  for (const d of [-90, -45, 0, 45, 90]) {
    axisTicks.push(svg('text', { x: px(d), y: PH - 8, class: 'ph-small ph-mid' }, `${d}°`));
  }
  const plot = svg(
    'svg',
    { viewBox: `0 0 ${PW} ${PH}`, class: 'ph-plot', role: 'img', 'aria-label': msg.t('plotLabel') },
    svg('line', { x1: 40, y1: py(0), x2: PW - 20, y2: py(0), class: 'ph-axis' }),
    svg('line', { x1: 40, y1: py(0), x2: 40, y2: py(1), class: 'ph-axis' }),
    svg('text', { x: 34, y: py(1) + 4, class: 'ph-small ph-end' }, '1'),
    svg('text', { x: 34, y: py(0) + 4, class: 'ph-small ph-end' }, '0'),
    ...axisTicks,
    diffLine,
    specLine,
    nowLine,
    svg('text', { x: 48, y: 14, class: 'ph-small ph-plot-d-text' }, 'max(0, n·l)'),
    svg('text', { x: 160, y: 14, class: 'ph-small ph-plot-s-text' }, 'max(0, r·v)^n_s'),
  );
  const plotXs = new Float64Array(181);
  const plotD = new Float64Array(181);
  const plotS = new Float64Array(181);

  // --- the numbers
  const fDots = new Formula('', true, msg.t('terms'));
  const fA = new Formula('', true, msg.t('ambient'));
  const fD = new Formula('', true, msg.t('diffuse'));
  const fS = new Formula('', true, msg.t('specular'));
  const fSum = new Formula('', true, msg.t('sum'));
  // The four colours as one small framebuffer (one pixel per term), shown enlarged.
  const swatchFb = new Framebuffer(4, 1);
  const swatchCanvas = h('canvas', {
    width: 4,
    height: 1,
    class: 'ph-swatch-canvas',
    role: 'img',
    'aria-label': msg.t('terms'),
  });
  const swatchEls = (['ambient', 'diffuse', 'specular', 'sum'] as const).map((k) => {
    const val = h('span', { class: 'ph-swatch-val' });
    return { val, el: h('div', { class: 'ph-swatch-item' }, h('span', {}, msg.t(k)), val) };
  });

  const colourFields = (['ka', 'kd', 'ks'] as const).map((k) => ({
    key: k,
    field: new ColourField(msg.t(k), p[k], (c) => dispatch({ type: 'set', p: { [k]: c } })),
  }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => dispatch({ type: 'set', p: { [key]: Number(value) } }),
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
        stage,
        h('p', { class: 'hint', id: helpId }, msg.t('handleHelp')),
        h('h3', {}, msg.t('plotTitle')),
        plot,
        h('p', { class: 'note' }, msg.t('plotNote')),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('terms') },
          h('h3', {}, msg.t('terms')),
          swatchCanvas,
          h('div', { class: 'ph-swatches' }, ...swatchEls.map((s) => s.el)),
          fDots.el,
          fA.el,
          fD.el,
          fS.el,
          fSum.el,
        ),
        watchOut(msg.t('watchAmbient')),
        watchOut(msg.t('watchR')),
        controls.el,
        h('div', { class: 'controls' }, ...colourFields.map((c) => c.field.el)),
        h('div', { class: 'button-row' }, resetBtn),
        h('p', { class: 'note' }, msg.t('note'), ' ', msg.t('presenter')),
      ),
    ),
    message.el,
    live.el,
  );

  function dispatch(a: Action): void {
    const next = reduce(p, a);
    // Coerce through the table (clamping, rounding) so a value from a drag is a valid link value.
    for (const key of Object.keys(params) as (keyof Params)[]) {
      const spec = params[key];
      (next as Record<string, unknown>)[key] = spec.coerce(next[key] as never);
    }
    p = next;
    ctx.setParams(p);
    controls.set(p);
    for (const c of colourFields) c.field.set(p[c.key]);
    draw();
  }

  function draw(): void {
    const l = dirFromAngle(p.light);
    const v = dirFromAngle(p.viewer);
    nArrow.set(0, 1);
    lArrow.set(l[0], l[1]);
    vArrow.set(v[0], v[1]);
    lightHandle.place((OX + l[0] * R) / W, (OY - l[1] * R) / H);
    viewerHandle.place((OX + v[0] * R) / W, (OY - v[1] * R) / H);
    lightHandle.setLabel(msg.t('lightHandle', { deg: p.light }));
    viewerHandle.setLabel(msg.t('viewerHandle', { deg: p.viewer }));

    const t = message.guard(() => terms(p));
    if (t === undefined) return;
    rArrow.set(t.r[0], t.r[1]);
    rArrow.g.classList.toggle('ph-off', t.nDotL <= 0);

    // Dots, with the clamping visible where it bites.
    const nl = t.nDotL;
    const rv = t.rDotV;
    const clampTex = (x: number, what: string): string =>
      x < 0
        ? `\\underbrace{\\max(0,\\,${what})}_{${texNum(x)}\\,<\\,0\\ \\Rightarrow\\ 0}`
        : `\\max(0,\\,${what})`;
    fDots.set(
      `\\begin{aligned}n\\cdot l &= \\cos(${p.light}^\\circ) = ${texNum(nl)}\\\\ r &= 2(n\\cdot l)\\,n - l = (${texNum(t.r[0])},\\,${texNum(t.r[1])})\\\\ r\\cdot v &= ${texNum(rv)}\\end{aligned}`,
    );
    fA.set(`L_a = k_a\\cdot I_a = ${texRgb(p.ka)}\\cdot ${texNum(p.ia, 2)} = ${texRgb(t.ambient)}`);
    fD.set(
      `\\begin{aligned}L_d &= k_d\\cdot I\\cdot ${clampTex(nl, 'n\\cdot l')}\\\\ &= ${texRgb(p.kd)}\\cdot ${texNum(p.il, 2)}\\cdot ${texNum(t.diffuseFactor)} = ${texRgb(t.diffuse)}\\end{aligned}`,
    );
    fS.set(
      nl <= 0
        ? `L_s = 0 \\quad (n\\cdot l = ${texNum(nl)} \\le 0:\\ \\text{${msg.t('behind')}})`
        : `\\begin{aligned}L_s &= k_s\\cdot I\\cdot ${clampTex(rv, 'r\\cdot v')}^{${p.ns}}\\\\ &= ${texRgb(p.ks)}\\cdot ${texNum(p.il, 2)}\\cdot ${texNum(t.specularFactor, 4)} = ${texRgb(t.specular)}\\end{aligned}`,
    );
    fSum.set(`L = L_a + L_d + L_s = ${texRgb(t.color)}`);
    const vals = [t.ambient, t.diffuse, t.specular, t.color];
    swatchEls.forEach((s, i) => {
      const c = vals[i] ?? { r: 0, g: 0, b: 0 };
      swatchFb.set(i, 0, packColor(c.r, c.g, c.b));
      s.val.textContent = textRgb(c);
    });
    const sctx = swatchCanvas.getContext('2d');
    if (sctx !== null) present(sctx, swatchFb);
    swatchCanvas.setAttribute('aria-label', `${msg.t('terms')}: ${vals.map(textRgb).join(', ')}`);

    // The plot: diffuse is flat in the viewer angle, specular peaks at v = r.
    for (let k = 0; k <= 180; k++) {
      const deg = k - 90;
      const vx = Math.sin(degToRad(deg));
      const vy = Math.cos(degToRad(deg));
      const d = t.r[0] * vx + t.r[1] * vy;
      plotXs[k] = px(deg);
      plotD[k] = py(t.diffuseFactor);
      plotS[k] = py(nl > 0 && d > 0 ? d ** p.ns : 0);
    }
    setAttrs(diffLine, { points: points(plotXs, plotD) });
    setAttrs(specLine, { points: points(plotXs, plotS) });
    const vd = Math.max(-90, Math.min(90, p.viewer));
    setAttrs(nowLine, { x1: px(vd), x2: px(vd), y1: py(0), y2: py(1.05) });
    nowLine.classList.toggle('ph-off', Math.abs(p.viewer) > 90);

    live.say(
      msg.t('say', {
        l: p.light,
        v: p.viewer,
        nl: fmt(nl),
        rv: fmt(rv),
        a: textRgb(t.ambient),
        d: textRgb(t.diffuse),
        s: textRgb(t.specular),
        sum: textRgb(t.color),
      }) + (nl <= 0 ? msg.t('sayClamped') : ''),
    );
  }

  draw();
  return {
    step: (d) => dispatch({ type: 'viewer', deg: p.viewer + 10 * d }),
    reset: () => dispatch({ type: 'reset' }),
    destroy: () => live.destroy(),
  };
}

export const phongPoint = defineWidget({ params, mount });
