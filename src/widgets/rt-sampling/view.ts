// The "Antialiasing by supersampling" widget: the sampling patterns inside one pixel and their effect on a jagged edge, side by side with one ray per pixel.
import { fmt } from '../../services/i18n';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { fitCanvas } from '../../render/surface';
import { savePngButton } from '../kit/savepng';
import { cssColour } from '../kit/plane2d';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  coverage,
  IMG_H,
  IMG_W,
  inside,
  KINDS,
  params,
  patternsFor,
  referenceCoverage,
  rmsError,
  type Params,
} from './model';
import type { Sample2 } from '../../core';

type Key = Parameters<typeof msg.t>[0];
type Kind = (typeof KINDS)[number];

/** Coverage 0…1 as a grey (1 = black). */
function grey(c: number): number {
  const v = Math.round(255 * (1 - c));
  return packRGBA(v, v, v, 255);
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('note'));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    p,
    (k, v) => {
      p = { ...p, [k]: v };
      ctx.setParams(p);
      render();
    },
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
  const oneCap = h('figcaption', {}, msg.t('one'));
  const manyCap = h('figcaption', {});
  const oneErr = h('p', { class: 'rt-err' });
  const manyErr = h('p', { class: 'rt-err' });
  const table = new DataTable<{ kind: Kind; e: number }>(
    [
      { header: () => msg.t('colKind'), cell: (r) => msg.t(`k_${r.kind}`) },
      { header: () => msg.t('colError'), cell: (r) => fmt(r.e, 4), numeric: true },
    ],
    msg.t('errorsTitle', { n: p.spp }),
  );
  const fbOne = new Framebuffer(IMG_W, IMG_H);
  const fbMany = new Framebuffer(IMG_W, IMG_H);
  const small = h('canvas', { width: IMG_W, height: IMG_H });
  const covOne = new Float64Array(IMG_W * IMG_H);
  const covMany = new Float64Array(IMG_W * IMG_H);
  let ref = referenceCoverage(p.angle);
  let refAngle = p.angle;
  let patterns: Sample2[][] = [];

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
            oneCap,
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
    message.el,
    live.el,
  );

  for (const c of [oneCanvas, manyCanvas]) {
    c.addEventListener('click', (e) => {
      const r = c.getBoundingClientRect();
      const x = Math.floor(((e.clientX - r.left) / r.width) * IMG_W);
      const y = Math.floor(((e.clientY - r.top) / r.height) * IMG_H);
      p = { ...p, px: Math.max(0, Math.min(IMG_W - 1, x)), py: Math.max(0, Math.min(IMG_H - 1, y)) };
      controls.set(p);
      ctx.setParams(p);
      render();
    });
  }

  function drawZoom(canvas: HTMLCanvasElement, fb: Framebuffer): void {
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
    g.strokeRect(p.px * cell + dpr, p.py * cell + dpr, cell - 2 * dpr, cell - 2 * dpr);
  }

  function drawPixel(pat: readonly Sample2[]): { k: number } {
    const g = pixelCanvas.getContext('2d');
    let k = 0;
    if (g === null) return { k };
    const S = pixelCanvas.width;
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, S, S);
    // The dark part of the figure inside this pixel, rasterised finely.
    const N = 70;
    g.fillStyle = '#9ca3af';
    for (let j = 0; j < N; j++) {
      for (let i = 0; i < N; i++) {
        if (inside(p.px + (i + 0.5) / N, p.py + (j + 0.5) / N, p.angle))
          g.fillRect((i * S) / N, (j * S) / N, S / N + 0.5, S / N + 0.5);
      }
    }
    // Strata of the grid-based patterns.
    const side = Math.round(Math.sqrt(pat.length));
    if (p.kind === 'regular' || p.kind === 'jittered') {
      g.strokeStyle = '#6b7280';
      g.lineWidth = 1;
      g.beginPath();
      for (let s = 1; s < side; s++) {
        g.moveTo((s * S) / side, 0);
        g.lineTo((s * S) / side, S);
        g.moveTo(0, (s * S) / side);
        g.lineTo(S, (s * S) / side);
      }
      g.stroke();
    }
    g.strokeStyle = '#111111';
    g.lineWidth = 2;
    g.strokeRect(1, 1, S - 2, S - 2);
    for (const [sx, sy] of pat) {
      const hit = inside(p.px + sx, p.py + sy, p.angle);
      if (hit) k++;
      g.beginPath();
      g.arc(sx * S, sy * S, 5, 0, 2 * Math.PI);
      g.fillStyle = hit ? '#0b57d0' : '#ffffff';
      g.fill();
      g.strokeStyle = hit ? '#ffffff' : '#0b57d0';
      g.lineWidth = 2;
      g.stroke();
    }
    return { k };
  }

  function render(): void {
    const ok = message.guard(() => {
      const n = Number(p.spp);
      patterns = patternsFor(p.kind, n, p.seed);
      if (refAngle !== p.angle) {
        ref = referenceCoverage(p.angle);
        refAngle = p.angle;
      }
      coverage([[[0.5, 0.5]]], p.angle, covOne);
      coverage(patterns, p.angle, covMany);
      const rows = KINDS.map((kind) => ({
        kind,
        e: rmsError(coverage(patternsFor(kind, n, p.seed), p.angle), ref),
      }));
      table.setCaption(msg.t('errorsTitle', { n }));
      table.render(rows, KINDS.indexOf(p.kind));
      return n;
    });
    if (ok === undefined) return;
    const n = ok;
    for (let k = 0; k < covOne.length; k++) {
      const x = k % IMG_W;
      const y = (k - x) / IMG_W;
      fbOne.set(x, y, grey(covOne[k] ?? 0));
      fbMany.set(x, y, grey(covMany[k] ?? 0));
    }
    drawZoom(oneCanvas, fbOne);
    drawZoom(manyCanvas, fbMany);
    const kindName = msg.t(`k_${p.kind}`);
    manyCap.textContent = msg.t('many', { kind: kindName, n });
    manyCanvas.setAttribute('aria-label', msg.t('manyLabel', { kind: kindName, n }));
    const e1 = rmsError(covOne, ref);
    const en = rmsError(covMany, ref);
    oneErr.textContent = msg.t('error', { e: fmt(e1, 4) });
    manyErr.textContent = msg.t('error', { e: fmt(en, 4) });
    const idx = p.py * IMG_W + p.px;
    const pat = patterns[(p.px * 7 + p.py * 13) % patterns.length] ?? [];
    const { k } = drawPixel(pat);
    pixelCap.textContent = msg.t('pixelCap', {
      n: pat.length,
      k,
      c: fmt(covMany[idx] ?? 0, 3),
      e: fmt(ref[idx] ?? 0, 3),
    });
    live.say(msg.t('say', { kind: kindName, n, e: fmt(en, 4), e1: fmt(e1, 4) }));
  }

  const onResize = (): void => render();
  window.addEventListener('resize', onResize);
  window.addEventListener('cgc-theme', onResize);
  live.sayNow(msg.t('note'));
  render();
  return {
    destroy: () => {
      window.removeEventListener('resize', onResize);
      window.removeEventListener('cgc-theme', onResize);
      live.destroy();
    },
  };
}

export const rtSampling = defineWidget({ params, mount });
