// A line chart on the figure surface with its own x and y scales (a plot of a quantity against another, not a
// plane with one unit): axes with ticks and titles, series, bands, markers, and draggable handles.
import { FigureSurface, inkOf, type Frame, type Ink } from '../../render/surface';

export interface ChartHandle {
  id: string;
  x: number;
  y: number;
  label: string;
  /** Key step (chart units, along either axis; Shift moves ten times as far). */
  step: number;
  ink: Ink;
}

export interface ChartOptions {
  label: string;
  xTitle: string;
  yTitle: string;
  png: () => string;
  /** Height / width of the plot (default 0.55). */
  aspect?: number;
  handleHelp?: string;
  onHandleMove?: (id: string, x: number, y: number) => void;
}

const M = { left: 52, right: 14, top: 12, bottom: 40 };

/** Tick values: a 1-2-5 step giving about `n` ticks over [a, b]. */
export function ticks(a: number, b: number, n = 6): number[] {
  const span = b - a;
  if (!(span > 0) || !Number.isFinite(span)) return [];
  const raw = span / n;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((k) => k * p).find((s) => s >= raw) ?? raw;
  const out: number[] = [];
  for (let v = Math.ceil(a / step) * step; v <= b + step * 1e-9; v += step)
    out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

const tickText = (v: number): string => String(Number(v.toPrecision(6))).replace('-', '−');

export class Chart {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly surface: FigureSurface;
  private x0 = 0;
  private x1 = 1;
  private y0 = 0;
  private y1 = 1;
  private w = 480;
  private h = 260;
  private f: Frame | null = null;
  /** Paints one frame (called on every redraw: resize, theme). */
  draw: (c: Chart) => void = () => {};

  constructor(private readonly opts: ChartOptions) {
    this.surface = new FigureSurface({
      label: opts.label,
      className: 'vr-chart',
      handleClass: 'handle3',
      handleHelp: opts.handleHelp,
      keyStep: 1,
      bigStep: 10,
      png: opts.png,
      toCss: (p) => [this.px(p[0] ?? 0), this.py(p[1] ?? 0)],
      fromCss: (px, py) => [this.fromPx(px), this.fromPy(py)],
      onHandleMove: (id, p) => opts.onHandleMove?.(id, p[0] ?? 0, p[1] ?? 0),
      redraw: () => this.redraw(),
    });
    this.el = this.surface.el;
    this.canvas = this.surface.canvas;
  }

  setRange(x0: number, x1: number, y0: number, y1: number): void {
    [this.x0, this.x1, this.y0, this.y1] = [x0, x1, y0, y1];
  }

  setHandles(hs: ChartHandle[]): void {
    this.surface.setHandles(
      hs.map((hd) => ({
        id: hd.id,
        pos: [hd.x, hd.y],
        label: this.opts.handleHelp === undefined ? hd.label : `${hd.label}. ${this.opts.handleHelp}`,
        step: hd.step,
        className: `ink-${hd.ink}`,
      })),
    );
  }

  px(x: number): number {
    return M.left + ((x - this.x0) / (this.x1 - this.x0)) * (this.w - M.left - M.right);
  }
  py(y: number): number {
    return M.top + ((this.y1 - y) / (this.y1 - this.y0)) * (this.h - M.top - M.bottom);
  }
  fromPx(px: number): number {
    return this.x0 + ((px - M.left) / (this.w - M.left - M.right)) * (this.x1 - this.x0);
  }
  fromPy(py: number): number {
    return this.y1 - ((py - M.top) / (this.h - M.top - M.bottom)) * (this.y1 - this.y0);
  }

  private ink(i: Ink): string {
    return this.f === null ? '#000' : inkOf(this.f.palette, i);
  }

  redraw(): void {
    this.w = Math.max(240, this.surface.width(480));
    this.h = Math.round(this.w * (this.opts.aspect ?? 0.55));
    const f = this.surface.frame(this.w, this.h, { style: 'height' });
    this.f = f;
    if (f === null) return;
    const g = f.ctx;
    g.fillStyle = f.palette.bg;
    g.fillRect(0, 0, this.w, this.h);
    g.font = '12px system-ui, sans-serif';
    g.lineWidth = 1;
    g.strokeStyle = f.palette.gridLine;
    g.fillStyle = f.palette.muted;
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const x of ticks(this.x0, this.x1)) {
      g.beginPath();
      g.moveTo(this.px(x), this.py(this.y0));
      g.lineTo(this.px(x), this.py(this.y1));
      g.stroke();
      g.fillText(tickText(x), this.px(x), this.py(this.y0) + 4);
    }
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const y of ticks(this.y0, this.y1, 5)) {
      g.beginPath();
      g.moveTo(this.px(this.x0), this.py(y));
      g.lineTo(this.px(this.x1), this.py(y));
      g.stroke();
      g.fillText(tickText(y), this.px(this.x0) - 4, this.py(y));
    }
    g.fillStyle = f.palette.fg;
    g.textAlign = 'center';
    g.textBaseline = 'bottom';
    g.fillText(this.opts.xTitle, (M.left + this.w - M.right) / 2, this.h - 2);
    g.save();
    g.translate(12, (M.top + this.h - M.bottom) / 2);
    g.rotate(-Math.PI / 2);
    g.textBaseline = 'middle';
    g.fillText(this.opts.yTitle, 0, 0);
    g.restore();
    g.textAlign = 'left';
    g.save();
    g.beginPath();
    g.rect(M.left, M.top, this.w - M.left - M.right, this.h - M.top - M.bottom);
    g.clip();
    this.draw(this);
    g.restore();
    g.strokeStyle = f.palette.border;
    g.strokeRect(M.left, M.top, this.w - M.left - M.right, this.h - M.top - M.bottom);
    this.surface.placeHandles();
  }

  series(xs: ArrayLike<number>, ys: ArrayLike<number>, ink: Ink, width = 2, dashed = false): void {
    const g = this.f?.ctx;
    if (g === undefined) return;
    g.strokeStyle = this.ink(ink);
    g.lineWidth = width;
    g.setLineDash(dashed ? [6, 4] : []);
    g.beginPath();
    let pen = false;
    for (let i = 0; i < xs.length; i++) {
      const x = xs[i] ?? NaN;
      const y = ys[i] ?? NaN;
      if (!Number.isFinite(x) || !Number.isFinite(y)) {
        pen = false;
        continue;
      }
      if (pen) g.lineTo(this.px(x), this.py(y));
      else g.moveTo(this.px(x), this.py(y));
      pen = true;
    }
    g.stroke();
    g.setLineDash([]);
  }

  /** A band between two x values (a range of the quantity on the x axis). */
  vband(xa: number, xb: number, ink: Ink, alpha = 0.15): void {
    const g = this.f?.ctx;
    if (g === undefined) return;
    g.fillStyle = this.ink(ink);
    g.globalAlpha = alpha;
    const a = this.px(Math.max(this.x0, Math.min(xa, this.x1)));
    const b = this.px(Math.max(this.x0, Math.min(xb, this.x1)));
    g.fillRect(Math.min(a, b), M.top, Math.abs(b - a), this.h - M.top - M.bottom);
    g.globalAlpha = 1;
  }

  vline(x: number, ink: Ink, dashed = true): void {
    this.series([x, x], [this.y0, this.y1], ink, 1.5, dashed);
  }

  hline(y: number, ink: Ink, dashed = true): void {
    this.series([this.x0, this.x1], [y, y], ink, 1.5, dashed);
  }

  dot(x: number, y: number, ink: Ink, r = 5): void {
    const g = this.f?.ctx;
    if (g === undefined) return;
    g.fillStyle = this.ink(ink);
    g.beginPath();
    g.arc(this.px(x), this.py(y), r, 0, 2 * Math.PI);
    g.fill();
  }

  text(x: number, y: number, s: string, ink: Ink): void {
    const g = this.f?.ctx;
    if (g === undefined) return;
    g.fillStyle = this.ink(ink);
    g.font = '12px system-ui, sans-serif';
    g.textBaseline = 'bottom';
    g.fillText(s, this.px(x) + 6, this.py(y) - 4);
  }

  destroy(): void {
    this.surface.destroy();
  }
}
