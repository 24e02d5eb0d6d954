// The parametrisation widget: the shape textured by the chosen mapping (the textured software pipeline) beside
// the texture square; the pointer on the object marks its (u, v) in the square, a point picked in the square
// marks its points on the object; the seam, the poles, the formula with the current numbers and the stretch.
import { mat4 } from 'gl-matrix';
import {
  chartPoint,
  degToRad,
  intersectShape,
  ownMap,
  chartOf,
  perspective,
  resampleTexture,
  type Shape,
  type Texture,
  type Vec3Tuple,
} from '../../core';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { makeCamera, projectPoint, type Camera } from '../../render/pipeline';
import { present } from '../../render/present';
import { canvasFont, FigureSurface, PLANE_KEYS, type Palette } from '../../render/surface';
import { mappedMesh, shadeMesh, type MappedMesh } from '../../render/texmapmesh';
import { renderTextured } from '../../render/texpipe';
import { drawTexture } from '../../render/texsample';
import { imageKey, makePattern } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { ImagePicker } from '../kit/imagefile';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { model, params, type Action, type Params, type State, type View } from './model';
import './style.css';

type MsgKey = Parameters<typeof msg.t>[0];

/** The 3D image's size in pixels (drawn scaled to the figure's CSS size). */
const FB = 300;
const DIST = 4.4;
const FOV = degToRad(40);
const EYE: Vec3Tuple = [0, 0, DIST];
const CAMERA: Camera = makeCamera(EYE, [0, 0, 0], [0, 1, 0], perspective(FOV, 1, 0.1, 20));
/** The light in world space (towards the upper left front), unit length. */
const LIGHT: Vec3Tuple = (() => {
  const l: Vec3Tuple = [-0.4, 0.6, 0.7];
  const n = Math.hypot(...l);
  return [l[0] / n, l[1] / n, l[2] / n];
})();

/** World = Rx(pitch) · Ry(yaw) · object (the last factor acts first). */
function toWorld(p: readonly number[], yaw: number, pitch: number): Vec3Tuple {
  const cy = Math.cos(yaw);
  const sy = Math.sin(yaw);
  const x1 = cy * (p[0] ?? 0) + sy * (p[2] ?? 0);
  const z1 = -sy * (p[0] ?? 0) + cy * (p[2] ?? 0);
  const y1 = p[1] ?? 0;
  const cx = Math.cos(pitch);
  const sx = Math.sin(pitch);
  return [x1, cx * y1 - sx * z1, sx * y1 + cx * z1];
}

/** Object = Ry(−yaw) · Rx(−pitch) · world. */
function toObject(w: readonly number[], yaw: number, pitch: number): Vec3Tuple {
  const cx = Math.cos(pitch);
  const sx = Math.sin(pitch);
  const y1 = cx * (w[1] ?? 0) + sx * (w[2] ?? 0);
  const z1 = -sx * (w[1] ?? 0) + cx * (w[2] ?? 0);
  const x1 = w[0] ?? 0;
  const cy = Math.cos(yaw);
  const sy = Math.sin(yaw);
  return [cy * x1 - sy * z1, y1, sy * x1 + cy * z1];
}

/** The texture a view shows: the pattern or the own image (resampled), cached by its key. */
let texCache: { key: string; tex: Texture } | null = null;
function textureOf(v: View): { key: string; tex: Texture } {
  const key = v.image === null ? v.pattern : imageKey(v.image);
  if (texCache?.key !== key)
    texCache = {
      key,
      tex:
        v.image === null
          ? makePattern(v.pattern, v.pattern === 'checker' ? 8 : 16)
          : resampleTexture(v.image, 256, 256),
    };
  return texCache;
}

const patternName = (v: View): string =>
  v.image === null ? msg.t(`pattern.${v.pattern}` as MsgKey) : msg.t('ownImage');

// ---------------------------------------------------------------------------------------------------------
// The 3D view

/** The rendered object: re-rendered only when the shape, the mapping, the turn or the texture change. */
class ObjectImage {
  readonly fb = new Framebuffer(FB, FB);
  readonly canvas = document.createElement('canvas');
  private mesh: MappedMesh | null = null;
  private meshKey = '';
  private key = '';
  private readonly M = mat4.create();

  constructor() {
    this.canvas.width = FB;
    this.canvas.height = FB;
  }

  update(v: View, bg: number): void {
    const t = textureOf(v);
    const key = `${v.shape}/${v.mapping}/${v.fix}/${v.yaw}/${v.pitch}/${t.key}/${bg}`;
    if (key === this.key) return;
    this.key = key;
    const mk = `${v.shape}/${v.mapping}/${v.fix}`;
    if (this.mesh === null || mk !== this.meshKey) {
      this.mesh = mappedMesh(v.shape, v.mapping, v.fix);
      this.meshKey = mk;
    }
    const yaw = degToRad(v.yaw);
    const pitch = degToRad(v.pitch);
    const l = toObject(LIGHT, yaw, pitch);
    shadeMesh(this.mesh, l[0], l[1], l[2]);
    mat4.fromXRotation(this.M, pitch);
    mat4.rotateY(this.M, this.M, yaw);
    this.fb.clear(bg);
    renderTextured(this.fb, this.mesh, this.M, CAMERA, {
      chain: [t.tex],
      filter: v.image === null ? 'nearest' : 'bilinear',
      // Planar u reaches exactly 1 on the cube's right side: clamp keeps the last column there. The others
      // repeat, so that the repaired seam triangles (u + 1) sample the same texels.
      wrap: v.mapping === 'planar' ? 'clamp' : 'repeat',
      cull: 'none',
    });
    const ctx = this.canvas.getContext('2d');
    if (ctx !== null) present(ctx, this.fb);
  }
}

/** The eye ray through CSS pixel (px, py) of an S×S figure, in object space. */
function pickRay(px: number, py: number, S: number, yaw: number, pitch: number): [Vec3Tuple, Vec3Tuple] {
  const t = Math.tan(FOV / 2);
  const x = ((2 * px) / S - 1) * t;
  const y = (1 - (2 * py) / S) * t;
  return [toObject(EYE, yaw, pitch), toObject([x, y, -1], yaw, pitch)];
}

/** Whether an object point is the first thing the eye sees along its ray (not hidden by the object). */
function visible(shape: Shape, p: Vec3Tuple, yaw: number, pitch: number): boolean {
  const o = toObject(EYE, yaw, pitch);
  const d: Vec3Tuple = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
  const first = intersectShape(shape, o, d)[0];
  return first === undefined || first.t > 1 - 1e-4;
}

function drawOverlays(g: CanvasRenderingContext2D, v: View, pal: Palette, S: number): void {
  const yaw = degToRad(v.yaw);
  const pitch = degToRad(v.pitch);
  const at = (p: Vec3Tuple): [number, number] | null => {
    const q = projectPoint(CAMERA, toWorld(p, yaw, pitch), S, S);
    return q === null ? null : [q[0] + 0.5, q[1] + 0.5];
  };
  // The seam: dots, dark under light, the hidden ones left out.
  for (const p of v.seam) {
    if (!visible(v.shape, p, yaw, pitch)) continue;
    const q = at(p);
    if (q === null) continue;
    g.fillStyle = '#000';
    g.fillRect(q[0] - 2, q[1] - 2, 4, 4);
    g.fillStyle = '#ff0';
    g.fillRect(q[0] - 1, q[1] - 1, 2, 2);
  }
  for (const p of v.poles) {
    const q = at(p);
    if (q === null || !visible(v.shape, p, yaw, pitch)) continue;
    ring(g, q[0], q[1], 7, pal.accent2);
  }
  g.font = canvasFont(pal, 12, '600');
  v.points.forEach((pt, k) => {
    const q = at(pt.p);
    if (q === null) return;
    const shown = visible(v.shape, pt.p, yaw, pitch);
    g.setLineDash(shown ? [] : [3, 3]);
    ring(g, q[0], q[1], 6, pal.accent);
    g.setLineDash([]);
    if (v.points.length > 1) tag(g, `${k + 1}`, q[0] + 9, q[1] - 18, pal);
  });
}

/** White text on a black box (readable on any texture and in every theme), top-left at (x, y). */
function tag(g: CanvasRenderingContext2D, text: string, x: number, y: number, pal: Palette): void {
  const lh = 16 * pal.fontScale;
  g.fillStyle = '#000';
  g.fillRect(x, y, g.measureText(text).width + 8, lh + 4);
  g.fillStyle = '#fff';
  g.textBaseline = 'middle';
  g.fillText(text, x + 4, y + 2 + lh / 2);
  g.textBaseline = 'alphabetic';
}

/** A marker ring with a dark and a light edge, readable on any texture. */
function ring(g: CanvasRenderingContext2D, x: number, y: number, r: number, ink: string): void {
  g.beginPath();
  g.arc(x, y, r, 0, Math.PI * 2);
  g.lineWidth = 4;
  g.strokeStyle = '#000';
  g.stroke();
  g.lineWidth = 2;
  g.strokeStyle = ink;
  g.stroke();
}

function objectFigure(io: ViewIO<State, Action>) {
  const image = new ObjectImage();
  let shown: View | null = null;
  let S = 320;
  let orbit: { x: number; y: number; yaw: number; pitch: number } | null = null;
  const angles = (): [number, number] => [degToRad(io.state().yaw), degToRad(io.state().pitch)];
  /** The object point under CSS pixel (px, py), or null beside the object. */
  const hitAt = (px: number, py: number): Vec3Tuple | null => {
    const [yaw, pitch] = angles();
    const [o, d] = pickRay(px, py, S, yaw, pitch);
    return intersectShape(io.state().shape, o, d)[0]?.p ?? null;
  };
  const surface: FigureSurface = new FigureSurface({
    label: msg.t('viewTitle'),
    className: 'param-view',
    handleClass: 'grid-handle',
    handleHelp: `${msg.t('objHelp')} ${shellMsg.t('handleHelp')}`,
    keyStep: 0.01,
    bigStep: 10,
    keys: PLANE_KEYS,
    png: () => 'parametrisation-object.png',
    toCss: (pos) => {
      const [yaw, pitch] = angles();
      const p = chartPoint(io.state().shape, pos[2] ?? 0, pos[0] ?? 0, pos[1] ?? 0);
      if (p === null) return null;
      const q = projectPoint(CAMERA, toWorld(p, yaw, pitch), S, S);
      return q === null ? null : [q[0] + 0.5, q[1] + 0.5];
    },
    fromCss: (px, py) => {
      const p = hitAt(px, py);
      if (p === null) return null;
      const shape = io.state().shape;
      const [s, t] = ownMap(shape, p);
      return [s, t, chartOf(shape, p)];
    },
    onHandleMove: (_id, pos) =>
      io.dispatch({ type: 'objmove', chart: pos[2] ?? 0, s: pos[0] ?? 0, t: pos[1] ?? 0 }),
    onCanvasDrag: (phase, px, py) => {
      if (phase === 'up') {
        orbit = null;
        return;
      }
      if (phase === 'down') {
        const p = hitAt(px, py);
        const s = io.state();
        orbit = p === null ? { x: px, y: py, yaw: s.yaw, pitch: s.pitch } : null;
      }
      if (orbit !== null) {
        const yaw = Math.round(orbit.yaw + (px - orbit.x) * 0.6);
        const pitch = Math.round(orbit.pitch + (py - orbit.y) * 0.6);
        io.dispatch({ type: 'set', values: { yaw: ((yaw + 540) % 360) - 180, pitch } });
        return;
      }
      const p = hitAt(px, py);
      if (p !== null) io.dispatch({ type: 'objpick', p });
    },
    redraw: () => draw(),
  });
  // Hovering (no button pressed) marks the point under the pointer too.
  surface.canvas.addEventListener('pointermove', (e) => {
    if (e.buttons !== 0 || e.pointerType === 'touch') return;
    const r = surface.canvas.getBoundingClientRect();
    const p = hitAt(e.clientX - r.left, e.clientY - r.top);
    if (p !== null) io.dispatch({ type: 'objpick', p });
  });
  const draw = (): void => {
    const v = shown;
    S = Math.min(360, surface.width(320));
    const f = surface.frame(S, S);
    if (f === null || v === null) return;
    const bg = packColor(0.5, 0.52, 0.56);
    image.update(v, bg);
    f.ctx.imageSmoothingEnabled = true;
    f.ctx.drawImage(image.canvas, 0, 0, S, S);
    drawOverlays(f.ctx, v, f.palette, S);
    surface.placeHandles();
  };
  return {
    el: h('figure', { class: 'param-figure' }, h('figcaption', {}, msg.t('viewTitle')), surface.el),
    render(v: View) {
      shown = v;
      surface.canvas.setAttribute(
        'aria-label',
        msg.t('viewLabel', {
          shape: msg.t(`shape.${v.shape}`),
          pattern: patternName(v),
          map: msg.t(`map.${v.mapping}`),
          yaw: v.yaw,
          pitch: v.pitch,
        }),
      );
      const first = v.points[0];
      surface.setHandles(
        first === undefined
          ? []
          : [
              {
                id: 'object',
                pos: [first.own[0], first.own[1], first.chart],
                label: msg.t('objHandle', { p: `(${first.p.map((c) => fmt(c, 2)).join(', ')})` }),
              },
            ],
      );
      draw();
    },
    destroy: () => surface.destroy(),
  };
}

// ---------------------------------------------------------------------------------------------------------
// The texture square

function squareFigure(io: ViewIO<State, Action>) {
  const fb = new Framebuffer(256, 256);
  const image = document.createElement('canvas');
  image.width = fb.width;
  image.height = fb.height;
  let imgKey = '';
  let shown: View | null = null;
  let S = 320;
  const surface = new FigureSurface({
    label: msg.t('squareTitle'),
    className: 'param-square',
    handleClass: 'grid-handle',
    handleHelp: shellMsg.t('handleHelp'),
    keyStep: 0.01,
    bigStep: 10,
    keys: PLANE_KEYS,
    png: () => 'parametrisation-texture.png',
    toCss: (p) => [(p[0] ?? 0) * S, (1 - (p[1] ?? 0)) * S],
    fromCss: (x, y) => [x / S, 1 - y / S],
    constrain: (p) => p.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 1000) / 1000),
    onHandleMove: (_id, p) => io.dispatch({ type: 'texpick', u: p[0] ?? 0, v: p[1] ?? 0 }),
    onCanvasDrag: (phase, x, y) => {
      if (phase !== 'up') io.dispatch({ type: 'texpick', u: x / S, v: 1 - y / S });
    },
    redraw: () => draw(),
  });
  const draw = (): void => {
    const v = shown;
    S = Math.min(360, surface.width(320));
    const f = surface.frame(S, S);
    if (f === null || v === null) return;
    const t = textureOf(v);
    if (t.key !== imgKey) {
      imgKey = t.key;
      drawTexture(fb, t.tex, { u0: 0, u1: 1, v0: 0, v1: 1 }, 'nearest', 'clamp');
      const ctx = image.getContext('2d');
      if (ctx !== null) present(ctx, fb);
    }
    const g = f.ctx;
    g.imageSmoothingEnabled = false;
    g.drawImage(image, 0, 0, S, S);
    // The seam: u = 0 and u = 1 are the same line on the object (not for planar mapping).
    if (v.mapping === 'cylindrical' || v.mapping === 'spherical') {
      g.setLineDash([6, 4]);
      g.lineWidth = 3;
      for (const [ink, w] of [
        ['#000', 4],
        ['#ff0', 2],
      ] as const) {
        g.strokeStyle = ink;
        g.lineWidth = w;
        g.beginPath();
        g.moveTo(1, 0);
        g.lineTo(1, S);
        g.moveTo(S - 1, 0);
        g.lineTo(S - 1, S);
        g.stroke();
      }
      g.setLineDash([]);
    }
    const [u, w] = v.uv;
    ring(g, u * S, (1 - w) * S, 7, f.palette.accent);
    g.font = canvasFont(f.palette, 12, '600');
    tag(g, `(u, v) = (${fmt(u, 3)}, ${fmt(w, 3)})`, 4, 4, f.palette);
    surface.placeHandles();
  };
  return {
    el: h('figure', { class: 'param-figure' }, h('figcaption', {}, msg.t('squareTitle')), surface.el),
    render(v: View) {
      shown = v;
      const [u, w] = v.uv;
      surface.canvas.setAttribute(
        'aria-label',
        msg.t('squareLabel', { pattern: patternName(v), u: fmt(u, 3), v: fmt(w, 3) }),
      );
      surface.setHandles([
        { id: 'uv', pos: [u, w], label: msg.t('texHandle', { u: fmt(u, 3), v: fmt(w, 3) }) },
      ]);
      draw();
    },
    destroy: () => surface.destroy(),
  };
}

// ---------------------------------------------------------------------------------------------------------

function group(keys: readonly (keyof Params)[]) {
  return Object.fromEntries(keys.map((k) => [k, params[k]])) as unknown as typeof params;
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const obj = objectFigure(io);
  const square = squareFigure(io);
  const formula = new Formula('', true, msg.t('formulaTitle'));
  const stretch = h('p', { class: 'param-stretch' });
  const say = h('p', { class: 'current-pixel' });
  const controls = new ParamControls(
    group(['shape', 'map', 'pattern', 'yaw', 'pitch', 'fix', 'u', 'v']),
    (k) => msg.t(k as MsgKey),
    io.state(),
    (key, value) => {
      const values = { [key]: value } as Partial<Params>;
      // Typing u or v makes the texture point the source again.
      if (key === 'u' || key === 'v') values.from = 'texture';
      io.dispatch({ type: 'set', values });
    },
    (key, c) => msg.t(`${key}.${c}` as MsgKey),
  );
  const figures = h('div', { class: 'param-figures' }, obj.el, square.el);
  const picker = new ImagePicker((image) => io.dispatch({ type: 'image', image }), figures);
  host.append(
    h(
      'div',
      { class: 'widget-body tex-param' },
      h(
        'div',
        { class: 'widget-figure' },
        figures,
        h('p', { class: 'hint' }, msg.t('pickHelp')),
        h('p', { class: 'hint' }, msg.t('seamLegend')),
        say,
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('formulaTitle') },
          h('h3', {}, msg.t('formulaTitle')),
          formula.el,
          h('h3', {}, msg.t('stretchTitle')),
          stretch,
          h('p', { class: 'hint' }, msg.t('stretchNote')),
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h(
          'aside',
          { class: 'note watch-out', 'aria-label': msg.t('watchTitle') },
          h('strong', {}, `${msg.t('watchTitle')}: `),
          msg.t('watchOut'),
        ),
        controls.el,
        h('p', { class: 'hint' }, msg.t('fixNote')),
        picker.el,
      ),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      obj.render(v);
      square.render(v);
      formula.set(v.tex);
      stretch.textContent = v.stretchText;
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      obj.destroy();
      square.destroy();
    },
  };
}

export const textureParam = defineModelWidget({ model, liveLabel: () => msg.t('liveLabel'), view });
