// The "perspective-correct vs affine" widget: the lecture's worked example on a screen triangle, stepped through its
// four steps with every intermediate row, and a tilted textured quad rendered affinely and perspective-correctly
// by the textured pipeline, with their difference image.
import { mat4 } from 'gl-matrix';
import { degToRad, perspective, resampleTexture, type Texture } from '../../core';
import { Framebuffer, packRGBA, unpackRGBA } from '../../render/framebuffer';
import { makeCamera } from '../../render/pipeline';
import { present } from '../../render/present';
import { canvasFont, FigureSurface, readPalette } from '../../render/surface';
import { renderTextured, type TexMesh } from '../../render/texpipe';
import { imageKey, makePattern } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { ImagePicker } from '../kit/imagefile';
import { cssColour, Plane2D } from '../kit/plane2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import {
  FRAMES,
  fracText,
  model,
  params,
  type Action,
  type Params,
  type State,
  type Vertex,
  type VertexId,
  type View,
} from './model';
import './style.css';

type MsgKey = Parameters<typeof msg.t>[0];

/** The screen triangle with its vertices' depth and (u, v), the point P, and handles for all four. */
function triangleFigure(io: ViewIO<State, Action>) {
  let shown: View | null = null;
  const plane = new Plane2D({ x0: -1, x1: 7, y0: -1, y1: 6 }, msg.t('triangleTitle'), 0.1, {
    png: () => 'perspective-triangle.png',
  });
  plane.onHandleMove = (id, x, y) => io.dispatch({ type: 'move', id: id as VertexId, x, y });
  plane.onDraw = (g, p) => {
    const v = shown;
    if (v === null) return;
    const [a, b, c] = v.verts as [Vertex, Vertex, Vertex];
    g.beginPath();
    g.moveTo(p.toX(a.x), p.toY(a.y));
    g.lineTo(p.toX(b.x), p.toY(b.y));
    g.lineTo(p.toX(c.x), p.toY(c.y));
    g.closePath();
    g.fillStyle = 'rgba(80, 140, 220, 0.18)';
    g.fill();
    g.lineWidth = 2;
    g.strokeStyle = cssColour('--accent', '#0b57d0');
    g.stroke();
    g.font = canvasFont(readPalette(g.canvas), 13, '600');
    g.fillStyle = cssColour('--fg', '#111');
    for (const q of v.verts) {
      g.textAlign = 'left';
      g.textBaseline = 'bottom';
      g.fillText(
        `${q.id}: z = ${fmt(q.z, 2)}, (u, v) = (${fracText(q.u)}, ${fracText(q.v)})`,
        p.toX(q.x) + 8,
        p.toY(q.y) - 6,
      );
    }
    // P with lines to the vertices: the three sub-triangles whose areas are the weights.
    g.setLineDash([4, 4]);
    g.lineWidth = 1;
    g.strokeStyle = cssColour('--fg', '#111');
    g.beginPath();
    for (const q of v.verts) {
      g.moveTo(p.toX(v.p[0]), p.toY(v.p[1]));
      g.lineTo(p.toX(q.x), p.toY(q.y));
    }
    g.stroke();
    g.setLineDash([]);
    g.textAlign = 'left';
    g.textBaseline = 'top';
    g.fillText(
      `P (${fracText(v.result[0] ?? 0)}, ${fracText(v.result[1] ?? 0)})`,
      p.toX(v.p[0]) + 8,
      p.toY(v.p[1]) + 6,
    );
  };
  return {
    el: plane.el,
    render(v: View, s: State) {
      shown = v;
      plane.canvas.setAttribute(
        'aria-label',
        msg.t('triangleLabel', {
          ax: fmt(s.ax, 1),
          ay: fmt(s.ay, 1),
          bx: fmt(s.bx, 1),
          by: fmt(s.by, 1),
          cx: fmt(s.cx, 1),
          cy: fmt(s.cy, 1),
          px: fmt(s.px, 1),
          py: fmt(s.py, 1),
        }),
      );
      const hd = (id: VertexId, name: string, x: number, y: number) => ({
        id,
        x,
        y,
        label: msg.t('handle', { id: name, x: fmt(x, 1), y: fmt(y, 1) }),
      });
      plane.setHandles([
        hd('a', 'A', s.ax, s.ay),
        hd('b', 'B', s.bx, s.by),
        hd('c', 'C', s.cx, s.cy),
        hd('p', 'P', s.px, s.py),
      ]);
      plane.render();
    },
    destroy: () => plane.destroy(),
  };
}

/** The four steps as a list: each with its sentence and formula, the ones not reached yet hidden. */
function stepsPanel() {
  const items = Array.from({ length: FRAMES }, (_, k) => {
    const f = new Formula('', true, msg.t('stepsTitle'));
    const li = h('li', { class: 'persp-step' }, h('p', {}, msg.t(`step${k}` as MsgKey)), f.el);
    return { li, f };
  });
  const table = new DataTable<{ v?: Vertex; sum?: number[]; w?: number }>(
    [
      { header: () => msg.t('colVertex'), cell: (r) => (r.v !== undefined ? r.v.id : msg.t('sumRow')) },
      { header: () => msg.t('colScreen'), cell: (r) => (r.v ? `(${fmt(r.v.x, 2)}, ${fmt(r.v.y, 2)})` : '') },
      { header: () => msg.t('colZ'), cell: (r) => (r.v ? fmt(r.v.z, 2) : ''), numeric: true },
      {
        header: () => msg.t('colUv'),
        cell: (r) => (r.v ? `(${fracText(r.v.u)}, ${fracText(r.v.v)}, 1)` : ''),
      },
      {
        header: () => msg.t('colH'),
        cell: (r) =>
          r.v
            ? `(${r.v.h.map((x) => fracText(x)).join(', ')})`
            : `(${(r.sum ?? []).map((x) => fracText(x)).join(', ')})`,
      },
      { header: () => msg.t('colW'), cell: (r) => (r.w === undefined ? '' : fracText(r.w)), numeric: true },
    ],
    msg.t('tableTitle'),
  );
  const result = h('p', { class: 'persp-result' });
  const outside = h('p', { class: 'note', hidden: true }, msg.t('outside'));
  const el = h(
    'section',
    { class: 'panel', 'aria-label': msg.t('stepsTitle') },
    h('h3', {}, msg.t('stepsTitle')),
    h('ol', { class: 'persp-steps', start: 0 }, ...items.map((i) => i.li)),
    table.el,
    outside,
    result,
  );
  return {
    el,
    render(v: View) {
      items.forEach((it, k) => {
        it.li.hidden = k > v.frame;
        it.li.classList.toggle('current', k === v.frame);
        if (k === v.frame) it.li.setAttribute('aria-current', 'step');
        else it.li.removeAttribute('aria-current');
        it.f.set(v.tex[k] ?? '');
      });
      // The table fills in as the steps go: homogenised rows from step 1, weights from 2, the sum from 3.
      const rows: Array<{ v?: Vertex; sum?: number[]; w?: number }> = v.verts.map((q, k) => ({
        v: v.frame >= 1 ? q : { ...q, h: [] },
        ...(v.frame >= 2 ? { w: v.bary[k] } : {}),
      }));
      if (v.frame >= 3) rows.push({ sum: v.sum });
      table.render(rows, -1);
      outside.hidden = v.inside;
      result.hidden = v.frame < 4;
      result.textContent = msg.t('resultText', {
        u: fracText(v.result[0] ?? 0),
        v: fracText(v.result[1] ?? 0),
        au: fracText(v.affine[0] ?? 0),
        av: fracText(v.affine[1] ?? 0),
      });
    },
  };
}

// ---------------------------------------------------------------------------------------------------------
// The tilted quad, affine and perspective-correct, and the difference image

const QW = 240;
const QH = 180;

const QUAD: TexMesh = {
  positions: Float32Array.from([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
  uvs: Float32Array.from([0, 0, 1, 0, 1, 1, 0, 1]),
  indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
};
const CAMERA = makeCamera([0, 0, 3.1], [0, 0, 0], [0, 1, 0], perspective(degToRad(45), QW / QH, 0.1, 20));
const MODEL = mat4.create();
const BG = packRGBA(0, 0, 0);

/** The three pictures and the numbers of the difference: rendered once per tilt and texture. */
class QuadPictures {
  readonly affine = new Framebuffer(QW, QH);
  readonly correct = new Framebuffer(QW, QH);
  readonly diff = new Framebuffer(QW, QH);
  differing = 0;
  covered = 0;
  maxDiff = 0;
  private key = '';

  update(tilt: number, tex: Texture, key: string): boolean {
    if (key === this.key) return false;
    this.key = key;
    mat4.fromXRotation(MODEL, -degToRad(tilt));
    for (const [fb, interpolation] of [
      [this.affine, 'affine'],
      [this.correct, 'perspective'],
    ] as const) {
      fb.clear(BG);
      renderTextured(fb, QUAD, MODEL, CAMERA, {
        chain: [tex],
        filter: 'nearest',
        wrap: 'clamp',
        interpolation,
      });
    }
    this.differing = 0;
    this.covered = 0;
    this.maxDiff = 0;
    const a = this.affine.color;
    const b = this.correct.color;
    for (let i = 0; i < a.length; i++) {
      if (this.correct.depth[i] !== Infinity) this.covered++;
      const pa = unpackRGBA(a[i] ?? 0);
      const pb = unpackRGBA(b[i] ?? 0);
      const d = Math.max(Math.abs(pa[0] - pb[0]), Math.abs(pa[1] - pb[1]), Math.abs(pa[2] - pb[2]));
      if (d > 0) this.differing++;
      if (d > this.maxDiff) this.maxDiff = d;
      // White where the two differ, as much as they differ.
      this.diff.color[i] = packRGBA(d, d, d);
    }
    return true;
  }
}

function quadFigure(title: string, what: () => Framebuffer, png: string) {
  const image = document.createElement('canvas');
  image.width = QW;
  image.height = QH;
  let label = title;
  const surface = new FigureSurface({
    label: title,
    className: 'persp-quad',
    png: () => png,
    toCss: () => null,
    fromCss: () => null,
    redraw: () => draw(),
  });
  const draw = (): void => {
    const w = Math.min(360, surface.width(QW));
    const f = surface.frame(w, (w * QH) / QW);
    if (f === null) return;
    f.ctx.imageSmoothingEnabled = false;
    f.ctx.drawImage(image, 0, 0, w, (w * QH) / QW);
  };
  return {
    el: h('figure', { class: 'persp-quad-figure' }, h('figcaption', {}, title), surface.el),
    update(aria: string) {
      const ctx = image.getContext('2d');
      if (ctx !== null) present(ctx, what());
      if (aria !== label) {
        label = aria;
        surface.canvas.setAttribute('aria-label', aria);
      }
      draw();
    },
    destroy: () => surface.destroy(),
  };
}

function quadPanel() {
  const pics = new QuadPictures();
  const figs = [
    quadFigure(msg.t('affineTitle'), () => pics.affine, 'quad-affine.png'),
    quadFigure(msg.t('correctTitle'), () => pics.correct, 'quad-perspective.png'),
    quadFigure(msg.t('diffTitle'), () => pics.diff, 'quad-difference.png'),
  ];
  const titles = [msg.t('affineTitle'), msg.t('correctTitle'), msg.t('diffTitle')];
  const diffText = h('p', { class: 'persp-diff' });
  const el = h(
    'section',
    { class: 'panel', 'aria-label': msg.t('quadTitle') },
    h('h3', {}, msg.t('quadTitle')),
    h('div', { class: 'persp-quads' }, ...figs.map((f) => f.el)),
    diffText,
    h('p', { class: 'hint' }, msg.t('quadNote')),
  );
  let tex: { key: string; tex: Texture } | null = null;
  return {
    el,
    render(v: View) {
      const key = v.image === null ? v.pattern : imageKey(v.image);
      if (tex?.key !== key)
        tex = { key, tex: v.image === null ? makePattern(v.pattern, 8) : resampleTexture(v.image, 128, 128) };
      pics.update(v.tilt, tex.tex, `${v.tilt}/${key}`);
      const pattern = v.image === null ? msg.t(`pattern.${v.pattern}` as MsgKey) : msg.t('ownImage');
      figs.forEach((f, k) =>
        f.update(msg.t('quadLabel', { what: titles[k] ?? '', pattern, tilt: v.tilt, w: QW, h: QH })),
      );
      diffText.textContent = msg.t('diffText', {
        n: pics.differing,
        total: pics.covered,
        pct: fmt(pics.covered > 0 ? (100 * pics.differing) / pics.covered : 0, 1),
        max: pics.maxDiff,
      });
    },
    destroy: () => figs.forEach((f) => f.destroy()),
  };
}

// ---------------------------------------------------------------------------------------------------------

function group(keys: readonly (keyof Params)[]) {
  const table = Object.fromEntries(keys.map((k) => [k, params[k]])) as Partial<typeof params>;
  return table as typeof params;
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const tri = triangleFigure(io);
  const stepper = new Stepper(FRAMES, (k) => io.dispatch({ type: 'seek', to: k }));
  const steps = stepsPanel();
  const quad = quadPanel();
  const groups: Array<[MsgKey, (keyof Params)[]]> = [
    ['groupA', ['ax', 'ay', 'za', 'ua', 'va']],
    ['groupB', ['bx', 'by', 'zb', 'ub', 'vb']],
    ['groupC', ['cx', 'cy', 'zc', 'uc', 'vc']],
    ['groupP', ['px', 'py', 'tilt', 'pattern']],
  ];
  const controls = groups.map(([title, keys]) => {
    const c = new ParamControls(
      group(keys),
      (k) => msg.t(k as MsgKey),
      io.state(),
      (key, value) => io.dispatch({ type: 'set', values: { [key]: value } }),
      (key, c) => msg.t(`${key}.${c}` as MsgKey),
    );
    return { c, el: h('fieldset', { class: 'persp-group' }, h('legend', {}, msg.t(title)), c.el) };
  });
  const lecture = h('button', { type: 'button' }, msg.t('lecture'));
  lecture.addEventListener('click', () => io.dispatch({ type: 'lecture' }));
  const say = h('p', { class: 'current-pixel' });
  const picker = new ImagePicker((image) => io.dispatch({ type: 'image', image }), quad.el);
  host.append(
    h(
      'div',
      { class: 'widget-body tex-perspective' },
      h(
        'div',
        { class: 'widget-figure' },
        tri.el,
        h('p', { class: 'hint' }, `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`),
        stepper.el,
        say,
        steps.el,
        quad.el,
      ),
      h(
        'div',
        { class: 'widget-side' },
        h('div', { class: 'button-row' }, lecture),
        h(
          'aside',
          { class: 'note watch-out', 'aria-label': msg.t('watchTitle') },
          h('strong', {}, `${msg.t('watchTitle')}: `),
          msg.t('watchOut'),
        ),
        ...controls.map((c) => c.el),
        picker.el,
      ),
    ),
  );
  return {
    render(v, s) {
      controls.forEach((c) => c.c.set(s));
      stepper.setCount(FRAMES, v.frame);
      tri.render(v, s);
      steps.render(v);
      quad.render(v);
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      stepper.destroy();
      tri.destroy();
      quad.destroy();
    },
  };
}

export const texturePerspective = defineModelWidget({ model, liveLabel: () => msg.t('stepsTitle'), view });
