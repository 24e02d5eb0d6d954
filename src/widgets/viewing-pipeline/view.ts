// The "pipeline stage by stage" widget: one triangle followed through every space, a table of its coordinates and a view of each stage.
import { mat4 } from 'gl-matrix';
import { render, type Mesh } from '../../render/pipeline';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { View3D } from '../kit/view3d';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/viewing.css';
import { msg } from './messages';
import { IMG_H, IMG_W, model, params, STAGES, type Action, type State, type View } from './model';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];
const COLORS = Float32Array.from([0.9, 0.25, 0.2, 0.2, 0.7, 0.3, 0.25, 0.4, 0.95]);
const I4 = mat4.create();

interface Row {
  name: string;
  cells: string[];
}

/** A triangle fan over the points, each vertex in one of the three colours. */
function meshOf(pts: number[][]): Mesh {
  const pos = new Float32Array(pts.length * 3);
  pts.forEach((q, i) => pos.set([q[0] ?? 0, q[1] ?? 0, q[2] ?? 0], i * 3));
  const idx: number[] = [];
  for (let k = 1; k + 1 < pts.length; k++) idx.push(0, k, k + 1);
  const col = new Float32Array(pts.length * 3);
  for (let i = 0; i < pts.length; i++) col.set(COLORS.subarray((i % 3) * 3, (i % 3) * 3 + 3), i * 3);
  return { positions: pos, colors: col, indices: Uint32Array.from(idx) };
}

/** The stage's points in its own space: the triangle (or the clipped polygon), the axes, NDC's cube. */
function drawSpace(space: View3D, v: View): void {
  const { stage, shown } = v;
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
    shown.forEach((q, i) => o.label([q[0] ?? 0, q[1] ?? 0, q[2] ?? 0], v.pointLabels[i] ?? '', 'fg'));
  };
  space.redraw();
}

/** The rendered image (screen and raster stages), with the vertices' screen coordinates at the screen stage. */
function drawImage(image: View3D, v: View): void {
  const s = v.sp;
  image.setCamera({ view: s.V, projection: s.P });
  image.draw = (fb, cam, o) => {
    render(fb, meshOf(s.model), s.M, cam, { cull: 'none' });
    if (v.stage === 'screen') {
      s.world.forEach((q, i) => {
        o.dot(q, 'fg', 4);
        o.label(q, v.screenLabels[i] ?? '', 'fg');
      });
    }
  };
  image.redraw();
}

/** The stage's title, its view (space or image) and the stepper: the figure column. */
function figure(io: IO) {
  const space = new View3D({ label: msg.t('viewLabel'), handleHelp: '', dist: 9, yaw: 0.6, pitch: 0.4 });
  const image = new View3D({ label: msg.t('s_raster'), handleHelp: '', fixed: true });
  const title = h('h3', { class: 'stage-title' });
  const stepper = new Stepper(STAGES.length, (k) => io.dispatch({ type: 'seek', to: k }), io.state().stage);
  const spaceFig = h('figure', { class: 'view3d-figure' }, space.el, h('figcaption', {}, msg.t('viewLabel')));
  const imageFig = h('figure', { class: 'view3d-figure' }, image.el, h('figcaption', {}, msg.t('s_raster')));
  const el = h('div', { class: 'widget-figure' }, title, spaceFig, imageFig, stepper.el);
  function render(v: View, _s: State): void {
    stepper.setCount(STAGES.length, v.k);
    title.textContent = v.title;
    spaceFig.hidden = v.showImage;
    imageFig.hidden = !v.showImage;
    if (v.showImage) drawImage(image, v);
    else drawSpace(space, v);
  }
  const destroy = (): void => {
    stepper.destroy();
    space.destroy();
    image.destroy();
  };
  return { el, render, destroy };
}

/** The fields, the table of every vertex in every space and the notes: the side column. */
function side(io: IO) {
  const lighting = h('p', { class: 'note lighting', 'data-lighting': '' }, msg.t('lighting'));
  const polygon = h('p', { class: 'status' });
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('space'), cell: (r) => r.name },
      ...['A', 'B', 'C'].map((name, j) => ({
        header: () => name,
        vector: true,
        cell: (r: Row) => r.cells[j] ?? '',
      })),
    ],
    msg.t('tableCaption'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', key, value: Number(value) }),
  );
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    table.el,
    polygon,
    lighting,
    h('p', { class: 'note' }, msg.t('convention', { w: IMG_W, h: IMG_H })),
  );
  function render(v: View, s: State): void {
    controls.set(s);
    lighting.hidden = !v.lighting;
    table.render(v.rows, v.currentRow);
    polygon.textContent = v.polygon;
  }
  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say, 'widget-body side-wide');
}

export const viewingPipeline = defineModelWidget({ model, liveLabel: () => msg.t('viewLabel'), view });
