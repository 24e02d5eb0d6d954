// The "flat vs Gouraud vs Phong shading" widget: one mesh in three views, normals drawn, a difference image on demand.
import { present } from '../../render/present';
import type { Framebuffer } from '../../render/framebuffer';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { SphereFigure } from '../kit/spherefigure';
import { setAttrs, svg } from '../kit/svg';
import { msg } from './messages';
import {
  MODES,
  model,
  params,
  SIZE,
  type Action,
  type MeshKind,
  type Params,
  type State,
  type View,
} from './model';
import './interp.css';

const NOTE_KEY = { flat: 'flatNote', gouraud: 'gouraudNote', phong: 'phongNote' } as const;

function show(f: SphereFigure, fb: Framebuffer): void {
  const ctx = f.canvas.getContext('2d');
  if (ctx !== null) present(ctx, fb);
}

/** Dragging in a view orbits the camera (mouse, touch, pen): the figure captures the pointer. */
function orbitOnDrag(stage: HTMLElement, io: ViewIO<State, Action>): void {
  let last: { x: number; y: number } | null = null;
  stage.addEventListener('pointerdown', (e) => {
    last = { x: e.clientX, y: e.clientY };
    stage.setPointerCapture(e.pointerId);
  });
  stage.addEventListener('pointermove', (e) => {
    if (last === null) return;
    const dx = e.clientX - last.x;
    const dy = e.clientY - last.y;
    if (Math.abs(dx) + Math.abs(dy) < 2) return;
    last = { x: e.clientX, y: e.clientY };
    io.dispatch({ type: 'orbit', dyaw: -dx * 0.6, dpitch: dy * 0.6 });
  });
  const end = (): void => {
    last = null;
  };
  stage.addEventListener('pointerup', end);
  stage.addEventListener('pointercancel', end);
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const figures = MODES.map(
    (m) => new SphereFigure(SIZE, msg.t(m), `${msg.t(m)}: ${msg.t(NOTE_KEY[m])}`, `is-${m}`),
  );
  const normalPaths = figures.map((f) => {
    const path = svg('path', { class: 'is-normals' });
    f.overlay.append(path);
    return path;
  });
  const diffFig = new SphereFigure(SIZE, msg.t('diff'), '', 'is-diff');
  const diffStats = h('p', { class: 'hint' });
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) =>
      io.dispatch({
        type: 'set',
        p: { [key]: typeof value === 'string' || typeof value === 'boolean' ? value : Number(value) },
      }),
    (key, c) => (key === 'mesh' ? msg.t(`m_${c as MeshKind}`) : msg.t(`d_${c as Params['diff']}`)),
  );
  const presetBtn = h('button', { type: 'button' }, msg.t('preset'));
  presetBtn.addEventListener('click', () => io.dispatch({ type: 'presetLostHighlight' }));
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => io.dispatch({ type: 'reset' }));
  for (const f of [...figures, diffFig]) orbitOnDrag(f.stage, io);

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure is-figure' },
        h('div', { class: 'sf-row is-views' }, ...figures.map((f) => f.el), diffFig.el),
        diffStats,
        h('p', { class: 'hint' }, msg.t('dragHelp')),
        h('div', { class: 'button-row' }, presetBtn, resetBtn),
        h('p', { class: 'note' }, msg.t('presetNote')),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('p', { class: 'note' }, msg.t('lecture')),
        h('p', { class: 'note' }, msg.t('presenter')),
      ),
    ),
  );

  return {
    render(v, s) {
      controls.set(s);
      v.views.forEach((mv, i) => {
        const f = figures[i];
        if (f === undefined) return;
        show(f, mv.fb);
        f.setLabel(mv.label);
        const path = normalPaths[i];
        if (path !== undefined) setAttrs(path, { d: mv.normals });
      });
      diffFig.el.hidden = v.diff === null;
      diffStats.hidden = v.diff === null;
      if (v.diff !== null) {
        show(diffFig, v.diff.fb);
        diffFig.setCaption(v.diff.caption);
        diffFig.setLabel(v.diff.label);
        diffStats.textContent = `${v.diff.caption}: ${v.diff.stats}`;
      }
    },
    announce: (v) => v.say,
    fail(s) {
      controls.set(s);
      for (const f of figures) {
        f.fb.clear(0);
        f.present();
      }
    },
  };
}

export const interp = defineModelWidget({ model, liveLabel: () => msg.t('diff'), view });
