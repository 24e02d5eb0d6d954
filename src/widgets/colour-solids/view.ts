// The "RGB cube and HSV cone" widget: both colour solids ray-cast in software, rotatable together, the colour marked in each.
import { canvasFont, readPalette } from '../../render/surface';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel, marker, ringMarker } from '../../render/colourpics';
import { OrbitCamera, project, renderCone, renderCube } from '../../render/solids';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { savePngButton } from '../kit/savepng';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import '../kit/colour.css';
import './style.css';
import { msg } from './messages';
import { derive, model, params, VIEWS, type Action, type Params, type SolidLabel, type View } from './model';

type IO = ViewIO<Params, Action>;

const SIZE = 280;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);
const GREY = packRGBA(140, 140, 140);
const proj = new Float64Array(3);

type Label = readonly [string, number, number, number];
const CUBE_LABELS: readonly Label[] = [
  ['R', 1.18, -0.08, -0.08],
  ['G', -0.08, 1.18, -0.08],
  ['B', -0.08, -0.08, 1.18],
];

/**
 * One solid's picture: its canvas, framebuffer and orbit camera (centred on `centre`), turned by a drag or the
 * arrow keys on the focused picture.
 */
function solid(io: IO, kind: 'cube' | 'cone', helpId: string, span: number, centre: readonly number[]) {
  const fb = new Framebuffer(SIZE, SIZE);
  const cv = h('canvas', {
    class: 'colour-canvas solid-canvas',
    width: SIZE,
    height: SIZE,
    role: 'img',
    tabindex: 0,
    'aria-describedby': helpId,
    'data-solid': kind,
  });
  const cam = new OrbitCamera();
  cam.span = span;
  const [cx = 0, cy = 0, cz = 0] = centre;

  // Drag to rotate (pointer events: mouse, touch, pen); arrow keys on a focused picture.
  let last: [number, number] | null = null;
  cv.addEventListener('pointerdown', (e) => {
    last = [e.clientX, e.clientY];
    cv.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  cv.addEventListener('pointermove', (e) => {
    if (last === null) return;
    const dx = e.clientX - last[0];
    const dy = e.clientY - last[1];
    last = [e.clientX, e.clientY];
    io.dispatch({ type: 'rotate', dyaw: -dx * 0.6, dpitch: dy * 0.6 });
  });
  const end = (): void => {
    last = null;
  };
  cv.addEventListener('pointerup', end);
  cv.addEventListener('pointercancel', end);
  cv.addEventListener('keydown', (e) => {
    const k = e.shiftKey ? 15 : 5;
    const d: Record<string, [number, number]> = {
      ArrowLeft: [k, 0],
      ArrowRight: [-k, 0],
      ArrowUp: [0, k],
      ArrowDown: [0, -k],
    };
    const m = Object.hasOwn(d, e.key) ? d[e.key] : undefined;
    if (m === undefined) return;
    e.preventDefault();
    e.stopPropagation();
    io.dispatch({ type: 'rotate', dyaw: m[0], dpitch: m[1] });
  });

  /** Marks world point p; a mark on the far side is drawn as a thin grey ring. */
  function mark(p: readonly [number, number, number]): boolean {
    project(proj, cam, cx, cy, cz, p[0], p[1], p[2], SIZE, SIZE);
    const px = proj[0] ?? 0;
    const py = proj[1] ?? 0;
    const tMark = 4 - (proj[2] ?? 0);
    const surface = fb.depth[Math.floor(py) * SIZE + Math.floor(px)] ?? Infinity;
    const visible = tMark <= surface + 0.03;
    // The widget publishes where its mark is, so a test can read the surface pixel there.
    cv.dataset.mark = `${Math.floor(px)},${Math.floor(py)},${visible ? 1 : 0}`;
    if (visible) marker(fb, px, py, 7, BLACK, WHITE);
    else {
      ringMarker(fb, px, py, 7, 1.5, GREY);
      ringMarker(fb, px, py, 9, 1, WHITE);
    }
    return visible;
  }

  /** Thin text labels over the rendered picture (corner names, hue angles). */
  function labels(items: readonly Label[]): void {
    const c2d = cv.getContext('2d');
    if (c2d === null) return;
    present(c2d, fb);
    c2d.font = canvasFont(readPalette(cv), 13, '600');
    c2d.textAlign = 'center';
    c2d.textBaseline = 'middle';
    c2d.fillStyle = getComputedStyle(document.documentElement).getPropertyValue('--fg').trim() || '#000';
    for (const [text, x, y, z] of items) {
      project(proj, cam, cx, cy, cz, x, y, z, SIZE, SIZE);
      c2d.fillText(text, proj[0] ?? 0, proj[1] ?? 0);
    }
  }

  function render(s: Params, cut: number, point: [number, number, number], label: SolidLabel): void {
    const bg = cssPixel('--bg', WHITE);
    const edge = cssPixel('--fg', BLACK);
    cam.set(s.yaw, s.pitch);
    (kind === 'cube' ? renderCube : renderCone)(fb, cam, cut, bg, edge);
    const visible = mark(point);
    labels(
      kind === 'cube'
        ? CUBE_LABELS
        : [
            ['0°', 1.2, 0, 1],
            ['120°', -0.6, 1.04, 1],
            ['240°', -0.6, -1.04, 1],
            [msg.t('k'), 0, 0, -0.14],
          ],
    );
    cv.setAttribute('aria-label', visible ? label.front : label.hidden);
  }
  return { el: cv, render };
}

/** The two solids, the hint and the formula: the figure column. */
function figure(io: IO) {
  const helpId = `solids-help-${Math.random().toString(36).slice(2, 8)}`;
  const cube = solid(io, 'cube', helpId, 2.2, [0.5, 0.5, 0.5]);
  const cone = solid(io, 'cone', helpId, 2.8, [0, 0, 0.5]);
  const formula = new Formula('', true, msg.t('coneTitle'));
  const el = h(
    'div',
    { class: 'widget-figure' },
    h(
      'div',
      { class: 'colour-figure-grid' },
      h('figure', {}, cube.el, h('figcaption', {}, msg.t('cubeTitle'))),
      h('figure', {}, cone.el, h('figcaption', {}, msg.t('coneTitle'))),
    ),
    h('p', { class: 'hint', id: helpId }, msg.t('help')),
    formula.el,
    h(
      'div',
      { class: 'button-row' },
      savePngButton(cube.el, () => 'rgb-cube.png'),
      savePngButton(cone.el, () => derive(io.state()).file),
    ),
  );
  function render(v: View, s: Params): void {
    cube.render(s, v.placement.cutAt, v.cubePoint, v.cubeLabel);
    cone.render(s, v.placement.cutAt, v.conePoint, v.coneLabel);
    formula.set(v.tex);
  }
  return { el, render };
}

/** The colour, the angles, the cut and the preset views: the side column. */
function side(io: IO) {
  const hex = new HexField(
    msg.t('colour'),
    io.state().c,
    msg.t('hexBad'),
    (rgb) => io.dispatch({ type: 'colour', rgb }),
    msg.t('systemPicker'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) =>
      io.dispatch({ type: 'set', patch: { [key]: key === 'cut' ? value === true : Number(value) } }),
  );
  const viewButtons = VIEWS.map((v) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(v.id));
    b.addEventListener('click', () => io.dispatch({ type: 'set', patch: { yaw: v.yaw, pitch: v.pitch } }));
    return b;
  });
  const el = h(
    'div',
    { class: 'widget-side' },
    h('div', { class: 'controls' }, hex.el),
    controls.el,
    h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('presetView') }, ...viewButtons),
    h('p', { class: 'note' }, msg.t('cutNote')),
    h('p', { class: 'note' }, msg.t('greyNote')),
  );
  function fields(s: Params): void {
    hex.set(s.c);
    controls.set(s);
  }
  return { el, render: (_v: View, s: Params) => fields(s), fail: fields };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const colourSolids = defineModelWidget({ model, liveLabel: () => msg.t('colour'), view });
