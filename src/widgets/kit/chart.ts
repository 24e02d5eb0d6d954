// A line chart on the figure surface with its own x and y scales (a plot of a quantity against another, not a
// plane with one unit): axes with ticks and titles, series, bands, markers, and draggable handles.
import { canvasFont, FigureSurface, inkOf, type Frame, type Ink } from '../../render/surface';
import { superscript } from '../../services/tex';
import { drawLabel, labelWidth } from '../../render/labels';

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
  /** Logarithmic axes (the range must be positive; values ≤ 0 are left out of series). */
  xLog?: boolean;
  yLog?: boolean;
}

/** The margins at desk size (presenter mode scales them with its canvas font). */
const M1 = { left: 52, right: 20, top: 12, bottom: 40 };

/** Tick values: a 1-2-5 step giving about `n` ticks over [a, b]. */
function ticks(a: number, b: number, n = 6): number[] {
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

/** Ticks of a logarithmic axis: the powers of ten in [a, b] (with 2 and 5 between when there are few). */
function logTicks(a: number, b: number): number[] {
  if (!(a > 0) || !(b > a) || !Number.isFinite(b)) return [];
  const k0 = Math.ceil(Math.log10(a) - 1e-9);
  const k1 = Math.floor(Math.log10(b) + 1e-9);
  const every = Math.max(1, Math.ceil((k1 - k0 + 1) / 8));
  const out: number[] = [];
  for (let k = k0; k <= k1; k += every) out.push(Number((10 ** k).toPrecision(12)));
  if (k1 - k0 < 2)
    for (let k = k0 - 1; k <= k1; k++)
      for (const m of [2, 5]) {
        const v = Number((m * 10 ** k).toPrecision(12));
        if (v >= a && v <= b) out.push(v);
      }
  return out.sort((x, y) => x - y);
}

/** A power of ten as text: plain from 0.001 to 10000, else 10 with a superscript exponent. */
function logTickText(v: number): string {
  const k = Math.log10(v);
  if (Math.abs(k - Math.round(k)) > 1e-9 || (k >= -3 && k <= 4)) return tickText(v);
  return `10${superscript(Math.round(k))}`;
}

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
  private m = M1;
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

  /** An axis value in the axis' own units: log10 on a logarithmic axis. */
  private ax(v: number): number {
    return this.opts.xLog === true ? Math.log10(v) : v;
  }
  private ay(v: number): number {
    return this.opts.yLog === true ? Math.log10(v) : v;
  }

  px(x: number): number {
    const M = this.m;
    const a = this.ax(this.x0);
    return M.left + ((this.ax(x) - a) / (this.ax(this.x1) - a)) * (this.w - M.left - M.right);
  }
  py(y: number): number {
    const M = this.m;
    const b = this.ay(this.y1);
    return M.top + ((b - this.ay(y)) / (b - this.ay(this.y0))) * (this.h - M.top - M.bottom);
  }
  fromPx(px: number): number {
    const M = this.m;
    const a = this.ax(this.x0);
    const v = a + ((px - M.left) / (this.w - M.left - M.right)) * (this.ax(this.x1) - a);
    return this.opts.xLog === true ? 10 ** v : v;
  }
  fromPy(py: number): number {
    const M = this.m;
    const b = this.ay(this.y1);
    const v = b - ((py - M.top) / (this.h - M.top - M.bottom)) * (b - this.ay(this.y0));
    return this.opts.yLog === true ? 10 ** v : v;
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
    const sc = f.palette.fontScale;
    const M = (this.m = {
      left: Math.round(M1.left * sc),
      // Room for half of the last x tick's text ("10000"), which is centred on the plot's right edge.
      right: Math.round(M1.right * sc),
      top: M1.top,
      bottom: Math.round(M1.bottom * sc),
    });
    const g = f.ctx;
    g.fillStyle = f.palette.bg;
    g.fillRect(0, 0, this.w, this.h);
    g.font = canvasFont(f.palette, 12);
    g.lineWidth = 1;
    g.strokeStyle = f.palette.gridLine;
    g.fillStyle = f.palette.muted;
    g.textAlign = 'center';
    g.textBaseline = 'top';
    const xl = this.opts.xLog === true;
    const yl = this.opts.yLog === true;
    for (const x of xl ? logTicks(this.x0, this.x1) : ticks(this.x0, this.x1)) {
      g.beginPath();
      g.moveTo(this.px(x), this.py(this.y0));
      g.lineTo(this.px(x), this.py(this.y1));
      g.stroke();
      g.fillText(xl ? logTickText(x) : tickText(x), this.px(x), this.py(this.y0) + 4);
    }
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const y of yl ? logTicks(this.y0, this.y1) : ticks(this.y0, this.y1, 5)) {
      g.beginPath();
      g.moveTo(this.px(this.x0), this.py(y));
      g.lineTo(this.px(this.x1), this.py(y));
      g.stroke();
      g.fillText(yl ? logTickText(y) : tickText(y), this.px(this.x0) - 4, this.py(y));
    }
    // The axis titles with real subscripts ("D_{object}" as D with a lowered "object"), centred on their axis.
    const px = 12 * sc;
    const font = canvasFont(f.palette, 12);
    const sub = canvasFont(f.palette, 12 * 0.72);
    const title = (t: string, x: number, y: number): void => {
      drawLabel(g, t, x - labelWidth(g, t, font, sub) / 2, y, px, font, sub, f.palette.fg, f.palette.bg);
    };
    title(this.opts.xTitle, (M.left + this.w - M.right) / 2, this.h - 2 - px * 1.1);
    g.save();
    g.translate(12 * sc, (M.top + this.h - M.bottom) / 2);
    g.rotate(-Math.PI / 2);
    title(this.opts.yTitle, 0, -px / 2);
    g.restore();
    g.font = font;
    g.fillStyle = f.palette.fg;
    g.textBaseline = 'bottom';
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
      const off = (this.opts.xLog === true && !(x > 0)) || (this.opts.yLog === true && !(y > 0));
      if (!Number.isFinite(x) || !Number.isFinite(y) || off) {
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
    g.fillRect(Math.min(a, b), this.m.top, Math.abs(b - a), this.h - this.m.top - this.m.bottom);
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
    if (this.f !== null) g.font = canvasFont(this.f.palette, 12);
    g.textBaseline = 'bottom';
    g.fillText(s, this.px(x) + 6, this.py(y) - 4);
  }

  destroy(): void {
    this.surface.destroy();
  }
}
