// A canvas that shows a View2D scene: sized to its box times devicePixelRatio, themed from CSS variables, redrawn on
// resize and on 'cgc-theme'; thin text labels go on top with canvas 2D after the framebuffer is presented.
import { present } from '../../render/present';
import { fitCanvas } from '../../render/surface';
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

function readPalette(el: Element): ScenePalette {
  const s = getComputedStyle(el);
  const v = (name: string, fallback: string): string => {
    const t = s.getPropertyValue(name).trim();
    return t === '' ? fallback : t;
  };
  const css = {
    bg: v('--grid-bg', '#ffffff'),
    fg: v('--fg', '#111111'),
    muted: v('--fg-muted', '#3f3f46'),
    accent: v('--accent', '#0b57d0'),
    accent2: v('--accent-2', '#b3261e'),
    good: v('--good', '#146c2e'),
  };
  return {
    fontScale: Number(v('--canvas-font-scale', '1')) || 1,
    bg: parseColor(css.bg, BLACK),
    line: parseColor(v('--grid-line', '#a1a1aa'), BLACK),
    fg: parseColor(css.fg, BLACK),
    muted: parseColor(css.muted, BLACK),
    accent: parseColor(css.accent, BLACK),
    accent2: parseColor(css.accent2, BLACK),
    good: parseColor(css.good, BLACK),
    bad: parseColor(v('--bad', '#b3261e'), BLACK),
    css,
  };
}

export type SceneDraw = (view: View2D, pal: ScenePalette) => void;
export type SceneLabels = (
  ctx: CanvasRenderingContext2D,
  view: View2D,
  pal: ScenePalette,
  dpr: number,
) => void;

export class SceneCanvas {
  readonly canvas: HTMLCanvasElement;
  readonly view = new View2D();
  palette: ScenePalette;
  private dpr = 1;
  private readonly resize: ResizeObserver | null;
  private readonly onTheme = (): void => {
    this.palette = readPalette(this.canvas);
    this.render();
  };
  private frame = 0;

  /** `aspect` is height / width; `maxHeight` caps the CSS height (a phone in landscape, a projector). */
  constructor(
    label: string,
    private readonly draw: SceneDraw,
    private readonly labels: SceneLabels | null = null,
    private readonly aspect = 0.75,
    private readonly maxHeight = 560,
  ) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'scene-canvas';
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', label);
    this.palette = readPalette(document.documentElement);
    this.resize = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.request());
    window.addEventListener('cgc-theme', this.onTheme);
  }

  /** Starts observing the size once the canvas is in the document. */
  attach(): void {
    this.palette = readPalette(this.canvas);
    const parent = this.canvas.parentElement;
    if (parent !== null) this.resize?.observe(parent);
    this.render();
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
    const parent = this.canvas.parentElement;
    const cssW = Math.max(200, Math.floor(parent?.clientWidth ?? 480));
    const cssH = Math.max(160, Math.min(this.maxHeight, Math.round(cssW * this.aspect)));
    this.dpr = fitCanvas(this.canvas, cssW, cssH).scale;
    this.view.resize(this.canvas.width, this.canvas.height);
    this.draw(this.view, this.palette);
    const ctx = this.canvas.getContext('2d');
    if (ctx === null) return;
    present(ctx, this.view.fb);
    // What the e2e tests need to find a world point among the device pixels.
    const d = this.canvas.dataset;
    d.scale = String(this.view.scale);
    d.ox = String(this.view.ox);
    d.oy = String(this.view.oy);
    if (this.labels !== null) this.labels(ctx, this.view, this.palette, this.dpr);
  }

  get devicePixelRatio(): number {
    return this.dpr;
  }

  destroy(): void {
    if (this.frame !== 0) cancelAnimationFrame(this.frame);
    this.resize?.disconnect();
    window.removeEventListener('cgc-theme', this.onTheme);
  }
}

/** Axis tick numbers every `step` world units along both axes, in the overlay. */
export function axisLabels(
  ctx: CanvasRenderingContext2D,
  view: View2D,
  pal: ScenePalette,
  dpr: number,
  step: number,
): void {
  const v = view.visible();
  ctx.save();
  ctx.fillStyle = pal.css.muted;
  ctx.font = `${Math.round(11 * dpr * pal.fontScale)}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let x = Math.ceil(v.xmin / step) * step; x <= v.xmax; x += step) {
    if (Math.abs(x) < step / 2) continue;
    ctx.fillText(String(Math.round(x * 100) / 100).replace('-', '−'), view.px(x), view.py(0) + 3 * dpr);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let y = Math.ceil(v.ymin / step) * step; y <= v.ymax; y += step) {
    if (Math.abs(y) < step / 2) continue;
    ctx.fillText(String(Math.round(y * 100) / 100).replace('-', '−'), view.px(0) - 4 * dpr, view.py(y));
  }
  ctx.restore();
}

/** A tick step that keeps labels about 40 CSS pixels apart or more. */
export function niceStep(scale: number, dpr: number): number {
  const unitsPer40 = (40 * dpr) / scale;
  for (const s of [0.5, 1, 2, 5, 10, 20]) if (s >= unitsPer40) return s;
  return 50;
}
