// The "Ray tracer" widget's view: the picture at display resolution from the workers (coarse, fine, then accumulated samples; cancellable by button and Esc), orbit by drag, wheel, pinch or keys, click a pixel for its ray tree.
import '../kit/raytrace.css';
import './style.css';
import { fmt } from '../../services/i18n';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import type { RayNode } from '../../render/raytracer';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { cssColour } from '../kit/plane2d';
import { TracerPool } from '../kit/rtpool';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { savePngButton } from '../kit/savepng';
import { msg } from './messages';
import { MAX_SIDE, model, params, type Action, type State, type View } from './model';

type Key = Parameters<typeof msg.t>[0];
type IO = ViewIO<State, Action>;
/** Where a render is: the picture's data-stage attribute (the e2e test reads it), and its status line. */
type Stage = 'running' | 'coarse' | 'fine' | 'done' | 'samples' | 'cancelled';

/** The canvas's CSS size: square, as wide as its column allows. */
function cssSide(canvas: HTMLCanvasElement): number {
  return Math.max(200, Math.min(560, canvas.parentElement?.clientWidth ?? 480));
}

/** Sizes the square canvas to its column; returns its backing side: the content box × devicePixelRatio, capped. */
function fitSquare(canvas: HTMLCanvasElement): number {
  const css = cssSide(canvas);
  canvas.style.width = canvas.style.height = `${css}px`;
  // The picture inside the border: its content box is what is displayed.
  const inner = canvas.clientWidth > 0 ? canvas.clientWidth : css;
  const px = Math.min(MAX_SIDE, Math.round(inner * (window.devicePixelRatio || 1)));
  if (canvas.width !== px) canvas.width = canvas.height = px;
  return px;
}

/** Pointer, wheel and keys on the picture: orbit, zoom, pick a pixel (self-contained; no shared surface yet). */
function orbitInput(canvas: HTMLCanvasElement, io: IO, pick: (e: PointerEvent) => void): () => void {
  const pointers = new Map<number, { x: number; y: number }>();
  let moved = false;
  let travel = 0;
  let pinch = 0;
  const spread = (): number => {
    const [a, b] = [...pointers.values()];
    return a === undefined || b === undefined ? 0 : Math.hypot(a.x - b.x, a.y - b.y);
  };
  const down = (e: PointerEvent): void => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 1) {
      moved = false;
      travel = 0;
    }
    pinch = spread();
  };
  const move = (e: PointerEvent): void => {
    const prev = pointers.get(e.pointerId);
    if (prev === undefined) return;
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    const dx = e.clientX - prev.x;
    const dy = e.clientY - prev.y;
    travel += Math.abs(dx) + Math.abs(dy);
    // A few pixels of jitter are still a click.
    if (!moved && travel < 4) return;
    if (!moved) {
      moved = true;
      io.dispatch({ type: 'drag', on: true });
    }
    if (pointers.size >= 2) {
      const d = spread();
      if (pinch > 0 && d > 0) io.dispatch({ type: 'zoom', factor: pinch / d });
      pinch = d;
    } else io.dispatch({ type: 'orbit', dyaw: -dx * 0.5, dpitch: dy * 0.3 });
  };
  const up = (e: PointerEvent): void => {
    if (!pointers.delete(e.pointerId)) return;
    pinch = spread();
    if (pointers.size > 0) return;
    if (moved) io.dispatch({ type: 'drag', on: false });
    else if (e.type === 'pointerup') pick(e);
  };
  const wheel = (e: WheelEvent): void => {
    e.preventDefault();
    io.dispatch({ type: 'zoom', factor: Math.exp(Math.max(-1, Math.min(1, e.deltaY * 0.0015))) });
  };
  const key = (e: KeyboardEvent): void => {
    const a: Action | null =
      e.key === 'ArrowLeft'
        ? { type: 'orbit', dyaw: 5, dpitch: 0 }
        : e.key === 'ArrowRight'
          ? { type: 'orbit', dyaw: -5, dpitch: 0 }
          : e.key === 'ArrowUp'
            ? { type: 'orbit', dyaw: 0, dpitch: 5 }
            : e.key === 'ArrowDown'
              ? { type: 'orbit', dyaw: 0, dpitch: -5 }
              : e.key === '+' || e.key === '='
                ? { type: 'zoom', factor: 1 / 1.15 }
                : e.key === '-'
                  ? { type: 'zoom', factor: 1.15 }
                  : null;
    if (a === null) return;
    e.preventDefault();
    e.stopPropagation();
    io.dispatch(a);
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('keydown', key);
  return () => {
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('keydown', key);
  };
}

/** The ray tree of one pixel as nested lists (each ray's sentence from derive). */
function renderTree(nodes: readonly RayNode[], texts: readonly string[], parent: number): HTMLElement {
  const ul = h('ul', { class: 'rt-tree-list' });
  nodes.forEach((n, k) => {
    if (n.parent !== parent) return;
    const sw = h('span', { class: 'rt-swatch', 'aria-hidden': 'true' });
    const c = n.color.map((v) => Math.round(255 * Math.min(1, Math.max(0, v)) ** (1 / 2.2)));
    sw.style.background = `rgb(${c[0] ?? 0}, ${c[1] ?? 0}, ${c[2] ?? 0})`;
    const li = h('li', { class: `rt-ray rt-${n.kind}` }, sw, ' ', texts[k] ?? '');
    if (nodes.some((m) => m.parent === n.id)) li.append(renderTree(nodes, texts, n.id));
    ul.append(li);
  });
  return ul;
}

/** The picked pixel's ray tree and the vectors at its first mirror or glass hit (asked of the workers). */
function treePanel(io: IO, pool: TracerPool) {
  const treeTitle = h('h3', {}, msg.t('tree', { x: 0, y: 0 }));
  // The list scrolls, so it is focusable (keyboard users can scroll it) and named.
  const treeList = h('div', { class: 'rt-tree', tabindex: 0, role: 'region' }, msg.t('treeEmpty'));
  const opticsIntro = h('p', {});
  const opticsBox = h('div', { class: 'rt-optics-formulas' });
  const opticsNote = h('p', {});
  const formulas: Formula[] = [];
  const els = [
    h('section', { class: 'panel', 'aria-label': msg.t('tree', { x: 0, y: 0 }) }, treeTitle, treeList),
    h(
      'section',
      { class: 'panel rt-optics', 'aria-label': msg.t('optics') },
      h('h3', {}, msg.t('optics')),
      opticsIntro,
      opticsBox,
      opticsNote,
    ),
  ];
  let treeKey = '';
  let treeReq = 0;
  let shown: View['tree'] = null;

  async function ask(v: View): Promise<void> {
    const mine = ++treeReq;
    const nodes = await pool.tree(v.spec, v.opts, v.side, v.side, v.tx, v.ty);
    if (mine === treeReq) io.dispatch({ type: 'tree', key: v.treeKey, nodes });
  }

  return {
    els,
    render(v: View, s: State): void {
      if (v.treeKey !== treeKey && !s.dragging) {
        treeKey = v.treeKey;
        void ask(v);
      }
      if (v.tree === null || v.tree === shown) return;
      shown = v.tree;
      treeTitle.textContent = msg.t('tree', { x: v.tx, y: v.ty });
      treeList.setAttribute('aria-label', treeTitle.textContent);
      replace(treeList, renderTree(v.tree.nodes, v.tree.texts, -1));
      opticsIntro.textContent = v.optics.intro;
      opticsNote.textContent = v.optics.note;
      replace(
        opticsBox,
        ...v.optics.tex.map((tex, k) => {
          const f = (formulas[k] ??= new Formula('', true, msg.t('optics')));
          f.set(tex);
          return f.el;
        }),
      );
    },
  };
}

/** The picture, its status, the Cancel button and the ray tree: the figure column and the workers. */
function figure(io: IO) {
  const pool = new TracerPool();
  const canvas = h('canvas', { class: 'rt-render', role: 'img', tabindex: 0, 'data-stage': 'running' });
  const status = h('p', { class: 'rt-status', role: 'status' });
  const cancelNote = h('p', { class: 'rt-status rt-cancelled' });
  const cancelBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('cancel'));
  const trees = treePanel(io, pool);
  const el = h(
    'div',
    { class: 'widget-figure' },
    canvas,
    status,
    h(
      'div',
      { class: 'button-row' },
      cancelBtn,
      savePngButton(canvas, () => 'ray-traced.png'),
    ),
    cancelNote,
    h('p', { class: 'hint' }, `${msg.t('dragHelp')} ${msg.t('clickHelp')}`),
    ...trees.els,
  );
  let fb = new Framebuffer(1, 1);
  let vm: View | null = null;
  let job = 0;
  let restarts = 0;
  let stage: Stage = 'running';
  let renderKey = '';
  let cancels = 0;

  function setStage(next: Stage, text: string): void {
    stage = next;
    canvas.setAttribute('data-stage', next);
    canvas.setAttribute('aria-busy', String(next === 'running' || next === 'coarse' || next === 'fine'));
    status.textContent = text;
  }

  function start(v: View, s: State): void {
    if (pool.busy) {
      restarts++;
      cancelNote.textContent = msg.t('cancelled', { n: restarts });
    }
    if (fb.width !== v.side) fb = new Framebuffer(v.side, v.side);
    job = pool.render(v.spec, v.opts, fb, v.plan);
    setStage('running', msg.t(s.dragging ? 'statusDrag' : 'statusCoarse', { job }));
    canvas.setAttribute('aria-label', msg.t('image', { n: s.tris }));
  }

  pool.onRows = (_fb, step) => {
    if (stage === 'running' && step > 1) setStage('coarse', status.textContent ?? '');
    else if ((stage === 'running' || stage === 'coarse') && step === 1)
      setStage('fine', msg.t('statusFine', { job }));
    draw();
  };
  pool.onError = (m) => io.message.show(m);
  pool.onDone = (r) => {
    setStage(
      'done',
      msg.t('statusDone', {
        job,
        ms: fmt(r.ms, 0),
        rays: r.stats.rays,
        shadow: r.stats.shadowRays,
        rps: fmt(Math.round((r.stats.rays / Math.max(1, r.ms)) * 1000), 0),
        build: fmt(r.buildMs, 1),
      }),
    );
    draw();
  };
  pool.onPass = (pass) => setStage('samples', msg.t('statusSamples', { job, n: pass + 1 }));

  const cancel = (): void => {
    if (stage === 'done' || stage === 'cancelled') return;
    io.dispatch({ type: 'cancel' });
  };
  cancelBtn.addEventListener('click', cancel);
  const onKey = (e: KeyboardEvent): void => {
    if (e.key === 'Escape' && stage !== 'done' && stage !== 'cancelled') cancel();
  };
  document.addEventListener('keydown', onKey);

  const pick = (e: PointerEvent): void => {
    const r = canvas.getBoundingClientRect();
    const side = vm?.side ?? 1;
    io.dispatch({
      type: 'pick',
      x: Math.max(0, Math.min(side - 1, Math.floor(((e.clientX - r.left) / r.width) * side))),
      y: Math.max(0, Math.min(side - 1, Math.floor(((e.clientY - r.top) / r.height) * side))),
    });
  };
  const stopInput = orbitInput(canvas, io, pick);

  // The backing store follows the displayed size × devicePixelRatio (capped): the display resolution.
  const measure = (): void => io.dispatch({ type: 'display', px: fitSquare(canvas) });
  const resize = new ResizeObserver(measure);
  if (el.parentElement !== null) resize.observe(el);

  const small = h('canvas', {});
  function draw(): void {
    const g = canvas.getContext('2d');
    if (g === null || vm === null) return;
    if (fb.width === canvas.width) present(g, fb);
    else {
      small.width = fb.width;
      small.height = fb.height;
      const sg = small.getContext('2d');
      if (sg !== null) present(sg, fb);
      g.imageSmoothingEnabled = false;
      g.drawImage(small, 0, 0, canvas.width, canvas.height);
    }
    const cell = canvas.width / fb.width;
    const mark = Math.max(3 * cell, 9);
    g.strokeStyle = cssColour('--accent', '#0b57d0');
    g.lineWidth = 2 * (window.devicePixelRatio || 1);
    g.strokeRect((vm.tx + 0.5) * cell - mark / 2, (vm.ty + 0.5) * cell - mark / 2, mark, mark);
  }

  function render(v: View, s: State): void {
    vm = v;
    // Nothing is rendered before the canvas has been measured (the display resolution is its size).
    if (s.display === 0) {
      measure();
      return;
    }
    if (v.renderKey !== renderKey) {
      renderKey = v.renderKey;
      start(v, s);
    } else if (v.cancels !== cancels) {
      pool.cancel();
      setStage('cancelled', msg.t('statusCancelled', { job }));
    }
    cancels = v.cancels;
    trees.render(v, s);
    draw();
  }

  const destroy = (): void => {
    resize.disconnect();
    stopInput();
    document.removeEventListener('keydown', onKey);
    pool.destroy();
  };
  return { el, render, destroy, observe: () => resize.observe(el) };
}

/** The controls, Snell's numbers and the note: the side column. */
function side(io: IO) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value }),
    (k, c) =>
      k === 'res'
        ? c === 'display'
          ? msg.t('r_display')
          : `${c} × ${c}`
        : k === 'accel' || k === 'fresnel' || k === 'light'
          ? msg.t(`${k === 'accel' ? 'a' : k === 'fresnel' ? 'f' : 'l'}_${c}` as Key)
          : c,
  );
  // One formula per line: the whole relation on one line was cut off in its box.
  const snell = [0, 1, 2].map(() => new Formula('', true, msg.t('snell')));
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('snell') },
      h('h3', {}, msg.t('snell')),
      ...snell.map((f) => f.el),
    ),
    h('p', { class: 'note' }, msg.t('note')),
  );
  return {
    el,
    render(v: View, s: State): void {
      controls.set(s);
      snell.forEach((f, k) => f.set(v.snellTex[k] ?? ''));
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  const fig = figure(io);
  const aside = side(io);
  host.append(h('div', { class: 'widget-body' }, fig.el, aside.el));
  fig.observe();
  return {
    render(v, s) {
      aside.render(v, s);
      fig.render(v, s);
    },
    announce: (v) => (v.tree === null ? '' : msg.t('say', { x: v.tx, y: v.ty, n: v.tree.nodes.length })),
    destroy: fig.destroy,
  };
}

export const rtTracer = defineModelWidget({ model, liveLabel: () => msg.t('clickHelp'), view });
