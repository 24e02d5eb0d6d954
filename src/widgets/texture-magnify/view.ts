// The "Magnification: nearest vs bilinear" widget: one small texture enlarged both ways side by side, a probe
// whose four texels, weights and sum are worked out with numbers, and the wrap modes outside [0, 1].
import { canvasFont, readPalette } from '../../render/surface';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { drawTexture, type Filter } from '../../render/texsample';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { cssColour, Plane2D } from '../kit/plane2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { model, params, rgbText, windowOf, type Action, type State, type Tap, type View } from './model';
import './style.css';

/** The texture's picture at a fixed resolution (a multiple of the texel count, so nearest texels are equal). */
const IMAGE_SIDE = 384;

/** One enlarged picture of the texture with its probe: a Plane2D over (u, v), its image drawn by `filter`. */
function textureFigure(io: ViewIO<State, Action>, filter: Filter) {
  const title = filter === 'nearest' ? msg.t('nearestTitle') : msg.t('bilinearTitle');
  let shown: View | null = null;
  let fb: Framebuffer | null = null;
  const image = document.createElement('canvas');
  let imageKey = '';
  let win = windowOf(io.state().view);
  const draw = (g: CanvasRenderingContext2D, p: Plane2D): void => {
    if (shown === null) return;
    const v = shown;
    const side = Math.ceil(IMAGE_SIDE / v.tex.width) * v.tex.width * (win.u1 - win.u0);
    const key = `${v.pattern}/${v.tex.width}/${v.wrap}/${win.u0}`;
    if (fb === null || fb.width !== side || key !== imageKey) {
      if (fb === null || fb.width !== side) fb = new Framebuffer(side, side);
      drawTexture(fb, v.tex, win, filter, v.wrap);
      image.width = side;
      image.height = side;
      const ctx = image.getContext('2d');
      if (ctx !== null) present(ctx, fb);
      imageKey = key;
    }
    const x0 = p.toX(win.u0);
    const y0 = p.toY(win.v1);
    g.imageSmoothingEnabled = false;
    g.drawImage(image, x0, y0, p.toX(win.u1) - x0, p.toY(win.v0) - y0);
    drawTexelGrid(g, p, v, win);
    if (filter === 'nearest') drawNearestCell(g, p, v);
    else drawTaps(g, p, v.taps, v.tex.width, v.tex.height);
  };
  const plane = new Plane2D({ x0: win.u0, x1: win.u1, y0: win.v0, y1: win.v1 }, title, 0.02, {
    png: () => `texture-${filter}.png`,
  });
  plane.onHandleMove = (_id, u, v) => io.dispatch({ type: 'probe', u, v });
  plane.onDraw = draw;
  const el = h('figure', { class: 'tex-figure' }, h('figcaption', {}, title), plane.el);
  return {
    el,
    render(v: View, s: State) {
      shown = v;
      if (v.win.u0 !== win.u0) {
        win = v.win;
        plane.setWindow({ x0: win.u0, x1: win.u1, y0: win.v0, y1: win.v1 });
      }
      const u = fmt(s.pu, 2);
      const vv = fmt(s.pv, 2);
      plane.canvas.setAttribute(
        'aria-label',
        msg.t('figureLabel', { filter: title, w: v.tex.width, h: v.tex.height, u, v: vv }),
      );
      plane.setHandles([{ id: 'probe', x: s.pu, y: s.pv, label: msg.t('probe', { u, v: vv }) }]);
      plane.render();
    },
    destroy: () => plane.destroy(),
  };
}

/** Texel borders (thin, light over dark) and the unit square of the texture (dashed) over the picture. */
function drawTexelGrid(
  g: CanvasRenderingContext2D,
  p: Plane2D,
  v: View,
  win: { u0: number; u1: number; v0: number; v1: number },
): void {
  const W = v.tex.width;
  const H = v.tex.height;
  g.lineWidth = 1;
  g.strokeStyle = 'rgba(255, 255, 255, 0.35)';
  g.beginPath();
  for (let i = Math.ceil(win.u0 * W); i <= win.u1 * W; i++) {
    g.moveTo(p.toX(i / W), p.toY(win.v0));
    g.lineTo(p.toX(i / W), p.toY(win.v1));
  }
  for (let j = Math.ceil(win.v0 * H); j <= win.v1 * H; j++) {
    g.moveTo(p.toX(win.u0), p.toY(j / H));
    g.lineTo(p.toX(win.u1), p.toY(j / H));
  }
  g.stroke();
  if (win.u0 < 0) {
    g.setLineDash([6, 4]);
    g.lineWidth = 2;
    g.strokeStyle = cssColour('--fg', '#111');
    g.strokeRect(p.toX(0), p.toY(1), p.toX(1) - p.toX(0), p.toY(0) - p.toY(1));
    g.setLineDash([]);
  }
}

/** The texel cell that contains the probe, outlined. */
function drawNearestCell(g: CanvasRenderingContext2D, p: Plane2D, v: View): void {
  const W = v.tex.width;
  const H = v.tex.height;
  const { i, j } = v.nearest;
  const x = p.toX(i / W);
  const y = p.toY((j + 1) / H);
  const w = p.toX((i + 1) / W) - x;
  const hh = p.toY(j / H) - y;
  g.lineWidth = 4;
  g.strokeStyle = '#000';
  g.strokeRect(x, y, w, hh);
  g.lineWidth = 2;
  g.strokeStyle = cssColour('--accent', '#0b57d0');
  g.strokeRect(x, y, w, hh);
}

/** The four texel centres of the bilinear lookup, joined into a square, each with its weight. */
function drawTaps(g: CanvasRenderingContext2D, p: Plane2D, taps: readonly Tap[], W: number, H: number): void {
  const at = (t: Tap): [number, number] => [p.toX((t.i + 0.5) / W), p.toY((t.j + 0.5) / H)];
  const order = [0, 1, 3, 2];
  g.lineWidth = 2;
  g.strokeStyle = cssColour('--accent', '#0b57d0');
  g.beginPath();
  order.forEach((k, n) => {
    const t = taps[k];
    if (t === undefined) return;
    const [x, y] = at(t);
    if (n === 0) g.moveTo(x, y);
    else g.lineTo(x, y);
  });
  g.closePath();
  g.stroke();
  g.font = canvasFont(readPalette(g.canvas), 13, '600');
  const base = taps[0];
  for (const t of taps) {
    const [x, y] = at(t);
    g.fillStyle = '#fff';
    g.strokeStyle = '#000';
    g.lineWidth = 2;
    g.beginPath();
    g.arc(x, y, 4, 0, Math.PI * 2);
    g.fill();
    g.stroke();
    // Each weight sits outside the square of centres, on its own corner's side, so no two labels meet.
    const right = base !== undefined && t.i > base.i;
    const top = base !== undefined && t.j > base.j;
    g.textAlign = right ? 'left' : 'right';
    g.textBaseline = top ? 'bottom' : 'top';
    const lx = x + (right ? 6 : -6);
    const ly = y + (top ? -6 : 6);
    const label = fmt(t.weight, 3);
    g.lineWidth = 3;
    g.strokeText(label, lx, ly);
    g.fillText(label, lx, ly);
  }
}

/** One row of the taps table (a texel, or the sum). */
type Row = { tap: Tap } | { sum: number[] };

function numbersPanel() {
  const fX = new Formula('', true, msg.t('formulas'));
  const fW = new Formula('', true, msg.t('formulas'));
  const fSum = new Formula('', true, msg.t('formulas'));
  const fNear = new Formula('', true, msg.t('nearestTitle'));
  const quarter = h('p', { class: 'note', hidden: true }, msg.t('allQuarter'));
  const table = new DataTable<Row>(
    [
      {
        header: () => msg.t('colTexel'),
        cell: (r) => ('tap' in r ? `(${r.tap.i}, ${r.tap.j})` : msg.t('sumRow')),
      },
      { header: () => msg.t('colRead'), cell: (r) => ('tap' in r ? `(${r.tap.readI}, ${r.tap.readJ})` : '') },
      { header: () => msg.t('colValue'), cell: (r) => ('tap' in r ? rgbText(r.tap.value) : '') },
      {
        header: () => msg.t('colWeight'),
        cell: (r) => ('tap' in r ? fmt(r.tap.weight, 4) : '1'),
        numeric: true,
      },
      {
        header: () => msg.t('colProduct'),
        cell: (r) => ('tap' in r ? rgbText(r.tap.value.map((x) => x * r.tap.weight)) : rgbText(r.sum)),
      },
    ],
    msg.t('tapsTitle'),
  );
  const el = h(
    'section',
    { class: 'panel', 'aria-label': msg.t('formulas') },
    h('h3', {}, msg.t('formulas')),
    fX.el,
    fW.el,
    fSum.el,
    quarter,
    table.el,
    h('h3', {}, msg.t('nearestTitle')),
    fNear.el,
  );
  return {
    el,
    render(v: View) {
      fX.set(v.texX);
      fW.set(v.texWeights);
      fSum.set(v.texSum);
      fNear.set(v.texNearest);
      quarter.hidden = !v.allQuarter;
      table.render([...v.taps.map((tap) => ({ tap })), { sum: v.sum }]);
    },
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const near = textureFigure(io, 'nearest');
  const bil = textureFigure(io, 'bilinear');
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', values: { [key]: value } }),
    (key, c) => msg.t(`${key}.${c}` as Parameters<typeof msg.t>[0]),
  );
  const lecture = h('button', { type: 'button' }, msg.t('lecture'));
  lecture.addEventListener('click', () => io.dispatch({ type: 'lecture' }));
  const numbers = numbersPanel();
  const say = h('p', { class: 'current-pixel' });
  host.append(
    h(
      'div',
      { class: 'widget-body tex-magnify' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'tex-pair' }, near.el, bil.el),
        say,
        h('p', { class: 'hint' }, `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`),
        h('p', { class: 'hint' }, msg.t('compare')),
        numbers.el,
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('div', { class: 'button-row' }, lecture),
        h('p', { class: 'note' }, msg.t('convention')),
        h('p', { class: 'hint' }, msg.t('wrapNote')),
      ),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      near.render(v, s);
      bil.render(v, s);
      numbers.render(v);
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      near.destroy();
      bil.destroy();
    },
  };
}

export const textureMagnify = defineModelWidget({ model, liveLabel: () => msg.t('formulas'), view });
