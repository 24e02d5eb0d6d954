// The "alpha blending" widget: three translucent discs composited by the core in a reorderable order, the
// probe's layer-by-layer blend in numbers, the result of all six orders, and premultiplied "over" both ways.
import './style.css';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { present } from '../../render/present';
import { clamp, FigureSurface, fitCanvas } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h, replace } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import {
  DISCS,
  model,
  NAMES,
  params,
  rgbText,
  type Action,
  type Name,
  type OrderResult,
  type State,
  type View,
} from './model';

/** The picture's resolution (cells of the unit square); enlarged with smoothing to the canvas. */
const IMG = 200;

/** Per cell of the picture its coverage mask (bit k = disc k): fixed, so computed once. */
const MASKS = (() => {
  const m = new Uint8Array(IMG * IMG);
  for (let row = 0; row < IMG; row++) {
    const y = 1 - (row + 0.5) / IMG;
    for (let col = 0; col < IMG; col++) {
      const x = (col + 0.5) / IMG;
      let mask = 0;
      NAMES.forEach((n, k) => {
        if (Math.hypot(x - DISCS[n].x, y - DISCS[n].y) <= DISCS[n].r) mask |= 1 << k;
      });
      m[row * IMG + col] = mask;
    }
  }
  return m;
})();

const css = (c: { r: number; g: number; b: number }): string =>
  `rgb(${[c.r, c.g, c.b].map((v) => Math.round(clamp(v, 0, 1) * 255)).join(', ')})`;

function discFigure(io: ViewIO<State, Action>) {
  const fb = new Framebuffer(IMG, IMG);
  const small = document.createElement('canvas');
  small.width = IMG;
  small.height = IMG;
  const packed = new Uint32Array(8);
  let shown: View | null = null;
  let side = 320;
  const surface: FigureSurface = new FigureSurface({
    label: msg.t('figureLabel', { o: 'A, B, C' }),
    png: () => 'blending.png',
    className: 'blend-figure',
    handleClass: 'grid-handle',
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    keyStep: 0.01,
    bigStep: 5,
    toCss: (p) => [(p[0] ?? 0) * side, (1 - (p[1] ?? 0)) * side],
    fromCss: (px, py) => [px / side, 1 - py / side],
    constrain: (p) => p.map((v) => Math.round(clamp(v, 0, 1) * 100) / 100),
    onHandleMove: (_id, p) => io.dispatch({ type: 'probe', x: p[0] ?? 0, y: p[1] ?? 0 }),
    redraw: () => draw(),
  });
  function draw(): void {
    const v = shown;
    if (v === null) return;
    side = Math.min(420, surface.width(320));
    const f = surface.frame(side, side);
    if (f === null) return;
    for (let m = 0; m < 8; m++) {
      const c = v.regionColours[m] ?? v.bg;
      packed[m] = packColor(c.r, c.g, c.b, 1);
    }
    const out = fb.color;
    for (let i = 0; i < MASKS.length; i++) out[i] = packed[MASKS[i] ?? 0] ?? 0;
    const sctx = small.getContext('2d');
    if (sctx !== null) {
      present(sctx, fb);
      f.ctx.imageSmoothingEnabled = true;
      f.ctx.drawImage(small, 0, 0, side, side);
    }
    // The discs' outlines and names.
    f.ctx.strokeStyle = f.palette.border;
    f.ctx.lineWidth = 1;
    f.ctx.font = '600 15px system-ui, sans-serif';
    f.ctx.fillStyle = '#111';
    for (const n of NAMES) {
      const d = DISCS[n];
      f.ctx.beginPath();
      f.ctx.arc(d.x * side, (1 - d.y) * side, d.r * side, 0, 2 * Math.PI);
      f.ctx.stroke();
      const lx = d.x + (d.x - 0.5) * 1.2;
      const ly = d.y + (d.y - 0.52) * 1.2;
      f.ctx.fillStyle = v.bg.r < 0.4 ? '#fff' : '#111';
      f.ctx.fillText(n, lx * side - 5, (1 - ly) * side + 5);
    }
    surface.placeHandles();
  }
  return {
    el: surface.el,
    render(v: View, s: State) {
      shown = v;
      surface.canvas.setAttribute('aria-label', msg.t('figureLabel', { o: msg.t(s.order) }));
      surface.setHandles([
        { id: 'probe', pos: [s.px, s.py], label: msg.t('probe', { x: fmt(s.px, 2), y: fmt(s.py, 2) }) },
      ]);
      draw();
    },
    destroy: () => surface.destroy(),
  };
}

function swatches() {
  const canvas = h('canvas', { class: 'blend-swatches', role: 'img' });
  return {
    el: canvas,
    render(orders: OrderResult[]) {
      const w = 6 * 64;
      const hh = 56;
      const scale = fitCanvas(canvas, w, hh).scale;
      const g = canvas.getContext('2d');
      if (g === null) return;
      g.setTransform(scale, 0, 0, scale, 0, 0);
      g.clearRect(0, 0, w, hh);
      const fg = getComputedStyle(canvas).color;
      orders.forEach((o, i) => {
        g.fillStyle = css(o.colour);
        g.fillRect(i * 64 + 4, 0, 56, 36);
        g.strokeStyle = fg;
        g.lineWidth = o.current ? 3 : 1;
        g.strokeRect(i * 64 + 4, 0, 56, 36);
        g.fillStyle = fg;
        g.font = `${o.current ? '700' : '400'} 13px system-ui, sans-serif`;
        g.textAlign = 'center';
        g.fillText(o.order, i * 64 + 32, 52);
      });
      canvas.setAttribute(
        'aria-label',
        msg.t('ordersLabel', { list: orders.map((o) => `${o.order}: ${rgbText(o.colour)}`).join('; ') }),
      );
    },
  };
}

function figure(io: ViewIO<State, Action>) {
  const fig = discFigure(io);
  const say = h('p', { class: 'current-pixel' });
  const stack = h('ol', { class: 'blend-stack', 'aria-label': msg.t('stackTitle') });
  const sw = swatches();
  const distinct = h('p', {});
  const table = new DataTable<OrderResult>(
    [
      {
        header: () => msg.t('colOrder'),
        cell: (o) => (o.current ? msg.t('current', { o: o.order }) : o.order),
      },
      { header: () => msg.t('colColour'), cell: (o) => rgbText(o.colour), numeric: true },
    ],
    msg.t('ordersTitle'),
  );
  const el = h(
    'div',
    { class: 'widget-figure' },
    fig.el,
    say,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('stackTitle') },
      h('h3', {}, msg.t('stackTitle')),
      stack,
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('ordersTitle') },
      h('h3', {}, msg.t('ordersTitle')),
      sw.el,
      distinct,
      table.el,
    ),
  );
  const layerItem = (n: Name, k: number, alpha: number): HTMLElement => {
    const fwd = h(
      'button',
      { type: 'button', class: 'secondary', disabled: k === 2 },
      msg.t('frontOf', { n }),
    );
    const back = h(
      'button',
      { type: 'button', class: 'secondary', disabled: k === 0 },
      msg.t('backOf', { n }),
    );
    fwd.addEventListener('click', () => io.dispatch({ type: 'shift', layer: n, by: 1 }));
    back.addEventListener('click', () => io.dispatch({ type: 'shift', layer: n, by: -1 }));
    return h('li', {}, h('span', {}, msg.t('layerLine', { n, a: fmt(alpha, 2) })), ' ', back, ' ', fwd);
  };
  let lastOrder = '';
  return {
    el,
    render(v: View, s: State) {
      fig.render(v, s);
      say.textContent = v.say;
      // Rebuilt only when the order or an opacity changes, so a focused button survives other updates.
      const sig = v.stack.map((l) => `${l.name}${l.alpha}`).join();
      if (sig !== lastOrder) {
        const focused = document.activeElement?.textContent ?? null;
        replace(stack, ...v.stack.map((l, k) => layerItem(l.name, k, l.alpha)));
        if (focused !== null) {
          const again = [...stack.querySelectorAll('button')].find(
            (b) => b.textContent === focused && !b.disabled,
          );
          again?.focus();
        }
        lastOrder = sig;
      }
      sw.render(v.orders);
      table.render(
        v.orders,
        v.orders.findIndex((o) => o.current),
      );
      distinct.textContent = v.distinct > 1 ? msg.t('distinct', { d: v.distinct }) : msg.t('distinctOne');
    },
    destroy: () => fig.destroy(),
  };
}

function side(io: ViewIO<State, Action>) {
  const controls = setControls(params, msg, io);
  const fSteps = new Formula('', true, msg.t('stepsTitle'));
  const fPre = new Formula('', true, msg.t('premulTitle'));
  const preText = h('p', {});
  const preCheck = h('p', { class: 'hint' });
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('stepsTitle') },
      h('h3', {}, msg.t('stepsTitle')),
      fSteps.el,
    ),
    watchOut(msg.t('watchOrder')),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('premulTitle') },
      h('h3', {}, msg.t('premulTitle')),
      fPre.el,
      preText,
      preCheck,
    ),
  );
  const rgba = (c: { r: number; g: number; b: number; a: number }): string =>
    `${rgbText(c)}; α ${fmt(c.a, 3)}`;
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fSteps.set(v.texSteps);
      fPre.set(v.texPremul);
      replace(preText, ...rich(msg.t('premulText', { l: rgba(v.premul.left), r: rgba(v.premul.right) })));
      preCheck.textContent = msg.t('straightNote', { c: rgbText(v.premul.straight) });
    },
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const visibilityBlending = defineModelWidget({ model, liveLabel: () => msg.t('stepsTitle'), view });
