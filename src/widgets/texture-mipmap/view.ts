// The "mip-map pyramid" widget: the levels side by side, built by the box filter texel by texel with the
// lecture's ¼-sum in numbers, the memory series towards 4/3, and a trilinear lookup at a probe.
import { canvasFont, FigureSurface, type Frame } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { model, params, type Action, type State, type View } from './model';
import { msg } from './messages';
import './style.css';

const GAP = 14;
const LABEL = 22;

/** Where each level sits on the canvas: level L at (x, y) with side `size`, texels of `size / width` px. */
interface Layout {
  x: number[];
  y: number;
  size: number[];
  width: number;
  height: number;
}

function layout(cssW: number, levels: number): Layout {
  // Sizes S, S/2, S/4, … plus the gaps fill the width: S (2 − 2^(1−L)) + gaps = cssW.
  const series = 2 - Math.pow(2, 1 - levels);
  const s0 = Math.max(64, Math.min(340, (cssW - GAP * (levels - 1)) / series));
  const x: number[] = [];
  const size: number[] = [];
  let at = 0;
  for (let l = 0; l < levels; l++) {
    x.push(at);
    size.push(s0 / Math.pow(2, l));
    at += s0 / Math.pow(2, l) + GAP;
  }
  return { x, y: LABEL, size, width: cssW, height: LABEL + s0 + 4 };
}

const css = (c: readonly number[]): string =>
  `rgb(${c.map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255)).join(', ')})`;

/** Draws the levels (built texels in colour, the others blank), the current step and the probe. */
function drawPyramid(f: Frame, L: Layout, v: View): void {
  const { ctx: g, palette: pal } = f;
  g.clearRect(0, 0, L.width, L.height);
  g.font = canvasFont(pal, 13, '600');
  g.textBaseline = 'bottom';
  let built = 0;
  v.chain.forEach((tex, l) => {
    const x0 = L.x[l] ?? 0;
    const side = L.size[l] ?? 0;
    const cell = side / tex.width;
    g.fillStyle = pal.fg;
    g.fillText(msg.t('levelLabel', { l, w: tex.width, h: tex.height }), x0, L.y - 4);
    for (let j = 0; j < tex.height; j++) {
      for (let i = 0; i < tex.width; i++) {
        const shown = l === 0 || built < v.frame;
        if (l > 0) built++;
        const o = (j * tex.width + i) * tex.channels;
        g.fillStyle = shown ? css([tex.data[o] ?? 0, tex.data[o + 1] ?? 0, tex.data[o + 2] ?? 0]) : pal.bg2;
        g.fillRect(x0 + i * cell, L.y + (tex.height - 1 - j) * cell, cell, cell);
      }
    }
    g.strokeStyle = pal.border;
    g.lineWidth = 1;
    g.strokeRect(x0, L.y, side, side);
  });
  const c = v.current;
  if (c !== undefined) {
    const below = L.size[c.level - 1] ?? 0;
    const cb = below / (v.chain[c.level - 1]?.width ?? 1);
    const here = L.size[c.level] ?? 0;
    const ch = here / (v.chain[c.level]?.width ?? 1);
    const hb = v.chain[c.level - 1]?.height ?? 1;
    const hh = v.chain[c.level]?.height ?? 1;
    const bx = (L.x[c.level - 1] ?? 0) + 2 * c.i * cb;
    const by = L.y + (hb - 2 - 2 * c.j) * cb;
    const tx = (L.x[c.level] ?? 0) + c.i * ch;
    const ty = L.y + (hh - 1 - c.j) * ch;
    g.lineWidth = 3;
    g.strokeStyle = pal.accent;
    g.strokeRect(bx, by, 2 * cb, 2 * cb);
    g.strokeStyle = pal.accent2;
    g.strokeRect(tx, ty, ch, ch);
    g.beginPath();
    g.moveTo(bx + 2 * cb, by + cb);
    g.lineTo(tx, ty + ch / 2);
    g.stroke();
  }
  // The probe on the two levels the trilinear lookup reads.
  for (const l of new Set([v.trilinear.l0, v.trilinear.l1])) {
    const side = L.size[l] ?? 0;
    const px = (L.x[l] ?? 0) + v.trilinear.u * side;
    const py = L.y + (1 - v.trilinear.v) * side;
    g.strokeStyle = '#000';
    g.lineWidth = 4;
    g.beginPath();
    g.arc(px, py, 6, 0, Math.PI * 2);
    g.stroke();
    g.strokeStyle = '#fff';
    g.lineWidth = 2;
    g.stroke();
  }
}

function pyramidFigure(io: ViewIO<State, Action>) {
  let shown: View | null = null;
  let L: Layout = layout(480, 3);
  const redraw = (): void => {
    if (shown === null) return;
    L = layout(surface.width(), shown.chain.length);
    const f = surface.frame(L.width, L.height);
    if (f !== null) drawPyramid(f, L, shown);
    surface.placeHandles();
  };
  const surface = new FigureSurface({
    label: msg.t('figureLabel', { top: 2, n: 4 }),
    png: () => 'mipmap.png',
    className: 'mip-figure',
    handleClass: 'grid-handle',
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    keyStep: 0.01,
    bigStep: 5,
    toCss: (p) => [
      (L.x[0] ?? 0) + (p[0] ?? 0) * (L.size[0] ?? 0),
      L.y + (1 - (p[1] ?? 0)) * (L.size[0] ?? 0),
    ],
    fromCss: (px, py) => {
      const s = L.size[0] ?? 1;
      return [(px - (L.x[0] ?? 0)) / s, 1 - (py - L.y) / s];
    },
    constrain: (p) => p.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 100) / 100),
    onHandleMove: (_id, p) => io.dispatch({ type: 'probe', u: p[0] ?? 0, v: p[1] ?? 0 }),
    redraw,
  });
  return {
    el: surface.el,
    render(v: View, s: State) {
      shown = v;
      surface.canvas.setAttribute('aria-label', msg.t('figureLabel', { top: v.chain.length - 1, n: s.n }));
      surface.setHandles([
        { id: 'probe', pos: [s.pu, s.pv], label: msg.t('probe', { u: fmt(s.pu, 2), v: fmt(s.pv, 2) }) },
      ]);
      redraw();
    },
    destroy: () => surface.destroy(),
  };
}

function panels() {
  const fBox = new Formula('', true, msg.t('boxTitle'));
  const fMem = new Formula('', true, msg.t('memoryTitle'));
  const fTri = new Formula('', true, msg.t('trilinearTitle'));
  const memText = h('p', {});
  const triText = h('p', {});
  const coreText = h('p', { class: 'hint' });
  const el = h(
    'div',
    {},
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('boxTitle') },
      h('h3', {}, msg.t('boxTitle')),
      fBox.el,
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('trilinearTitle') },
      h('h3', {}, msg.t('trilinearTitle')),
      fTri.el,
      triText,
      coreText,
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('memoryTitle') },
      h('h3', {}, msg.t('memoryTitle')),
      fMem.el,
      memText,
    ),
  );
  const rgb = (c: readonly number[]): string => c.map((x) => fmt(x, 3)).join(', ');
  return {
    el,
    render(v: View) {
      fBox.set(v.texBox);
      fMem.set(v.texMemory);
      fTri.set(v.texTrilinear);
      memText.textContent = msg.t('memoryText', { r: fmt(v.memoryRatio, 4) });
      const t = v.trilinear;
      triText.textContent = msg.t('trilinearText', {
        l0: t.l0,
        l1: t.l1,
        a: rgb(t.b0),
        b: rgb(t.b1),
        c: rgb(t.result),
      });
      coreText.textContent = msg.t('coreCheck', { c: rgb(t.core) });
    },
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const fig = pyramidFigure(io);
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', values: { [key]: value } }),
    (key, c) => msg.t((key === 'pattern' ? `pattern.${c}` : c) as Parameters<typeof msg.t>[0]),
  );
  const say = h('p', { class: 'current-pixel' });
  const info = panels();
  host.append(
    h(
      'div',
      { class: 'widget-body tex-mipmap' },
      h('div', { class: 'widget-figure' }, fig.el, stepper.el, say, info.el),
      h('div', { class: 'widget-side' }, controls.el),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      stepper.setCount(v.count, v.frame);
      fig.render(v, s);
      info.render(v);
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      stepper.destroy();
      fig.destroy();
    },
  };
}

export const textureMipmap = defineModelWidget({ model, liveLabel: () => msg.t('boxTitle'), view });
