// The "depth precision" widget: the wall and the poster as the small z-buffer stores them (z-fighting stripes,
// the fighting pixels counted), the stored depth and the smallest resolvable step against the eye distance,
// and the mapping, the quantisation and the step at the wall's distance with numbers.
import './style.css';
import { DEPTH_FORMATS, type DepthFormat } from '../../core';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { canvasFont, FigureSurface, type Frame } from '../../render/surface';
import { Chart } from '../kit/chart';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { sig } from '../../services/tex';
import { IMG_H, IMG_W, model, params, type Action, type State, type View } from './model';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

/** The picture's colours: background, the red wall, the blue poster, the marked fighting pixels. */
const SKY = packRGBA(226, 232, 240, 255);
const WALL = packRGBA(200, 36, 36, 255);
const POSTER = packRGBA(37, 99, 235, 255);
const FIGHT = packRGBA(250, 204, 21, 255);

function paint(fb: Framebuffer, v: View, mark: boolean): void {
  const { shown, fight } = v.image;
  const c = fb.color;
  for (let p = 0; p < c.length; p++) {
    const o = shown[p];
    c[p] = mark && fight[p] === 1 ? FIGHT : o === 2 ? POSTER : o === 1 ? WALL : SKY;
  }
}

function drawImage(
  f: Frame,
  fb: Framebuffer,
  small: HTMLCanvasElement,
  d: number,
  cssW: number,
  cssH: number,
): void {
  const g = f.ctx;
  const sg = small.getContext('2d');
  if (sg !== null) present(sg, fb);
  g.imageSmoothingEnabled = false;
  g.drawImage(small, 0, 0, cssW, cssH);
  // The centre column looks along the line where the wall is at distance d.
  const x = cssW / 2;
  g.strokeStyle = f.palette.fg;
  g.lineWidth = 1.5;
  g.setLineDash([5, 4]);
  g.beginPath();
  g.moveTo(x, 0);
  g.lineTo(x, cssH);
  g.stroke();
  g.setLineDash([]);
  const label = msg.t('marker', { d: sig(d) });
  g.font = canvasFont(f.palette, 13, '600');
  g.textBaseline = 'top';
  const w = g.measureText(label).width;
  g.fillStyle = f.palette.bg;
  g.fillRect(x + 4, 4, w + 8, 18 * f.palette.fontScale + 4);
  g.fillStyle = f.palette.fg;
  g.fillText(label, x + 8, 6);
}

function picture() {
  let shown: { v: View; s: State } | null = null;
  // The z-buffer's picture and the small canvas that enlarges it without smoothing (made once, reused).
  const fb = new Framebuffer(IMG_W, IMG_H);
  const small = h('canvas', { width: IMG_W, height: IMG_H });
  const surface = new FigureSurface({
    label: msg.t('imageLabel'),
    className: 'depth-image',
    png: () => 'z-fighting.png',
    toCss: () => null,
    fromCss: () => null,
    redraw: () => draw(),
  });
  function draw(): void {
    const cssW = Math.max(240, surface.width(480));
    const cssH = Math.round((cssW * IMG_H) / IMG_W);
    const f = surface.frame(cssW, cssH);
    if (f === null) return;
    if (shown === null) f.ctx.clearRect(0, 0, cssW, cssH);
    else drawImage(f, fb, small, shown.s.dist, cssW, cssH);
  }
  return {
    surface,
    render(v: View, s: State) {
      shown = { v, s };
      paint(fb, v, s.mark);
      draw();
    },
    clear() {
      shown = null;
      draw();
    },
  };
}

const short = (f: DepthFormat): string => msg.t(`short_${f}` as Key);

function drawSteps(c: Chart, v: View): void {
  // Each curve's name a little before its right end (inside the plot), where the curves are apart.
  const at = Math.floor(v.ds.length * 0.82);
  const x = v.ds[at] ?? 1;
  // Labels of curves that coincide (float32 on 24-bit far out) go one under the other.
  const placed: number[] = [c.py(v.steps[v.format][at] ?? 1)];
  const label = (y: number, text: string): void => {
    let py = c.py(y);
    while (placed.some((p) => Math.abs(p - py) < 14)) py += 14;
    placed.push(py);
    c.text(x, c.fromPy(py), text, 'muted');
  };
  for (const fm of DEPTH_FORMATS) {
    if (fm === v.format) continue;
    c.series(v.ds, v.steps[fm], 'muted', 1.5, true);
    label(v.steps[fm][at] ?? 1, short(fm));
  }
  const gapD = v.image.rowDistance;
  const gap = v.image.rowGap;
  c.series(gapD, gap, 'good', 2.5);
  const g = gap.findIndex(Number.isFinite);
  if (g >= 0) c.text(gapD[g] ?? 1, gap[g] ?? 1, msg.t('gapLabel'), 'good');
  c.series(v.ds, v.steps[v.format], 'accent', 3);
  c.text(x, v.steps[v.format][at] ?? 1, short(v.format), 'accent');
  const m = v.marker;
  if (m !== null) {
    c.vline(m.d, 'fg');
    c.dot(m.d, m.step, 'accent', 5);
    c.dot(m.d, m.gap, 'good', 5);
  }
}

/** The step chart's y range: every curve, at most 16 decades below its top. */
function stepRange(v: View): [number, number] {
  let lo = Infinity;
  let hi = 0;
  const take = (a: Float64Array): void => {
    for (const y of a)
      if (y > 0 && Number.isFinite(y)) {
        lo = Math.min(lo, y);
        hi = Math.max(hi, y);
      }
  };
  for (const fm of DEPTH_FORMATS) take(v.steps[fm]);
  take(v.image.rowGap);
  if (!(hi > 0)) return [1e-9, 1];
  return [Math.max(lo / 2, hi * 1e-16), hi * 2];
}

function figure() {
  const pic = picture();
  const count = h('p', { class: 'depth-count' });
  const depthChart = new Chart({
    label: msg.t('depthChartLabel'),
    xTitle: msg.t('depthChartX'),
    yTitle: msg.t('depthChartY'),
    png: () => 'stored-depth.png',
    aspect: 0.45,
    xLog: true,
  });
  const stepChart = new Chart({
    label: msg.t('stepChartLabel'),
    xTitle: msg.t('stepChartX'),
    yTitle: msg.t('stepChartY'),
    png: () => 'depth-step.png',
    aspect: 0.6,
    xLog: true,
    yLog: true,
  });
  const el = h(
    'div',
    // Focusable: on the projector the figure column scrolls, and a keyboard must be able to scroll it.
    { class: 'widget-figure depth-figure', tabindex: 0, role: 'group', 'aria-label': msg.t('imageTitle') },
    h('h3', {}, msg.t('imageTitle')),
    pic.surface.el,
    h('p', { class: 'hint' }, msg.t('legend')),
    h('section', { class: 'panel depth-count-panel', 'aria-label': msg.t('countTitle') }, count),
    h('figure', {}, depthChart.el),
    h('figure', {}, stepChart.el, h('figcaption', {}, msg.t('stepLegend'))),
  );
  return {
    el,
    render(v: View, s: State) {
      pic.render(v, s);
      count.textContent = v.countText;
      depthChart.setRange(v.near, v.far, 0, 1);
      depthChart.draw = (c) => {
        c.series(v.ds, v.stored, 'accent', 2.5);
        if (v.marker !== null) {
          c.vline(v.marker.d, 'fg');
          c.dot(v.marker.d, v.marker.stored, 'accent', 5);
        }
      };
      depthChart.redraw();
      const [y0, y1] = stepRange(v);
      stepChart.setRange(v.near, v.far, y0, y1);
      stepChart.draw = (c) => drawSteps(c, v);
      stepChart.redraw();
    },
    fail() {
      pic.clear();
      count.textContent = '';
      depthChart.draw = () => {};
      depthChart.redraw();
      stepChart.draw = () => {};
      stepChart.redraw();
    },
    destroy() {
      pic.surface.destroy();
      depthChart.destroy();
      stepChart.destroy();
    },
  };
}

function side(io: IO) {
  const controls = setControls(params, msg, io);
  const fDepth = new Formula('', true, msg.t('depthTitle'));
  const fStored = new Formula('', true, msg.t('storedTitle'));
  const fStep = new Formula('', true, msg.t('stepTitle'));
  const verdict = h('p', { class: 'depth-verdict' });
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('formulaTitle') },
      h('h3', {}, msg.t('formulaTitle')),
      fDepth.el,
      fStored.el,
      fStep.el,
      verdict,
      h('p', { class: 'hint' }, ...rich(msg.t('formulaNote'))),
    ),
    watchOut(msg.t('watch')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fDepth.set(v.texDepth);
      fStored.set(v.texStored === '' ? '\\;' : v.texStored);
      fStep.set(v.texStep === '' ? '\\;' : v.texStep);
      verdict.textContent = v.verdict;
    },
    fail: (s: State) => {
      controls.set(s);
      verdict.textContent = '';
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(), side(io), (v) => v.say);
}

export const visibilityDepth = defineModelWidget({ model, liveLabel: () => msg.t('countTitle'), view });
