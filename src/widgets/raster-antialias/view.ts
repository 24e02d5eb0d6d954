// The "Antialiased lines" widget: one line aliased and with Wu's antialiasing, intensities per pixel, zoomed and at real size.
import '../kit/raster.css';
import type { Pixel } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Overlay } from '../../render/pixelgrid';
import { present } from '../../render/present';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { aaModel, H, params, W, type AaColumn, type AaModel, type Params } from './model';

/** Ink with the pixel's intensity as coverage (alpha), so it reads on light and dark backgrounds alike. */
function ink(intensity: number): number {
  return packRGBA(37, 99, 235, Math.round(255 * intensity));
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let model: AaModel | null = null;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('wu'));
  const help = `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`;
  const gA = new PixelGrid({ cols: W, rows: H, label: '', handleHelp: help, maxCell: 40 });
  const gW = new PixelGrid({ cols: W, rows: H, label: '', handleHelp: help, maxCell: 40 });
  const fbA = new Framebuffer(W, H);
  const fbW = new Framebuffer(W, H);
  const prevA = h('canvas', {
    class: 'preview',
    width: W,
    height: H,
    role: 'img',
    'aria-label': msg.t('previewAliased'),
  });
  const prevW = h('canvas', {
    class: 'preview',
    width: W,
    height: H,
    role: 'img',
    'aria-label': msg.t('previewWu'),
  });
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => update({ ...p, [key]: Number(value) }),
  );
  const roundedText = h('p', {});
  const zeroText = h('p', { class: 'note', hidden: true }, msg.t('zero'));
  const table = new DataTable<AaColumn>(
    [
      {
        header: () => msg.t('colMajor', { major: model?.steep === true ? 'y' : 'x' }),
        cell: (c) => fmt(c.major),
        numeric: true,
      },
      {
        header: () => msg.t('colPixels'),
        cell: (c) => c.pixels.map((q) => `(${fmt(q.x)}, ${fmt(q.y)}): ${fmt(q.intensity)}`).join('; '),
      },
      { header: () => msg.t('colSum'), cell: (c) => fmt(c.sum), numeric: true },
    ],
    msg.t('table'),
  );

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h(
          'div',
          { class: 'raster-pair raster-stack' },
          h('figure', {}, h('figcaption', {}, msg.t('aliased')), gA.el),
          h('figure', {}, h('figcaption', {}, msg.t('wu')), gW.el),
        ),
        h(
          'figure',
          { class: 'preview-figure' },
          h('div', { class: 'button-row' }, prevA, prevW),
          h('figcaption', {}, msg.t('preview')),
        ),
        h('section', { class: 'panel', 'aria-label': msg.t('table') }, table.el),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('p', { class: 'note' }, msg.t('sum')),
        roundedText,
        zeroText,
      ),
    ),
    message.el,
    live.el,
  );

  const onMove = (id: string, x: number, y: number): void => {
    update(id === 'start' ? { ...p, x0: x, y0: y } : { ...p, x1: x, y1: y });
  };
  gA.onHandleMove = onMove;
  gW.onHandleMove = onMove;

  function update(next: Params): void {
    p = next;
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function handles(g: PixelGrid, name: string): void {
    g.setHandles([
      {
        id: 'start',
        x: p.x0,
        y: p.y0,
        step: 0.5,
        label: msg.t('handleStart', { x: fmt(p.x0), y: fmt(p.y0), grid: name }),
      },
      {
        id: 'end',
        x: p.x1,
        y: p.y1,
        step: 0.5,
        label: msg.t('handleEnd', { x: fmt(p.x1), y: fmt(p.y1), grid: name }),
      },
    ]);
  }

  function draw(): void {
    model = message.guard(() => aaModel(p)) ?? null;
    const m = model;
    gA.fb.clear(0);
    gW.fb.clear(0);
    fbA.clear(0);
    fbW.clear(0);
    const labels: Overlay[] = [];
    if (m !== null) {
      const put = (fb: Framebuffer, [x, y]: Pixel, c: number): void => fb.set(x, H - 1 - y, c);
      for (const q of m.aliased) {
        gA.setCell(q[0], q[1], ink(1));
        put(fbA, q, ink(1));
      }
      for (const q of m.wu) {
        gW.setCell(q.x, q.y, ink(q.intensity));
        put(fbW, [q.x, q.y], ink(q.intensity));
        labels.push({
          kind: 'label',
          at: [q.x - 0.42, q.y - 0.3],
          text: fmt(q.intensity, 2).replace(/^0\./, '.'),
        });
      }
    }
    const seg: Overlay = { kind: 'segment', a: [p.x0, p.y0], b: [p.x1, p.y1], style: 'edge' };
    gA.overlays = [seg];
    gW.overlays = [seg, ...labels];
    const vals = { x0: fmt(p.x0), y0: fmt(p.y0), x1: fmt(p.x1), y1: fmt(p.y1) };
    gA.canvas.setAttribute('aria-label', msg.t('gridAliased', vals));
    gW.canvas.setAttribute('aria-label', msg.t('gridWu', vals));
    handles(gA, msg.t('aliased'));
    handles(gW, msg.t('wu'));
    gA.render();
    gW.render();
    for (const [c, fb] of [
      [prevA, fbA],
      [prevW, fbW],
    ] as const) {
      const g = c.getContext('2d');
      if (g !== null) present(g, fb);
    }
    if (m === null) return;
    table.render(m.columns);
    roundedText.textContent = msg.t('rounded', {
      x0: fmt(Math.round(p.x0)),
      y0: fmt(Math.round(p.y0)),
      x1: fmt(Math.round(p.x1)),
      y1: fmt(Math.round(p.y1)),
    });
    zeroText.hidden = !(p.x0 === p.x1 && p.y0 === p.y1);
    live.say(msg.t('say', { n: m.wu.length, c: m.columns.length, m: m.aliased.length }));
  }

  draw();
  return {
    destroy: () => {
      gA.destroy();
      gW.destroy();
      live.destroy();
    },
  };
}

export const rasterAntialias = defineWidget({ params, mount });
