// The "pipeline stage by stage" widget: one triangle followed through every space, a table of its coordinates and a view of each stage.
import { mat4 } from 'gl-matrix';
import { fmt } from '../../services/i18n';
import { render, type Mesh } from '../../render/pipeline';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { View3D } from '../kit/view3d';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import '../kit/viewing.css';
import { msg } from './messages';
import { IMG_H, IMG_W, params, spaces, STAGES, type Params, type Spaces } from './model';

type Key = Parameters<typeof msg.t>[0];
const COLORS = Float32Array.from([0.9, 0.25, 0.2, 0.2, 0.7, 0.3, 0.25, 0.4, 0.95]);
const I4 = mat4.create();
const list = (v: readonly number[] | null | undefined, n = 4): string =>
  v == null
    ? ''
    : `(${v
        .slice(0, n)
        .map((x) => fmt(x, 2))
        .join(', ')})`;
const COLS = ['model', 'world', 'camera', 'clip', 'ndc', 'screen'] as const;
/** The stage index from which each column is filled. */
const FROM: Record<(typeof COLS)[number], number> = {
  model: 0,
  world: 1,
  camera: 2,
  clip: 3,
  ndc: 5,
  screen: 6,
};

interface Row {
  name: string;
  i: number;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let sp: Spaces | undefined;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('viewLabel'));
  const space = new View3D({ label: msg.t('viewLabel'), handleHelp: '', dist: 9, yaw: 0.6, pitch: 0.4 });
  const image = new View3D({ label: msg.t('s_raster'), handleHelp: '', fixed: true });
  const title = h('h3', { class: 'stage-title' });
  const lighting = h('p', { class: 'note lighting', 'data-lighting': '' }, msg.t('lighting'));
  const polygon = h('p', { class: 'status' });
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('vertex'), cell: (r) => r.name },
      ...COLS.map((c) => ({
        header: () => msg.t(c),
        numeric: true,
        cell: (r: Row) => {
          if (sp === undefined || stepper.cursor < FROM[c]) return '…';
          const v = sp[c][r.i];
          if (v === null) return msg.t('clipped');
          return list(v, c === 'ndc' || c === 'screen' ? 3 : 4);
        },
      })),
    ],
    msg.t('tableCaption'),
  );
  const stepper = new Stepper(STAGES.length, () => draw());
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    p,
    (key, value) => {
      p = { ...p, [key]: Number(value) };
      ctx.setParams(p);
      draw();
    },
  );
  const spaceFig = h('figure', { class: 'view3d-figure' }, space.el, h('figcaption', {}, msg.t('viewLabel')));
  const imageFig = h('figure', { class: 'view3d-figure' }, image.el, h('figcaption', {}, msg.t('s_raster')));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h('div', { class: 'widget-figure' }, title, spaceFig, imageFig, stepper.el),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        table.el,
        polygon,
        lighting,
        h('p', { class: 'note' }, msg.t('convention', { w: IMG_W, h: IMG_H })),
      ),
    ),
    message.el,
    live.el,
  );

  function meshOf(pts: number[][]): Mesh {
    const pos = new Float32Array(pts.length * 3);
    pts.forEach((q, i) => pos.set([q[0] ?? 0, q[1] ?? 0, q[2] ?? 0], i * 3));
    const idx: number[] = [];
    for (let k = 1; k + 1 < pts.length; k++) idx.push(0, k, k + 1);
    const col = new Float32Array(pts.length * 3);
    for (let i = 0; i < pts.length; i++) col.set(COLORS.subarray((i % 3) * 3, (i % 3) * 3 + 3), i * 3);
    return { positions: pos, colors: col, indices: Uint32Array.from(idx) };
  }

  function draw(): void {
    sp = message.guard(() => spaces(p));
    const k = stepper.cursor;
    const stage = STAGES[k] ?? 'model';
    title.textContent = `${msg.t('stage')} ${k + 1}: ${msg.t(`s_${stage}` as Key)}`;
    lighting.hidden = stage !== 'world' && stage !== 'camera';
    table.render(['A', 'B', 'C'].map((name, i) => ({ name, i })));
    if (sp === undefined) return;
    const s = sp;
    const n = s.clipped.length;
    polygon.textContent = k >= 4 ? msg.t('polygon', { n, t: Math.max(0, n - 2) }) : '';
    const showImage = stage === 'screen' || stage === 'raster';
    spaceFig.hidden = showImage;
    imageFig.hidden = !showImage;
    if (showImage) {
      image.setCamera({ view: s.V, projection: s.P });
      image.draw = (fb, cam, o) => {
        render(fb, meshOf(s.model), s.M, cam, { cull: 'none' });
        if (stage === 'screen') {
          s.world.forEach((q, i) => {
            o.dot(q, 'fg', 4);
            o.label(q, `${'ABC'[i] ?? ''} ${list(s.screen[i], 2)}`, 'fg');
          });
        }
      };
      image.redraw();
    } else {
      const pts =
        stage === 'model'
          ? s.model
          : stage === 'world'
            ? s.world
            : stage === 'camera'
              ? s.camera
              : stage === 'clip'
                ? s.clip
                : s.clipped;
      const shown =
        stage === 'ndc'
          ? s.clipped.map((c) => [
              (c[0] ?? 0) / (c[3] ?? 1),
              (c[1] ?? 0) / (c[3] ?? 1),
              (c[2] ?? 0) / (c[3] ?? 1),
            ])
          : pts;
      space.draw = (fb, cam, o) => {
        if (shown.length >= 3) render(fb, meshOf(shown), I4, cam, { cull: 'none' });
        const L = stage === 'clip' || stage === 'clipping' ? 4 : 1.5;
        o.arrow([0, 0, 0], [L, 0, 0], 'u', 'x');
        o.arrow([0, 0, 0], [0, L, 0], 'v', 'y');
        o.arrow([0, 0, 0], [0, 0, L], 'w', 'z');
        if (stage === 'ndc') {
          const c = [-1, 1];
          for (const a of c)
            for (const b of c) {
              o.line([-1, a, b], [1, a, b], 'muted');
              o.line([a, -1, b], [a, 1, b], 'muted');
              o.line([a, b, -1], [a, b, 1], 'muted');
            }
        }
        if (stage === 'camera') o.label([0, 0, -2], '−z', 'w');
        shown.forEach((q, i) =>
          o.label(
            [q[0] ?? 0, q[1] ?? 0, q[2] ?? 0],
            stage === 'clipping' || stage === 'ndc' ? String(i + 1) : ('ABC'[i] ?? ''),
            'fg',
          ),
        );
      };
      space.redraw();
    }
    live.say(
      msg.t('say', {
        k: k + 1,
        n: STAGES.length,
        stage: msg.t(`s_${stage}` as Key),
        detail: polygon.textContent,
      }),
    );
  }

  draw();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      space.destroy();
      image.destroy();
      live.destroy();
    },
  };
}

export const viewingPipeline = defineWidget({ params, mount });
