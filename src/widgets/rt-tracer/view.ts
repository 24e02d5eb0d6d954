// The "Ray tracer" widget: Whitted ray tracing in workers (progressive, cancellable) with shadows, reflection, refraction, Fresnel and area lights; click a pixel for its ray tree.
import { fmt } from '../../services/i18n';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import type { RayNode } from '../../render/raytracer';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { fitCanvas } from '../../render/surface';
import { savePngButton } from '../kit/savepng';
import { cssColour } from '../kit/plane2d';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { optionsOf, params, snellNumbers, specOf, VIEW_ONLY, type Params } from './model';
import { TracerPool } from '../kit/rtpool';

type Key = Parameters<typeof msg.t>[0];

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('tree', { x: p.tx, y: p.ty }));
  const pool = new TracerPool();
  let fb = new Framebuffer(p.res, p.res);
  let job = 0;
  let cancelled = 0;
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    p,
    (k, v) => {
      p = { ...p, [k]: v };
      p.tx = Math.min(p.tx, p.res - 1);
      p.ty = Math.min(p.ty, p.res - 1);
      ctx.setParams(p);
      if (VIEW_ONLY.has(k)) {
        draw();
        void showTree();
      } else start();
    },
    (k, c) =>
      k === 'accel' || k === 'fresnel' || k === 'light'
        ? msg.t(`${k === 'accel' ? 'a' : k === 'fresnel' ? 'f' : 'l'}_${c}` as Key)
        : c,
  );
  const canvas = h('canvas', {
    class: 'rt-render',
    role: 'img',
    'aria-label': msg.t('image', { n: p.tris }),
  });
  const status = h('p', { class: 'rt-status', role: 'status' });
  const cancelNote = h('p', { class: 'rt-status rt-cancelled' });
  const treeTitle = h('h3', {}, msg.t('tree', { x: p.tx, y: p.ty }));
  // The list scrolls, so it is focusable (keyboard users can scroll it) and named.
  const treeList = h(
    'div',
    { class: 'rt-tree', tabindex: 0, role: 'region', 'aria-label': msg.t('tree', { x: p.tx, y: p.ty }) },
    msg.t('treeEmpty'),
  );
  const snell = new Formula('', true, msg.t('snell'));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        canvas,
        h(
          'div',
          { class: 'figure-tools' },
          savePngButton(canvas, () => 'ray-traced.png'),
        ),
        status,
        cancelNote,
        h('p', { class: 'hint' }, msg.t('clickHelp')),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('tree', { x: p.tx, y: p.ty }) },
          treeTitle,
          treeList,
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('section', { class: 'panel', 'aria-label': msg.t('snell') }, h('h3', {}, msg.t('snell')), snell.el),
        h('p', { class: 'note' }, msg.t('note')),
      ),
    ),
    message.el,
    live.el,
  );

  function start(): void {
    if (pool.busy) {
      cancelled++;
      cancelNote.textContent = msg.t('cancelled', { n: cancelled });
    }
    if (fb.width !== p.res) fb = new Framebuffer(p.res, p.res);
    job = pool.render(specOf(p), optionsOf(p), fb);
    status.textContent = msg.t('statusRun', { job, workers: pool.size });
    canvas.setAttribute('aria-busy', 'true');
    canvas.setAttribute('aria-label', msg.t('image', { n: p.tris }));
    const { critical, r0 } = snellNumbers(p.ior);
    snell.set(
      `n_1 \\sin\\theta_1 = n_2 \\sin\\theta_2,\\quad \\theta_c = \\arcsin\\tfrac{1}{${texNum(p.ior, 2)}} = ${texNum(critical, 1)}^\\circ,\\quad R_0 = \\left(\\tfrac{1-${texNum(p.ior, 2)}}{1+${texNum(p.ior, 2)}}\\right)^2 = ${texNum(r0, 4)},\\quad F_{\\text{Schlick}} = R_0 + (1-R_0)(1-\\cos\\theta)^5`,
    );
    draw();
  }

  pool.onRows = () => draw();
  pool.onError = (m) => message.show(m);
  pool.onDone = (r) => {
    canvas.setAttribute('aria-busy', 'false');
    status.textContent = msg.t('statusDone', {
      job,
      ms: fmt(r.ms, 0),
      rays: r.stats.rays,
      shadow: r.stats.shadowRays,
      rps: fmt(Math.round((r.stats.rays / Math.max(1, r.ms)) * 1000), 0),
      build: fmt(r.buildMs, 1),
    });
    draw();
    void showTree();
  };

  const small = h('canvas', {});
  function draw(): void {
    const css = Math.max(200, Math.min(560, canvas.parentElement?.clientWidth ?? 480));
    const dpr = fitCanvas(canvas, css, css).scale;
    const g = canvas.getContext('2d');
    if (g === null) return;
    small.width = fb.width;
    small.height = fb.height;
    const sg = small.getContext('2d');
    if (sg !== null) present(sg, fb);
    g.imageSmoothingEnabled = false;
    g.drawImage(small, 0, 0, canvas.width, canvas.height);
    const cell = canvas.width / fb.width;
    g.strokeStyle = cssColour('--accent', '#0b57d0');
    g.lineWidth = 2 * dpr;
    g.strokeRect((p.tx - 1) * cell, (p.ty - 1) * cell, 3 * cell, 3 * cell);
  }

  canvas.addEventListener('click', (e) => {
    const r = canvas.getBoundingClientRect();
    p = {
      ...p,
      tx: Math.max(0, Math.min(p.res - 1, Math.floor(((e.clientX - r.left) / r.width) * p.res))),
      ty: Math.max(0, Math.min(p.res - 1, Math.floor(((e.clientY - r.top) / r.height) * p.res))),
    };
    controls.set(p);
    ctx.setParams(p);
    draw();
    void showTree();
  });

  let treeReq = 0;
  async function showTree(): Promise<void> {
    const mine = ++treeReq;
    const nodes = await pool.tree(specOf(p), optionsOf(p), p.res, p.res, p.tx, p.ty);
    if (mine !== treeReq) return;
    treeTitle.textContent = msg.t('tree', { x: p.tx, y: p.ty });
    treeList.setAttribute('aria-label', treeTitle.textContent);
    replace(treeList, renderTree(nodes, -1));
    live.say(msg.t('say', { x: p.tx, y: p.ty, n: nodes.length }));
  }

  function describe(n: RayNode): string {
    const parts = [msg.t(`k_${n.kind}`)];
    if (n.kind === 'shadow')
      parts.push(n.t === null ? msg.t('lightFree') : msg.t('blocked', { obj: n.object }));
    else parts.push(n.t === null ? msg.t('missRay') : msg.t('hit', { obj: n.object, t: fmt(n.t, 3) }));
    if (n.kind !== 'camera') parts.push(msg.t('weight', { w: fmt(n.weight, 3) }));
    parts.push(msg.t('colour', { r: fmt(n.color[0], 3), g: fmt(n.color[1], 3), b: fmt(n.color[2], 3) }));
    if (n.note !== '') parts.push(msg.t(`n_${n.note}` as Key));
    return parts.join(', ');
  }

  function renderTree(nodes: RayNode[], parent: number): HTMLElement {
    const ul = h('ul', { class: 'rt-tree-list' });
    for (const n of nodes) {
      if (n.parent !== parent) continue;
      const sw = h('span', { class: 'rt-swatch', 'aria-hidden': 'true' });
      const c = n.color.map((v) => Math.round(255 * Math.min(1, Math.max(0, v)) ** (1 / 2.2)));
      sw.style.background = `rgb(${c[0] ?? 0}, ${c[1] ?? 0}, ${c[2] ?? 0})`;
      const li = h('li', { class: `rt-ray rt-${n.kind}` }, sw, ' ', describe(n));
      if (nodes.some((m) => m.parent === n.id)) li.append(renderTree(nodes, n.id));
      ul.append(li);
    }
    return ul;
  }

  window.addEventListener('cgc-theme', draw);
  live.sayNow(msg.t('clickHelp'));
  start();
  return {
    destroy: () => {
      window.removeEventListener('cgc-theme', draw);
      pool.destroy();
      live.destroy();
    },
  };
}

export const rtTracer = defineWidget({ params, mount });
