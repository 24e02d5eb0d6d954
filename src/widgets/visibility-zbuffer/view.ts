// The "z-buffer step by step" widget: the colour buffer and the depth buffer (numbers and grey) one under the
// other, the current fragment's incoming and stored value and the test, in the chosen depth convention.
import '../kit/raster.css';
import './style.css';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { shellMsg } from '../../services/messages';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { H, model, params, W, type Action, type State, type View } from './model';

/** The triangles' colours (blue, orange, green: apart for the common colour-vision deficiencies). */
const TRI_RGB: ReadonlyArray<readonly [number, number, number]> = [
  [37, 99, 235],
  [234, 88, 12],
  [22, 163, 74],
];
const TRI_PACKED = TRI_RGB.map(([r, g, b]) => packRGBA(r, g, b, 255));
/** The depth buffer's cleared cells: dark (far); the colour buffer's are transparent (the grid shows). */
const EMPTY = packRGBA(24, 24, 32, 255);

function outlines(v: View): Overlay[] {
  return v.triangles.map((t) => ({
    kind: 'polygon',
    points: [
      [t.a[0], t.a[1]],
      [t.b[0], t.b[1]],
      [t.c[0], t.c[1]],
    ],
    style: 'edge',
  }));
}

function currentMark(v: View): Highlight[] {
  const c = v.current;
  return c === undefined ? [] : [{ x: c.x, y: c.y, kind: c.pass ? 'mark' : 'diff' }];
}

function figure(io: ViewIO<State, Action>) {
  const colour = new PixelGrid({
    cols: W,
    rows: H,
    label: msg.t('colourLabel'),
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 36,
    png: () => 'zbuffer-colour.png',
  });
  const depth = new PixelGrid({
    cols: W,
    rows: H,
    label: msg.t('depthLabel'),
    maxCell: 36,
    png: () => 'zbuffer-depth.png',
  });
  colour.onHandleMove = (id, x, y) => {
    const k = Number(id.slice(1));
    if (k === 0 || k === 1 || k === 2) io.dispatch({ type: 'move', tri: k, x, y });
  };
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  const say = h('p', { class: 'current-pixel' });
  const depthTitle = h('h3', {});
  let shown: View | null = null;
  const table = new DataTable<number>(
    [
      { header: () => msg.t('rowY'), cell: (y) => String(y), numeric: true },
      ...Array.from({ length: W }, (_, x) => ({
        header: () => `x = ${x}`,
        cell: (y: number) => shown?.cells[y * W + x]?.text ?? '',
        numeric: true,
      })),
    ],
    msg.t('tableCaption'),
  );
  const el = h(
    'div',
    { class: 'widget-figure zbuf-figure' },
    h('h3', {}, msg.t('colourTitle')),
    colour.el,
    stepper.el,
    say,
    h('p', { class: 'hint' }, msg.t('legend')),
    depthTitle,
    depth.el,
    h('details', { class: 'zbuf-table' }, h('summary', {}, msg.t('showTable')), table.el),
  );

  function render(v: View): void {
    shown = v;
    stepper.setCount(v.count, v.frame);
    colour.fb.clear(0);
    depth.fb.clear(EMPTY);
    const labels: Overlay[] = [];
    for (const c of v.cells) {
      if (c.owner >= 0) colour.setCell(c.x, c.y, TRI_PACKED[c.owner] ?? EMPTY);
      const g = Math.round(c.grey * 255);
      if (c.owner >= 0) depth.setCell(c.x, c.y, packRGBA(g, g, g, 255));
      // The cleared value is said once in the caption; the cells show the values written.
      if (c.owner >= 0) labels.push({ kind: 'label', at: [c.x - 0.45, c.y - 0.3], text: c.text });
    }
    colour.overlays = outlines(v);
    colour.highlights = currentMark(v);
    depth.overlays = labels;
    depth.highlights = currentMark(v);
    colour.setHandles(
      v.triangles.map((t, k) => ({
        id: `t${k}`,
        x: Math.max(0, Math.min(W - 1, t.a[0])),
        y: Math.max(0, Math.min(H - 1, t.a[1])),
        label: msg.t('handle', { k: k + 1, x: t.a[0], y: t.a[1] }),
      })),
    );
    colour.render();
    depth.render();
    table.render(
      Array.from({ length: H }, (_, i) => H - 1 - i),
      v.current === undefined ? -1 : H - 1 - v.current.y,
    );
    say.textContent = v.say;
    depthTitle.textContent = msg.t('depthTitle', { v: v.clearText });
  }

  function fail(): void {
    colour.fb.clear(0);
    depth.fb.clear(EMPTY);
    colour.overlays = [];
    depth.overlays = [];
    colour.highlights = [];
    depth.highlights = [];
    colour.render();
    depth.render();
    say.textContent = '';
  }

  return {
    el,
    render,
    fail,
    destroy: () => {
      stepper.destroy();
      colour.destroy();
      depth.destroy();
    },
  };
}

function side(io: ViewIO<State, Action>) {
  const controls = setControls(params, msg, io);
  const fStore = new Formula('', true, msg.t('storeTitle'));
  const fTest = new Formula('', true, msg.t('testTitle'));
  const tally = h('p', { class: 'zbuf-tally' });
  const el = h(
    'div',
    { class: 'widget-side' },
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('fragmentTitle') },
      h('h3', {}, msg.t('fragmentTitle')),
      fStore.el,
      fTest.el,
      tally,
      h('p', { class: 'hint' }, msg.t('noteTie')),
    ),
    watchOut(msg.t('watchSummary')),
    controls.el,
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fStore.set(v.texStore);
      fTest.set(v.texTest);
      tally.textContent = msg.t('tally', v.tally);
    },
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const visibilityZbuffer = defineModelWidget({ model, liveLabel: () => msg.t('fragmentTitle'), view });
