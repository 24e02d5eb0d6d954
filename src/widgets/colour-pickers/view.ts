// The "Linked pickers" widget: one colour shown and edited at once as RGB, CMY, CMYK (both forms) and HSV, with the formulas.
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import {
  drawWheel,
  huePoint,
  hueAtPoint,
  marker,
  svAtPoint,
  svPoint,
  wheelLayout,
  wheelPart,
  cssPixel,
} from '../../render/colourpics';
import { h } from '../kit/dom';
import { SliderField } from '../kit/controls';
import { Formula } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { watchOut } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/colour.css';
import './style.css';
import { msg } from './messages';
import { derive, EXAMPLES, model, type Action, type Derived, type State } from './model';

const SIZE = 320;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);

type IO = ViewIO<State, Action>;

const panel = (title: string, ...children: (HTMLElement | string)[]): HTMLElement =>
  h('section', { class: 'panel', 'aria-label': title }, h('h3', {}, title), ...children);

/** Arrow keys as a step (dx, dy), y up; Shift for steps of 10. */
function keyStep(e: KeyboardEvent, f: (dx: number, dy: number) => void): void {
  const dirs: Record<string, [number, number]> = {
    ArrowLeft: [-1, 0],
    ArrowRight: [1, 0],
    ArrowUp: [0, 1],
    ArrowDown: [0, -1],
  };
  const d = Object.hasOwn(dirs, e.key) ? dirs[e.key] : undefined;
  if (d === undefined) return;
  e.preventDefault();
  e.stopPropagation();
  const k = e.shiftKey ? 10 : 1;
  f(d[0] * k, d[1] * k);
}

/** The hue ring with the S-V square, its two focusable handles and the pointer drags on it. */
function wheel(io: IO) {
  const layout = wheelLayout(SIZE);
  const fb = new Framebuffer(SIZE, SIZE);
  const canvas = h('canvas', {
    class: 'wheel-canvas',
    width: SIZE,
    height: SIZE,
    role: 'img',
    'aria-label': msg.t('wheelLabel', { h: 0 }),
  });
  const helpId = `wheel-help-${Math.random().toString(36).slice(2, 8)}`;
  const hueHandle = h('button', { type: 'button', class: 'wheel-handle', 'aria-describedby': helpId });
  const svHandle = h('button', { type: 'button', class: 'wheel-handle', 'aria-describedby': helpId });
  const wrap = h('div', { class: 'wheel-wrap' }, canvas, hueHandle, svHandle);

  // Pointer: the part hit at the press decides what the drag changes (the ring: hue only).
  let dragPart: 'ring' | 'square' | null = null;
  const toPixel = (e: PointerEvent): [number, number] => {
    const r = canvas.getBoundingClientRect();
    return [((e.clientX - r.left) * SIZE) / r.width, ((e.clientY - r.top) * SIZE) / r.height];
  };
  const pointerTo = (x: number, y: number): void => {
    if (dragPart === 'ring') io.dispatch({ type: 'hsv', h: Math.round(hueAtPoint(layout, x, y) * 10) / 10 });
    else if (dragPart === 'square') {
      const [s, v] = svAtPoint(layout, x, y);
      io.dispatch({ type: 'hsv', s: Math.round(s * 1000) / 1000, v: Math.round(v * 1000) / 1000 });
    }
  };
  wrap.addEventListener('pointerdown', (e) => {
    const [x, y] = toPixel(e);
    dragPart = wheelPart(layout, x, y);
    if (dragPart === null) return;
    wrap.setPointerCapture(e.pointerId);
    e.preventDefault();
    (dragPart === 'ring' ? hueHandle : svHandle).focus({ preventScroll: true });
    pointerTo(x, y);
  });
  wrap.addEventListener('pointermove', (e) => {
    if (dragPart === null) return;
    const [x, y] = toPixel(e);
    pointerTo(x, y);
  });
  const endDrag = (): void => {
    dragPart = null;
  };
  wrap.addEventListener('pointerup', endDrag);
  wrap.addEventListener('pointercancel', endDrag);

  hueHandle.addEventListener('keydown', (e) =>
    keyStep(e, (dx, dy) =>
      io.dispatch({ type: 'hsv', h: Math.round(io.state().hsv.h) + (dx !== 0 ? dx : dy) }),
    ),
  );
  svHandle.addEventListener('keydown', (e) =>
    keyStep(e, (dx, dy) => {
      const { s, v } = io.state().hsv;
      io.dispatch({ type: 'hsv', s: Math.round(s * 100 + dx) / 100, v: Math.round(v * 100 + dy) / 100 });
    }),
  );

  function placeHandles(): void {
    const { hsv } = io.state();
    const scale = canvas.clientWidth > 0 ? canvas.clientWidth / SIZE : 1;
    const [hx, hy] = huePoint(layout, hsv.h);
    const [sx, sy] = svPoint(layout, hsv.s, hsv.v);
    hueHandle.style.left = `${hx * scale}px`;
    hueHandle.style.top = `${hy * scale}px`;
    svHandle.style.left = `${sx * scale}px`;
    svHandle.style.top = `${sy * scale}px`;
  }

  function render(d: Derived, s: State): void {
    canvas.setAttribute('aria-label', d.wheelLabel);
    hueHandle.setAttribute('aria-label', d.hueHandle);
    svHandle.setAttribute('aria-label', d.svHandle);
    drawWheel(fb, layout, s.hsv.h, cssPixel('--bg', WHITE));
    const [hx, hy] = huePoint(layout, s.hsv.h);
    marker(fb, hx, hy, 9, BLACK, WHITE);
    const [sx, sy] = svPoint(layout, s.hsv.s, s.hsv.v);
    marker(fb, sx, sy, 7, BLACK, WHITE);
    const c2d = canvas.getContext('2d');
    if (c2d !== null) present(c2d, fb);
    placeHandles();
  }

  const ro = typeof ResizeObserver === 'function' ? new ResizeObserver(() => placeHandles()) : null;
  ro?.observe(canvas);
  return { el: wrap, canvas, helpId, render, destroy: () => ro?.disconnect() };
}

/** The wheel, the swatch, the lecture's examples and the formulas: the figure column. */
function figure(io: IO) {
  const w = wheel(io);
  const swatch = h('div', { class: 'colour-swatch', role: 'img' });
  const swatchText = h('span', { class: 'swatch-text' });
  const fCmy = new Formula('', true, msg.t('fRgbCmy'));
  const fCmyk = new Formula('', true, msg.t('fCmyk'));
  const fPrint = new Formula('', true, msg.t('fPrint'));
  const fHsv = new Formula('', true, msg.t('fHsv'));
  const fHsvRgb = new Formula('', true, msg.t('fHsvRgb'));
  const greyNote = h('p', { class: 'note grey-note' });
  const exampleButtons = EXAMPLES.map((name) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(`ex_${name}`));
    b.addEventListener('click', () => io.dispatch({ type: 'example', name }));
    return b;
  });
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('div', { class: 'picker-top' }, w.el, h('div', { class: 'swatch-box' }, swatch, swatchText)),
    h('p', { class: 'hint', id: w.helpId }, msg.t('wheelHelp')),
    h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('examples') }, ...exampleButtons),
    greyNote,
    h(
      'div',
      { class: 'button-row' },
      savePngButton(w.canvas, () => `hsv-wheel-${derive(io.state()).hex.slice(1)}.png`),
    ),
    panel(
      msg.t('formulas'),
      h('h4', {}, msg.t('fRgbCmy')),
      fCmy.el,
      h('h4', {}, msg.t('fCmyk')),
      fCmyk.el,
      h('h4', {}, msg.t('fPrint')),
      fPrint.el,
      h('h4', {}, msg.t('fHsv')),
      fHsv.el,
      h('h4', {}, msg.t('fHsvRgb')),
      fHsvRgb.el,
    ),
  );

  function render(d: Derived, s: State): void {
    w.render(d, s);
    swatch.style.backgroundColor = d.hex;
    swatch.setAttribute('aria-label', d.swatchLabel);
    swatchText.textContent = d.swatchText;
    fCmy.set(d.texCmy);
    fCmyk.set(d.texCmyk);
    fPrint.set(d.texPrint);
    fHsv.set(d.texHsv);
    fHsvRgb.set(d.texHsvRgb);
    greyNote.hidden = !d.grey;
    greyNote.textContent = d.greyNote;
  }
  return { el, render, destroy: w.destroy };
}

/** The RGB, HSV, CMY, CMYK and print panels: every field edits the one colour. */
function side(io: IO) {
  const ch = ['r', 'g', 'b'] as const;
  const rgb8 = ch.map(
    (c) =>
      new SliderField(msg.t(`${c}8`), 0, 255, 1, 0, (v) =>
        io.dispatch({ type: 'channel', channel: c, value: v / 255 }),
      ),
  );
  const rgb1 = ch.map(
    (c) =>
      new SliderField(msg.t(`${c}1`), 0, 1, 0.001, 0, (v) =>
        io.dispatch({ type: 'channel', channel: c, value: v }),
      ),
  );
  const hex = new HexField(
    msg.t('hex'),
    io.state().rgb,
    msg.t('hexBad'),
    (rgb) => io.dispatch({ type: 'rgb', rgb }),
    msg.t('systemPicker'),
  );
  const cmyF = (['c', 'm', 'y'] as const).map(
    (k) =>
      new SliderField(msg.t(k === 'c' ? 'cC' : k === 'm' ? 'cM' : 'cY'), 0, 1, 0.001, 0, (v) =>
        io.dispatch({ type: 'cmy', cmy: { ...derive(io.state()).cmy, [k]: v } }),
      ),
  );
  const cmykF = (['c', 'm', 'y', 'k'] as const).map(
    (k) =>
      new SliderField(
        msg.t(k === 'c' ? 'kC' : k === 'm' ? 'kM' : k === 'y' ? 'kY' : 'kK'),
        0,
        1,
        0.001,
        0,
        (v) => io.dispatch({ type: 'cmyk', cmyk: { ...derive(io.state()).cmyk, [k]: v } }),
      ),
  );
  const hsvF = [
    new SliderField(msg.t('hH'), 0, 360, 1, 0, (v) => io.dispatch({ type: 'hsv', h: v })),
    new SliderField(msg.t('hS'), 0, 100, 0.1, 0, (v) => io.dispatch({ type: 'hsv', s: v / 100 })),
    new SliderField(msg.t('hV'), 0, 100, 0.1, 0, (v) => io.dispatch({ type: 'hsv', v: v / 100 })),
  ];
  const printCells = [h('dd'), h('dd'), h('dd'), h('dd')];
  const printList = h('dl', { class: 'facts' });
  ['C′', 'M′', 'Y′', 'K'].forEach((t, i) => printList.append(h('dt', {}, t), printCells[i] ?? ''));
  const el = h(
    'div',
    { class: 'widget-side' },
    panel(
      msg.t('rgbPanel'),
      h('div', { class: 'controls' }, ...rgb8.map((f) => f.el), ...rgb1.map((f) => f.el), hex.el),
    ),
    panel(msg.t('hsvPanel'), h('div', { class: 'controls' }, ...hsvF.map((f) => f.el))),
    panel(msg.t('cmyPanel'), h('div', { class: 'controls' }, ...cmyF.map((f) => f.el))),
    panel(msg.t('cmykPanel'), h('div', { class: 'controls' }, ...cmykF.map((f) => f.el))),
    panel(msg.t('printPanel'), printList, h('p', { class: 'note' }, msg.t('printNote'))),
    watchOut(msg.t('watchCmyk')),
  );

  function render(d: Derived, s: State): void {
    rgb8.forEach((f, i) => f.set(d.rgb8[i] ?? 0));
    rgb1.forEach((f, i) => f.set(d.rgb1[i] ?? 0));
    hex.set(s.rgb);
    cmyF.forEach((f, i) => f.set(d.cmyFields[i] ?? 0));
    cmykF.forEach((f, i) => f.set(d.cmykFields[i] ?? 0));
    hsvF.forEach((f, i) => f.set(d.hsvFields[i] ?? 0));
    printCells.forEach((cell, i) => (cell.textContent = d.printCells[i] ?? ''));
  }
  return { el, render };
}

function view(host: HTMLElement, io: IO): WidgetView<State, Derived> {
  return twoColumns(host, figure(io), side(io), (d) => d.say);
}

export const colourPickers = defineModelWidget({ model, liveLabel: () => msg.t('colour'), view });
