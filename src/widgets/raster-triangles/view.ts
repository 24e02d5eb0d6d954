// The "Triangles with edge functions" widget: the 3D pipeline's rasteriser, its edge functions, the fill rule on a shared edge, barycentrics.
import '../kit/raster.css';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { h, replace } from '../kit/dom';
import { rich } from '../kit/richtext';
import { ParamControls } from '../kit/controls';
import { twoColumns } from '../kit/columns';
import { Formula } from '../kit/formula';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { gridLabel, H, model, params, W, type Action, type HandleId, type State, type View } from './model';

const FIRST = packRGBA(37, 99, 235, 255);
const SECOND = packRGBA(234, 88, 12, 255);
const TINT = packRGBA(22, 163, 74, 70);

/** The outlines, corner labels and handles of both triangles and the probe (drawn with or without pixels). */
function outline(grid: PixelGrid, p: State, overlays: Overlay[]): void {
  const verts: [string, number, number][] = [
    ['A', p.ax, p.ay],
    ['B', p.bx, p.by],
    ['C', p.cx, p.cy],
  ];
  overlays.push({ kind: 'polygon', points: verts.map(([, x, y]) => [x, y]), style: 'edge' });
  if (p.pair) {
    const pts: [number, number][] = [
      [p.bx, p.by],
      [p.ax, p.ay],
      [p.dx, p.dy],
    ];
    overlays.push({ kind: 'polygon', points: pts, style: 'muted' });
    verts.push(['D', p.dx, p.dy]);
  }
  for (const [v, x, y] of verts) overlays.push({ kind: 'label', at: [x + 0.25, y + 0.25], text: v });
  grid.setHandles([
    ...verts.map(([v, x, y]) => ({ id: v.toLowerCase(), x, y, label: msg.t('handle', { v, x, y }) })),
    { id: 'p', x: p.px, y: p.py, label: msg.t('probeHandle', { x: p.px, y: p.py }) },
  ]);
}

/** The grid's pixels: the chosen edge's half-plane, both triangles, pixels set twice and samples on AB. */
function paintPixels(grid: PixelGrid, v: View, highlights: Highlight[], overlays: Overlay[]): void {
  const f = v.chosen;
  if (f !== undefined) {
    for (let y = 0; y < H; y++)
      for (let x = 0; x < W; x++) if (f.A * x + f.B * y + f.C > 0) grid.setCell(x, y, TINT);
    overlays.push({ kind: 'arrow', from: f.from, to: f.to, style: 'good', label: `E_${f.name}` });
  }
  for (const [x, y] of v.pixels2) grid.setCell(x, y, SECOND);
  for (const [x, y] of v.pixels1) grid.setCell(x, y, FIRST);
  for (const [x, y] of v.twice) highlights.push({ x, y, kind: 'diff' });
  for (const s of v.onShared) highlights.push({ x: s.p[0], y: s.p[1], kind: 'mark' });
}

/** The grid with its handles and the probe under the pointer, and the panels: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const grid = new PixelGrid({
    png: () => 'triangles.png',
    cols: W,
    rows: H,
    label: '',
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  grid.onHandleMove = (id, x, y) => io.dispatch({ type: 'handle', id: id as HandleId, x, y });
  const probeAt = (e: PointerEvent): void => {
    const c = grid.cellAt(e.clientX, e.clientY);
    if (c !== null) io.dispatch({ type: 'handle', id: 'p', x: c[0], y: c[1] });
  };
  grid.canvas.addEventListener('pointermove', (e) => {
    if (e.buttons !== 0 && e.pointerType === 'mouse') return;
    probeAt(e);
  });
  grid.canvas.addEventListener('pointerdown', probeAt);
  const windingText = h('p', {});
  const edgeList = h('ul', { class: 'scan-spans' });
  const sharedText = h('p', {});
  const countText = h('p', {});
  const probeTitle = h('h3', {});
  const probeText = h('p', { class: 'current-pixel' });
  const fEdges = new Formula('', true, msg.t('edges'));
  const fBary = new Formula('', true, msg.t('probe', { x: '', y: '' }));
  const el = h(
    'div',
    { class: 'widget-figure' },
    grid.el,
    h('p', { class: 'hint' }, msg.t('legend')),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('probe', { x: '', y: '' }) },
      probeTitle,
      probeText,
      fBary.el,
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('edges') },
      h('h3', {}, msg.t('edges')),
      windingText,
      fEdges.el,
      edgeList,
    ),
    h('p', { class: 'note' }, msg.t('rule')),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('sharedTitle') },
      h('h3', {}, msg.t('sharedTitle')),
      sharedText,
      countText,
    ),
  );

  function draw(s: State, v: View | null): void {
    grid.fb.clear(0);
    const highlights: Highlight[] = [];
    const overlays: Overlay[] = [];
    if (v !== null) paintPixels(grid, v, highlights, overlays);
    highlights.push({ x: s.px, y: s.py, kind: 'cursor' });
    outline(grid, s, overlays);
    grid.highlights = highlights;
    grid.overlays = overlays;
    grid.canvas.setAttribute('aria-label', gridLabel(s));
    grid.render();
  }

  function render(v: View, s: State): void {
    // A collinear triangle is valid input that covers nothing: say so in the message area.
    if (v.degenerate) io.message.show(msg.t('degenerate'));
    draw(s, v);
    windingText.textContent = v.winding;
    fEdges.set(v.texEdges);
    replace(edgeList, ...v.owned.map((t) => h('li', {}, t)));
    sharedText.textContent = v.shared;
    countText.textContent = v.counts;
    probeTitle.textContent = v.probeTitle;
    replace(probeText, ...rich(v.probeText));
    fBary.set(v.texBary);
  }

  return { el, render, fail: (s: State) => draw(s, null), destroy: () => grid.destroy() };
}

function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value }),
    (_k, c) => msg.t(`e_${c as 'none' | 'AB' | 'BC' | 'CA'}`),
  );
  const set = (_v: View, s: State): void => controls.set(s);
  return {
    el: h('div', { class: 'widget-side' }, controls.el),
    render: set,
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterTriangles = defineModelWidget({ model, liveLabel: () => msg.t('edges'), view });
