// The "Additive vs subtractive mixing" widget: three light discs beside three ink discs, every overlap region read out.
import { canvasFont, readPalette } from '../../render/surface';
import { Framebuffer, packColor, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel } from '../../render/colourpics';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { savePngButton } from '../kit/savepng';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/colour.css';
import { msg } from './messages';
import {
  maskAt,
  model,
  params,
  probe,
  SIZE,
  type Action,
  type Mode,
  type Picture,
  type Row,
  type State,
  type View,
} from './model';

type IO = ViewIO<State, Action>;

// One palette entry per mask (0 = background), rebuilt on every render; the pixel loop only looks up.
const palette = new Uint32Array(8);

/** One picture's canvas, its framebuffer and its pointer: a drag sets the spread, any move reads the colour. */
function mixCanvas(io: IO, mode: Mode, under: HTMLElement) {
  const fb = new Framebuffer(SIZE, SIZE);
  const cv = h('canvas', {
    class: 'colour-canvas mix-canvas',
    width: SIZE,
    height: SIZE,
    role: 'img',
    'aria-label': msg.t(mode === 'additive' ? 'addLabel' : 'subLabel'),
    'data-mode': mode,
  });
  let dragging = false;
  const at = (e: PointerEvent): [number, number] => {
    const r = cv.getBoundingClientRect();
    return [((e.clientX - r.left) * SIZE) / r.width, ((e.clientY - r.top) * SIZE) / r.height];
  };
  cv.addEventListener('pointerdown', (e) => {
    dragging = true;
    cv.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  cv.addEventListener('pointermove', (e) => {
    const [x, y] = at(e);
    if (dragging) io.dispatch({ type: 'drag', x, y });
    under.textContent = probe(io.state(), mode, x, y);
  });
  const end = (): void => {
    dragging = false;
  };
  cv.addEventListener('pointerup', end);
  cv.addEventListener('pointercancel', end);

  function render(pic: Picture, layout: View['layout'], bg: number): void {
    pic.colours.forEach((c, m) => (palette[m] = packColor(c.r, c.g, c.b)));
    const { color } = fb;
    // A thin frame in the page colour around the black/white ground keeps the picture's edge visible in both themes.
    for (let row = 0; row < SIZE; row++) {
      for (let x = 0; x < SIZE; x++) {
        const edge = row < 2 || x < 2 || row >= SIZE - 2 || x >= SIZE - 2;
        color[row * SIZE + x] = edge ? bg : (palette[maskAt(layout, x + 0.5, row + 0.5)] ?? 0);
      }
    }
    const c2d = cv.getContext('2d');
    if (c2d === null) return;
    present(c2d, fb);
    // Thin labels on the regions (text only; the picture itself is the framebuffer's).
    c2d.font = canvasFont(readPalette(cv), 13, '600');
    c2d.textAlign = 'center';
    c2d.textBaseline = 'middle';
    for (const l of pic.labels) {
      c2d.fillStyle = l.dark ? '#000' : '#fff';
      // Above the region's point, so the pixel at the point itself stays the region's colour.
      c2d.fillText(l.name, l.x, l.y - 10);
      cv.dataset[`p${l.mask}`] = `${Math.round(l.x)},${Math.round(l.y)}`;
    }
  }
  return { el: cv, render };
}

/** The two pictures, the readout under the pointer and the two formulas: the figure column. */
function figure(io: IO) {
  const under = h('p', { class: 'live mix-under', 'aria-live': 'polite' });
  const add = mixCanvas(io, 'additive', under);
  const sub = mixCanvas(io, 'subtractive', under);
  const fAdd = new Formula('', true, msg.t('additive'));
  const fSub = new Formula('', true, msg.t('subtractive'));
  const el = h(
    'div',
    { class: 'widget-figure' },
    h(
      'div',
      { class: 'colour-figure-grid' },
      h('figure', {}, add.el, h('figcaption', {}, msg.t('additive'))),
      h('figure', {}, sub.el, h('figcaption', {}, msg.t('subtractive'))),
    ),
    under,
    h('p', { class: 'hint' }, msg.t('dragHelp')),
    h(
      'div',
      { class: 'colour-figure-grid' },
      h('div', {}, fAdd.el, h('p', { class: 'note' }, msg.t('explainAdd'))),
      h('div', {}, fSub.el, h('p', { class: 'note' }, msg.t('explainSub'))),
    ),
    h(
      'div',
      { class: 'button-row' },
      savePngButton(add.el, () => 'additive-mixing.png'),
      savePngButton(sub.el, () => 'subtractive-mixing.png'),
    ),
  );
  function render(v: View, _s: State): void {
    const bg = cssPixel('--border', packRGBA(128, 128, 128));
    add.render(v.additive, v.layout, bg);
    sub.render(v.subtractive, v.layout, bg);
    fAdd.set(v.texAdd);
    fSub.set(v.texSub);
  }
  return { el, render };
}

function regionTable(mode: Mode): DataTable<Row> {
  return new DataTable<Row>(
    [
      { header: () => msg.t('colRegion'), cell: (r) => r.name },
      { header: () => msg.t('colRgb'), cell: (r) => `(${r.rgb8.join(', ')})`, numeric: true },
      { header: () => msg.t('colHex'), cell: (r) => r.hex },
      { header: () => msg.t('colName'), cell: (r) => r.result },
    ],
    msg.t(mode === 'additive' ? 'tableAdd' : 'tableSub'),
  );
}

/** The strengths, the presets and the two region tables: the side column. */
function side(io: IO) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', patch: { [key]: Number(value) } }),
  );
  const full = h('button', { type: 'button', class: 'secondary' }, msg.t('presetFull'));
  full.addEventListener('click', () => io.dispatch({ type: 'strength', value: 1 }));
  const half = h('button', { type: 'button', class: 'secondary' }, msg.t('presetHalf'));
  half.addEventListener('click', () => io.dispatch({ type: 'strength', value: 0.5 }));
  const tAdd = regionTable('additive');
  const tSub = regionTable('subtractive');
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('div', { class: 'button-row' }, full, half),
    tAdd.el,
    tSub.el,
  );
  function render(v: View, s: State): void {
    controls.set(s);
    tAdd.render(v.additive.rows);
    tSub.render(v.subtractive.rows);
  }
  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const colourMixing = defineModelWidget({ model, liveLabel: () => msg.t('colName'), view });
