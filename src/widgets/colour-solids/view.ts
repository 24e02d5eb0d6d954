// The "RGB cube and HSV cone" widget: both colour solids ray-cast in software, rotatable together, the colour marked in each.
import { fmt } from '../../services/i18n';
import { parseHex, toHex } from '../../core';
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel, marker, ringMarker } from '../../render/colourpics';
import { hsvToConePoint, OrbitCamera, project, renderCone, renderCube } from '../../render/solids';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { HexField } from '../kit/hexfield';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import '../kit/colour.css';
import './style.css';
import { msg } from './messages';
import { params, place, reduce, type Action, type Params } from './model';

const SIZE = 280;
const BLACK = packRGBA(0, 0, 0);
const WHITE = packRGBA(255, 255, 255);
const GREY = packRGBA(140, 140, 140);
const proj = new Float64Array(3);
const conePt = new Float64Array(3);

const VIEWS = [
  { id: 'viewFront', yaw: 35, pitch: 28 },
  { id: 'viewTop', yaw: -90, pitch: 85 },
  { id: 'viewSide', yaw: 0, pitch: 0 },
] as const;

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('colour'));
  const helpId = `solids-help-${Math.random().toString(36).slice(2, 8)}`;
  const cubeFb = new Framebuffer(SIZE, SIZE);
  const coneFb = new Framebuffer(SIZE, SIZE);
  const mk = (kind: string): HTMLCanvasElement =>
    h('canvas', {
      class: 'colour-canvas solid-canvas',
      width: SIZE,
      height: SIZE,
      role: 'img',
      tabindex: 0,
      'aria-describedby': helpId,
      'data-solid': kind,
    });
  const cubeCv = mk('cube');
  const coneCv = mk('cone');
  const cubeCam = new OrbitCamera();
  cubeCam.span = 2.2;
  const coneCam = new OrbitCamera();
  coneCam.span = 2.8;

  let frame = 0;
  const dispatch = (a: Action): void => {
    const next = message.guard(() => reduce(p, a));
    if (next === undefined) return;
    p = next;
    ctx.setParams(p);
    hex.set(p.c);
    controls.set(p);
    // Drags fire faster than frames: draw once per frame.
    if (frame === 0)
      frame = requestAnimationFrame(() => {
        frame = 0;
        draw();
      });
  };

  const hex = new HexField(
    msg.t('colour'),
    p.c,
    msg.t('hexBad'),
    (rgb) => dispatch({ type: 'colour', rgb }),
    msg.t('systemPicker'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) =>
      dispatch({ type: 'set', patch: { [key]: key === 'cut' ? value === true : Number(value) } }),
  );
  const viewButtons = VIEWS.map((v) => {
    const b = h('button', { type: 'button', class: 'secondary' }, msg.t(v.id));
    b.addEventListener('click', () => dispatch({ type: 'set', patch: { yaw: v.yaw, pitch: v.pitch } }));
    return b;
  });
  const formula = new Formula('', true, msg.t('coneTitle'));
  const cutNote = h('p', { class: 'note' }, msg.t('cutNote'));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h(
          'div',
          { class: 'colour-figure-grid' },
          h('figure', {}, cubeCv, h('figcaption', {}, msg.t('cubeTitle'))),
          h('figure', {}, coneCv, h('figcaption', {}, msg.t('coneTitle'))),
        ),
        h('p', { class: 'hint', id: helpId }, msg.t('help')),
        formula.el,
        h(
          'div',
          { class: 'button-row' },
          savePngButton(coneCv, () => `hsv-cone-${toHex(p.c).slice(1)}.png`),
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h('div', { class: 'controls' }, hex.el),
        controls.el,
        h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('presetView') }, ...viewButtons),
        cutNote,
        h('p', { class: 'note' }, msg.t('greyNote')),
      ),
    ),
    message.el,
    live.el,
  );

  /** Marks world point (x, y, z) of a solid; a mark on the far side is drawn as a thin grey ring. */
  function mark(
    fb: Framebuffer,
    cam: OrbitCamera,
    cx: number,
    cy: number,
    cz: number,
    x: number,
    y: number,
    z: number,
  ): boolean {
    project(proj, cam, cx, cy, cz, x, y, z, SIZE, SIZE);
    const px = proj[0] ?? 0;
    const py = proj[1] ?? 0;
    const tMark = 4 - (proj[2] ?? 0);
    const i = Math.floor(py) * SIZE + Math.floor(px);
    const surface = fb.depth[i] ?? Infinity;
    const visible = tMark <= surface + 0.03;
    // The widget publishes where its mark is, so a test can read the surface pixel there.
    (fb === cubeFb ? cubeCv : coneCv).dataset.mark = `${Math.floor(px)},${Math.floor(py)},${visible ? 1 : 0}`;
    if (visible) marker(fb, px, py, 7, BLACK, WHITE);
    else {
      ringMarker(fb, px, py, 7, 1.5, GREY);
      ringMarker(fb, px, py, 9, 1, WHITE);
    }
    return visible;
  }

  function label(
    cv: HTMLCanvasElement,
    cam: OrbitCamera,
    cx: number,
    cy: number,
    cz: number,
    items: readonly (readonly [string, number, number, number])[],
  ): void {
    const c2d = cv.getContext('2d');
    if (c2d === null) return;
    c2d.font = '600 13px system-ui, sans-serif';
    c2d.textAlign = 'center';
    c2d.textBaseline = 'middle';
    const fg = getComputedStyle(document.documentElement).getPropertyValue('--fg').trim() || '#000';
    c2d.fillStyle = fg;
    for (const [text, x, y, z] of items) {
      project(proj, cam, cx, cy, cz, x, y, z, SIZE, SIZE);
      c2d.fillText(text, proj[0] ?? 0, proj[1] ?? 0);
    }
  }

  function draw(): void {
    const bg = cssPixel('--bg', WHITE);
    const edge = cssPixel('--fg', BLACK);
    const pl = place(p);
    cubeCam.set(p.yaw, p.pitch);
    coneCam.set(p.yaw, p.pitch);
    renderCube(cubeFb, cubeCam, pl.cutAt, bg, edge);
    const cubeVisible = mark(cubeFb, cubeCam, 0.5, 0.5, 0.5, pl.cube[0], pl.cube[1], pl.cube[2]);
    renderCone(coneFb, coneCam, pl.cutAt, bg, edge);
    hsvToConePoint(conePt, pl.hsv.h, pl.hsv.s, pl.hsv.v);
    const coneVisible = mark(coneFb, coneCam, 0, 0, 0.5, conePt[0] ?? 0, conePt[1] ?? 0, conePt[2] ?? 0);
    const c1 = cubeCv.getContext('2d');
    if (c1 !== null) present(c1, cubeFb);
    const c2 = coneCv.getContext('2d');
    if (c2 !== null) present(c2, coneFb);
    // Corner names just outside the solids (thin text labels over the rendered picture).
    label(cubeCv, cubeCam, 0.5, 0.5, 0.5, [
      ['R', 1.18, -0.08, -0.08],
      ['G', -0.08, 1.18, -0.08],
      ['B', -0.08, -0.08, 1.18],
    ]);
    label(coneCv, coneCam, 0, 0, 0.5, [
      ['0°', 1.2, 0, 1],
      ['120°', -0.6, 1.04, 1],
      ['240°', -0.6, -1.04, 1],
      [msg.t('k'), 0, 0, -0.14],
    ]);
    const hexText = toHex(p.c);
    const n = (v: number): string => fmt(v, 3);
    const cutText = p.cut ? msg.t('cutText', { v: n(pl.cutAt) }) : '';
    cubeCv.setAttribute(
      'aria-label',
      msg.t('cubeLabel', {
        cut: cutText,
        yaw: fmt(p.yaw, 0),
        pitch: fmt(p.pitch, 0),
        hex: hexText,
        r: n(p.c.r),
        g: n(p.c.g),
        b: n(p.c.b),
        hidden: cubeVisible ? '' : msg.t('hiddenText'),
      }),
    );
    coneCv.setAttribute(
      'aria-label',
      msg.t('coneLabel', {
        cut: cutText,
        yaw: fmt(p.yaw, 0),
        pitch: fmt(p.pitch, 0),
        hex: hexText,
        v: n(pl.hsv.v),
        h: fmt(pl.hsv.h, 1),
        rho: n(pl.coneRadius),
        hidden: coneVisible ? '' : msg.t('hiddenText'),
      }),
    );
    const t = (v: number): string => texNum(v, 3);
    formula.set(
      `\\begin{gathered}p_{\\text{cube}}=(R,G,B)=(${t(p.c.r)},\\,${t(p.c.g)},\\,${t(p.c.b)})\\\\ p_{\\text{cone}}:\\;V=${t(pl.hsv.v)},\\;H=${t(pl.hsv.h)}^\\circ,\\;S\\cdot V=${t(pl.hsv.s)}\\cdot${t(pl.hsv.v)}=${t(pl.coneRadius)}\\end{gathered}`,
    );
    live.say(
      msg.t('say', {
        hex: hexText,
        r: n(p.c.r),
        g: n(p.c.g),
        b: n(p.c.b),
        v: n(pl.hsv.v),
        h: fmt(pl.hsv.h, 1),
        rho: n(pl.coneRadius),
      }),
    );
  }

  // Drag to rotate (pointer events: mouse, touch, pen); arrow keys on a focused picture.
  for (const cv of [cubeCv, coneCv]) {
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
      dispatch({ type: 'rotate', dyaw: -dx * 0.6, dpitch: dy * 0.6 });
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
      dispatch({ type: 'rotate', dyaw: m[0], dpitch: m[1] });
    });
  }

  const onTheme = (): void => draw();
  window.addEventListener('cgc-theme', onTheme);
  draw();
  return {
    // Presenter steps turn the solids by 15°.
    step: (d) => dispatch({ type: 'rotate', dyaw: 15 * d, dpitch: 0 }),
    reset: () =>
      dispatch({
        type: 'set',
        patch: { yaw: params.yaw.default, pitch: params.pitch.default, c: parseHex('#e07b39') },
      }),
    destroy: () => {
      if (frame !== 0) cancelAnimationFrame(frame);
      window.removeEventListener('cgc-theme', onTheme);
      live.destroy();
    },
  };
}

export const colourSolids = defineWidget({ params, mount });
