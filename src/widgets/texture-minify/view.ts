// The "minification, aliasing and the pixel footprint" widget: the floor to the horizon by the textured pipeline
// with four filters beside a 16×16-supersampled reference, their error images and RMS, and a picked pixel's
// footprint in texture space with its λ and the levels each method reads.
import { buildMipChain, type Texture } from '../../core';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { canvasFont, FigureSurface, readPalette, type KeyMap } from '../../render/surface';
import { errorImage, renderFloor, supersampleFloor } from '../../render/texfloor';
import { TEX_FILTERS, type TexFilter } from '../../render/texpipe';
import { drawTexture } from '../../render/texsample';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { ImagePicker } from '../kit/imagefile';
import { cssColour, Plane2D } from '../kit/plane2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { IMG_H, IMG_W, model, params, type Action, type MethodAt, type State, type View } from './model';
import './style.css';

type MsgKey = Parameters<typeof msg.t>[0];

const ROW_KEYS: KeyMap = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [1, -1], ArrowDown: [1, 1] };

/** The eight pictures of one scene (four methods, the reference, four error images) and the RMS numbers. */
class Pictures {
  readonly methods = TEX_FILTERS.map(() => new Framebuffer(IMG_W, IMG_H));
  readonly reference = new Framebuffer(IMG_W, IMG_H);
  readonly errors = TEX_FILTERS.map(() => new Framebuffer(IMG_W, IMG_H));
  rms: number[] = TEX_FILTERS.map(() => 0);
  private key = '';

  update(v: View): void {
    if (v.key === this.key) return;
    this.key = v.key;
    const chain: Texture[] = buildMipChain(v.tex);
    TEX_FILTERS.forEach((f, k) => renderFloor(this.methods[k] as Framebuffer, v.scene, chain, f));
    supersampleFloor(this.reference, v.scene, v.tex, 16);
    this.rms = TEX_FILTERS.map((_, k) =>
      errorImage(this.errors[k] as Framebuffer, this.methods[k] as Framebuffer, this.reference),
    );
  }
}

/** One picture at the chosen enlargement, with the picked pixel outlined; a click picks a pixel. */
function imageFigure(io: ViewIO<State, Action>, title: string, png: string, handle: boolean) {
  const image = document.createElement('canvas');
  image.width = IMG_W;
  image.height = IMG_H;
  let zoom = 2;
  let px = 0;
  let py = 0;
  const surface = new FigureSurface({
    label: title,
    className: 'minify-image',
    handleClass: 'grid-handle',
    handleHelp: `${msg.t('pickHelp')} ${shellMsg.t('handleHelp')}`,
    keyStep: 1,
    bigStep: 10,
    png: () => png,
    toCss: (p) => [((p[0] ?? 0) + 0.5) * zoom, ((p[1] ?? 0) + 0.5) * zoom],
    fromCss: (x, y) => [x / zoom - 0.5, y / zoom - 0.5],
    // The image's rows count down: arrow up moves to the row above.
    keys: ROW_KEYS,
    constrain: (p) => [
      Math.round(Math.min(IMG_W - 1, Math.max(0, p[0] ?? 0))),
      Math.round(Math.min(IMG_H - 1, Math.max(0, p[1] ?? 0))),
    ],
    onHandleMove: (_id, p) => io.dispatch({ type: 'pick', x: p[0] ?? 0, y: p[1] ?? 0 }),
    onCanvasDrag: (phase, x, y) => {
      if (phase !== 'up') io.dispatch({ type: 'pick', x: x / zoom, y: y / zoom });
    },
    redraw: () => draw(),
  });
  const draw = (): void => {
    const f = surface.frame(IMG_W * zoom, IMG_H * zoom);
    if (f === null) return;
    const g = f.ctx;
    g.imageSmoothingEnabled = false;
    g.drawImage(image, 0, 0, IMG_W * zoom, IMG_H * zoom);
    g.lineWidth = 2;
    g.strokeStyle = '#000';
    g.strokeRect(px * zoom - 2, py * zoom - 2, zoom + 4, zoom + 4);
    g.strokeStyle = '#ff0';
    g.lineWidth = 1;
    g.strokeRect(px * zoom - 1, py * zoom - 1, zoom + 2, zoom + 2);
    surface.placeHandles();
  };
  const caption = h('figcaption', {}, title);
  const rmsText = h('span', { class: 'minify-rms' });
  return {
    el: h('figure', { class: 'minify-figure' }, caption, surface.el, rmsText),
    update(fb: Framebuffer, v: View, label: string, rms?: string) {
      const ctx = image.getContext('2d');
      if (ctx !== null) present(ctx, fb);
      zoom = v.zoom;
      px = v.px;
      py = v.py;
      surface.canvas.setAttribute('aria-label', label);
      rmsText.textContent = rms ?? '';
      if (handle)
        surface.setHandles([{ id: 'pixel', pos: [v.px, v.py], label: msg.t('pixel', { x: v.px, y: v.py }) }]);
      draw();
    },
    destroy: () => surface.destroy(),
  };
}

/** Texture space around the footprint: the texels of level 0 (nearest, repeated), the projected pixel quad. */
function footprintFigure() {
  let shown: View | null = null;
  const fb = new Framebuffer(192, 192);
  const image = document.createElement('canvas');
  image.width = fb.width;
  image.height = fb.height;
  let win = { u0: 0, u1: 1, v0: 0, v1: 1 };
  let imageKey = '';
  const plane = new Plane2D({ x0: 0, x1: 1, y0: 0, y1: 1 }, msg.t('footprintTitle'), 0.01, {
    png: () => 'footprint.png',
  });
  plane.onDraw = (g, p) => {
    const v = shown;
    if (v === null || v.fp === null) return;
    const key = `${v.key}/${win.u0}/${win.v0}/${win.u1}`;
    if (key !== imageKey) {
      drawTexture(fb, v.tex, win, 'nearest', 'repeat');
      const ctx = image.getContext('2d');
      if (ctx !== null) present(ctx, fb);
      imageKey = key;
    }
    const x0 = p.toX(win.u0);
    const y0 = p.toY(win.v1);
    g.imageSmoothingEnabled = false;
    g.drawImage(image, x0, y0, p.toX(win.u1) - x0, p.toY(win.v0) - y0);
    const n = v.tex.width;
    if (p.toX(1 / n) - p.toX(0) > 6) {
      g.strokeStyle = 'rgba(255, 255, 255, 0.35)';
      g.lineWidth = 1;
      g.beginPath();
      for (let i = Math.ceil(win.u0 * n); i <= win.u1 * n; i++) {
        g.moveTo(p.toX(i / n), p.toY(win.v0));
        g.lineTo(p.toX(i / n), p.toY(win.v1));
      }
      for (let j = Math.ceil(win.v0 * n); j <= win.v1 * n; j++) {
        g.moveTo(p.toX(win.u0), p.toY(j / n));
        g.lineTo(p.toX(win.u1), p.toY(j / n));
      }
      g.stroke();
    }
    const c = v.fp.corners;
    g.beginPath();
    c.forEach(([u, w], k) => (k === 0 ? g.moveTo(p.toX(u), p.toY(w)) : g.lineTo(p.toX(u), p.toY(w))));
    g.closePath();
    g.lineWidth = 4;
    g.strokeStyle = '#000';
    g.stroke();
    g.lineWidth = 2;
    g.strokeStyle = cssColour('--accent', '#ff0');
    g.stroke();
    const [cu, cv] = v.fp.centre;
    g.fillStyle = '#fff';
    g.beginPath();
    g.arc(p.toX(cu), p.toY(cv), 4, 0, Math.PI * 2);
    g.fill();
    g.font = canvasFont(readPalette(g.canvas), 13, '600');
    g.fillStyle = cssColour('--fg', '#111');
    g.fillText(`λ = ${fmt(v.fp.lambda, 2)}`, p.toX(win.u0) + 6, p.toY(win.v1) + 16);
  };
  return {
    el: plane.el,
    render(v: View) {
      shown = v;
      if (v.fp !== null) {
        const us = v.fp.corners.map((c) => c[0]);
        const vs = v.fp.corners.map((c) => c[1]);
        const span = Math.max(
          Math.max(...us) - Math.min(...us),
          Math.max(...vs) - Math.min(...vs),
          3 / v.tex.width,
        );
        const [cu, cv] = v.fp.centre;
        win = { u0: cu - span, u1: cu + span, v0: cv - span, v1: cv + span };
        plane.setWindow({ x0: win.u0, x1: win.u1, y0: win.v0, y1: win.v1 });
        plane.canvas.setAttribute(
          'aria-label',
          msg.t('footprintLabel', { u: fmt(cu, 3), v: fmt(cv, 3), x: v.px, y: v.py }),
        );
      }
      plane.render();
    },
    destroy: () => plane.destroy(),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const pics = new Pictures();
  const methodTitle = (f: TexFilter): string => msg.t(`filter.${f}` as MsgKey);
  const images = TEX_FILTERS.map((f) => imageFigure(io, methodTitle(f), `floor-${f}.png`, false));
  const ref = imageFigure(io, msg.t('reference'), 'floor-reference.png', true);
  const errors = TEX_FILTERS.map((f) => imageFigure(io, methodTitle(f), `error-${f}.png`, false));
  const fpFig = footprintFigure();
  const formula = new Formula('', true, msg.t('footprintTitle'));
  const sky = h('p', { class: 'note', hidden: true }, msg.t('sky'));
  const table = new DataTable<MethodAt>(
    [
      { header: () => msg.t('colMethod'), cell: (m) => methodTitle(m.filter) },
      { header: () => msg.t('colLevels'), cell: (m) => m.levels.join(', ') },
      {
        header: () => msg.t('colFraction'),
        cell: (m) => (m.levels.length > 1 ? fmt(m.fraction, 3) : '–'),
        numeric: true,
      },
    ],
    msg.t('levelsTitle'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as MsgKey),
    io.state(),
    (key, value) => io.dispatch({ type: 'set', values: { [key]: value } }),
    (key, c) => msg.t(`${key}.${c}` as MsgKey),
  );
  const say = h('p', { class: 'current-pixel' });
  const figureColumn = h(
    'div',
    { class: 'widget-figure' },
    h('h3', {}, msg.t('imagesTitle')),
    h('div', { class: 'minify-grid' }, ref.el, ...images.map((i) => i.el)),
    h('p', { class: 'hint' }, msg.t('pickHelp')),
    say,
    h('h3', {}, msg.t('errorsTitle')),
    h('div', { class: 'minify-grid' }, ...errors.map((i) => i.el)),
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('footprintTitle') },
      h('h3', {}, msg.t('footprintTitle')),
      sky,
      fpFig.el,
      formula.el,
      h('p', { class: 'hint' }, msg.t('footprintNote')),
      table.el,
    ),
  );
  let imageName = '';
  const picker = new ImagePicker((image, name) => {
    imageName = name;
    io.dispatch({ type: 'image', image });
  }, figureColumn);
  host.append(
    h(
      'div',
      { class: 'widget-body tex-minify' },
      figureColumn,
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        picker.el,
        h('p', { class: 'note' }, msg.t('aliasNote')),
      ),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      pics.update(v);
      const pattern = s.image === null ? msg.t(`pattern.${s.pattern}` as MsgKey) : imageName;
      const label = (what: string): string =>
        msg.t('imageLabel', { what, pattern, w: IMG_W, h: IMG_H, x: v.px, y: v.py });
      ref.update(pics.reference, v, label(msg.t('reference')));
      TEX_FILTERS.forEach((f, k) => {
        const rms = msg.t('rms', { rms: fmt(pics.rms[k] ?? 0, 2) });
        images[k]?.update(pics.methods[k] as Framebuffer, v, label(methodTitle(f)), rms);
        errors[k]?.update(
          pics.errors[k] as Framebuffer,
          v,
          msg.t('errorLabel', { what: methodTitle(f), rms: fmt(pics.rms[k] ?? 0, 2) }),
          rms,
        );
      });
      sky.hidden = v.fp !== null;
      formula.set(v.texFootprint);
      fpFig.render(v);
      table.render(v.fp === null ? [] : v.methods);
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      [...images, ref, ...errors].forEach((i) => i.destroy());
      fpFig.destroy();
    },
  };
}

export const textureMinify = defineModelWidget({ model, liveLabel: () => msg.t('footprintTitle'), view });
