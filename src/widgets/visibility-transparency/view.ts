// The "occlusion with transparency" widget: the scene drawn with the chosen strategy beside the exact
// reference and their difference, the RMS error and the measured time, and every strategy in a table.
import './style.css';
import { Framebuffer } from '../../render/framebuffer';
import {
  rmsDifference,
  sceneShade,
  STRATEGIES,
  TransparencyRenderer,
  transparencyCamera,
  transparencyScene,
  type SceneObject,
  type Strategy,
  type StrategyOptions,
} from '../../render/transparency';
import { fmt } from '../../services/i18n';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h } from '../kit/dom';
import { FramebufferFigure } from '../kit/fbimage';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { model, params, type Action, type State, type View } from './model';

export const IMG_W = 240;
export const IMG_H = 180;
const BACKGROUND: readonly [number, number, number] = [0.95, 0.95, 0.97];
/** How long the controls stay still before the times are measured again with repeated runs. */
const REFINE_MS = 250;

interface Row {
  strategy: Strategy;
  rms: number;
  ms: number;
}

interface Result {
  rows: Row[];
  /** The opaque z-buffer's time (the scene drawn with every object opaque), for the ratios. */
  opaqueMs: number;
  needed: number;
  peeled: number;
}

/**
 * Every strategy's picture, error and time for one setup; `out` gets the chosen one's. The time is the median
 * of repeated runs, or with `quick` (while a control is being moved) the one run that drew the picture.
 */
function measure(
  tr: TransparencyRenderer,
  v: View,
  objects: readonly SceneObject[],
  ref: Framebuffer,
  out: Framebuffer,
  scratch: Framebuffer,
  diff: Framebuffer,
  quick: boolean,
): Result {
  const { camera, eye } = transparencyCamera(v.view, IMG_W, IMG_H);
  const opts: StrategyOptions = {
    background: BACKGROUND,
    order: v.order,
    layers: v.layers,
    eye,
    shade: sceneShade,
  };
  const needed = tr.reference(ref, objects, camera, opts);
  // One run for the picture (quick: its time is the figure), then repeated while 4 ms pass (3 to 16 runs):
  // the median run, which a pause of the collector or of another tab does not move.
  const times = new Float64Array(16);
  const timed = (f: () => void): number => {
    const t = performance.now();
    f();
    if (quick) return performance.now() - t;
    let n = 0;
    const start = performance.now();
    while (n < 16 && (n < 3 || performance.now() - start < 4)) {
      const t0 = performance.now();
      f();
      times[n++] = performance.now() - t0;
    }
    return times.subarray(0, n).sort()[n >> 1] ?? NaN;
  };
  let peeled = 0;
  const rows = STRATEGIES.map((strategy): Row => {
    const fb = strategy === v.strategy ? out : scratch;
    const ms = timed(() => tr.render(fb, strategy, objects, camera, opts));
    if (strategy === 'peeling') peeled = tr.peeledLayers;
    return { strategy, ms, rms: rmsDifference(fb, ref, strategy === v.strategy ? diff : undefined) };
  });
  const opaqueMs = timed(() => {
    scratch.clear(0);
    for (const ob of objects) tr.renderOpaque(scratch, ob, camera, sceneShade);
  });
  return { rows, opaqueMs, needed, peeled };
}

/** The figure; `refined` is told when the repeated timing has replaced a change's quick figures. */
function figure(refined: (v: View) => void) {
  const tr = new TransparencyRenderer(IMG_W, IMG_H);
  const scratch = new Framebuffer(IMG_W, IMG_H);
  const main = new FramebufferFigure(
    IMG_W,
    IMG_H,
    msg.t('labelStrategy', { s: '' }),
    () => 'transparency.png',
  );
  const ref = new FramebufferFigure(
    IMG_W,
    IMG_H,
    msg.t('labelReference'),
    () => 'transparency-reference.png',
  );
  const diff = new FramebufferFigure(IMG_W, IMG_H, msg.t('labelDiff'), () => 'transparency-difference.png');
  let scene: { key: string; objects: SceneObject[] } | null = null;
  let last: Result | null = null;
  // Each change draws every strategy once (a drag stays smooth); the repeated timing follows once the
  // controls have been still for REFINE_MS.
  let refine = 0;
  const result = h('p', { class: 'current-pixel transp-result' });
  const needed = h('p', { class: 'hint' });
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('colStrategy'), cell: (r) => msg.t(r.strategy) },
      { header: () => msg.t('colRms'), cell: (r) => fmt(r.rms, 2), numeric: true },
      { header: () => msg.t('colTime'), cell: (r) => fmt(r.ms, 1), numeric: true },
      {
        header: () => msg.t('colRatio'),
        cell: (r) => `${fmt(r.ms / Math.max(last?.opaqueMs ?? 1, 1e-3), 1)} ×`,
        numeric: true,
      },
    ],
    msg.t('tableCaption'),
  );
  const panel = (title: string, f: FramebufferFigure): HTMLElement =>
    h('figure', { class: 'transp-panel' }, h('figcaption', {}, title), f.el);
  /** The result line, the layers note and the table from `last`. */
  const texts = (v: View): void => {
    if (last === null) return;
    const row = last.rows.find((r) => r.strategy === v.strategy) ?? last.rows[0];
    result.textContent =
      row === undefined
        ? ''
        : msg.t('result', { s: msg.t(v.strategy), e: fmt(row.rms, 2), t: fmt(row.ms, 1) });
    result.dataset['rms'] = String(row?.rms ?? '');
    needed.textContent =
      v.strategy === 'peeling'
        ? msg.t('peeled', { k: last.peeled, m: last.needed })
        : msg.t('needed', { m: last.needed });
    table.render(last.rows, STRATEGIES.indexOf(v.strategy));
  };
  const el = h(
    'div',
    { class: 'widget-figure transp-figure' },
    h(
      'div',
      { class: 'transp-images' },
      panel(msg.t('imgStrategy'), main),
      panel(msg.t('imgReference'), ref),
      panel(msg.t('imgDiff'), diff),
    ),
    result,
    needed,
    h('section', { class: 'panel', 'aria-label': msg.t('tableCaption') }, table.el),
  );
  return {
    el,
    last: () => last,
    render(v: View) {
      const key = `${v.layout}:${v.alpha}`;
      if (scene === null || scene.key !== key) scene = { key, objects: transparencyScene(v.layout, v.alpha) };
      const objects = scene.objects;
      last = measure(tr, v, objects, ref.fb, main.fb, scratch, diff.fb, true);
      main.setLabel(msg.t('labelStrategy', { s: msg.t(v.strategy) }));
      main.show();
      ref.show();
      diff.show();
      texts(v);
      window.clearTimeout(refine);
      refine = window.setTimeout(() => {
        // The same pictures again, now with the median times.
        last = measure(tr, v, objects, ref.fb, main.fb, scratch, diff.fb, false);
        texts(v);
        refined(v);
      }, REFINE_MS);
    },
    fail() {
      window.clearTimeout(refine);
      last = null;
      main.show(false);
      ref.show(false);
      diff.show(false);
      result.textContent = '';
    },
    destroy() {
      window.clearTimeout(refine);
      main.destroy();
      ref.destroy();
      diff.destroy();
    },
  };
}

function side(io: ViewIO<State, Action>) {
  const controls = setControls(params, msg, io);
  const formula = new Formula('', true, msg.t('formulaTitle'));
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('formulaTitle') },
      h('h3', {}, msg.t('formulaTitle')),
      formula.el,
      h('p', { class: 'hint' }, msg.t('noteWboit')),
    ),
    watchOut(msg.t('watchOrder')),
    watchOut(msg.t('watchExact')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      formula.set(v.tex);
    },
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const say = (v: View): string => {
    const r = fig.last();
    if (r === null) return '';
    const e = (s: Strategy): string => fmt(r.rows.find((x) => x.strategy === s)?.rms ?? NaN, 1);
    const row = r.rows.find((x) => x.strategy === v.strategy);
    return msg.t('say', {
      s: msg.t(v.strategy),
      e: e(v.strategy),
      t: fmt(row?.ms ?? NaN, 1),
      u: e('unsorted'),
      o: e('sorted'),
      p: e('peeling'),
      w: e('wboit'),
      m: e('painter'),
    });
  };
  // The live region says the change at once (its quick time) and again with the repeated timing's median.
  const fig = figure((v) => io.live.say(say(v)));
  return twoColumns(host, fig, side(io), say);
}

export const visibilityTransparency = defineModelWidget({
  model,
  liveLabel: () => msg.t('tableCaption'),
  view,
});
