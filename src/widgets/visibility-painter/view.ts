// The "painter's algorithm" widget: the picture after each polygon painted back to front, the z-buffer's
// picture beside it, the wrong pixels crossed and counted, and the split (BSP) order that puts it right.
import '../kit/raster.css';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { fmt } from '../../services/i18n';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h } from '../kit/dom';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { H, model, params, W, type Action, type OrderRow, type State, type View } from './model';

/** The polygons' colours (blue, orange, green, purple). */
const POLY = [
  packRGBA(37, 99, 235, 255),
  packRGBA(234, 88, 12, 255),
  packRGBA(22, 163, 74, 255),
  packRGBA(147, 51, 234, 255),
];

function fill(grid: PixelGrid, owners: Int32Array): void {
  grid.fb.clear(0);
  owners.forEach((o, p) => {
    if (o >= 0) grid.setCell(p % W, Math.floor(p / W), POLY[o % POLY.length] ?? 0);
  });
}

function figure(io: ViewIO<State, Action>) {
  const paint = new PixelGrid({
    cols: W,
    rows: H,
    label: msg.t('paintLabel'),
    maxCell: 26,
    png: () => 'painter.png',
  });
  const ref = new PixelGrid({
    cols: W,
    rows: H,
    label: msg.t('zLabel'),
    maxCell: 26,
    png: () => 'painter-zbuffer.png',
  });
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  const say = h('p', { class: 'current-pixel' });
  const count = h('p', { class: 'painter-count' });
  const el = h(
    'div',
    { class: 'widget-figure painter-figure' },
    h('h3', {}, msg.t('paintTitle')),
    paint.el,
    stepper.el,
    say,
    count,
    h('p', { class: 'hint' }, msg.t('legend')),
    h('h3', {}, msg.t('zTitle')),
    ref.el,
  );
  return {
    el,
    render(v: View) {
      stepper.setCount(v.count, v.frame);
      fill(paint, v.owners);
      fill(ref, v.reference);
      const edges: Overlay[] = v.outlines.map((pts) => ({ kind: 'polygon', points: pts, style: 'muted' }));
      paint.overlays =
        v.currentOutline === null
          ? edges
          : [...edges, { kind: 'polygon', points: v.currentOutline, style: 'accent' }];
      ref.overlays = edges;
      const done = v.frame === v.count - 1;
      paint.highlights = done ? v.wrong.map(([x, y]): Highlight => ({ x, y, kind: 'diff' })) : [];
      ref.highlights = [];
      paint.render();
      ref.render();
      say.textContent = v.say;
      count.textContent =
        v.wrong.length === 0 ? msg.t('rightCount') : msg.t('wrongCount', { w: v.wrong.length });
    },
    fail() {
      paint.fb.clear(0);
      ref.fb.clear(0);
      paint.render();
      ref.render();
      say.textContent = '';
    },
    destroy() {
      stepper.destroy();
      paint.destroy();
      ref.destroy();
    },
  };
}

function side(io: ViewIO<State, Action>) {
  const controls = setControls(params, msg, io);
  const table = new DataTable<OrderRow>(
    [
      { header: () => msg.t('colRank'), cell: (r) => String(r.rank), numeric: true },
      { header: () => msg.t('colPoly'), cell: (r) => String(r.polygon + 1), numeric: true },
      { header: () => msg.t('colKey'), cell: (r) => fmt(r.key, 2), numeric: true },
      { header: () => msg.t('colPixels'), cell: (r) => String(r.pixels), numeric: true },
      { header: () => msg.t('colPainted'), cell: (r) => (r.painted ? msg.t('yes') : msg.t('no')) },
    ],
    msg.t('orderTitle'),
  );
  const cost = h('p', {});
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('section', { class: 'panel', 'aria-label': msg.t('orderTitle') }, table.el, cost),
    watchOut(msg.t('watchFail')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      table.render(v.rows, v.frame - 1);
      cost.textContent = v.cost;
    },
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const visibilityPainter = defineModelWidget({ model, liveLabel: () => msg.t('orderTitle'), view });
