// The "Raster images" widget: paint a small framebuffer cell by cell and see where each pixel lives in ImageData.
import { pixelAddress } from '../../core';
import { Framebuffer, packRGBA, unpackRGBA } from '../../render/framebuffer';
import { PixelGrid } from '../../render/pixelgrid';
import { present } from '../../render/present';
import { shellMsg } from '../../services/messages';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { fitCells, PALETTE, params, reduce, type Action, type ColourName, type State } from './model';

const PACKED = PALETTE.map(({ rgba: [r, g, b, a] }) => packRGBA(r, g, b, a));

function colourLabel(name: ColourName): string {
  return msg.t(`c_${name}`);
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  const fitted = fitCells(ctx.values.cells, ctx.values.w, ctx.values.h);
  let state: State = { p: { ...ctx.values, cells: fitted.cells } };
  // A brush outside a smaller image moves inside it.
  state = reduce(state, { type: 'move', x: state.p.x, y: state.p.y });

  const message = new MessageArea();
  const live = new LiveRegion(msg.t('cellInfo'));
  const grid = new PixelGrid({
    png: () => 'raster-image-grid.png',
    cols: state.p.w,
    rows: state.p.h,
    label: msg.t('gridLabel', { w: state.p.w, h: state.p.h }),
    handleHelp: `${msg.t('paintHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  const preview = h('canvas', { class: 'preview', role: 'img', 'aria-label': msg.t('previewLabel') });
  let previewFb = new Framebuffer(state.p.w, state.p.h);

  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    state.p,
    (key, value) => {
      if (key === 'w' || key === 'h') dispatch({ type: 'resize', [key]: Number(value) });
      else if (key === 'ink') dispatch({ type: 'ink', ink: value as ColourName });
      else if (key === 'x') dispatch({ type: 'move', x: Number(value), y: state.p.y });
      else if (key === 'y') dispatch({ type: 'move', x: state.p.x, y: Number(value) });
    },
    (_k, c) => colourLabel(c as ColourName),
  );

  const stepper = new Stepper(
    state.p.w * state.p.h,
    (k) => dispatch({ type: 'seekIndex', pixel: k }, false),
    pixelAddress(state.p.x, state.p.y, state.p.w, state.p.h).pixel,
  );

  const info = {
    coords: h('dd'),
    row: h('dd'),
    index: h('dd'),
    bytes: h('dd'),
  };
  const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  const formula = new Formula();
  const painted = h('p', { class: 'painted' });

  const clearBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('clear'));
  const fillBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('fill'));
  clearBtn.addEventListener('click', () => dispatch({ type: 'clear' }));
  fillBtn.addEventListener('click', () => dispatch({ type: 'fill' }));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        grid.el,
        stepper.el,
        h('div', { class: 'button-row' }, clearBtn, fillBtn),
        h('p', { class: 'hint' }, msg.t('paintHelp')),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('cellInfo') },
          h('h3', {}, msg.t('cellInfo'), ' ', swatch),
          h(
            'dl',
            { class: 'facts' },
            h('dt', {}, msg.t('coords')),
            info.coords,
            h('dt', {}, msg.t('row')),
            info.row,
            h('dt', {}, msg.t('index')),
            info.index,
            h('dt', {}, msg.t('bytes')),
            info.bytes,
          ),
          formula.el,
          painted,
        ),
        h('p', { class: 'note' }, msg.t('convention'), ' ', msg.t('walk')),
        h('figure', { class: 'preview-figure' }, preview, h('figcaption', {}, msg.t('preview'))),
      ),
    ),
    message.el,
    live.el,
  );
  if (fitted.changed) message.show(msg.t('cellsBad'));

  grid.onCellPointer = (x, y, phase) => {
    if (phase !== 'up') dispatch({ type: 'paint', x, y });
  };
  grid.onHandleMove = (_id, x, y) => dispatch({ type: 'move', x, y });

  function dispatch(a: Action, syncStepper = true): void {
    const before = state;
    state = reduce(state, a);
    if (state.p !== before.p) ctx.setParams(state.p);
    if (state.p.w !== before.p.w || state.p.h !== before.p.h) {
      grid.setSize(state.p.w, state.p.h);
      grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { w: state.p.w, h: state.p.h }));
      previewFb = new Framebuffer(state.p.w, state.p.h);
      stepper.setCount(state.p.w * state.p.h);
    }
    controls.set(state.p);
    if (syncStepper) {
      const addr = pixelAddress(state.p.x, state.p.y, state.p.w, state.p.h);
      if (addr.pixel !== stepper.cursor) stepper.setCount(state.p.w * state.p.h, addr.pixel);
    }
    draw();
  }

  function draw(): void {
    const { w, h: hh, cells, x: cx, y: cy } = state.p;
    for (let y = 0; y < hh; y++) {
      for (let x = 0; x < w; x++) {
        const c = PACKED[cells[y * w + x] ?? 0] ?? 0;
        grid.setCell(x, y, c);
        previewFb.set(x, hh - 1 - y, c);
      }
    }
    grid.highlights = [{ x: cx, y: cy, kind: 'cursor' }];
    grid.setHandles([{ id: 'brush', x: cx, y: cy, label: msg.t('cursorHandle', { x: cx, y: cy }) }]);
    grid.render();
    preview.width = w;
    preview.height = hh;
    const pctx = preview.getContext('2d');
    if (pctx !== null) present(pctx, previewFb);

    message.guard(() => {
      const addr = pixelAddress(cx, cy, w, hh);
      const idx = cells[cy * w + cx] ?? 0;
      const [r, g, b, a] = unpackRGBA(PACKED[idx] ?? 0);
      const name = colourLabel(PALETTE[idx]?.name ?? 'empty');
      info.coords.textContent = `(${cx}, ${cy})`;
      info.row.textContent = `${hh} − 1 − ${cy} = ${addr.row}`;
      info.index.textContent = `4 · (${addr.row} · ${w} + ${cx}) = ${addr.byte}`;
      info.bytes.textContent = `[${addr.byte}…${addr.byte + 3}] = ${r}, ${g}, ${b}, ${a}`;
      swatch.className = `swatch swatch-${PALETTE[idx]?.name ?? 'empty'}`;
      formula.set(
        `i = 4\\cdot(\\underbrace{(h-1-y)}_{\\text{row}}\\cdot w + x) = 4\\cdot((${hh}-1-${cy})\\cdot ${w} + ${cx}) = ${addr.byte}`,
      );
      const n = cells.reduce((acc, c) => acc + (c !== 0 ? 1 : 0), 0);
      const paintedText = msg.t('painted', { n, total: w * hh });
      painted.textContent = paintedText;
      live.say(
        msg.t('say', {
          x: cx,
          y: cy,
          color: name,
          r,
          g,
          b,
          a,
          i: addr.byte,
          j: addr.byte + 3,
          painted: paintedText,
        }),
      );
    });
  }

  // The brush button paints on click (Enter and Space activate it too).
  grid.el.addEventListener('click', (e) => {
    if (e.target instanceof HTMLElement && e.target.dataset.handle === 'brush') {
      dispatch({ type: 'paint', x: state.p.x, y: state.p.y });
    }
  });

  draw();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      grid.destroy();
      live.destroy();
    },
  };
}

export const rasterImages = defineWidget({ params, mount });
