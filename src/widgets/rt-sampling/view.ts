// The "Antialiasing by supersampling" widget: the sampling patterns inside one pixel and their effect on a jagged edge, side by side with one ray per pixel.
import { fmt } from '../../services/i18n';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { fitCanvas } from '../../render/surface';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { cssColour } from '../kit/plane2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { savePngButton } from '../kit/savepng';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { IMG_H, IMG_W, KINDS, model, params, PIXEL_GRID, type Action, type State, type View } from './model';
import './rt-sampling.css';

type Key = Parameters<typeof msg.t>[0];
type Kind = (typeof KINDS)[number];

/** Coverage 0…1 as a grey (1 = black). */
function grey(c: number): number {
  const v = Math.round(255 * (1 - c));
  return packRGBA(v, v, v, 255);
}

/** An image of coverages, enlarged without smoothing to the canvas's width, the picked pixel outlined. */
function drawZoom(
  canvas: HTMLCanvasElement,
  small: HTMLCanvasElement,
  fb: Framebuffer,
  cov: Float64Array,
  s: State,
): void {
  for (let k = 0; k < cov.length; k++) fb.set(k % IMG_W, Math.floor(k / IMG_W), grey(cov[k] ?? 0));
  const w = Math.max(120, Math.round(canvas.clientWidth || 360));
  const hh = Math.round((w * IMG_H) / IMG_W);
  const dpr = fitCanvas(canvas, w, hh, { style: 'none' }).scale;
  const sctx = small.getContext('2d');
  const g = canvas.getContext('2d');
  if (sctx === null || g === null) return;
  present(sctx, fb);
  g.imageSmoothingEnabled = false;
  g.drawImage(small, 0, 0, canvas.width, canvas.height);
  const cell = canvas.width / IMG_W;
  g.strokeStyle = cssColour('--accent', '#0b57d0');
  g.lineWidth = 2 * dpr;
  g.strokeRect(s.px * cell + dpr, s.py * cell + dpr, cell - 2 * dpr, cell - 2 * dpr);
}

/** The picked pixel enlarged: its dark part, the strata of grid patterns, and each sample (filled = hit). */
function drawPixel(canvas: HTMLCanvasElement, v: View): void {
  const g = canvas.getContext('2d');
  if (g === null) return;
  const S = canvas.width;
  const N = PIXEL_GRID;
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, S, S);
  g.fillStyle = '#9ca3af';
  for (let j = 0; j < N; j++)
    for (let i = 0; i < N; i++)
      if (v.pixelMask[j * N + i] === 1) g.fillRect((i * S) / N, (j * S) / N, S / N + 0.5, S / N + 0.5);
  if (v.strata > 0) {
    g.strokeStyle = '#6b7280';
    g.lineWidth = 1;
    g.beginPath();
    for (let k = 1; k < v.strata; k++) {
      g.moveTo((k * S) / v.strata, 0);
      g.lineTo((k * S) / v.strata, S);
      g.moveTo(0, (k * S) / v.strata);
      g.lineTo(S, (k * S) / v.strata);
    }
    g.stroke();
  }
  g.strokeStyle = '#111111';
  g.lineWidth = 2;
  g.strokeRect(1, 1, S - 2, S - 2);
  for (const p of v.samples) {
    g.beginPath();
    g.arc(p.x * S, p.y * S, 5, 0, 2 * Math.PI);
    g.fillStyle = p.hit ? '#0b57d0' : '#ffffff';
    g.fill();
    g.strokeStyle = p.hit ? '#ffffff' : '#0b57d0';
    g.lineWidth = 2;
    g.stroke();
  }
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (k, v) => io.dispatch({ type: 'set', p: { [k]: v } }),
    (k, c) => (k === 'kind' ? msg.t(`k_${c as Kind}`) : c),
  );
  const pixelCanvas = h('canvas', {
    class: 'rt-pixel',
    role: 'img',
    'aria-label': msg.t('pixel'),
    width: 280,
    height: 280,
  });
  const pixelCap = h('figcaption', {});
  const oneCanvas = h('canvas', { class: 'rt-zoom', role: 'img', 'aria-label': msg.t('oneLabel') });
  const manyCanvas = h('canvas', { class: 'rt-zoom', role: 'img', 'aria-label': '' });
  const manyCap = h('figcaption', {});
  const oneErr = h('p', { class: 'rt-err' });
  const manyErr = h('p', { class: 'rt-err' });
  const table = new DataTable<{ kind: Kind; e: number }>(
    [
      { header: () => msg.t('colKind'), cell: (r) => msg.t(`k_${r.kind}`) },
      { header: () => msg.t('colError'), cell: (r) => fmt(r.e, 4), numeric: true },
    ],
    msg.t('errorsTitle', { n: io.state().spp }),
  );
  const fbOne = new Framebuffer(IMG_W, IMG_H);
  const fbMany = new Framebuffer(IMG_W, IMG_H);
  const small = h('canvas', { width: IMG_W, height: IMG_H });
  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h(
          'div',
          { class: 'rt-side-by-side' },
          h(
            'figure',
            {},
            oneCanvas,
            h('figcaption', {}, msg.t('one')),
            oneErr,
            savePngButton(oneCanvas, () => 'one-ray.png'),
          ),
          h(
            'figure',
            {},
            manyCanvas,
            manyCap,
            manyErr,
            savePngButton(manyCanvas, () => 'many-rays.png'),
          ),
        ),
        h('p', { class: 'hint' }, msg.t('pickHelp')),
        h(
          'figure',
          { class: 'rt-pixel-figure' },
          pixelCanvas,
          pixelCap,
          savePngButton(pixelCanvas, () => 'pixel-samples.png'),
        ),
      ),
      h('div', { class: 'widget-side' }, controls.el, table.el, h('p', { class: 'note' }, msg.t('note'))),
    ),
  );
  for (const c of [oneCanvas, manyCanvas]) {
    c.addEventListener('click', (e) => {
      const r = c.getBoundingClientRect();
      io.dispatch({
        type: 'pick',
        x: ((e.clientX - r.left) / r.width) * IMG_W,
        y: ((e.clientY - r.top) / r.height) * IMG_H,
      });
    });
  }

  let last: { v: View; s: State } | null = null;
  function render(v: View, s: State): void {
    last = { v, s };
    controls.set(s);
    table.setCaption(msg.t('errorsTitle', { n: v.n }));
    table.render(v.rows, v.selected);
    drawZoom(oneCanvas, small, fbOne, v.covOne, s);
    drawZoom(manyCanvas, small, fbMany, v.covMany, s);
    const kindName = msg.t(`k_${s.kind}`);
    manyCap.textContent = msg.t('many', { kind: kindName, n: v.n });
    manyCanvas.setAttribute('aria-label', msg.t('manyLabel', { kind: kindName, n: v.n }));
    oneErr.textContent = msg.t('error', { e: fmt(v.errOne, 4) });
    manyErr.textContent = msg.t('error', { e: fmt(v.errMany, 4) });
    drawPixel(pixelCanvas, v);
    pixelCap.textContent = msg.t('pixelCap', {
      n: v.samples.length,
      k: v.hits,
      c: fmt(v.covPicked, 3),
      e: fmt(v.refPicked, 3),
    });
  }
  // The zoomed images follow the canvas's width.
  const onResize = (): void => {
    if (last !== null) render(last.v, last.s);
  };
  window.addEventListener('resize', onResize);
  return {
    render,
    announce: (v, s) =>
      msg.t('say', { kind: msg.t(`k_${s.kind}`), n: v.n, e: fmt(v.errMany, 4), e1: fmt(v.errOne, 4) }),
    fail: (s) => controls.set(s),
    destroy: () => window.removeEventListener('resize', onResize),
  };
}

export const rtSampling = defineModelWidget({ model, liveLabel: () => msg.t('note'), view });
