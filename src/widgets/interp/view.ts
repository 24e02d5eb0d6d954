// The "flat vs Gouraud vs Phong shading" widget: one mesh in three views, normals drawn, a difference image on demand.
import { degToRad } from '../../core';
import {
  normalSegments,
  renderShaded,
  shadedMesh,
  type MeshMaterial,
  type ShadedMesh,
  type ShadingMode,
} from '../../render/shaded';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { brightestPixel, SphereFigure } from '../kit/spherefigure';
import { setAttrs, svg } from '../kit/svg';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  buildMesh,
  diffImage,
  lightDir,
  params,
  reduce,
  type Action,
  type MeshKind,
  type Params,
} from './model';

const SIZE = 220;
const MODES: readonly ShadingMode[] = ['flat', 'gouraud', 'phong'];
const MAT: MeshMaterial = {
  ka: { r: 0.9, g: 0.45, b: 0.1 },
  kd: { r: 0.9, g: 0.45, b: 0.1 },
  ks: { r: 0.8, g: 0.8, b: 0.8 },
  shininess: 40,
  ia: 0.12,
  il: 1,
};
const NOTE_KEY = { flat: 'flatNote', gouraud: 'gouraudNote', phong: 'phongNote' } as const;

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('diff'));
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
  let segs = new Float32Array(4096 * 4);

  let meshKey = '';
  let mesh: ShadedMesh = shadedMesh(buildMesh('sphere', 8));

  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) =>
      dispatch({
        type: 'set',
        p: { [key]: typeof value === 'string' || typeof value === 'boolean' ? value : Number(value) },
      }),
    (key, c) => (key === 'mesh' ? msg.t(`m_${c as MeshKind}`) : msg.t(`d_${c as Params['diff']}`)),
  );
  const presetBtn = h('button', { type: 'button' }, msg.t('preset'));
  presetBtn.addEventListener('click', () => dispatch({ type: 'presetLostHighlight' }));
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => dispatch({ type: 'reset' }));

  const row = h('div', { class: 'sf-row is-views' }, ...figures.map((f) => f.el), diffFig.el);
  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure is-figure' },
        row,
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
    message.el,
    live.el,
  );

  // Dragging in any view orbits the camera (mouse, touch, pen).
  for (const f of [...figures, diffFig]) {
    let last: { x: number; y: number } | null = null;
    f.stage.addEventListener('pointerdown', (e) => {
      last = { x: e.clientX, y: e.clientY };
      f.stage.setPointerCapture(e.pointerId);
    });
    f.stage.addEventListener('pointermove', (e) => {
      if (last === null) return;
      const dx = e.clientX - last.x;
      const dy = e.clientY - last.y;
      if (Math.abs(dx) + Math.abs(dy) < 2) return;
      last = { x: e.clientX, y: e.clientY };
      dispatch({ type: 'orbit', dyaw: -dx * 0.6, dpitch: dy * 0.6 });
    });
    const end = (): void => {
      last = null;
    };
    f.stage.addEventListener('pointerup', end);
    f.stage.addEventListener('pointercancel', end);
  }

  function dispatch(a: Action): void {
    const next = reduce(p, a);
    for (const key of Object.keys(params) as (keyof Params)[]) {
      (next as Record<string, unknown>)[key] = params[key].coerce(next[key] as never);
    }
    p = next;
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function draw(): void {
    const key = `${p.mesh}:${p.tess}`;
    if (key !== meshKey) {
      mesh = shadedMesh(buildMesh(p.mesh, p.tess));
      meshKey = key;
      const need = Math.max(mesh.smooth.positions.length / 3, mesh.smooth.indices.length / 3) * 4;
      if (segs.length < need) segs = new Float32Array(need);
    }
    const cam = {
      yaw: degToRad(p.yaw),
      pitch: degToRad(p.pitch),
      extent: p.mesh === 'torus' ? 1.15 : 1.2,
    };
    const light = lightDir(p);
    const mat = { ...MAT, shininess: p.ns };
    const meshName = msg.t(`m_${p.mesh}`);
    const peaks: number[] = [];
    let faces = 0;
    const ok = message.guard(() => {
      figures.forEach((f, i) => {
        const mode = MODES[i] ?? 'phong';
        const stats = renderShaded(f.fb, mesh, cam, light, mat, mode, 0);
        faces = stats.faces;
        f.present();
        const b = brightestPixel(f.fb);
        peaks.push(Math.round(b.luma));
        f.setLabel(
          msg.t('viewLabel', {
            mode: msg.t(mode),
            mesh: meshName,
            faces: stats.faces,
            peak: Math.round(b.luma),
          }),
        );
        const path = normalPaths[i];
        if (path === undefined) return;
        if (!p.normals) {
          setAttrs(path, { d: 'M0 0' });
          return;
        }
        const n = normalSegments(mesh, cam, mode === 'flat' ? 'face' : 'vertex', 0.18, f.fb, segs);
        let d = '';
        for (let k = 0; k < n; k++) {
          d += `M${(segs[k * 4] ?? 0).toFixed(1)} ${(segs[k * 4 + 1] ?? 0).toFixed(1)}L${(segs[k * 4 + 2] ?? 0).toFixed(1)} ${(segs[k * 4 + 3] ?? 0).toFixed(1)}`;
        }
        setAttrs(path, { d: d === '' ? 'M0 0' : d });
      });
      return true;
    });
    if (ok !== true) {
      for (const f of figures) {
        f.fb.clear(0);
        f.present();
      }
      return;
    }
    let sayDiff = '';
    diffFig.el.hidden = p.diff === 'none';
    diffStats.hidden = p.diff === 'none';
    if (p.diff !== 'none') {
      const [aName, bName] = p.diff.split('-') as [ShadingMode, ShadingMode];
      const a = figures[MODES.indexOf(aName)];
      const b = figures[MODES.indexOf(bName)];
      if (a !== undefined && b !== undefined) {
        const r = diffImage(a.fb.bytes, b.fb.bytes, diffFig.fb.bytes);
        diffFig.present();
        const what = msg.t(`d_${p.diff}`);
        const stats = msg.t('diffStats', { max: r.max, n: r.differing });
        diffFig.setCaption(msg.t('diffTitle', { what }));
        diffFig.setLabel(msg.t('diffLabel', { what, stats }));
        diffStats.textContent = `${msg.t('diffTitle', { what })}: ${stats}`;
        sayDiff = msg.t('sayDiff', { what, stats });
      }
    }
    live.say(
      msg.t('say', {
        mesh: meshName,
        faces,
        f: peaks[0] ?? 0,
        g: peaks[1] ?? 0,
        p: peaks[2] ?? 0,
        diff: sayDiff,
      }),
    );
  }

  draw();
  return {
    step: (d) => dispatch({ type: 'orbit', dyaw: 15 * d, dpitch: 0 }),
    reset: () => dispatch({ type: 'reset' }),
    destroy: () => live.destroy(),
  };
}

export const interp = defineWidget({ params, mount });
