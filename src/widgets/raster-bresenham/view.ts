// The "Bresenham step by step" widget: drag a line in any octant, watch the normalisation, step the loop with D, dDE, dDNE.
import { bresenhamPseudoCode, type LineStep } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { fitCanvas } from '../../render/surface';
import { PixelGrid, type Highlight } from '../../render/pixelgrid';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  candidatesOf,
  clampFrame,
  frameCount,
  lineTrace,
  midpointOf,
  minorAxis,
  octantRange,
  params,
  R,
  type LineTrace,
  type Params,
} from './model';

const SET = packRGBA(37, 99, 235, 255);
const PENDING = packRGBA(37, 99, 235, 56);

/** "E" or "NE (y +1)": the choice with the original axis the minor step moves along. */
export function choiceLabel(t: LineTrace, s: LineStep): string {
  const { axis, step } = minorAxis(t);
  const c = s.move === 'E' ? msg.t('choiceE') : msg.t('choiceNE', { axis, sign: step > 0 ? '+' : '−' });
  return s.last ? msg.t('choiceLast', { c }) : c;
}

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
    const am = (-(k - 0.5) * Math.PI) / 4;
    g.fillStyle = k === octant ? col('--bg', '#ffffff') : col('--fg', '#111111');
    g.font = '600 14px system-ui, sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(String(k), cx + Math.cos(am) * r * 0.68, cy + Math.sin(am) * r * 0.68);
  }
  const len = Math.hypot(dx, dy);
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

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let trace: LineTrace | null = null;

  const message = new MessageArea();
  const live = new LiveRegion(msg.t('trace'));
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
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => {
      if (key === 'x0' || key === 'y0' || key === 'x1' || key === 'y1')
        setEnds({ ...p, [key]: Number(value) });
    },
  );
  const stepper = new Stepper(1, (k) => {
    p = { ...p, s: k };
    ctx.setParams(p);
    draw();
  });

  const octantTitle = h('h3', {});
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
  const current = h('p', { class: 'current-pixel' });
  const table = new DataTable<LineStep>(
    [
      { header: () => msg.t('colStep'), cell: (s) => String(s.index + 1), numeric: true },
      { header: () => msg.t('colX'), cell: (s) => fmt(s.x), numeric: true },
      { header: () => msg.t('colY'), cell: (s) => fmt(s.y), numeric: true },
      { header: () => msg.t('colXn'), cell: (s) => fmt(s.xNorm), numeric: true },
      { header: () => msg.t('colYn'), cell: (s) => fmt(s.yNorm), numeric: true },
      { header: () => msg.t('colD'), cell: (s) => fmt(s.D), numeric: true },
      { header: () => msg.t('colChoice'), cell: (s) => (trace === null ? s.move : choiceLabel(trace, s)) },
      { header: () => msg.t('colDNext'), cell: (s) => fmt(s.DNext), numeric: true },
    ],
    msg.t('trace'),
  );

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        grid.el,
        stepper.el,
        current,
        h('p', { class: 'hint' }, msg.t('legendCurrent')),
        h('section', { class: 'panel', 'aria-label': msg.t('trace') }, table.el),
      ),
      h(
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
          h('p', { class: 'hint' }, msg.t('midNote')),
        ),
        h('section', { class: 'panel', 'aria-label': msg.t('code') }, h('h3', {}, msg.t('code')), code),
        watchOut(msg.t('watchSwap')),
        watchOut(msg.t('watchDelta')),
      ),
    ),
    message.el,
    live.el,
  );
  octantTitle.id = 'bres-oct';

  grid.onHandleMove = (id, x, y) => {
    if (id === 'start') setEnds({ ...p, x0: x, y0: y });
    else setEnds({ ...p, x1: x, y1: y });
  };

  function rebuild(): void {
    trace = message.guard(() => lineTrace(p)) ?? null;
    const n = trace === null ? 1 : frameCount(trace);
    const s = trace === null ? 0 : clampFrame(trace, p.s);
    p = { ...p, s };
    stepper.setCount(n, s);
  }

  function setEnds(next: Params): void {
    p = { ...next };
    rebuild();
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function normItem(applied: boolean, text: string): HTMLElement {
    return h(
      'li',
      { class: applied ? 'applied' : 'not-applied' },
      text,
      ' ',
      h('span', { class: 'verdict' }, `(${applied ? msg.t('applied') : msg.t('notApplied')})`),
    );
  }

  function draw(): void {
    grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { x0: p.x0, y0: p.y0, x1: p.x1, y1: p.y1 }));
    grid.fb.clear(0);
    grid.highlights = [];
    grid.overlays = [];
    grid.setHandles([
      { id: 'start', x: p.x0, y: p.y0, label: msg.t('handleStart', { x: p.x0, y: p.y0 }) },
      { id: 'end', x: p.x1, y: p.y1, label: msg.t('handleEnd', { x: p.x1, y: p.y1 }) },
    ]);
    const t = trace;
    if (t === null) {
      grid.render();
      return;
    }
    const S = t.setup;
    const frame = clampFrame(t, p.s);
    // Pixels already set are solid, the ones still to come faint.
    t.steps.forEach((s, i) => grid.setCell(s.x, s.y, i < frame ? SET : PENDING));
    grid.overlays = [{ kind: 'segment', a: [S.x0, S.y0], b: [S.x1, S.y1], style: 'ideal' }];
    const highlights: Highlight[] = [];
    const step = frame >= 1 ? t.steps[frame - 1] : undefined;
    if (step !== undefined) {
      highlights.push({ x: step.x, y: step.y, kind: 'current' });
      const cand = candidatesOf(t, step);
      if (cand !== null)
        highlights.push(
          { x: cand.E[0], y: cand.E[1], kind: 'mark' },
          { x: cand.NE[0], y: cand.NE[1], kind: 'mark' },
        );
      const mid = midpointOf(t, step);
      if (mid !== null) grid.overlays.push({ kind: 'point', p: mid, style: 'accent', label: 'M' });
    }
    grid.highlights = highlights;
    grid.render();

    // Octant and normalisation.
    const [a, b] = octantRange(S.octant);
    octantTitle.textContent = msg.t('octant', { k: S.octant });
    octantText.textContent = msg.t('octantRange', { k: S.octant, a, b });
    compass.setAttribute('aria-label', msg.t('octantRange', { k: S.octant, a, b }));
    drawCompass(compass, S.octant, S.x1 - S.x0, S.y1 - S.y0);
    const rawDx = S.x1 - S.x0;
    const rawDy = S.y1 - S.y0;
    replace(
      normList,
      h('li', {}, msg.t('ruleM', { dy: fmt(rawDy), dx: fmt(rawDx), m: fmt(S.m) })),
      normItem(S.swappedXY, msg.t('ruleSteep')),
      normItem(S.swappedEnds, msg.t('ruleEnds')),
      normItem(S.yStep < 0, msg.t('ruleStep')),
      h('li', {}, msg.t('ruleDeltas', { dx: fmt(S.dx), dy: fmt(S.dy) })),
    );
    afterNorm.textContent = msg.t('afterNorm', { ax: fmt(S.start.x), ay: fmt(S.start.y), bx: fmt(S.end.x) });
    const countOk = t.steps.length === S.pixelCount;
    countText.textContent = `${msg.t('pixelCount', { adx: Math.abs(rawDx), ady: Math.abs(rawDy), n: S.pixelCount })}. ${
      countOk
        ? msg.t('pixelCountOk', { n: t.steps.length })
        : msg.t('pixelCountBad', { n: t.steps.length, m: S.pixelCount })
    }`;
    countText.classList.toggle('ok', countOk);
    zeroNote.hidden = !(rawDx === 0 && rawDy === 0);

    fSetup.set(
      `\\begin{aligned} D_0 &= dx - 2\\,dy = ${texNum(S.dx)} - 2\\cdot ${texNum(S.dy)} = ${texNum(S.D0)} \\\\ ` +
        `dD_E &= -2\\,dy = ${texNum(S.dDE)} \\\\ dD_{NE} &= 2\\,(dx - dy) = 2\\cdot(${texNum(S.dx)} - ${texNum(S.dy)}) = ${texNum(S.dDNE)} \\end{aligned}`,
    );
    if (step === undefined) {
      fStep.set(
        `\\text{step} = ${texNum(S.yStep)},\\quad (x, y) = (${texNum(S.start.x)}, ${texNum(S.start.y)})`,
      );
    } else if (step.move === 'NE') {
      fStep.set(
        `D = ${texNum(step.D)} < 0 \\Rightarrow \\text{NE}:\\; y \\leftarrow y + \\text{step},\\; D \\leftarrow D + dD_{NE} = ${texNum(step.D)} + ${texNum(step.dDNE)} = ${texNum(step.DNext)}`,
      );
    } else {
      fStep.set(
        `D = ${texNum(step.D)} \\ge 0 \\Rightarrow \\text{E}:\\; D \\leftarrow D + dD_E = ${texNum(step.D)} + (${texNum(step.dDE)}) = ${texNum(step.DNext)}`,
      );
    }

    // Pseudo-code: the lines this frame ran, and its current one.
    const ran = step === undefined ? S.pseudoCodeLines : step.pseudoCodeLines;
    const cur =
      step === undefined ? (S.pseudoCodeLines[S.pseudoCodeLines.length - 1] ?? -1) : step.pseudoCodeLine;
    codeLines.forEach((li, i) => {
      li.classList.toggle('ran', ran.includes(i));
      li.classList.toggle('current', i === cur);
      if (i === cur) li.setAttribute('aria-current', 'step');
      else li.removeAttribute('aria-current');
    });

    table.render(t.steps, frame - 1);
    if (step === undefined) {
      current.textContent = msg.t('setupSay', {
        k: S.octant,
        swap: S.swappedXY ? msg.t('swapYes') : msg.t('swapNo'),
        ends: S.swappedEnds ? msg.t('endsYes') : msg.t('endsNo'),
        step: fmt(S.yStep),
        dx: fmt(S.dx),
        dy: fmt(S.dy),
        D: fmt(S.D0),
        n: S.pixelCount,
      });
    } else {
      current.textContent = msg.t('stepSay', {
        i: step.index + 1,
        n: t.steps.length,
        x: fmt(step.x),
        y: fmt(step.y),
        D: fmt(step.D),
        c: choiceLabel(t, step),
        Dn: fmt(step.DNext),
      });
    }
    live.say(current.textContent);
  }

  const onTheme = (): void => draw();
  window.addEventListener('cgc-theme', onTheme);
  rebuild();
  draw();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      grid.destroy();
      live.destroy();
      window.removeEventListener('cgc-theme', onTheme);
    },
  };
}

export const rasterBresenham = defineWidget({ params, mount });
