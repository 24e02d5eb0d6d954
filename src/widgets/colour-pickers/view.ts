// The "Linked pickers" widget: one colour shown and edited at once as RGB, CMY, CMYK (both forms) and HSV, with the formulas.
import { fmt } from '../../services/i18n';
import { rgbToHsvSteps, type HSV } from '../../core';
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
import { Formula, texNum } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { derive, EXAMPLES, params, reduce, stateFrom, type Action, type State } from './model';

const SIZE = 320;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);

function r3(v: number): number {
  return Number(v.toFixed(3));
}

/** The hue formula of the sector in TeX, with the current numbers put in. */
function hueFormula(sector: string, r: number, g: number, b: number, delta: number): string {
  const n = (v: number): string => texNum(v, 3);
  switch (sector) {
    case 'max=r':
      return `h=60^\\circ\\cdot\\frac{G-B}{\\Delta}=60^\\circ\\cdot\\frac{${n(g)}-${n(b)}}{${n(delta)}}`;
    case 'max=g':
      return `h=60^\\circ\\cdot\\left(\\frac{B-R}{\\Delta}+2\\right)=60^\\circ\\cdot\\left(\\frac{${n(b)}-${n(r)}}{${n(delta)}}+2\\right)`;
    default:
      return `h=60^\\circ\\cdot\\left(\\frac{R-G}{\\Delta}+4\\right)=60^\\circ\\cdot\\left(\\frac{${n(r)}-${n(g)}}{${n(delta)}}+4\\right)`;
  }
}

function pct(v: number): string {
  return fmt(v * 100, 1);
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = stateFrom(ctx.values);
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('colour'));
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
  const swatch = h('div', { class: 'colour-swatch', role: 'img' });
  const swatchText = h('span', { class: 'swatch-text' });

  const dispatch = (a: Action): void => {
    const next = message.guard(() => reduce(state, a));
    if (next === undefined) return;
    state = next;
    ctx.setParams({ c: state.rgb });
    update();
  };

  // RGB: 8-bit sliders, 0–1 fields and hex.
  const ch = ['r', 'g', 'b'] as const;
  const rgb8 = ch.map(
    (c) =>
      new SliderField(msg.t(`${c}8`), 0, 255, 1, 0, (v) =>
        dispatch({ type: 'channel', channel: c, value: v / 255 }),
      ),
  );
  const rgb1 = ch.map(
    (c) =>
      new SliderField(msg.t(`${c}1`), 0, 1, 0.001, 0, (v) =>
        dispatch({ type: 'channel', channel: c, value: v }),
      ),
  );
  const hex = new HexField(
    msg.t('hex'),
    state.rgb,
    msg.t('hexBad'),
    (rgb) => dispatch({ type: 'rgb', rgb }),
    msg.t('systemPicker'),
  );
  const cmyF = (['c', 'm', 'y'] as const).map(
    (k) =>
      new SliderField(msg.t(k === 'c' ? 'cC' : k === 'm' ? 'cM' : 'cY'), 0, 1, 0.001, 0, (v) =>
        dispatch({ type: 'cmy', cmy: { ...derive(state).cmy, [k]: v } }),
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
        (v) => dispatch({ type: 'cmyk', cmyk: { ...derive(state).cmyk, [k]: v } }),
      ),
  );
  const hsvF = [
    new SliderField(msg.t('hH'), 0, 360, 1, 0, (v) => dispatch({ type: 'hsv', h: v })),
    new SliderField(msg.t('hS'), 0, 100, 0.1, 0, (v) => dispatch({ type: 'hsv', s: v / 100 })),
    new SliderField(msg.t('hV'), 0, 100, 0.1, 0, (v) => dispatch({ type: 'hsv', v: v / 100 })),
  ];
  const printCells = [h('dd'), h('dd'), h('dd'), h('dd')];
  const fCmy = new Formula('', true, msg.t('fRgbCmy'));
  const fCmyk = new Formula('', true, msg.t('fCmyk'));
  const fPrint = new Formula('', true, msg.t('fPrint'));
  const fHsv = new Formula('', true, msg.t('fHsv'));
  const greyNote = h('p', { class: 'note grey-note' });

  const exampleButtons = EXAMPLES.map((name) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(`ex_${name}`));
    b.addEventListener('click', () => dispatch({ type: 'example', name }));
    return b;
  });

  const panel = (title: string, ...children: (HTMLElement | string)[]): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': title }, h('h3', {}, title), ...children);

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'picker-top' }, wrap, h('div', { class: 'swatch-box' }, swatch, swatchText)),
        h('p', { class: 'hint', id: helpId }, msg.t('wheelHelp')),
        h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('examples') }, ...exampleButtons),
        greyNote,
        h(
          'div',
          { class: 'button-row' },
          savePngButton(canvas, () => `hsv-wheel-${derive(state).hex.slice(1)}.png`),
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
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        panel(
          msg.t('rgbPanel'),
          h('div', { class: 'controls' }, ...rgb8.map((f) => f.el), ...rgb1.map((f) => f.el), hex.el),
        ),
        panel(msg.t('hsvPanel'), h('div', { class: 'controls' }, ...hsvF.map((f) => f.el))),
        panel(msg.t('cmyPanel'), h('div', { class: 'controls' }, ...cmyF.map((f) => f.el))),
        panel(msg.t('cmykPanel'), h('div', { class: 'controls' }, ...cmykF.map((f) => f.el))),
        panel(
          msg.t('printPanel'),
          h(
            'dl',
            { class: 'facts' },
            h('dt', {}, 'C′'),
            printCells[0] ?? '',
            h('dt', {}, 'M′'),
            printCells[1] ?? '',
            h('dt', {}, 'Y′'),
            printCells[2] ?? '',
            h('dt', {}, 'K'),
            printCells[3] ?? '',
          ),
          h('p', { class: 'note' }, msg.t('printNote')),
        ),
        watchOut(msg.t('watchCmyk')),
      ),
    ),
    message.el,
    live.el,
  );

  // Pointer: the part hit at the press decides what the drag changes (the ring: hue only).
  let dragPart: 'ring' | 'square' | null = null;
  const toPixel = (e: PointerEvent): [number, number] => {
    const r = canvas.getBoundingClientRect();
    return [((e.clientX - r.left) * SIZE) / r.width, ((e.clientY - r.top) * SIZE) / r.height];
  };
  const pointerTo = (x: number, y: number): void => {
    if (dragPart === 'ring') dispatch({ type: 'hsv', h: Math.round(hueAtPoint(layout, x, y) * 10) / 10 });
    else if (dragPart === 'square') {
      const [s, v] = svAtPoint(layout, x, y);
      dispatch({ type: 'hsv', s: Math.round(s * 1000) / 1000, v: Math.round(v * 1000) / 1000 });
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

  const keyStep = (e: KeyboardEvent, f: (dx: number, dy: number) => void): void => {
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
  };
  hueHandle.addEventListener('keydown', (e) =>
    keyStep(e, (dx, dy) => dispatch({ type: 'hsv', h: Math.round(state.hsv.h) + (dx !== 0 ? dx : dy) })),
  );
  svHandle.addEventListener('keydown', (e) =>
    keyStep(e, (dx, dy) =>
      dispatch({
        type: 'hsv',
        s: Math.round(state.hsv.s * 100 + dx) / 100,
        v: Math.round(state.hsv.v * 100 + dy) / 100,
      }),
    ),
  );

  function placeHandles(): void {
    const scale = canvas.clientWidth > 0 ? canvas.clientWidth / SIZE : 1;
    const [hx, hy] = huePoint(layout, state.hsv.h);
    const [sx, sy] = svPoint(layout, state.hsv.s, state.hsv.v);
    hueHandle.style.left = `${hx * scale}px`;
    hueHandle.style.top = `${hy * scale}px`;
    svHandle.style.left = `${sx * scale}px`;
    svHandle.style.top = `${sy * scale}px`;
  }

  function drawPicture(): void {
    const hsv: HSV = state.hsv;
    drawWheel(fb, layout, hsv.h, cssPixel('--bg', WHITE));
    const [hx, hy] = huePoint(layout, hsv.h);
    marker(fb, hx, hy, 9, BLACK, WHITE);
    const [sx, sy] = svPoint(layout, hsv.s, hsv.v);
    marker(fb, sx, sy, 7, BLACK, WHITE);
    const c2d = canvas.getContext('2d');
    if (c2d !== null) present(c2d, fb);
    placeHandles();
  }

  function update(): void {
    const d = derive(state);
    const { r, g, b } = state.rgb;
    rgb8.forEach((f, i) => f.set(d.rgb8[i] ?? 0));
    rgb1.forEach((f, i) => f.set(r3([r, g, b][i] ?? 0)));
    hex.set(state.rgb);
    cmyF.forEach((f, i) => f.set(r3([d.cmy.c, d.cmy.m, d.cmy.y][i] ?? 0)));
    cmykF.forEach((f, i) => f.set(r3([d.cmyk.c, d.cmyk.m, d.cmyk.y, d.cmyk.k][i] ?? 0)));
    hsvF[0]?.set(Number(state.hsv.h.toFixed(1)));
    hsvF[1]?.set(Number((state.hsv.s * 100).toFixed(1)));
    hsvF[2]?.set(Number((state.hsv.v * 100).toFixed(1)));
    const p = d.cmykPrint;
    [p.c, p.m, p.y, p.k].forEach((v, i) => {
      const cell = printCells[i];
      if (cell !== undefined) cell.textContent = `${fmt(v, 3)} (${pct(v)} %)`;
    });
    swatch.style.backgroundColor = d.hex;
    swatch.setAttribute('aria-label', msg.t('swatch', { hex: d.hex }));
    swatchText.textContent = `${d.hex}  ·  RGB (${d.rgb8.join(', ')})`;
    canvas.setAttribute('aria-label', msg.t('wheelLabel', { h: fmt(state.hsv.h, 1) }));
    hueHandle.setAttribute('aria-label', msg.t('hueHandle', { h: fmt(state.hsv.h, 1) }));
    svHandle.setAttribute('aria-label', msg.t('svHandle', { s: pct(state.hsv.s), v: pct(state.hsv.v) }));

    const n = (v: number): string => texNum(v, 3);
    fCmy.set(
      `\\begin{pmatrix}C\\\\M\\\\Y\\end{pmatrix}=\\begin{pmatrix}1-R\\\\1-G\\\\1-B\\end{pmatrix}=\\begin{pmatrix}1-${n(r)}\\\\1-${n(g)}\\\\1-${n(b)}\\end{pmatrix}=\\begin{pmatrix}${n(d.cmy.c)}\\\\${n(d.cmy.m)}\\\\${n(d.cmy.y)}\\end{pmatrix}`,
    );
    fCmyk.set(
      `\\begin{aligned}&K=\\min(C,M,Y)=\\min(${n(d.cmy.c)},${n(d.cmy.m)},${n(d.cmy.y)})=${n(d.cmyk.k)}\\\\ &(C-K,\\;M-K,\\;Y-K)=(${n(d.cmyk.c)},\\;${n(d.cmyk.m)},\\;${n(d.cmyk.y)})\\end{aligned}`,
    );
    fPrint.set(
      d.cmyk.k === 1
        ? `K=1:\\quad C'=\\tfrac{C-K}{1-K}=\\tfrac{0}{0}\\;\\Rightarrow\\;(C',M',Y',K)=(0,0,0,1)`
        : `C'=\\frac{C-K}{1-K}=\\frac{${n(d.cmy.c)}-${n(d.cmyk.k)}}{1-${n(d.cmyk.k)}}=${n(p.c)},\\quad M'=${n(p.m)},\\quad Y'=${n(p.y)}`,
    );
    const st = rgbToHsvSteps(state.rgb);
    const hueTex = d.grey
      ? `\\Delta=0\\;\\Rightarrow\\;h\\;\\text{${msg.t('txtUndef')}}\\;h=0`
      : `${hueFormula(st.sector, st.rgb.r, st.rgb.g, st.rgb.b, st.delta)}=${n(st.hRaw)}^\\circ${st.hRaw !== st.h ? `\\equiv ${n(st.h)}^\\circ` : ''}`;
    fHsv.set(
      `\\begin{aligned}&\\max=${n(st.max)},\\;\\min=${n(st.min)},\\;\\Delta=\\max-\\min=${n(st.delta)}\\\\ &${hueTex}\\\\ &s=${d.black ? `0\\;(\\max=0)` : `\\tfrac{\\Delta}{\\max}=${n(st.s)}`},\\;v=\\max=${n(st.v)}\\end{aligned}`,
    );
    greyNote.hidden = !d.grey;
    greyNote.textContent = d.grey
      ? `${msg.t('greyNote', { h: fmt(state.hsv.h, 1) })}${d.black ? ` ${msg.t('blackNote')}` : ''}`
      : '';
    const say = msg.t('say', {
      hex: d.hex,
      r: d.rgb8[0],
      g: d.rgb8[1],
      b: d.rgb8[2],
      h: d.grey ? msg.t('hueUndef') : fmt(d.coreHsv.h, 1),
      s: pct(d.coreHsv.s),
      v: pct(d.coreHsv.v),
      c: fmt(d.cmy.c),
      m: fmt(d.cmy.m),
      y: fmt(d.cmy.y),
      kc: fmt(d.cmyk.c),
      km: fmt(d.cmyk.m),
      ky: fmt(d.cmyk.y),
      kk: fmt(d.cmyk.k),
    });
    live.say(d.grey ? `${say} ${msg.t('sayGrey')}` : say);
    drawPicture();
  }

  const onTheme = (): void => drawPicture();
  window.addEventListener('cgc-theme', onTheme);
  const ro = typeof ResizeObserver === 'function' ? new ResizeObserver(() => placeHandles()) : null;
  ro?.observe(canvas);

  update();
  // Presenter keys walk through the lecture's examples.
  let exampleIndex = -1;
  return {
    step: (dir) => {
      exampleIndex = (exampleIndex + dir + EXAMPLES.length) % EXAMPLES.length;
      const name = EXAMPLES[exampleIndex];
      if (name !== undefined) dispatch({ type: 'example', name });
    },
    reset: () => {
      exampleIndex = -1;
      dispatch({ type: 'example', name: 'red' });
    },
    destroy: () => {
      window.removeEventListener('cgc-theme', onTheme);
      ro?.disconnect();
      live.destroy();
    },
  };
}

export const colourPickers = defineWidget({ params, mount });
