// The "Raster images" widget: paint a small framebuffer cell by cell and see where each pixel lives in ImageData.
import '../kit/raster.css';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { PixelGrid } from '../../render/pixelgrid';
import { present } from '../../render/present';
import { shellMsg } from '../../services/messages';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { twoColumns } from '../kit/columns';
import { Formula } from '../kit/formula';
import { Stepper } from '../kit/stepper';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { model, PALETTE, params, type Action, type ColourName, type State, type View } from './model';

const PACKED = PALETTE.map(({ rgba: [r, g, b, a] }) => packRGBA(r, g, b, a));

function colourLabel(name: ColourName): string {
  return msg.t(`c_${name}`);
}

/** The paint grid with its brush, the stepper in memory order and the buttons: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const p0 = io.state().p;
  const grid = new PixelGrid({
    png: () => 'raster-image-grid.png',
    cols: p0.w,
    rows: p0.h,
    label: msg.t('gridLabel', { w: p0.w, h: p0.h }),
    handleHelp: `${msg.t('paintHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  let size = [p0.w, p0.h];
  grid.onCellPointer = (x, y, phase) => {
    if (phase !== 'up') io.dispatch({ type: 'paint', x, y });
  };
  grid.onHandleMove = (_id, x, y) => io.dispatch({ type: 'move', x, y });
  // The brush button paints on click (Enter and Space activate it too).
  grid.el.addEventListener('click', (e) => {
    if (e.target instanceof HTMLElement && e.target.dataset.handle === 'brush') {
      const { x, y } = io.state().p;
      io.dispatch({ type: 'paint', x, y });
    }
  });
  const stepper = new Stepper(p0.w * p0.h, (k) => io.dispatch({ type: 'seekIndex', pixel: k }));
  const clearBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('clear'));
  const fillBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('fill'));
  clearBtn.addEventListener('click', () => io.dispatch({ type: 'clear' }));
  fillBtn.addEventListener('click', () => io.dispatch({ type: 'fill' }));
  const el = h(
    'div',
    { class: 'widget-figure' },
    grid.el,
    stepper.el,
    h('div', { class: 'button-row' }, clearBtn, fillBtn),
    h('p', { class: 'hint' }, msg.t('paintHelp')),
  );

  /** The cells into the grid (and the preview's framebuffer, canvas rows counting down). */
  function render(v: View, _s: State, preview?: Framebuffer): void {
    if (size[0] !== v.w || size[1] !== v.h) {
      size = [v.w, v.h];
      grid.setSize(v.w, v.h);
      grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { w: v.w, h: v.h }));
    }
    stepper.setCount(v.w * v.h, v.pixel);
    for (let y = 0; y < v.h; y++) {
      for (let x = 0; x < v.w; x++) {
        const c = PACKED[v.cells[y * v.w + x] ?? 0] ?? 0;
        grid.setCell(x, y, c);
        preview?.set(x, v.h - 1 - y, c);
      }
    }
    grid.highlights = [{ x: v.x, y: v.y, kind: 'cursor' }];
    grid.setHandles([{ id: 'brush', x: v.x, y: v.y, label: msg.t('cursorHandle', { x: v.x, y: v.y }) }]);
    grid.render();
  }

  return { el, render, destroy: () => (stepper.destroy(), grid.destroy()) };
}

/** The controls, the brush cell's address and the real-size preview: the side column. */
function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state().p,
    (key, value) => {
      const { x, y } = io.state().p;
      if (key === 'w' || key === 'h') io.dispatch({ type: 'resize', [key]: Number(value) });
      else if (key === 'ink') io.dispatch({ type: 'ink', ink: value as ColourName });
      else if (key === 'x') io.dispatch({ type: 'move', x: Number(value), y });
      else if (key === 'y') io.dispatch({ type: 'move', x, y: Number(value) });
    },
    (_k, c) => colourLabel(c as ColourName),
  );
  const info = { coords: h('dd'), row: h('dd'), index: h('dd'), bytes: h('dd') };
  const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  const formula = new Formula();
  const painted = h('p', { class: 'painted' });
  const preview = h('canvas', { class: 'preview', role: 'img', 'aria-label': msg.t('previewLabel') });
  const dl = h('dl', { class: 'facts' });
  for (const k of ['coords', 'row', 'index', 'bytes'] as const) dl.append(h('dt', {}, msg.t(k)), info[k]);
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('cellInfo') },
      h('h3', {}, msg.t('cellInfo'), ' ', swatch),
      dl,
      formula.el,
      painted,
    ),
    h('p', { class: 'note' }, msg.t('convention'), ' ', msg.t('walk')),
    h('figure', { class: 'preview-figure' }, preview, h('figcaption', {}, msg.t('preview'))),
  );

  function render(v: View, s: State, fb: Framebuffer): void {
    controls.set(s.p);
    // The link's cells were cut to the size: said until the first action.
    if (v.cut) io.message.show(msg.t('cellsBad'));
    preview.width = v.w;
    preview.height = v.h;
    const g = preview.getContext('2d');
    if (g !== null) present(g, fb);
    for (const k of ['coords', 'row', 'index', 'bytes'] as const) info[k].textContent = v[k];
    swatch.className = `swatch swatch-${v.colour}`;
    formula.set(v.tex);
    painted.textContent = v.painted;
  }

  return { el, render, fail: (s: State) => controls.set(s.p) };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const fig = figure(io);
  const aside = side(io);
  let fb = new Framebuffer(1, 1);
  // The preview's framebuffer follows the image's size; the figure fills it while it draws the grid.
  const withPreview = (v: View): Framebuffer => {
    if (fb.width !== v.w || fb.height !== v.h) fb = new Framebuffer(v.w, v.h);
    return fb;
  };
  return twoColumns(
    host,
    { el: fig.el, render: (v, s) => fig.render(v, s, withPreview(v)), destroy: fig.destroy },
    { el: aside.el, render: (v, s) => aside.render(v, s, withPreview(v)), fail: aside.fail },
    (v) => v.say,
  );
}

export const rasterImages = defineModelWidget({ model, liveLabel: () => msg.t('cellInfo'), view });
