// A View2D scene on the figure surface (sizing, palette, handles, pointer capture, Save as PNG); thin text labels
// go on top with canvas 2D after the framebuffer is presented.
import { present } from '../../render/present';
import { FigureSurface, readPalette, type Palette } from '../../render/surface';
import { parseColor, View2D, type RGBA } from '../../render/scene2d';

export interface ScenePalette {
  bg: RGBA;
  line: RGBA;
  fg: RGBA;
  muted: RGBA;
  accent: RGBA;
  accent2: RGBA;
  good: RGBA;
  bad: RGBA;
  /** The same colours as CSS strings, for the label overlay. */
  css: { fg: string; muted: string; accent: string; accent2: string; good: string; bg: string };
  /** Canvas text scale (presenter mode: larger). */
  fontScale: number;
}

const BLACK: RGBA = { r: 0, g: 0, b: 0, a: 1 };

/** The scene's colours from the surface's palette (read once per frame from the CSS variables). */
function scenePalette(p: Palette): ScenePalette {
  const css = { bg: p.gridBg, fg: p.fg, muted: p.muted, accent: p.accent, accent2: p.accent2, good: p.good };
  return {
    fontScale: p.fontScale,
    bg: parseColor(css.bg, BLACK),
    line: parseColor(p.gridLine, BLACK),
    fg: parseColor(css.fg, BLACK),
    muted: parseColor(css.muted, BLACK),
    accent: parseColor(css.accent, BLACK),
    accent2: parseColor(css.accent2, BLACK),
    good: parseColor(css.good, BLACK),
    bad: parseColor(p.bad, BLACK),
    css,
  };
}

type SceneDraw = (view: View2D, pal: ScenePalette) => void;
type SceneLabels = (ctx: CanvasRenderingContext2D, view: View2D, pal: ScenePalette, dpr: number) => void;

/** A handle of a scene: a world point, its accessible name and its key step (world units). */
interface SceneHandle {
  id: string;
  x: number;
  y: number;
  label: string;
  step?: number;
}

/** How a scene looks and what it takes as input beyond the picture. */
interface SceneOptions {
  /** Thin text labels drawn over the presented framebuffer (device pixels). */
  labels?: SceneLabels | null;
  /** Height / width. */
  aspect?: number;
  /** Caps the CSS height (a phone in landscape, a projector). */
  maxHeight?: number;
  /** The PNG's file name (every figure has Save as PNG). */
  png: () => string;
  /** A sentence for screen readers on how the keys move a handle. */
  handleHelp?: string;
  /** Shift moves a handle this many key steps. */
  bigStep?: number;
  /** Snaps or clamps a proposed world position of a handle. */
  constrain?: (pos: number[], id: string) => number[];
  /** A handle was dragged or moved by a key, to the (constrained) world position. */
  onHandleMove?: (id: string, x: number, y: number) => void;
  /** A drag on the canvas itself (not on a handle), in world coordinates. */
  onCanvasDrag?: (phase: 'down' | 'move' | 'up', x: number, y: number) => void;
}

/**
 * A View2D scene on the figure surface: the framebuffer is sized to the surface's width times devicePixelRatio
 * and presented into its canvas, themed from the surface's palette, redrawn on resize and on 'cgc-theme'; handles
 * are data (world points), and the surface captures the pointer for them and for drags on the canvas.
 */
export class SceneCanvas {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly view = new View2D();
  palette: ScenePalette;
  private readonly surface: FigureSurface;
  private readonly aspect: number;
  private readonly maxHeight: number;
  private readonly labels: SceneLabels | null;
  /** Device pixels per CSS pixel of the last frame. */
  private dpr = 1;
  private frame = 0;

  constructor(
    label: string,
    private readonly draw: SceneDraw,
    opts: SceneOptions,
  ) {
    this.aspect = opts.aspect ?? 0.75;
    this.maxHeight = opts.maxHeight ?? 560;
    this.labels = opts.labels ?? null;
    const { onHandleMove, onCanvasDrag, constrain } = opts;
    this.surface = new FigureSurface({
      label,
      className: 'scene-box',
      canvasClass: 'scene-canvas',
      handleClass: 'scene-handle',
      handleHelp: opts.handleHelp,
      bigStep: opts.bigStep ?? 10,
      png: opts.png,
      toCss: (p) => [this.view.px(p[0] ?? 0) / this.dpr, this.view.py(p[1] ?? 0) / this.dpr],
      fromCss: (px, py) => this.toWorld(px, py),
      constrain: constrain === undefined ? undefined : (p, hd) => constrain(p, hd.id),
      onHandleMove:
        onHandleMove === undefined ? undefined : (id, p) => onHandleMove(id, p[0] ?? 0, p[1] ?? 0),
      onCanvasDrag:
        onCanvasDrag === undefined
          ? undefined
          : (phase, px, py) => {
              const [x, y] = this.toWorld(px, py);
              onCanvasDrag(phase, x, y);
            },
      redraw: () => this.request(),
    });
    this.el = this.surface.el;
    this.canvas = this.surface.canvas;
    this.palette = scenePalette(readPalette());
  }

  /** The world point under CSS pixel (px, py) of the canvas. */
  private toWorld(px: number, py: number): [number, number] {
    const v = this.view;
    return [(px * this.dpr - v.ox) / v.scale, (v.oy - py * this.dpr) / v.scale];
  }

  /** Draws the first frame once the figure is in the document (the surface then follows its width). */
  attach(): void {
    this.render();
  }

  /** Replaces the handles (their buttons are kept by id, so focus survives a move). */
  setHandles(handles: readonly SceneHandle[]): void {
    this.surface.setHandles(
      handles.map((hd) => ({ id: hd.id, pos: [hd.x, hd.y], label: hd.label, step: hd.step })),
    );
  }

  /** Redraws in the next animation frame (many changes in one frame draw once). */
  request(): void {
    if (this.frame !== 0) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.render();
    });
  }

  render(): void {
    const cssW = Math.max(200, Math.floor(this.surface.width(480)));
    const cssH = Math.max(160, Math.min(this.maxHeight, Math.round(cssW * this.aspect)));
    const f = this.surface.frame(cssW, cssH);
    if (f === null) return;
    this.dpr = f.fit.sx;
    this.palette = scenePalette(f.palette);
    this.view.resize(this.canvas.width, this.canvas.height);
    this.draw(this.view, this.palette);
    // The framebuffer and the labels are in device pixels.
    f.ctx.setTransform(1, 0, 0, 1, 0, 0);
    present(f.ctx, this.view.fb);
    // What the e2e tests need to find a world point among the device pixels.
    const d = this.canvas.dataset;
    d.scale = String(this.view.scale);
    d.ox = String(this.view.ox);
    d.oy = String(this.view.oy);
    if (this.labels !== null) this.labels(f.ctx, this.view, this.palette, this.dpr);
    this.surface.placeHandles();
  }

  get devicePixelRatio(): number {
    return this.dpr;
  }

  destroy(): void {
    if (this.frame !== 0) cancelAnimationFrame(this.frame);
    this.surface.destroy();
  }
}

/** The tick number as the figures write it: at most two decimals, a real minus sign. */
function tickText(v: number): string {
  return String(Math.round(v * 100) / 100).replace('-', '−');
}

/** `v` moved into [lo, hi] (lo when the range is empty: a label wider than the canvas starts at its left). */
function within(v: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(Math.max(lo, hi), v));
}

/**
 * Axis tick numbers every `step` world units along both axes, in the overlay. A number at the edge of the canvas is
 * moved inside it whole, so that "−4" at the left edge is not cut to "4".
 */
export function axisLabels(
  ctx: CanvasRenderingContext2D,
  view: View2D,
  pal: ScenePalette,
  dpr: number,
  step: number,
): void {
  const v = view.visible();
  const W = view.fb.width;
  const H = view.fb.height;
  const size = Math.round(11 * dpr * pal.fontScale);
  const pad = 2 * dpr;
  ctx.save();
  ctx.fillStyle = pal.css.muted;
  ctx.font = `${size}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const xRow = within(view.py(0) + 3 * dpr, pad, H - size - pad);
  for (let x = Math.ceil(v.xmin / step) * step; x <= v.xmax; x += step) {
    if (Math.abs(x) < step / 2) continue;
    const text = tickText(x);
    const half = ctx.measureText(text).width / 2;
    ctx.fillText(text, within(view.px(x), half + pad, W - half - pad), xRow);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let y = Math.ceil(v.ymin / step) * step; y <= v.ymax; y += step) {
    if (Math.abs(y) < step / 2) continue;
    const text = tickText(y);
    const w = ctx.measureText(text).width;
    const right = within(view.px(0) - 4 * dpr, w + pad, W - pad);
    ctx.fillText(text, right, within(view.py(y), size / 2 + pad, H - size / 2 - pad));
  }
  ctx.restore();
}

/** A tick step that keeps labels about 40 CSS pixels apart or more. */
export function niceStep(scale: number, dpr: number): number {
  const unitsPer40 = (40 * dpr) / scale;
  for (const s of [0.5, 1, 2, 5, 10, 20]) if (s >= unitsPer40) return s;
  return 50;
}

/** A scene that draws a view model: `show(v)` keeps it for the next frame (nothing is drawn before the first). */
export function modelScene<V>(
  label: string,
  draw: (view: View2D, pal: ScenePalette, v: V) => void,
  opts: SceneOptions,
): { scene: SceneCanvas; show: (v: V) => void } {
  let shown: V | null = null;
  const scene = new SceneCanvas(
    label,
    (view, pal) => {
      if (shown !== null) draw(view, pal, shown);
    },
    opts,
  );
  return { scene, show: (v) => (shown = v) };
}
