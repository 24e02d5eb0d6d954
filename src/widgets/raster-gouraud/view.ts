// The "Gouraud along the scanline" widget: vertex colours blended down the edges and across each span, pixel by pixel.
import '../kit/raster.css';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Overlay } from '../../render/pixelgrid';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { Stepper } from '../kit/stepper';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import {
  H,
  model,
  params,
  W,
  type Action,
  type ColourName,
  type State,
  type Vertex,
  type View,
} from './model';

/** The triangle's outline, its corner labels and handles (drawn with or without pixels). */
function triangle(grid: PixelGrid, s: State): Overlay[] {
  const verts: [string, number, number][] = [
    ['A', s.ax, s.ay],
    ['B', s.bx, s.by],
    ['C', s.cx, s.cy],
  ];
  grid.setHandles(
    verts.map(([v, x, y]) => ({ id: v.toLowerCase(), x, y, label: msg.t('handle', { v, x, y }) })),
  );
  const out: Overlay[] = [{ kind: 'polygon', points: verts.map(([, x, y]) => [x, y]), style: 'edge' }];
  for (const [v, x, y] of verts) out.push({ kind: 'label', at: [x + 0.25, y + 0.25], text: v });
  return out;
}

/** The grid, the stepper, the current pixel and the two interpolations: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const grid = new PixelGrid({
    png: () => 'gouraud.png',
    cols: W,
    rows: H,
    label: '',
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  let shown: View | null = null;
  grid.onHandleMove = (id, x, y) => io.dispatch({ type: 'vertex', v: id as Vertex, x, y });
  grid.canvas.addEventListener('click', (e) => {
    const c = grid.cellAt(e.clientX, e.clientY);
    const i = c === null || shown === null ? -1 : shown.pixels.findIndex((q) => q.x === c[0] && q.y === c[1]);
    if (i >= 0) io.dispatch({ type: 'seek', to: i });
  });
  const current = h('p', { class: 'current-pixel' });
  const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  const leftText = h('li', {});
  const rightText = h('li', {});
  const fEdges = new Formula('', true, msg.t('edges'));
  const fSpan = new Formula('', true, msg.t('span'));
  const el = h(
    'div',
    { class: 'widget-figure' },
    grid.el,
    stepper.el,
    h('p', { class: 'current-row' }, swatch, ' ', current),
    h('p', { class: 'hint' }, msg.t('legend')),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('edges') },
      h('h3', {}, msg.t('edges')),
      h('ul', { class: 'scan-spans' }, leftText, rightText),
      fEdges.el,
    ),
    h('section', { class: 'panel', 'aria-label': msg.t('span') }, h('h3', {}, msg.t('span')), fSpan.el),
  );

  function render(v: View, s: State): void {
    shown = v;
    stepper.setCount(v.count, v.frame);
    grid.fb.clear(0);
    v.pixels.forEach((q, i) => {
      const [r, g, b] = v.bytes[i] ?? [0, 0, 0];
      grid.setCell(q.x, q.y, packRGBA(r, g, b, 255));
    });
    const cur = v.cur;
    grid.highlights = [{ x: cur.x, y: cur.y, kind: 'current' }];
    grid.overlays = triangle(grid, s);
    grid.overlays.push(
      { kind: 'hline', y: cur.y, style: 'scan' },
      { kind: 'point', p: [cur.left.x, cur.y], style: 'accent' },
      { kind: 'point', p: [cur.right.x, cur.y], style: 'accent' },
    );
    grid.canvas.setAttribute('aria-label', v.gridLabel);
    grid.render();
    const [r, g, b] = v.curBytes;
    current.textContent = v.current;
    swatch.style.background = `rgb(${r}, ${g}, ${b})`;
    leftText.textContent = v.leftText;
    rightText.textContent = v.rightText;
    fEdges.set(v.texEdges);
    fSpan.set(v.texSpan);
  }

  function fail(s: State): void {
    shown = null;
    stepper.setCount(1, 0);
    grid.fb.clear(0);
    grid.highlights = [];
    grid.overlays = triangle(grid, s);
    grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { ...s, x: '–', y: '–' }));
    grid.render();
    current.textContent = '';
    leftText.textContent = '';
    rightText.textContent = '';
    fEdges.set('');
    fSpan.set('');
  }

  return { el, render, fail, destroy: () => (stepper.destroy(), grid.destroy()) };
}

/** The controls and the explanation: the side column. */
function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => {
      if (key === 'ca' || key === 'cb' || key === 'cc')
        io.dispatch({ type: 'colour', key, colour: value as ColourName });
      else if (key !== 's') io.dispatch({ type: 'coord', key, value: Number(value) });
    },
    (_k, c) => msg.t(`c_${c as ColourName}`),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('p', { class: 'note' }, ...rich(msg.t('explain'))),
  );
  const set = (_v: View, s: State): void => controls.set(s);
  return { el, render: set, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterGouraud = defineModelWidget({ model, liveLabel: () => msg.t('pixel'), view });
