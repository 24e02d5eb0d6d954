// A 2D figure in world coordinates (y up) on the figure surface: a world window fitted to the canvas, a unit grid,
// focusable draggable handles (pointer and arrow keys) and the palette's colours.
import {
  FigureSurface,
  round2,
  WindowMap,
  type FitOptions,
  type Frame,
  type Palette,
  type SurfaceHandle,
} from '../../render/surface';

interface Handle2D {
  id: string;
  x: number;
  y: number;
  label: string;
}

/** A colour from the page's CSS variables (so light, dark and presenter themes all work). */
export function cssColour(name: string, fallback: string): string {
  const v = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return v === '' ? fallback : v;
}

/** How a plane looks and sizes itself (Plot2D is a plane with other choices). */
interface Plane2DOptions {
  className?: string;
  canvasClass?: string;
  handleClass?: string;
  /** Shift multiplies the key step by this. */
  bigStep?: number;
  /** Round handle moves to hundredths (default true). */
  round?: boolean;
  sizing?: FitOptions;
  minWidth?: number;
  png?: () => string;
}

export class Plane2D {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** Called with the new world position while a handle is dragged or moved by a key. */
  onHandleMove: ((id: string, x: number, y: number) => void) | null = null;
  /** Redraw hook: called with the context in CSS pixels; map world points with toX/toY. */
  onDraw: ((g: CanvasRenderingContext2D, p: Plane2D) => void) | null = null;
  protected readonly map: WindowMap;
  protected readonly surface: FigureSurface;
  protected cssW = 1;
  protected cssH = 1;

  constructor(
    /** World window: x from x0 to x1, y from y0 to y1 (kept in aspect, centred). */
    win: { x0: number; x1: number; y0: number; y1: number },
    label: string,
    keyStep = 0.1,
    private readonly look: Plane2DOptions = {},
  ) {
    this.map = new WindowMap(win.x0, win.x1, win.y0, win.y1);
    this.surface = new FigureSurface({
      label,
      className: look.className ?? 'plane2d',
      canvasClass: look.canvasClass ?? 'plane2d-canvas',
      handleClass: look.handleClass ?? 'plane2d-handle',
      keyStep,
      bigStep: look.bigStep ?? 5,
      png: look.png ?? (() => 'figure.png'),
      toCss: (p) => [this.toX(p[0] ?? 0), this.toY(p[1] ?? 0)],
      fromCss: (px, py) => [this.fromX(px), this.fromY(py)],
      constrain: look.round === false ? undefined : (p) => p.map(round2),
      onHandleMove: (id, p) => this.onHandleMove?.(id, p[0] ?? 0, p[1] ?? 0),
      redraw: () => this.render(),
    });
    this.el = this.surface.el;
    this.canvas = this.surface.canvas;
  }

  /** Shows another world window (the next render fits it into the canvas). */
  setWindow(win: { x0: number; x1: number; y0: number; y1: number }): void {
    this.map.x0 = win.x0;
    this.map.x1 = win.x1;
    this.map.y0 = win.y0;
    this.map.y1 = win.y1;
  }

  toX(x: number): number {
    return this.map.toX(x);
  }
  toY(y: number): number {
    return this.map.toY(y);
  }
  fromX(px: number): number {
    return this.map.fromX(px);
  }
  fromY(py: number): number {
    return this.map.fromY(py);
  }
  /** Screen pixels per world unit. */
  get pxPerUnit(): number {
    return this.map.scale;
  }
  /** The palette of the last frame (light, dark or projection). */
  get palette(): Palette | null {
    return this.surface.palette;
  }

  setHandles(handles: Handle2D[]): void {
    this.surface.setHandles(
      handles.map((hd) => ({ id: hd.id, pos: [hd.x, hd.y], label: hd.label, title: hd.label })),
    );
  }

  protected setSurfaceHandles(handles: SurfaceHandle[]): void {
    this.surface.setHandles(handles);
  }

  /** The CSS height for a width: the window's aspect. */
  protected heightOf(w: number): number {
    return Math.round(this.map.heightFor(w));
  }

  /** The background: the grid colour and unit lines, so the numbers in the formulas can be read off. */
  protected background(f: Frame): void {
    const g = f.ctx;
    g.fillStyle = f.palette.gridBg;
    g.fillRect(0, 0, this.cssW, this.cssH);
    g.strokeStyle = f.palette.gridLine;
    g.lineWidth = 0.5;
    this.unitGrid(g);
  }

  /** Strokes the unit lines of the window. */
  protected unitGrid(g: CanvasRenderingContext2D): void {
    const m = this.map;
    g.beginPath();
    for (let x = Math.ceil(m.x0); x <= m.x1; x++) {
      g.moveTo(this.toX(x), this.toY(m.y0));
      g.lineTo(this.toX(x), this.toY(m.y1));
    }
    for (let y = Math.ceil(m.y0); y <= m.y1; y++) {
      g.moveTo(this.toX(m.x0), this.toY(y));
      g.lineTo(this.toX(m.x1), this.toY(y));
    }
    g.stroke();
  }

  render(): void {
    const w = Math.max(this.look.minWidth ?? 1, this.surface.width(480));
    const hh = this.heightOf(w);
    this.cssW = w;
    this.cssH = hh;
    this.map.fit(w, hh);
    const f = this.surface.frame(w, hh, this.look.sizing ?? { style: 'height' });
    if (f !== null) {
      this.background(f);
      this.onDraw?.(f.ctx, this);
    }
    this.surface.placeHandles();
  }

  destroy(): void {
    this.surface.destroy();
  }
}
