// The "Acceleration" widget: the same mesh scene rendered by brute force, BVH (SAH or median) and k-d tree in workers, with the counters, the boxes level by level, BVH against k-d tree, the AABB slab test and O(n) against O(log n).
import '../kit/raytrace.css';
import './style.css';
import { fmt } from '../../services/i18n';
import type { BVHNodeInfo } from '../../core';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { fitCanvas } from '../../render/surface';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { cssColour } from '../kit/plane2d';
import { savePngButton } from '../kit/savepng';
import { DataTable } from '../kit/table';
import { TracerPool } from '../kit/rtpool';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import {
  CONFIGS,
  differingPixels,
  keyOf,
  model,
  params,
  projector,
  sceneCamera,
  scalingPoints,
  shownConfig,
  type Action,
  type Params,
  type ScalingPoint,
  type State,
  type View,
} from './model';

type Key = Parameters<typeof msg.t>[0];
type IO = ViewIO<State, Action>;

/** The twelve edges of a box, projected into the picture. */
function drawBox(
  g: CanvasRenderingContext2D,
  proj: (x: number, y: number, z: number) => [number, number] | null,
  b: BVHNodeInfo,
): void {
  const c: ([number, number] | null)[] = [];
  for (let k = 0; k < 8; k++)
    c.push(proj(k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]));
  g.beginPath();
  for (let k = 0; k < 8; k++) {
    for (const bit of [1, 2, 4]) {
      // Each edge once: from the corner without the bit to the corner with it.
      if (k & bit) continue;
      const pa = c[k];
      const pb = c[k | bit];
      if (pa == null || pb == null) continue;
      g.moveTo(pa[0], pa[1]);
      g.lineTo(pb[0], pb[1]);
    }
  }
  g.stroke();
}

/** Brute force against the BVH's measured work per ray, both axes logarithmic. */
function drawPlot(plot: HTMLCanvasElement, scaling: readonly ScalingPoint[]): void {
  const css = Math.max(260, Math.min(640, plot.parentElement?.clientWidth ?? 480));
  const H = Math.round(css * 0.55);
  const dpr = fitCanvas(plot, css, H).scale;
  const g = plot.getContext('2d');
  if (g === null) return;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = cssColour('--grid-bg', '#fff');
  g.fillRect(0, 0, css, H);
  const L = 48;
  const B = H - 28;
  const lx = (n: number): number => L + ((Math.log10(n) - 2) / (Math.log10(30000) - 2)) * (css - L - 10);
  const ly = (v: number): number => B - (Math.log10(Math.max(1, v)) / Math.log10(30000)) * (B - 10);
  g.strokeStyle = cssColour('--grid-line', '#aaa');
  g.fillStyle = cssColour('--fg', '#111');
  g.font = '11px sans-serif';
  g.lineWidth = 1;
  for (const v of [1, 10, 100, 1000, 10000]) {
    g.beginPath();
    g.moveTo(L, ly(v));
    g.lineTo(css - 10, ly(v));
    g.stroke();
    g.fillText(String(v), 4, ly(v) + 4);
  }
  for (const n of [100, 1000, 10000]) g.fillText(`n = ${n}`, lx(n) - 16, H - 10);
  const line = (key: 'brute' | 'bvh', colour: string, dash: number[]): void => {
    g.strokeStyle = colour;
    g.fillStyle = colour;
    g.lineWidth = 2.5;
    g.setLineDash(dash);
    g.beginPath();
    scaling.forEach((s, i) => (i === 0 ? g.moveTo(lx(s.n), ly(s[key])) : g.lineTo(lx(s.n), ly(s[key]))));
    g.stroke();
    g.setLineDash([]);
    for (const s of scaling) {
      g.beginPath();
      g.arc(lx(s.n), ly(s[key]), 3.5, 0, 2 * Math.PI);
      g.fill();
    }
  };
  line('brute', cssColour('--bad', '#b3261e'), [6, 4]);
  line('bvh', cssColour('--good', '#146c2e'), []);
  g.font = '12px sans-serif';
  g.fillStyle = cssColour('--bad', '#b3261e');
  g.fillText(msg.t('legendBrute'), L + 8, 18);
  g.fillStyle = cssColour('--good', '#146c2e');
  g.fillText(msg.t('legendBvh'), L + 8, 34);
  const last = scaling[scaling.length - 1];
  if (last !== undefined)
    plot.setAttribute('aria-label', msg.t('plotLabel', { n: last.n, b: last.brute, v: fmt(last.bvh, 1) }));
}

/** The picture from the workers with the boxes over it, its status and the buttons: the figure column. */
function figure(io: IO) {
  const pool = new TracerPool();
  const canvas = h('canvas', { class: 'rt-render', role: 'img', 'aria-label': '' });
  const status = h('p', { class: 'rt-status', 'aria-live': 'off' });
  const boxInfo = h('p', { class: 'hint' });
  const compareBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('compare'));
  compareBtn.addEventListener('click', () => io.dispatch({ type: 'compare' }));
  const el = h(
    'div',
    { class: 'widget-figure' },
    canvas,
    status,
    boxInfo,
    h(
      'div',
      { class: 'button-row' },
      compareBtn,
      savePngButton(canvas, () => 'bvh-render.png'),
    ),
  );
  let fb = new Framebuffer(1, 1);
  let vm: View | null = null;
  let job = 0;
  let started = { key: '', warm: false };
  // The last picture per method and size, for "same picture as brute force" (pixels stay out of the state).
  const pixels = new Map<string, Uint8ClampedArray>();
  const small = h('canvas', {});

  function drawImage(): void {
    const css = Math.max(160, Math.min(520, canvas.parentElement?.clientWidth ?? 400));
    const dpr = fitCanvas(canvas, css, css).scale;
    const g = canvas.getContext('2d');
    if (g === null || vm === null) return;
    small.width = fb.width;
    small.height = fb.height;
    const sg = small.getContext('2d');
    if (sg !== null) present(sg, fb);
    g.imageSmoothingEnabled = false;
    g.drawImage(small, 0, 0, canvas.width, canvas.height);
    const proj = projector(sceneCamera(), canvas.width, canvas.height);
    g.strokeStyle = cssColour('--accent', '#0b57d0');
    g.lineWidth = 1.2 * dpr;
    for (const b of vm.boxes) drawBox(g, proj, b);
  }

  pool.onRows = () => drawImage();
  pool.onError = (m) => io.message.show(m);
  pool.onDone = (r) => {
    const s = io.state();
    const copy = fb.bytes.slice();
    if (!started.warm) pixels.set(started.key, copy);
    const brute = pixels.get(keyOf(CONFIGS[0]!, s));
    const same = started.warm || brute === undefined ? null : differingPixels(brute, copy);
    io.dispatch({ type: 'done', job, r, same });
  };

  return {
    el,
    render(v: View, s: State): void {
      vm = v;
      if (v.job !== job) {
        job = v.job;
        started = { key: keyOf(shownConfig(s), s), warm: s.running?.round === 0 };
        if (fb.width !== v.side) fb = new Framebuffer(v.side, v.side);
        pool.render(v.spec, v.opts, fb);
      }
      canvas.setAttribute('aria-busy', String(v.busy));
      canvas.setAttribute('aria-label', v.label);
      status.textContent = v.status;
      boxInfo.textContent = v.boxInfo;
      compareBtn.disabled = s.running !== null;
      drawImage();
    },
    destroy: () => pool.destroy(),
  };
}

/** The controls, the last image's facts, BVH against k-d tree and the slab test: the side column. */
function side(io: IO) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value }),
    (k, c) =>
      k === 'accel'
        ? msg.t(`a_${c as Params['accel']}`)
        : k === 'strategy'
          ? msg.t(`s_${c as Params['strategy']}`)
          : c,
  );
  const facts = h('dl', { class: 'facts rt-facts' });
  const bvhText = h('p', { class: 'rt-structure-bvh' });
  const kdText = h('p', { class: 'rt-structure-kd' });
  const structure = h(
    'section',
    { class: 'panel rt-structure', 'aria-label': msg.t('structureTitle') },
    h('h3', {}, msg.t('structureTitle')),
    bvhText,
    kdText,
  );
  const slab = new Formula('', true, msg.t('slabTitle'));
  const slabText = h('p', {});
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('section', { class: 'panel', 'aria-label': msg.t('stats') }, h('h3', {}, msg.t('stats')), facts),
    structure,
    h(
      'section',
      { class: 'panel rt-slab', 'aria-label': msg.t('slabTitle') },
      h('h3', {}, msg.t('slabTitle')),
      h('p', {}, msg.t('slabIntro')),
      slab.el,
      slabText,
    ),
  );
  return {
    el,
    render(v: View, s: State): void {
      controls.set(s);
      facts.replaceChildren(...v.facts.flatMap(([k, val]) => [h('dt', {}, k), h('dd', {}, val)]));
      structure.hidden = v.structure === null;
      bvhText.textContent = v.structure?.bvh ?? '';
      kdText.textContent = v.structure?.kd ?? '';
      slab.set(v.slabTex);
      slabText.textContent = v.slabText;
    },
  };
}

/** Below both columns: the watch-out, the comparison table and how it was measured, the O(n) plot. */
function below() {
  const columns = ['colMethod', 'compareMedian', 'testsPerRay', 'nodesPerRay', 'buildTime', 'depth'] as const;
  const table = new DataTable<string[]>(
    columns.map((c, i) => ({
      header: () => msg.t(c),
      cell: (row: string[]) => row[i] ?? '',
      numeric: i > 0,
    })),
    msg.t('compareTitle'),
  );
  const plot = h('canvas', { class: 'rt-plot', role: 'img', 'aria-label': msg.t('plotTitle') });
  const els = [
    watchOut(msg.t('watch')),
    table.el,
    h('p', { class: 'hint rt-compare-how' }, msg.t('compareHow')),
    h(
      'figure',
      { class: 'rt-plot-figure' },
      plot,
      h('figcaption', {}, msg.t('plotTitle')),
      savePngButton(plot, () => 'bvh-timings.png'),
    ),
    h('p', { class: 'note' }, msg.t('note')),
  ];
  return {
    els,
    render(v: View): void {
      table.render(v.table, v.current);
      drawPlot(plot, scalingPoints());
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  const fig = figure(io);
  const aside = side(io);
  const rest = below();
  host.append(h('div', { class: 'widget-body' }, fig.el, aside.el), ...rest.els);
  return {
    render(v, s) {
      aside.render(v, s);
      rest.render(v);
      fig.render(v, s);
    },
    announce: (v) => v.say,
    destroy: fig.destroy,
  };
}

export const rtAccel = defineModelWidget({ model, liveLabel: () => msg.t('stats'), view });
