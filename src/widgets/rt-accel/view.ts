// The "Acceleration" widget: the same mesh scene rendered by brute force, BVH (SAH or median) and k-d tree in workers, with the counters, the boxes level by level and O(n) against O(log n).
import '../kit/raytrace.css';
import './style.css';
import { fmt } from '../../services/i18n';
import { buildBVH, buildKdTree, type BVHNodeInfo } from '../../core';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { fitCanvas } from '../../render/surface';
import { buildScene } from '../../render/rtjob';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { cssColour } from '../kit/plane2d';
import { savePngButton } from '../kit/savepng';
import { DataTable } from '../kit/table';
import { TracerPool, type RenderResult } from '../kit/rtpool';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  comparePlan,
  differingPixels,
  median,
  WARM_SIDE,
  type CompareRun,
  measureScaling,
  optionsOf,
  params,
  projector,
  specOf,
  type Params,
  type ScalingPoint,
} from './model';

type Key = Parameters<typeof msg.t>[0];
type Config = { accel: Params['accel']; strategy: Params['strategy'] };
const CONFIGS: Config[] = [
  { accel: 'brute', strategy: 'sah' },
  { accel: 'bvh', strategy: 'sah' },
  { accel: 'bvh', strategy: 'median' },
  { accel: 'kd', strategy: 'sah' },
];
let scaling: ScalingPoint[] | null = null;

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('stats'));
  const pool = new TracerPool();
  const configName = (c: Config): string =>
    c.accel === 'bvh' ? `${msg.t('a_bvh')}, ${msg.t(`s_${c.strategy}`)}` : msg.t(`a_${c.accel}`);
  const keyOf = (c: Config, q: Params = p): string =>
    `${q.tris}|${q.res}|${c.accel}|${c.accel === 'bvh' ? c.strategy : ''}`;
  const results = new Map<string, { r: RenderResult; pixels: Uint8ClampedArray }>();
  /** Per method of the comparison: its timed renders (ms, the tree already built) and its build time. */
  const timings = new Map<string, { times: number[]; buildMs: number }>();
  let queue: CompareRun<Config>[] = [];
  let running: CompareRun<Config> | null = null;
  let shown: Config = { accel: p.accel, strategy: p.strategy };

  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    p,
    (k, v) => {
      p = { ...p, [k]: v };
      ctx.setParams(p);
      if (k === 'level' || k === 'boxes') drawImage();
      else {
        // A changed scene or method ends a comparison: its times would mix two scenes.
        queue = [];
        running = null;
        start();
      }
    },
    (k, c) =>
      k === 'accel'
        ? msg.t(`a_${c as Params['accel']}`)
        : k === 'strategy'
          ? msg.t(`s_${c as Params['strategy']}`)
          : c,
  );
  const canvas = h('canvas', { class: 'rt-render', role: 'img', 'aria-label': '' });
  const status = h('p', { class: 'rt-status', 'aria-live': 'off' });
  const boxInfo = h('p', { class: 'hint' });
  const facts = h('dl', { class: 'facts rt-facts' });
  const compareBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('compare'));
  const table = new DataTable<Config>(
    [
      { header: () => msg.t('colMethod'), cell: (c) => configName(c) },
      {
        header: () => msg.t('compareMedian'),
        cell: (c) => {
          const t = timings.get(keyOf(c));
          return t === undefined || t.times.length < 3 ? '–' : `${fmt(median(t.times), 0)} ms`;
        },
        numeric: true,
      },
      {
        header: () => msg.t('testsPerRay'),
        cell: (c) => cell(c, (r) => fmt(r.stats.triangleTests / Math.max(1, r.stats.meshRays), 1)),
        numeric: true,
      },
      {
        header: () => msg.t('nodesPerRay'),
        cell: (c) => cell(c, (r) => fmt(r.stats.nodeVisits / Math.max(1, r.stats.meshRays), 1)),
        numeric: true,
      },
      {
        header: () => msg.t('buildTime'),
        cell: (c) => {
          const t = timings.get(keyOf(c));
          return t === undefined ? cell(c, (r) => `${fmt(r.buildMs, 1)} ms`) : `${fmt(t.buildMs, 1)} ms`;
        },
        numeric: true,
      },
      { header: () => msg.t('depth'), cell: (c) => cell(c, (r) => String(r.depth)), numeric: true },
    ],
    msg.t('compareTitle'),
  );
  const plot = h('canvas', { class: 'rt-plot', role: 'img', 'aria-label': msg.t('plotTitle') });

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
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
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('section', { class: 'panel', 'aria-label': msg.t('stats') }, h('h3', {}, msg.t('stats')), facts),
      ),
    ),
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
    message.el,
    live.el,
  );

  function cell(c: Config, f: (r: RenderResult) => string): string {
    const e = results.get(keyOf(c));
    return e === undefined ? '–' : f(e.r);
  }

  let fb = new Framebuffer(p.res, p.res);
  let boxes: { level: number; list: BVHNodeInfo[] } | null = null;
  let tree: { key: string; nodeBounds(level: number): BVHNodeInfo[]; depth: number } | null = null;

  /** Renders the next comparison run, or else the chosen method at the chosen resolution. */
  function start(): void {
    running = queue.shift() ?? null;
    const c = running?.config ?? { accel: p.accel, strategy: p.strategy };
    shown = c;
    const side = running?.round === 0 ? WARM_SIDE : p.res;
    if (fb.width !== side) fb = new Framebuffer(side, side);
    status.textContent =
      running === null
        ? `${msg.t('rendering')} (${configName(c)})`
        : msg.t('comparing', {
            method: configName(c),
            what: running.round === 0 ? msg.t('warmUp') : msg.t('timedRun', { k: running.round }),
          });
    canvas.setAttribute('aria-busy', 'true');
    pool.render(specOf(p), optionsOf({ ...p, ...c }), fb);
    drawImage();
  }

  pool.onRows = () => drawImage();
  pool.onError = (m) => message.show(m);
  pool.onDone = (r) => {
    const run = running;
    if (run !== null) {
      const key = keyOf(run.config);
      const t = timings.get(key) ?? { times: [], buildMs: r.buildMs };
      // The warm-up builds the tree (its time is the build's); the timed renders reuse it.
      if (run.round === 0) timings.set(key, { times: [], buildMs: r.buildMs });
      else {
        t.times.push(r.ms);
        timings.set(key, t);
        results.set(key, { r, pixels: fb.bytes.slice() });
      }
      table.render(CONFIGS);
      start();
      return;
    }
    const copy = fb.bytes.slice();
    results.set(keyOf(shown), { r, pixels: copy });
    canvas.setAttribute('aria-busy', 'false');
    showStats(r, copy);
  };

  function showStats(r: RenderResult, pixels: Uint8ClampedArray): void {
    const rays = Math.max(1, r.stats.meshRays);
    const brute = results.get(keyOf(CONFIGS[0]!));
    const same =
      brute === undefined
        ? msg.t('sameUnknown')
        : ((n) => (n === 0 ? msg.t('sameYes') : msg.t('sameNo', { n })))(
            differingPixels(brute.pixels, pixels),
          );
    const rows: [string, string][] = [
      [msg.t('renderTime'), `${fmt(r.ms, 0)} ms`],
      [msg.t('raysPerSec'), fmt(Math.round((r.stats.rays / Math.max(1, r.ms)) * 1000), 0)],
      [msg.t('testsPerRay'), fmt(r.stats.triangleTests / rays, 1)],
      [msg.t('nodesPerRay'), fmt(r.stats.nodeVisits / rays, 1)],
      [msg.t('buildTime'), `${fmt(r.buildMs, 1)} ms`],
      [msg.t('depth'), String(r.depth)],
      [msg.t('nodeCount'), String(r.nodes)],
      [msg.t('workers'), `${r.workers}${r.shared ? ' (SharedArrayBuffer)' : ''}`],
      [msg.t('same'), same],
    ];
    facts.replaceChildren(...rows.flatMap(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
    status.textContent = `${configName(shown)}: ${fmt(r.ms, 0)} ms`;
    table.render(
      CONFIGS,
      CONFIGS.findIndex((c) => keyOf(c) === keyOf(shown)),
    );
    live.say(
      msg.t('say', {
        accel: configName(shown),
        ms: fmt(r.ms, 0),
        tests: fmt(r.stats.triangleTests / rays, 1),
        nodes: fmt(r.stats.nodeVisits / rays, 1),
      }),
    );
  }

  function currentTree(): typeof tree {
    if (p.accel === 'brute') return null;
    const key = `${p.tris}|${p.accel}|${p.strategy}`;
    if (tree?.key !== key) {
      // The same core builders the workers use, for the boxes on screen.
      const mesh = buildScene(specOf(p)).mesh ?? new Float32Array(0);
      const t = p.accel === 'kd' ? buildKdTree(mesh) : buildBVH(mesh, { strategy: p.strategy });
      tree = { key, nodeBounds: (l) => t.nodeBounds(l), depth: t.depth };
      boxes = null;
    }
    return tree;
  }

  function drawImage(): void {
    const css = Math.max(160, Math.min(520, canvas.parentElement?.clientWidth ?? 400));
    const dpr = fitCanvas(canvas, css, css).scale;
    const g = canvas.getContext('2d');
    if (g === null) return;
    const small = document.createElement('canvas');
    small.width = fb.width;
    small.height = fb.height;
    const sg = small.getContext('2d');
    if (sg !== null) present(sg, fb);
    g.imageSmoothingEnabled = false;
    g.drawImage(small, 0, 0, canvas.width, canvas.height);
    const t = p.boxes ? (message.guard(() => currentTree()) ?? null) : null;
    let label = msg.t('image', {
      accel: configName({ accel: p.accel, strategy: p.strategy }),
      level: p.level,
    });
    if (t !== null && p.boxes) {
      const level = Math.min(p.level, t.depth);
      if (boxes?.level !== level) boxes = { level, list: t.nodeBounds(level) };
      const proj = projector(buildSceneCamera(), canvas.width, canvas.height);
      g.strokeStyle = cssColour('--accent', '#0b57d0');
      g.lineWidth = 1.2 * dpr;
      for (const b of boxes.list) drawBox(g, proj, b);
      boxInfo.textContent = msg.t(p.accel === 'kd' ? 'cellsOf' : 'boxesOf', {
        count: boxes.list.length,
        level,
      });
      label += `. ${boxInfo.textContent}`;
    } else boxInfo.textContent = p.accel === 'brute' && p.boxes ? msg.t('noBoxes') : '';
    canvas.setAttribute('aria-label', label);
  }

  let cam: ReturnType<typeof buildScene> | null = null;
  function buildSceneCamera(): ReturnType<typeof buildScene> {
    // Only the camera is needed; the mesh-free spec keeps this cheap.
    cam ??= buildScene({ preset: 'mesh', triangles: 8, areaLight: false, lightSize: 0 });
    return cam;
  }

  function drawPlot(): void {
    scaling ??= measureScaling();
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
      scaling?.forEach((s, i) => (i === 0 ? g.moveTo(lx(s.n), ly(s[key])) : g.lineTo(lx(s.n), ly(s[key]))));
      g.stroke();
      g.setLineDash([]);
      for (const s of scaling ?? []) {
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

  compareBtn.addEventListener('click', () => {
    if (running !== null) return;
    const todo = CONFIGS.filter((c) => (timings.get(keyOf(c))?.times.length ?? 0) < 3);
    if (todo.length === 0) return;
    for (const c of todo) timings.delete(keyOf(c));
    queue = comparePlan(todo);
    start();
  });

  const onTheme = (): void => {
    drawImage();
    drawPlot();
  };
  window.addEventListener('cgc-theme', onTheme);
  live.sayNow(msg.t('rendering'));
  start();
  drawPlot();
  table.render(CONFIGS);
  return {
    destroy: () => {
      window.removeEventListener('cgc-theme', onTheme);
      pool.destroy();
      live.destroy();
    },
  };
}

function drawBox(
  g: CanvasRenderingContext2D,
  proj: (x: number, y: number, z: number) => [number, number] | null,
  b: BVHNodeInfo,
): void {
  const c: ([number, number] | null)[] = [];
  for (let k = 0; k < 8; k++)
    c.push(proj(k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]));
  const edges = [
    [0, 1],
    [2, 3],
    [4, 5],
    [6, 7],
    [0, 2],
    [1, 3],
    [4, 6],
    [5, 7],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
  ] as const;
  g.beginPath();
  for (const [a, bb] of edges) {
    const pa = c[a];
    const pb = c[bb];
    if (pa == null || pb == null) continue;
    g.moveTo(pa[0], pa[1]);
    g.lineTo(pb[0], pb[1]);
  }
  g.stroke();
}

export const rtAccel = defineWidget({ params, mount });
