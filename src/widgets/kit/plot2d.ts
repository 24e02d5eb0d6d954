// A small 2D plot (the clipping widget's): a Plane2D with the page's background, a faint unit grid, handles in
// the palette's inks and drawing helpers in world coordinates.
import { canvasFont, inkOf, SOFTWARE_FRAME, type Frame, type Ink } from '../../render/surface';
import { Plane2D } from './plane2d';
// The handles' and the canvas' look (a Plot2D may sit in any chapter's chunk).
import './view3d.css';
import './viewing.css';

interface Handle2 {
  id: string;
  x: number;
  y: number;
  label: string;
  ink: Ink;
  /** World units per arrow key (the plot's default when absent). */
  step?: number;
}

export class Plot2D extends Plane2D {
  ctx: CanvasRenderingContext2D | null = null;
  draw: (plot: Plot2D) => void = () => {};
  override onHandleMove: (id: string, x: number, y: number) => void = () => {};
  protected frameInk: (ink: Ink) => string = () => '#000';
  private font = '13px system-ui, sans-serif';

  constructor(
    label: string,
    protected readonly help: string,
    x0: number,
    x1: number,
    y0: number,
    y1: number,
    png = 'clipping.png',
  ) {
    super({ x0, x1, y0, y1 }, label, 0.1, {
      className: 'view3d clip2d',
      canvasClass: '',
      handleClass: 'handle3',
      bigStep: 10,
      round: false,
      minWidth: 120,
      // The canvas keeps its aspect through CSS (max-width 100%, height auto).
      sizing: { ...SOFTWARE_FRAME, style: 'none' },
      png: () => png,
    });
    this.onDraw = (g) => {
      this.ctx = g;
      this.draw(this);
    };
  }

  setRange(x0: number, x1: number, y0: number, y1: number): void {
    [this.map.x0, this.map.x1, this.map.y0, this.map.y1] = [x0, x1, y0, y1];
  }

  sx(x: number): number {
    return this.toX(x);
  }

  sy(y: number): number {
    return this.toY(y);
  }

  override setHandles(hs: Handle2[]): void {
    this.setSurfaceHandles(
      hs.map((hd) => ({
        id: hd.id,
        pos: [hd.x, hd.y],
        label: `${hd.label}. ${this.help}`,
        title: this.help,
        ...(hd.step === undefined ? {} : { step: hd.step }),
        className: `ink-${hd.ink}`,
      })),
    );
  }

  protected override heightOf(w: number): number {
    return this.map.heightFor(w);
  }

  protected override background(f: Frame): void {
    const c = f.ctx;
    this.frameInk = (ink) => inkOf(f.palette, ink);
    this.font = canvasFont(f.palette, 13);
    c.fillStyle = f.palette.bg;
    c.fillRect(0, 0, this.cssW, this.cssH);
    c.strokeStyle = f.palette.muted;
    c.globalAlpha = 0.25;
    c.lineWidth = 1;
    this.unitGrid(c);
    c.globalAlpha = 1;
  }

  redraw(): void {
    this.render();
  }

  seg(a: readonly number[], b: readonly number[]): void {
    const c = this.ctx;
    if (c === null) return;
    c.beginPath();
    c.moveTo(this.sx(a[0] ?? 0), this.sy(a[1] ?? 0));
    c.lineTo(this.sx(b[0] ?? 0), this.sy(b[1] ?? 0));
    c.stroke();
  }

  line(a: readonly number[], b: readonly number[], ink: Ink, width = 2, dashed = false): void {
    const c = this.ctx;
    if (c === null) return;
    c.strokeStyle = this.frameInk(ink);
    c.lineWidth = width;
    c.setLineDash(dashed ? [6, 4] : []);
    this.seg(a, b);
    c.setLineDash([]);
  }

  polygon(ps: readonly (readonly number[])[], ink: Ink, fill: boolean, dashed = false): void {
    const c = this.ctx;
    if (c === null || ps.length === 0) return;
    c.beginPath();
    ps.forEach((p, i) =>
      i === 0
        ? c.moveTo(this.sx(p[0] ?? 0), this.sy(p[1] ?? 0))
        : c.lineTo(this.sx(p[0] ?? 0), this.sy(p[1] ?? 0)),
    );
    c.closePath();
    if (fill) {
      c.fillStyle = this.frameInk(ink);
      c.globalAlpha = 0.3;
      c.fill();
      c.globalAlpha = 1;
    }
    c.strokeStyle = this.frameInk(ink);
    c.lineWidth = 2;
    c.setLineDash(dashed ? [6, 4] : []);
    c.stroke();
    c.setLineDash([]);
  }

  dot(p: readonly number[], ink: Ink, r = 5): void {
    const c = this.ctx;
    if (c === null) return;
    c.fillStyle = this.frameInk(ink);
    c.beginPath();
    c.arc(this.sx(p[0] ?? 0), this.sy(p[1] ?? 0), r, 0, 2 * Math.PI);
    c.fill();
  }

  text(p: readonly number[], s: string, ink: Ink): void {
    const c = this.ctx;
    if (c === null) return;
    c.fillStyle = this.frameInk(ink);
    c.font = this.font;
    c.fillText(s, this.sx(p[0] ?? 0) + 7, this.sy(p[1] ?? 0) - 7);
  }
}
