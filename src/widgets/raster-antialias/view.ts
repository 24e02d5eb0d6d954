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
import { twoColumns } from '../kit/columns';
import { endsMoved } from '../kit/ends';
import { setEndHandles } from '../kit/endhandles';
import { DataTable } from '../kit/table';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { H, model, params, W, type AaColumn, type Action, type State, type View } from './model';

/** Ink with the pixel's intensity as coverage (alpha), so it reads on light and dark backgrounds alike. */
function ink(intensity: number): number {
  return packRGBA(37, 99, 235, Math.round(255 * intensity));
}

function preview(label: string): HTMLCanvasElement {
  return h('canvas', { class: 'preview', width: W, height: H, role: 'img', 'aria-label': label });
}

/** Both zoomed grids, the real-size previews and the column table: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const help = `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`;
  const gA = new PixelGrid({ cols: W, rows: H, label: '', handleHelp: help, maxCell: 40 });
  const gW = new PixelGrid({ cols: W, rows: H, label: '', handleHelp: help, maxCell: 40 });
  const onMove = (id: string, x: number, y: number): void => io.dispatch(endsMoved(id, x, y));
  gA.onHandleMove = onMove;
  gW.onHandleMove = onMove;
  const fbA = new Framebuffer(W, H);
  const fbW = new Framebuffer(W, H);
  const prevA = preview(msg.t('previewAliased'));
  const prevW = preview(msg.t('previewWu'));
  let steep = false;
  const table = new DataTable<AaColumn>(
    [
      {
        header: () => msg.t('colMajor', { major: steep ? 'y' : 'x' }),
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
  const el = h(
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
  );

  /** The grids and previews: the pixels of `v` (none when derive failed), the ideal line and the handles. */
  function paint(s: State, v: View | null): void {
    for (const fb of [gA.fb, gW.fb, fbA, fbW]) fb.clear(0);
    const put = (fb: Framebuffer, [x, y]: Pixel, c: number): void => fb.set(x, H - 1 - y, c);
    const labels: Overlay[] = [];
    for (const q of v?.aliased ?? []) {
      gA.setCell(q[0], q[1], ink(1));
      put(fbA, q, ink(1));
    }
    v?.wu.forEach((q, i) => {
      gW.setCell(q.x, q.y, ink(q.intensity));
      put(fbW, [q.x, q.y], ink(q.intensity));
      labels.push({ kind: 'label', at: [q.x - 0.42, q.y - 0.3], text: v.labels[i] ?? '' });
    });
    const seg: Overlay = { kind: 'segment', a: [s.x0, s.y0], b: [s.x1, s.y1], style: 'edge' };
    gA.overlays = [seg];
    gW.overlays = [seg, ...labels];
    for (const [g, name] of [
      [gA, msg.t('aliased')],
      [gW, msg.t('wu')],
    ] as const) {
      setEndHandles(
        g,
        s,
        (end, x, y) =>
          msg.t(end === 'start' ? 'handleStart' : 'handleEnd', { x: fmt(x), y: fmt(y), grid: name }),
        0.5,
      );
      g.render();
    }
    for (const [c, fb] of [
      [prevA, fbA],
      [prevW, fbW],
    ] as const) {
      const g = c.getContext('2d');
      if (g !== null) present(g, fb);
    }
  }

  function render(v: View, s: State): void {
    steep = v.steep;
    gA.canvas.setAttribute('aria-label', v.gridAliased);
    gW.canvas.setAttribute('aria-label', v.gridWu);
    paint(s, v);
    table.render(v.columns);
  }

  return { el, render, fail: (s: State) => paint(s, null), destroy: () => (gA.destroy(), gW.destroy()) };
}

/** The controls, the column-sum rule and the rounded ends of the aliased line: the side column. */
function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'ends', [key]: Number(value) }),
  );
  const roundedText = h('p', {});
  const zeroText = h('p', { class: 'note', hidden: true }, msg.t('zero'));
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('p', { class: 'note' }, msg.t('sum')),
    roundedText,
    zeroText,
  );

  function render(v: View, s: State): void {
    controls.set(s);
    roundedText.textContent = v.rounded;
    zeroText.hidden = !v.zero;
  }

  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterAntialias = defineModelWidget({ model, liveLabel: () => msg.t('wu'), view });
