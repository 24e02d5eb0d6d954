// The "Interpolation depends on the colour model" widget: one gradient per model, their paths through the spaces, the probe values.
import { degToRad } from '../../core';
import { fmt } from '../../services/i18n';
import { Framebuffer, packColor, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel, hsvInto, line, marker, rect } from '../../render/colourpics';
import { OrbitCamera, project } from '../../render/solids';
import { h } from '../kit/dom';
import { SliderField } from '../kit/controls';
import { Formula } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { savePngButton } from '../kit/savepng';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/colour.css';
import './style.css';
import { msg } from './messages';
import {
  derive,
  hsvText,
  model,
  PATH_N,
  PRESETS,
  SPACES,
  spaceLabel,
  STRIP_W,
  T_STEPS,
  type Action,
  type Params,
  type ProbeRow,
  type View,
} from './model';

type IO = ViewIO<Params, Action>;
type ToXY = (out: Float64Array, r: number, g: number, b: number) => void;

const STRIP_H = 40;
const NOTCH = 6;
const PLOT = 240;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);

// Scratch at module scope: the drawing loops allocate nothing.
const pA = new Float64Array(3);
const pB = new Float64Array(3);
const hsvS = new Float64Array(3);
const cam = new OrbitCamera(-60, 22);
cam.span = 1.85;

/** Top view of the cone: a colour with hue h and saturation s sits at angle h, radius s. */
function discXY(out: Float64Array, r: number, g: number, b: number): void {
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const d = max - min;
  let hue = 0;
  if (d > 0) {
    if (max === r) hue = 60 * ((g - b) / d);
    else if (max === g) hue = 60 * ((b - r) / d + 2);
    else hue = 60 * ((r - g) / d + 4);
  }
  const s = max > 0 ? d / max : 0;
  const rad = (PLOT / 2 - 6) * s;
  const a = degToRad(hue);
  out[0] = PLOT / 2 + rad * Math.cos(a);
  out[1] = PLOT / 2 - rad * Math.sin(a);
}

const cubeXY: ToXY = (out, r, g, b) => {
  project(out, cam, 0.5, 0.5, 0.5, r, g, b, PLOT, PLOT);
};

/** A path of colours: a wide outline first, then each segment in its own colour. */
function drawPath(fb: Framebuffer, path: Float64Array, toXY: ToXY, outline: number): void {
  for (let pass = 0; pass < 2; pass++) {
    for (let k = 0; k < PATH_N; k++) {
      toXY(pA, path[3 * k] ?? 0, path[3 * k + 1] ?? 0, path[3 * k + 2] ?? 0);
      toXY(pB, path[3 * k + 3] ?? 0, path[3 * k + 4] ?? 0, path[3 * k + 5] ?? 0);
      const c =
        pass === 0 ? outline : packColor(path[3 * k] ?? 0, path[3 * k + 1] ?? 0, path[3 * k + 2] ?? 0);
      line(fb, pA[0] ?? 0, pA[1] ?? 0, pB[0] ?? 0, pB[1] ?? 0, pass === 0 ? 7 : 3, c);
    }
  }
}

function probeMarks(fb: Framebuffer, toXY: ToXY, rows: ProbeRow[]): void {
  for (const r of rows) {
    if (r.space === 'cmy') continue;
    toXY(pA, r.rgb.r, r.rgb.g, r.rgb.b);
    marker(fb, pA[0] ?? 0, pA[1] ?? 0, 7, BLACK, WHITE);
  }
}

/** The disc: every hue and saturation at full value. */
function drawDisc(fb: Framebuffer, bg: number): void {
  for (let row = 0; row < PLOT; row++) {
    for (let x = 0; x < PLOT; x++) {
      const dx = x + 0.5 - PLOT / 2;
      const dy = PLOT / 2 - (row + 0.5);
      const s = Math.hypot(dx, dy) / (PLOT / 2 - 6);
      let c = bg;
      if (s <= 1) {
        let a = (Math.atan2(dy, dx) * 180) / Math.PI;
        if (a < 0) a += 360;
        hsvInto(hsvS, a, s, 1);
        c = packColor(hsvS[0] ?? 0, hsvS[1] ?? 0, hsvS[2] ?? 0);
      }
      fb.color[row * PLOT + x] = c;
    }
  }
}

/** The cube: twelve edges, corners in their colours. */
function drawCube(fb: Framebuffer, bg: number, fg: number): void {
  fb.clear(bg);
  for (let e = 0; e < 12; e++) {
    const axis = e >> 2;
    const a = (e & 1) === 1 ? 1 : 0;
    const b = (e & 2) === 2 ? 1 : 0;
    const p0 = axis === 0 ? [0, a, b] : axis === 1 ? [a, 0, b] : [a, b, 0];
    const p1 = axis === 0 ? [1, a, b] : axis === 1 ? [a, 1, b] : [a, b, 1];
    cubeXY(pA, p0[0] ?? 0, p0[1] ?? 0, p0[2] ?? 0);
    cubeXY(pB, p1[0] ?? 0, p1[1] ?? 0, p1[2] ?? 0);
    line(fb, pA[0] ?? 0, pA[1] ?? 0, pB[0] ?? 0, pB[1] ?? 0, 1, fg);
  }
  for (let k = 0; k < 8; k++) {
    const r = k & 1;
    const g = (k >> 1) & 1;
    const b = (k >> 2) & 1;
    cubeXY(pA, r, g, b);
    const x = pA[0] ?? 0;
    const y = pA[1] ?? 0;
    rect(fb, x - 5, y - 5, x + 6, y + 6, fg);
    rect(fb, x - 4, y - 4, x + 5, y + 5, packColor(r, g, b));
  }
}

/** The three strips (one per colour model) with the probe's notch. */
function stripsFigure() {
  const fbs = SPACES.map(() => new Framebuffer(STRIP_W, STRIP_H));
  const canvases = SPACES.map((s) =>
    h('canvas', {
      class: 'colour-canvas strip-canvas',
      width: STRIP_W,
      height: STRIP_H,
      role: 'img',
      'data-space': s,
    }),
  );
  const rows = SPACES.map((s, i) =>
    h('div', { class: 'strip-row' }, h('span', { class: 'strip-name' }, spaceLabel(s)), canvases[i] ?? ''),
  );
  function render(v: View): void {
    const fg = cssPixel('--fg', BLACK);
    SPACES.forEach((_space, i) => {
      const buf = v.gradients.strips[i];
      const fb = fbs[i];
      const cv = canvases[i];
      if (buf === undefined || fb === undefined || cv === undefined) return;
      for (let x = 0; x < STRIP_W; x++) {
        const c = packColor(buf[3 * x] ?? 0, buf[3 * x + 1] ?? 0, buf[3 * x + 2] ?? 0);
        for (let row = 0; row < STRIP_H; row++) fb.color[row * STRIP_W + x] = c;
      }
      // The probe: notches at the top and bottom edge only, so the strip's middle row stays the pure gradient.
      rect(fb, v.notch - 1, 0, v.notch + 2, NOTCH, fg);
      rect(fb, v.notch - 1, STRIP_H - NOTCH, v.notch + 2, STRIP_H, fg);
      const c2d = cv.getContext('2d');
      if (c2d !== null) present(c2d, fb);
      cv.setAttribute('aria-label', v.stripLabels[i] ?? '');
    });
  }
  return { rows, render };
}

/** The paths through the hue disc and the RGB cube. */
function pathsFigure(io: IO) {
  const discFb = new Framebuffer(PLOT, PLOT);
  const cubeFb = new Framebuffer(PLOT, PLOT);
  const canvas = (label: string): HTMLCanvasElement =>
    h('canvas', { class: 'colour-canvas', width: PLOT, height: PLOT, role: 'img', 'aria-label': label });
  const disc = canvas(msg.t('discLabel'));
  const cube = canvas(msg.t('cubeLabel'));
  const el = h(
    'div',
    {},
    h(
      'div',
      { class: 'colour-figure-grid' },
      h(
        'figure',
        {},
        disc,
        h('figcaption', {}, msg.t('discTitle')),
        savePngButton(disc, () => 'hue-disc-paths.png'),
      ),
      h('figure', {}, cube, h('figcaption', {}, msg.t('cubeTitle'))),
    ),
    h('p', { class: 'hint' }, msg.t('legend')),
    h(
      'div',
      { class: 'button-row' },
      savePngButton(cube, () => derive(io.state()).file),
    ),
  );
  function render(v: View): void {
    const bg = cssPixel('--bg', WHITE);
    const fg = cssPixel('--fg', BLACK);
    const { pathRgb, pathHsv } = v.gradients;
    drawDisc(discFb, bg);
    drawPath(discFb, pathRgb, discXY, WHITE);
    drawPath(discFb, pathHsv, discXY, BLACK);
    probeMarks(discFb, discXY, v.rows);
    drawCube(cubeFb, bg, fg);
    drawPath(cubeFb, pathRgb, cubeXY, WHITE);
    drawPath(cubeFb, pathHsv, cubeXY, BLACK);
    probeMarks(cubeFb, cubeXY, v.rows);
    const dctx = disc.getContext('2d');
    if (dctx !== null) present(dctx, discFb);
    const cctx = cube.getContext('2d');
    if (cctx !== null) present(cctx, cubeFb);
  }
  return { el, render };
}

/** The strips, the stepper and the paths: the figure column. */
function figure(io: IO) {
  const strips = stripsFigure();
  const paths = pathsFigure(io);
  const stepper = new Stepper(
    T_STEPS + 1,
    (k) => io.dispatch({ type: 't', t: k / T_STEPS }),
    Math.round(io.state().t * T_STEPS),
  );
  const el = h(
    'div',
    { class: 'widget-figure' },
    ...strips.rows,
    stepper.el,
    h('p', { class: 'hint' }, msg.t('stepHelp')),
    h('p', { class: 'note' }, msg.t('lecture'), ' ', msg.t('cmyNote')),
    h('h3', {}, msg.t('pathsTitle')),
    paths.el,
  );
  function render(v: View, _s: Params): void {
    if (v.frame !== null && stepper.cursor !== v.frame) stepper.setCount(T_STEPS + 1, v.frame);
    strips.render(v);
    paths.render(v);
  }
  return { el, render, destroy: () => stepper.destroy() };
}

/** The end colours, t, the presets, the probe table and the formulas: the side column. */
function side(io: IO) {
  const s0 = io.state();
  const aField = new HexField(
    msg.t('start'),
    s0.a,
    msg.t('hexBad'),
    (rgb) => io.dispatch({ type: 'a', rgb }),
    `${msg.t('start')}: ${msg.t('systemPicker')}`,
  );
  const bField = new HexField(
    msg.t('end'),
    s0.b,
    msg.t('hexBad'),
    (rgb) => io.dispatch({ type: 'b', rgb }),
    `${msg.t('end')}: ${msg.t('systemPicker')}`,
  );
  const tField = new SliderField(msg.t('probe'), 0, 1, 0.01, s0.t, (t) => io.dispatch({ type: 't', t }));
  const swap = h('button', { type: 'button', class: 'secondary' }, msg.t('swap'));
  swap.addEventListener('click', () => io.dispatch({ type: 'swap' }));
  const presetButtons = PRESETS.map((pr) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(`p_${pr.id}`));
    b.addEventListener('click', () => io.dispatch({ type: 'preset', id: pr.id }));
    return b;
  });
  const table = new DataTable<ProbeRow>(
    [
      { header: () => msg.t('colSpace'), cell: (r) => spaceLabel(r.space) },
      { header: () => msg.t('colHex'), cell: (r) => r.hex },
      { header: () => msg.t('colRgb'), cell: (r) => `(${r.rgb8.join(', ')})`, numeric: true },
      { header: () => msg.t('colHsv'), cell: (r) => hsvText(r), numeric: true },
    ],
    msg.t('tableCaption', { t: fmt(s0.t, 2) }),
  );
  const fRgb = new Formula('', true, msg.t('formulaRgb'));
  const fHsv = new Formula('', true, msg.t('formulaHsv'));
  const arcNote = h('p', { class: 'note' });
  const el = h(
    'div',
    { class: 'widget-side' },
    h('div', { class: 'controls' }, aField.el, bField.el, tField.el),
    h('div', { class: 'button-row' }, swap),
    h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('presets') }, ...presetButtons),
    table.el,
    h('h4', {}, msg.t('formulaRgb')),
    fRgb.el,
    h('h4', {}, msg.t('formulaHsv')),
    fHsv.el,
    arcNote,
  );
  function setFields(s: Params): void {
    aField.set(s.a);
    bField.set(s.b);
    tField.set(s.t);
  }
  function render(v: View, s: Params): void {
    setFields(s);
    table.setCaption(v.caption);
    table.render(v.rows);
    fRgb.set(v.texRgb);
    fHsv.set(v.texHsv);
    arcNote.textContent = v.arcNote;
    arcNote.hidden = v.arcNote === '';
  }
  return { el, render, fail: setFields };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const colourInterpolation = defineModelWidget({ model, liveLabel: () => msg.t('probe'), view });
