// The "Interpolation depends on the colour model" widget: one gradient per model, their paths through the spaces, the probe values.
import { fmt } from '../../services/i18n';
import { type ColorSpace, degToRad, parseHex, radToDeg, rgbToHsv, toHex } from '../../core';
import { Framebuffer, packColor, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel, hsvInto, line, marker, rect } from '../../render/colourpics';
import { OrbitCamera, project } from '../../render/solids';
import { h } from '../kit/dom';
import { SliderField } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  hueArc,
  params,
  PRESETS,
  probe,
  reduce,
  SPACES,
  stripColours,
  type Action,
  type Params,
  type ProbeRow,
} from './model';

/** Column x of a strip is t = x / (W − 1): W odd puts t = 0.5 exactly on a column. */
export const STRIP_W = 401;
const STRIP_H = 40;
const NOTCH = 6;
const PLOT = 240;
const PATH_N = 64;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);

// Scratch buffers at module scope: the drawing loops allocate nothing.
const cols = SPACES.map(() => new Float64Array(3 * STRIP_W));
const pathRgb = new Float64Array(3 * (PATH_N + 1));
const pathHsv = new Float64Array(3 * (PATH_N + 1));
const pA = new Float64Array(3);
const pB = new Float64Array(3);
const hsvS = new Float64Array(3);

function spaceLabel(s: ColorSpace): string {
  return msg.t(s === 'rgb' ? 's_rgb' : s === 'cmy' ? 's_cmy' : 's_hsv');
}

function hsvText(r: ProbeRow): string {
  return `(${fmt(r.hsv.h, 1)}°, ${fmt(r.hsv.s * 100, 1)} %, ${fmt(r.hsv.v * 100, 1)} %)`;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('probe'));
  const stripFbs = SPACES.map(() => new Framebuffer(STRIP_W, STRIP_H));
  const strips = SPACES.map((s) =>
    h('canvas', {
      class: 'colour-canvas strip-canvas',
      width: STRIP_W,
      height: STRIP_H,
      role: 'img',
      'data-space': s,
    }),
  );
  const discFb = new Framebuffer(PLOT, PLOT);
  const cubeFb = new Framebuffer(PLOT, PLOT);
  const disc = h('canvas', {
    class: 'colour-canvas',
    width: PLOT,
    height: PLOT,
    role: 'img',
    'aria-label': msg.t('discLabel'),
  });
  const cube = h('canvas', {
    class: 'colour-canvas',
    width: PLOT,
    height: PLOT,
    role: 'img',
    'aria-label': msg.t('cubeLabel'),
  });
  const cam = new OrbitCamera(-60, 22);
  cam.span = 1.85;

  const dispatch = (a: Action): void => {
    const next = message.guard(() => reduce(p, a, parseHex));
    if (next === undefined) return;
    const endsChanged = toHex(next.a) !== toHex(p.a) || toHex(next.b) !== toHex(p.b);
    p = next;
    ctx.setParams(p);
    update(endsChanged);
  };

  const aField = new HexField(
    msg.t('start'),
    p.a,
    msg.t('hexBad'),
    (rgb) => dispatch({ type: 'a', rgb }),
    `${msg.t('start')}: ${msg.t('systemPicker')}`,
  );
  const bField = new HexField(
    msg.t('end'),
    p.b,
    msg.t('hexBad'),
    (rgb) => dispatch({ type: 'b', rgb }),
    `${msg.t('end')}: ${msg.t('systemPicker')}`,
  );
  const tField = new SliderField(msg.t('probe'), 0, 1, 0.01, p.t, (t) => dispatch({ type: 't', t }));
  const stepper = new Stepper(21, (k) => dispatch({ type: 't', t: k / 20 }), Math.round(p.t * 20));
  const swap = h('button', { type: 'button', class: 'secondary' }, msg.t('swap'));
  swap.addEventListener('click', () => dispatch({ type: 'swap' }));
  const presetButtons = PRESETS.map((pr) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(`p_${pr.id}`));
    b.addEventListener('click', () => dispatch({ type: 'preset', id: pr.id }));
    return b;
  });
  const table = new DataTable<ProbeRow>(
    [
      { header: () => msg.t('colSpace'), cell: (r) => spaceLabel(r.space) },
      { header: () => msg.t('colHex'), cell: (r) => r.hex },
      { header: () => msg.t('colRgb'), cell: (r) => `(${r.rgb8.join(', ')})`, numeric: true },
      { header: () => msg.t('colHsv'), cell: (r) => hsvText(r), numeric: true },
    ],
    msg.t('tableCaption', { t: fmt(p.t, 2) }),
  );
  const fRgb = new Formula('', true, msg.t('formulaRgb'));
  const fHsv = new Formula('', true, msg.t('formulaHsv'));
  const arcNote = h('p', { class: 'note' });

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        ...SPACES.map((s, i) =>
          h(
            'div',
            { class: 'strip-row' },
            h('span', { class: 'strip-name' }, spaceLabel(s)),
            strips[i] ?? '',
          ),
        ),
        stepper.el,
        h('p', { class: 'hint' }, msg.t('stepHelp')),
        h('p', { class: 'note' }, msg.t('lecture'), ' ', msg.t('cmyNote')),
        h('h3', {}, msg.t('pathsTitle')),
        h(
          'div',
          { class: 'colour-figure-grid' },
          h('figure', {}, disc, h('figcaption', {}, msg.t('discTitle'))),
          h('figure', {}, cube, h('figcaption', {}, msg.t('cubeTitle'))),
        ),
        h('p', { class: 'hint' }, msg.t('legend')),
        h(
          'div',
          { class: 'button-row' },
          savePngButton(cube, () => `rgb-cube-paths-${toHex(p.a).slice(1)}-${toHex(p.b).slice(1)}.png`),
        ),
      ),
      h(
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
      ),
    ),
    message.el,
    live.el,
  );

  function drawStrips(recompute: boolean): void {
    const fg = cssPixel('--fg', BLACK);
    const notch = Math.round(p.t * (STRIP_W - 1));
    SPACES.forEach((space, i) => {
      const buf = cols[i];
      const fb = stripFbs[i];
      const cv = strips[i];
      if (buf === undefined || fb === undefined || cv === undefined) return;
      if (recompute) stripColours(buf, p.a, p.b, space, STRIP_W);
      for (let x = 0; x < STRIP_W; x++) {
        const c = packColor(buf[3 * x] ?? 0, buf[3 * x + 1] ?? 0, buf[3 * x + 2] ?? 0);
        for (let row = 0; row < STRIP_H; row++) fb.color[row * STRIP_W + x] = c;
      }
      // The probe: notches at the top and bottom edge only, so the strip's middle row stays the pure gradient.
      rect(fb, notch - 1, 0, notch + 2, NOTCH, fg);
      rect(fb, notch - 1, STRIP_H - NOTCH, notch + 2, STRIP_H, fg);
      const c2d = cv.getContext('2d');
      if (c2d !== null) present(c2d, fb);
      cv.setAttribute(
        'aria-label',
        msg.t('stripLabel', { a: toHex(p.a), b: toHex(p.b), space: spaceLabel(space), t: fmt(p.t, 2) }),
      );
    });
  }

  function samplePaths(): void {
    const rgbBuf = cols[0];
    const hsvBuf = cols[2];
    if (rgbBuf === undefined || hsvBuf === undefined) return;
    // The strips already hold the core's colours; the paths take every (STRIP_W − 1)/PATH_N-th column.
    for (let k = 0; k <= PATH_N; k++) {
      const x = Math.round((k * (STRIP_W - 1)) / PATH_N);
      for (let c = 0; c < 3; c++) {
        pathRgb[3 * k + c] = rgbBuf[3 * x + c] ?? 0;
        pathHsv[3 * k + c] = hsvBuf[3 * x + c] ?? 0;
      }
    }
  }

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

  function drawPath(
    fb: Framebuffer,
    path: Float64Array,
    toXY: (out: Float64Array, r: number, g: number, b: number) => void,
    outline: number,
  ): void {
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

  function probeMarks(
    fb: Framebuffer,
    toXY: (out: Float64Array, r: number, g: number, b: number) => void,
    rows: ProbeRow[],
  ): void {
    for (const r of rows) {
      if (r.space === 'cmy') continue;
      toXY(pA, r.rgb.r, r.rgb.g, r.rgb.b);
      marker(fb, pA[0] ?? 0, pA[1] ?? 0, 7, BLACK, WHITE);
    }
  }

  const cubeXY = (out: Float64Array, r: number, g: number, b: number): void => {
    project(out, cam, 0.5, 0.5, 0.5, r, g, b, PLOT, PLOT);
  };

  function drawPlots(rows: ProbeRow[]): void {
    const bg = cssPixel('--bg', WHITE);
    const fg = cssPixel('--fg', BLACK);
    // The disc: every hue and saturation at full value.
    for (let row = 0; row < PLOT; row++) {
      for (let x = 0; x < PLOT; x++) {
        const dx = x + 0.5 - PLOT / 2;
        const dy = PLOT / 2 - (row + 0.5);
        const s = Math.hypot(dx, dy) / (PLOT / 2 - 6);
        let c = bg;
        if (s <= 1) {
          let a = radToDeg(Math.atan2(dy, dx));
          if (a < 0) a += 360;
          hsvInto(hsvS, a, s, 1);
          c = packColor(hsvS[0] ?? 0, hsvS[1] ?? 0, hsvS[2] ?? 0);
        }
        discFb.color[row * PLOT + x] = c;
      }
    }
    drawPath(discFb, pathRgb, discXY, WHITE);
    drawPath(discFb, pathHsv, discXY, BLACK);
    probeMarks(discFb, discXY, rows);

    // The cube: twelve edges, corners in their colours, then the paths.
    cubeFb.clear(bg);
    for (let e = 0; e < 12; e++) {
      const axis = e >> 2;
      const a = (e & 1) === 1 ? 1 : 0;
      const b = (e & 2) === 2 ? 1 : 0;
      const p0 = axis === 0 ? [0, a, b] : axis === 1 ? [a, 0, b] : [a, b, 0];
      const p1 = axis === 0 ? [1, a, b] : axis === 1 ? [a, 1, b] : [a, b, 1];
      cubeXY(pA, p0[0] ?? 0, p0[1] ?? 0, p0[2] ?? 0);
      cubeXY(pB, p1[0] ?? 0, p1[1] ?? 0, p1[2] ?? 0);
      line(cubeFb, pA[0] ?? 0, pA[1] ?? 0, pB[0] ?? 0, pB[1] ?? 0, 1, fg);
    }
    for (let k = 0; k < 8; k++) {
      const r = k & 1;
      const g = (k >> 1) & 1;
      const b = (k >> 2) & 1;
      cubeXY(pA, r, g, b);
      rect(cubeFb, (pA[0] ?? 0) - 5, (pA[1] ?? 0) - 5, (pA[0] ?? 0) + 6, (pA[1] ?? 0) + 6, fg);
      rect(
        cubeFb,
        (pA[0] ?? 0) - 4,
        (pA[1] ?? 0) - 4,
        (pA[0] ?? 0) + 5,
        (pA[1] ?? 0) + 5,
        packColor(r, g, b),
      );
    }
    drawPath(cubeFb, pathRgb, cubeXY, WHITE);
    drawPath(cubeFb, pathHsv, cubeXY, BLACK);
    probeMarks(cubeFb, cubeXY, rows);
    const dctx = disc.getContext('2d');
    if (dctx !== null) present(dctx, discFb);
    const cctx = cube.getContext('2d');
    if (cctx !== null) present(cctx, cubeFb);
  }

  function update(recompute: boolean): void {
    aField.set(p.a);
    bField.set(p.b);
    tField.set(p.t);
    const k = Math.round(p.t * 20);
    if (Math.abs(k / 20 - p.t) < 1e-9 && stepper.cursor !== k) stepper.setCount(21, k);
    const rows = message.guard(() => probe(p));
    if (rows === undefined) return;
    drawStrips(recompute);
    if (recompute) samplePaths();
    drawPlots(rows);
    table.setCaption(msg.t('tableCaption', { t: fmt(p.t, 2) }));
    table.render(rows);
    const t = p.t;
    const n = (v: number): string => texNum(v, 3);
    const rgb = rows[0];
    fRgb.set(
      `\\begin{gathered}c(t)=(1-t)\\,a+t\\,b\\\\=(1-${n(t)})\\begin{pmatrix}${n(p.a.r)}\\\\${n(p.a.g)}\\\\${n(p.a.b)}\\end{pmatrix}+${n(t)}\\begin{pmatrix}${n(p.b.r)}\\\\${n(p.b.g)}\\\\${n(p.b.b)}\\end{pmatrix}=\\begin{pmatrix}${n(rgb?.rgb.r ?? 0)}\\\\${n(rgb?.rgb.g ?? 0)}\\\\${n(rgb?.rgb.b ?? 0)}\\end{pmatrix}` +
        `\\\\[0.4em]\\text{CMY: }\\;(1-t)(1-a)+t\\,(1-b)\\\\=1-\\big((1-t)\\,a+t\\,b\\big)=1-c(t)\\end{gathered}`,
    );
    const arc = hueArc(p.a, p.b);
    const ha = rgbToHsv(p.a);
    const hb = rgbToHsv(p.b);
    const hsvRow = rows[2];
    fHsv.set(
      `\\begin{aligned}&h(t)=h_a+t\\,\\Delta h=${n(arc.h0)}^\\circ+${n(t)}\\cdot(${n(arc.dh)}^\\circ)\\equiv${n(hsvRow?.hsv.h ?? 0)}^\\circ\\\\&s(t)=(1-t)\\cdot${n(ha.s)}+t\\cdot${n(hb.s)}=${n(hsvRow?.hsv.s ?? 0)},\\quad v(t)=(1-t)\\cdot${n(ha.v)}+t\\cdot${n(hb.v)}=${n(hsvRow?.hsv.v ?? 0)}\\end{aligned}`,
    );
    const notes: string[] = [];
    if (arc.greyA || arc.greyB) notes.push(msg.t('greyEnd'));
    if (Math.abs(Math.abs(arc.dh) - 180) < 1e-9) notes.push(msg.t('half'));
    arcNote.textContent = notes.join(' ');
    arcNote.hidden = notes.length === 0;
    live.say(
      msg.t('say', {
        t: fmt(t, 2),
        rgb: `${rows[0]?.hex ?? ''} (${rows[0]?.rgb8.join(', ') ?? ''})`,
        cmy: `${rows[1]?.hex ?? ''}`,
        hsv: `${rows[2]?.hex ?? ''} ${rows[2] !== undefined ? hsvText(rows[2]) : ''}`,
      }),
    );
  }

  const onTheme = (): void => update(false);
  window.addEventListener('cgc-theme', onTheme);
  update(true);
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      window.removeEventListener('cgc-theme', onTheme);
      stepper.destroy();
      live.destroy();
    },
  };
}

export const colourInterpolation = defineWidget({ params, mount });
