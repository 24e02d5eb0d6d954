// The "HMD and AR" widget: the two eyes and their lenses' fields from above (drag the right eye for the IPD, its
// axis for the canting) with the overlap shaded and the angles in numbers; then either both eyes' images side by
// side with the overlap marked (HMD) or the see-through display's picture: the room, the rendered layer and
// their mix inside the display's field (AR).
import { degToRad, hmdEyeCamera, radToDeg } from '../../core';
import { arCompositeInto, drawRoomInto, onBlack } from '../../render/ar';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { drawVrObjects, drawVrScene } from '../../render/stereo';
import { canvasFont, inkOf, SOFTWARE_FRAME, type Frame } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { resizingColumn, twoColumns } from '../kit/columns';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { controlsWithReset, panel, pictureSurface, VrTopView } from '../kit/vr';
import { msg } from './messages';
import { AR_VIEW_DEG, AXIS_HANDLE, model, params, type Action, type State, type View } from './model';
import '../kit/view3d.css';
import '../kit/viewing.css';
import '../kit/vr.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

/** How far the edges are drawn (cm): beyond the view, the canvas clips them. */
const RAY = 200;
const GAP = 8;
const LABEL = 20;
const AR_ASPECT = 1.6;
const NEAR = 0.05;
const FAR = 50;

const dir = (az: number, len: number, from: readonly number[]): [number, number] => [
  (from[0] ?? 0) + Math.sin(az) * len,
  (from[1] ?? 0) + Math.cos(az) * len,
];
const degs = (r: number): string => fmt(radToDeg(r), 1);

/** The eyes, their fields, the overlap with its angle and start, the total field and the canting. */
function drawTop(top: VrTopView, v: View, s: State): void {
  const e = s.ipd / 20;
  const L = [-e, 0];
  const R = [e, 0];
  const { inner, outer } = v.b;
  if (v.b.overlap > 0) {
    const apex: [number, number] = [0, v.b.overlapStart / 10];
    top.polygon([apex, dir(inner, RAY, L), dir(-inner, RAY, R)], 'good', true);
    top.angle(apex, 26, -inner, inner, 'good', msg.t('overlapLabel', { a: degs(v.b.overlap) }), 40, 'fg');
    top.text(apex, msg.t('startLabel', { d: fmt(v.b.overlapStart, 1) }), 'fg');
  } else {
    top.text([-4, 30], msg.t('gapLabel', { a: degs(v.b.gap) }), 'bad');
  }
  top.line([0, -5], [0, 40], 'muted', 1, true);
  for (const [at, sgn, ink] of [
    [L, -1, 'accent2'],
    [R, 1, 'accent'],
  ] as const) {
    top.line(at, dir(sgn * outer, RAY, at), ink, 2);
    top.line(at, dir(-sgn * inner, RAY, at), ink, 2);
    top.line(at, dir(sgn * v.cant, RAY, at), ink, 1, true);
    const [a0, a1] = sgn < 0 ? [-outer, inner] : [-inner, outer];
    top.angle(at, 18, a0, a1, ink, `${degs(v.fov)}°`, 16);
    top.dot(at, ink, 4);
  }
  if (v.cant > 0) top.angle(R, 100, 0, v.cant, 'muted', `κ ${fmt(s.cant, 1)}°`, 18);
  // The total field: from one outer edge to the other, drawn as directions about the head's centre.
  top.angle([0, 0], 230, -outer, outer, 'fg', '', 0);
  top.text(dir(-outer * 0.8, 29, [0, 0]), msg.t('totalLabel', { a: degs(v.b.total) }), 'fg');
  top.text([-e - 3, -3], msg.t('leftEye'), 'accent2');
  top.text([e, -3], msg.t('rightEye'), 'accent');
}

function topFigure(io: IO) {
  const top = new VrTopView(msg.t('topLabel'), msg.t('handleHelp'), -30, 30, -5, 40, 5);
  top.onHandleMove = (id, x, y) => io.dispatch(id === 'eye' ? { type: 'eye', x } : { type: 'axis', x, y });
  return {
    top,
    render(v: View, s: State) {
      top.draw = () => drawTop(top, v, s);
      const e = s.ipd / 20;
      const axis = dir(v.cant, AXIS_HANDLE, [e, 0]);
      top.setHandles([
        { id: 'eye', x: e, y: 0, label: msg.t('eyeHandle', { x: fmt(e, 2) }), step: 0.05, ink: 'accent' },
        {
          id: 'axis',
          x: axis[0],
          y: axis[1],
          label: msg.t('axisHandle', { k: fmt(s.cant, 1) }),
          step: 0.5,
          ink: 'fg',
        },
      ]);
      top.redraw();
    },
    fail() {
      top.draw = () => {};
      top.redraw();
    },
    destroy: () => top.destroy(),
  };
}

/** The framebuffers of one layout (made again when the canvas size or the mode changes). */
class Buffers {
  readonly a: Framebuffer;
  readonly b: Framebuffer;
  readonly bigWorld: Framebuffer | null;
  readonly bigLayer: Framebuffer | null;
  readonly mix: Framebuffer | null;
  /** What the pictures were rendered for (they are rendered again only when it changes). */
  key = '';
  constructor(
    readonly key0: string,
    w: number,
    hh: number,
    big: [number, number] | null,
  ) {
    this.a = new Framebuffer(w, hh);
    this.b = new Framebuffer(w, hh);
    this.bigWorld = big === null ? null : new Framebuffer(big[0], big[1]);
    this.bigLayer = big === null ? null : new Framebuffer(big[0], big[1]);
    this.mix = big === null ? null : new Framebuffer(big[0], big[1]);
  }
}

function label(f: Frame, text: string, x: number, y: number): void {
  f.ctx.fillStyle = f.palette.fg;
  f.ctx.font = canvasFont(f.palette, 13, '600');
  f.ctx.textBaseline = 'bottom';
  f.ctx.fillText(text, x, y - 4);
  f.ctx.textBaseline = 'alphabetic';
}

/** A vertical dashed line across an image at NDC x (the overlap's edge). */
function edgeLine(f: Frame, x0: number, w: number, y0: number, hh: number, ndcX: number): void {
  const g = f.ctx;
  const x = x0 + ((ndcX + 1) / 2) * w;
  g.strokeStyle = '#146c2e';
  g.lineWidth = 3;
  g.setLineDash([8, 5]);
  g.beginPath();
  g.moveTo(x, y0);
  g.lineTo(x, y0 + hh);
  g.stroke();
  g.setLineDash([]);
}

function drawPair(f: Frame, b: Buffers, v: View, s: State, col: number, lab: number): void {
  const eyeCam = (eye: 'left' | 'right') =>
    hmdEyeCamera(eye, { ipd: s.ipd / 1000, fov: v.fov, cant: v.cant, near: NEAR, far: FAR });
  const key = `hmd ${s.ipd} ${v.fov} ${v.cant}`;
  if (b.key !== key) {
    drawVrScene(b.a, eyeCam('left'));
    drawVrScene(b.b, eyeCam('right'));
    b.key = key;
  }
  const sx = f.fit.sx;
  const sy = f.fit.sy;
  label(f, msg.t('leftImage'), 0, lab);
  label(f, msg.t('rightImage'), col + GAP, lab);
  present(f.ctx, b.a, 0, Math.round(lab * sy));
  present(f.ctx, b.b, Math.round((col + GAP) * sx), Math.round(lab * sy));
  // The overlap's inner edge in each image (the other end is the image's nasal border).
  if (v.inLeft !== null) edgeLine(f, 0, col, lab, col, v.inLeft[0]);
  if (v.inRight !== null) edgeLine(f, col + GAP, col, lab, col, v.inRight[1]);
}

function drawAr(f: Frame, b: Buffers, v: View, s: State, col: number, cssW: number, lab: number): void {
  const world = b.bigWorld;
  const layer = b.bigLayer;
  const mix = b.mix;
  if (world === null || layer === null || mix === null) return;
  const fov = degToRad(AR_VIEW_DEG);
  const cam = hmdEyeCamera('left', {
    ipd: s.ipd / 1000,
    fov,
    cant: 0,
    near: NEAR,
    far: FAR,
    aspect: AR_ASPECT,
  });
  if (b.key !== 'ar') {
    drawRoomInto(b.a, fov);
    drawVrObjects(b.b, cam);
    onBlack(b.b);
    drawRoomInto(world, fov);
    drawVrObjects(layer, cam);
    b.key = 'ar';
  }
  const W = mix.width;
  const H = mix.height;
  const r = v.arWindow;
  const rect = {
    x0: Math.round(r.x0 * W),
    x1: Math.round(r.x1 * W),
    y0: Math.round(r.y0 * H),
    y1: Math.round(r.y1 * H),
  };
  arCompositeInto(mix, layer, world, s.trans, s.alpha, s.mix, rect);
  const sx = f.fit.sx;
  const sy = f.fit.sy;
  const ih = col / AR_ASPECT;
  label(f, msg.t('world'), 0, lab);
  label(f, msg.t('layer'), col + GAP, lab);
  present(f.ctx, b.a, 0, Math.round(lab * sy));
  present(f.ctx, b.b, Math.round((col + GAP) * sx), Math.round(lab * sy));
  const y2 = lab + ih + GAP + lab;
  label(f, msg.t('seen'), 0, y2);
  present(f.ctx, mix, 0, Math.round(y2 * sy));
  // Where the mix is, in device pixels (what the e2e test reads back).
  f.ctx.canvas.dataset.mix = `0,${Math.round(y2 * sy)},${mix.width},${mix.height}`;
  const g = f.ctx;
  g.strokeStyle = inkOf(f.palette, 'accent');
  g.lineWidth = 2;
  const bigH = cssW / AR_ASPECT;
  g.strokeRect(r.x0 * cssW + 1, y2 + r.y0 * bigH + 1, (r.x1 - r.x0) * cssW - 2, (r.y1 - r.y0) * bigH - 2);
}

function pictures() {
  let shown: { v: View; s: State } | null = null;
  let bufs: Buffers | null = null;
  const surface = pictureSurface(msg.t('pairLabel'), 'vr-hmd-pictures', 'hmd.png', () => draw());
  function draw(): void {
    if (shown === null) return;
    const { v, s } = shown;
    const cssW = Math.max(280, surface.width(480));
    const col = (cssW - GAP) / 2;
    const ar = s.mode === 'ar';
    // The label rows grow with the canvas text (presenter mode).
    const lab = Math.round(LABEL * (surface.palette?.fontScale ?? 1));
    const cssH = ar ? 2 * lab + GAP + col / AR_ASPECT + cssW / AR_ASPECT : lab + col;
    const f = surface.frame(cssW, cssH, { ...SOFTWARE_FRAME, style: 'none' });
    if (f === null) return;
    const W = Math.max(1, Math.floor(col * f.fit.sx));
    const H = Math.max(1, Math.floor((ar ? col / AR_ASPECT : col) * f.fit.sy));
    const big: [number, number] | null = ar
      ? [Math.floor(cssW * f.fit.sx), Math.floor((cssW / AR_ASPECT) * f.fit.sy)]
      : null;
    const layout = `${s.mode} ${W} ${H} ${big?.join(' ') ?? ''}`;
    if (bufs === null || bufs.key0 !== layout) bufs = new Buffers(layout, W, H, big);
    f.ctx.clearRect(0, 0, cssW, cssH);
    if (ar) drawAr(f, bufs, v, s, col, cssW, lab);
    else drawPair(f, bufs, v, s, col, lab);
  }
  return {
    el: surface.el,
    render(v: View, s: State) {
      shown = { v, s };
      surface.canvas.setAttribute('aria-label', msg.t(s.mode === 'ar' ? 'arLabel' : 'pairLabel'));
      draw();
    },
    fail() {
      shown = null;
    },
    destroy: () => surface.destroy(),
  };
}

function figure(io: IO) {
  const top = topFigure(io);
  const pics = pictures();
  const caption = h('figcaption', {});
  const el = h(
    'div',
    { class: 'widget-figure vr-figure' },
    h('figure', {}, top.top.el, h('figcaption', {}, msg.t('topCaption'))),
    h('figure', {}, pics.el, caption),
  );
  const captionPart = {
    render: (_v: View, s: State) => {
      caption.textContent = msg.t(s.mode === 'ar' ? 'arCaption' : 'pairCaption');
    },
  };
  return resizingColumn(
    el,
    [top, pics, captionPart],
    () => io.state(),
    (s) => model.derive(s),
  );
}

interface Row {
  key: Key;
  value: string;
}

/** The parameter groups: always shown, the given field, the lens's numbers, the AR display's. */
const GROUPS = {
  main: { mode: params.mode, ipd: params.ipd, cant: params.cant, src: params.src },
  given: { fov: params.fov },
  lens: { half: params.half, focal: params.focal, lensR: params.lensR, relief: params.relief },
  ar: { mix: params.mix, trans: params.trans, alpha: params.alpha },
} as const;

function controls(io: IO) {
  const set = (key: string, value: unknown): void => io.dispatch({ type: 'set', values: { [key]: value } });
  const label = (k: string): string => msg.t(k as Key);
  const choiceLabel = (k: string, c: string): string => msg.t(`${k}.${c}` as Key);
  const s = io.state();
  const main = controlsWithReset(GROUPS.main, io, label, choiceLabel);
  const given = new ParamControls(GROUPS.given, label, s, set);
  const lens = new ParamControls(GROUPS.lens, label, s, set);
  const ar = new ParamControls(GROUPS.ar, label, s, set, choiceLabel);
  // Plain wrappers to hide (the controls' own grid display would win over `hidden`).
  const [wGiven, wLens, wAr] = [given, lens, ar].map((c) => h('div', {}, c.el));
  return {
    el: h('div', {}, main.el, wGiven, wLens, wAr),
    set(st: State) {
      main.controls.set(st);
      given.set(st);
      lens.set(st);
      ar.set(st);
      if (wGiven !== undefined) wGiven.hidden = st.src !== 'fov';
      if (wLens !== undefined) wLens.hidden = st.src !== 'lens';
      if (wAr !== undefined) wAr.hidden = st.mode !== 'ar';
    },
  };
}

function side(io: IO) {
  const ctl = controls(io);
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('quantity'), cell: (r) => msg.t(r.key) },
      { header: () => msg.t('value'), cell: (r) => r.value, numeric: true },
    ],
    msg.t('anglesTitle'),
  );
  const fLens = new Formula('', true, msg.t('lensTitle'));
  const limit = h('p', {});
  const lensPanel = panel(msg.t('lensTitle'), fLens.el, limit);
  const fAngles = new Formula('', true, msg.t('anglesTitle'));
  const fStart = new Formula('', true, msg.t('startTitle'));
  const fMix = new Formula('', true, msg.t('mixTitle'));
  const arPanel = panel(msg.t('mixTitle'), fMix.el, h('p', { class: 'hint' }, msg.t('mixNote')));
  const arWatch = watchOut(msg.t('watchAr'));
  const el = h(
    'div',
    { class: 'widget-side' },
    ctl.el,
    panel(msg.t('anglesTitle'), table.el, fAngles.el, h('p', { class: 'hint' }, msg.t('stereoNote'))),
    lensPanel,
    panel(msg.t('startTitle'), fStart.el),
    arPanel,
    watchOut(msg.t('watchHmd')),
    arWatch,
  );
  return {
    el,
    render(v: View, s: State) {
      ctl.set(s);
      const mm = (x: number): string => (Number.isFinite(x) ? `${fmt(x, 1)} mm` : msg.t('never'));
      table.render([
        { key: 'rowFov', value: `${degs(v.fov)}°` },
        { key: 'rowInner', value: `${degs(v.b.inner)}°` },
        { key: 'rowOuter', value: `${degs(v.b.outer)}°` },
        { key: 'rowOverlap', value: `${degs(v.b.overlap)}°` },
        { key: 'rowTotal', value: `${degs(v.b.total)}°` },
        { key: 'rowStart', value: mm(v.b.overlapStart) },
        { key: 'rowWidth', value: mm(v.width1m) },
      ]);
      fAngles.set(v.texAngles);
      fStart.set(v.texStart);
      lensPanel.hidden = v.lens === null;
      if (v.lens !== null) {
        fLens.set(v.texLens);
        limit.textContent = msg.t(v.lens.limitedBy === 'lens' ? 'limitLens' : 'limitDisplay');
      }
      arPanel.hidden = s.mode !== 'ar';
      arWatch.hidden = s.mode !== 'ar';
      fMix.set(v.texMix);
    },
    fail(s: State) {
      ctl.set(s);
      table.render([]);
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const vrHmd = defineModelWidget({ model, liveLabel: () => msg.t('topLabel'), view });
