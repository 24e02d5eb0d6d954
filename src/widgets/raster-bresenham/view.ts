// The "Bresenham step by step" widget: drag a line in any octant, watch the normalisation, step the loop with D, dDE, dDNE.
import '../kit/raster.css';
import { bresenhamPseudoCode, type LineStep } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { canvasFont, fitCanvas, readPalette } from '../../render/surface';
import { PixelGrid, type Highlight } from '../../render/pixelgrid';
import { h, replace } from '../kit/dom';
import { rich } from '../kit/richtext';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { endsMoved } from '../kit/ends';
import { setEndHandles } from '../kit/endhandles';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { choiceLabel, model, params, R, type Action, type State, type View } from './model';

const SET = packRGBA(37, 99, 235, 255);
const PENDING = packRGBA(37, 99, 235, 56);

/** The eight octants around a point, the current one filled, with the line's direction as an arrow (y up). */
function drawCompass(c: HTMLCanvasElement, octant: number, dx: number, dy: number): void {
  const size = 132;
  const dpr = fitCanvas(c, size, size).scale;
  const g = c.getContext('2d');
  if (g === null) return;
  const css = getComputedStyle(c);
  const col = (name: string, fb: string): string => css.getPropertyValue(name).trim() || fb;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, size, size);
  const cx = size / 2;
  const cy = size / 2;
  const r = size / 2 - 4;
  const len = Math.hypot(dx, dy);
  // The direction in canvas angles (y down); the current octant's number moves aside so the arrow misses it.
  const arrow = len > 0 ? Math.atan2(-dy / len, dx / len) : Number.NaN;
  for (let k = 1; k <= 8; k++) {
    // Canvas angles run clockwise (y down): negate the lecture's counter-clockwise angles.
    const a0 = (-(k - 1) * Math.PI) / 4;
    const a1 = (-k * Math.PI) / 4;
    g.beginPath();
    g.moveTo(cx, cy);
    g.arc(cx, cy, r, a0, a1, true);
    g.closePath();
    g.fillStyle = k === octant ? col('--accent', '#0b57d0') : col('--bg-2', '#f3f4f6');
    g.fill();
    g.strokeStyle = col('--border', '#71717a');
    g.lineWidth = 1;
    g.stroke();
    let am = (-(k - 0.5) * Math.PI) / 4;
    if (k === octant && Number.isFinite(arrow)) {
      const off = Math.atan2(Math.sin(am - arrow), Math.cos(am - arrow));
      if (Math.abs(off) < 0.3) am = arrow + (off < 0 ? -0.3 : 0.3);
    }
    g.fillStyle = k === octant ? col('--bg', '#ffffff') : col('--fg', '#111111');
    g.font = canvasFont(readPalette(c), 14, '600');
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(String(k), cx + Math.cos(am) * r * 0.68, cy + Math.sin(am) * r * 0.68);
  }
  if (len > 0) {
    const ux = dx / len;
    const uy = -dy / len;
    g.strokeStyle = col('--accent-2', '#b3261e');
    g.fillStyle = g.strokeStyle;
    g.lineWidth = 3;
    g.beginPath();
    g.moveTo(cx, cy);
    g.lineTo(cx + ux * r * 0.95, cy + uy * r * 0.95);
    g.stroke();
    g.beginPath();
    g.arc(cx, cy, 3.5, 0, Math.PI * 2);
    g.fill();
  }
}

/** The grid with its handles, the stepper and the trace table: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const p = io.state();
  const grid = new PixelGrid({
    png: () => 'bresenham.png',
    cols: 2 * R + 1,
    rows: 2 * R + 1,
    x0: -R,
    y0: -R,
    label: msg.t('gridLabel', { x0: p.x0, y0: p.y0, x1: p.x1, y1: p.y1 }),
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 34,
  });
  grid.onHandleMove = (id, x, y) => io.dispatch(endsMoved(id, x, y));
  const handles = (s: State): void =>
    setEndHandles(grid, s, (end, x, y) => msg.t(end === 'start' ? 'handleStart' : 'handleEnd', { x, y }));
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }), 0, 'setup');
  let shown: View | null = null;
  const table = new DataTable<LineStep>(
    [
      { header: () => msg.t('colStep'), cell: (s) => String(s.index + 1), numeric: true },
      { header: () => msg.t('colX'), cell: (s) => fmt(s.x), numeric: true },
      { header: () => msg.t('colY'), cell: (s) => fmt(s.y), numeric: true },
      { header: () => msg.t('colXn'), cell: (s) => fmt(s.xNorm), numeric: true },
      { header: () => msg.t('colYn'), cell: (s) => fmt(s.yNorm), numeric: true },
      { header: () => msg.t('colD'), cell: (s) => fmt(s.D), numeric: true },
      {
        header: () => msg.t('colChoice'),
        cell: (s) => (shown === null ? s.move : choiceLabel(shown.trace, s)),
      },
      { header: () => msg.t('colDNext'), cell: (s) => fmt(s.DNext), numeric: true },
    ],
    msg.t('trace'),
  );
  const current = h('p', { class: 'current-pixel' });
  const el = h(
    'div',
    { class: 'widget-figure' },
    grid.el,
    stepper.el,
    current,
    h('p', { class: 'hint' }, msg.t('legendCurrent')),
    h('section', { class: 'panel', 'aria-label': msg.t('trace') }, table.el),
  );

  function render(v: View, s: State): void {
    shown = v;
    stepper.setCount(v.count, v.frame);
    grid.canvas.setAttribute('aria-label', v.gridLabel);
    grid.fb.clear(0);
    handles(s);
    // Pixels already set are solid, the ones still to come faint.
    for (const px of v.pixels) grid.setCell(px.x, px.y, px.set ? SET : PENDING);
    const S = v.trace.setup;
    grid.overlays = [{ kind: 'segment', a: [S.x0, S.y0], b: [S.x1, S.y1], style: 'ideal' }];
    if (v.midpoint !== null)
      grid.overlays.push({ kind: 'point', p: v.midpoint, style: 'accent', label: 'M' });
    const highlights: Highlight[] = [];
    if (v.current !== null) highlights.push({ x: v.current[0], y: v.current[1], kind: 'current' });
    if (v.candidates !== null) {
      const { E, NE } = v.candidates;
      highlights.push({ x: E[0], y: E[1], kind: 'mark' }, { x: NE[0], y: NE[1], kind: 'mark' });
    }
    grid.highlights = highlights;
    grid.render();
    table.render(v.trace.steps, v.frame - 1);
    current.textContent = v.say;
  }

  function fail(s: State): void {
    grid.fb.clear(0);
    grid.highlights = [];
    grid.overlays = [];
    handles(s);
    grid.render();
  }

  return { el, render, fail, destroy: () => (stepper.destroy(), grid.destroy()) };
}

/** The octant, the normalisation, the formulas and the pseudo-code: the side column. */
function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => {
      if (key === 'x0' || key === 'y0' || key === 'x1' || key === 'y1') {
        io.dispatch({ type: 'ends', [key]: Number(value) });
      }
    },
  );
  const octantTitle = h('h3', { id: 'bres-oct' });
  const octantText = h('p', {});
  const compass = h('canvas', {
    class: 'octant-compass',
    role: 'img',
    'aria-label': msg.t('octant', { k: 1 }),
  });
  const normList = h('ol', { class: 'norm-list' });
  const afterNorm = h('p', {});
  const countText = h('p', { class: 'pixel-count' });
  const zeroNote = h('p', { class: 'note', hidden: true }, msg.t('zeroLength'));
  const fSetup = new Formula('', true, msg.t('formulas'));
  const fStep = new Formula('', true, msg.t('formulas'));
  // Focusable: the listing scrolls sideways on narrow screens and in presenter mode.
  const code = h('ol', { class: 'code-listing', start: 0, tabindex: 0, 'aria-label': msg.t('code') });
  const codeLines = bresenhamPseudoCode.map((line) => h('li', {}, h('code', {}, line)));
  code.append(...codeLines);
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel octant-panel', 'aria-labelledby': 'bres-oct' },
      octantTitle,
      h('div', { class: 'octant-row' }, compass, octantText),
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('normalisation') },
      h('h3', {}, msg.t('normalisation')),
      normList,
      afterNorm,
      countText,
      zeroNote,
    ),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('formulas') },
      h('h3', {}, msg.t('formulas')),
      fSetup.el,
      fStep.el,
      h('p', { class: 'hint' }, ...rich(msg.t('midNote'))),
    ),
    h('section', { class: 'panel', 'aria-label': msg.t('code') }, h('h3', {}, msg.t('code')), code),
    watchOut(msg.t('watchSwap')),
    watchOut(msg.t('watchDelta')),
  );

  function normItem(applied: boolean, text: string): HTMLElement {
    return h(
      'li',
      { class: applied ? 'applied' : 'not-applied' },
      text,
      ' ',
      h('span', { class: 'verdict' }, `(${applied ? msg.t('applied') : msg.t('notApplied')})`),
    );
  }

  function render(v: View, s: State): void {
    controls.set(s);
    octantTitle.textContent = v.octant.title;
    octantText.textContent = v.octant.text;
    compass.setAttribute('aria-label', v.octant.text);
    drawCompass(compass, v.octant.k, v.octant.dx, v.octant.dy);
    replace(
      normList,
      ...v.rules.map((r) => (r.applied === null ? h('li', {}, r.text) : normItem(r.applied, r.text))),
    );
    afterNorm.textContent = v.afterNorm;
    countText.textContent = v.countText;
    countText.classList.toggle('ok', v.countOk);
    zeroNote.hidden = !v.zeroLength;
    fSetup.set(v.texSetup);
    fStep.set(v.texStep);
    // Pseudo-code: the lines this frame ran, and its current one.
    codeLines.forEach((li, i) => {
      li.classList.toggle('ran', v.ran.includes(i));
      li.classList.toggle('current', i === v.codeLine);
      if (i === v.codeLine) li.setAttribute('aria-current', 'step');
      else li.removeAttribute('aria-current');
    });
  }

  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterBresenham = defineModelWidget({ model, liveLabel: () => msg.t('trace'), view });
