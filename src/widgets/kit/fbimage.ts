// A framebuffer shown enlarged on the figure surface: its pixels kept square and sharp (no smoothing), the
// width the column gives (up to a limit), Save as PNG, redrawn on resize and theme change.
import './fbimage.css';
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { FigureSurface } from '../../render/surface';
import { h } from './dom';

export class FramebufferFigure {
  readonly fb: Framebuffer;
  readonly surface: FigureSurface;
  private readonly small: HTMLCanvasElement;
  private shown = false;

  constructor(
    width: number,
    height: number,
    label: string,
    png: () => string,
    private readonly maxWidth = 520,
  ) {
    this.fb = new Framebuffer(width, height);
    this.small = h('canvas', { width, height });
    this.surface = new FigureSurface({
      label,
      className: 'fb-figure',
      png,
      toCss: () => null,
      fromCss: () => null,
      redraw: () => this.draw(),
    });
  }

  get el(): HTMLElement {
    return this.surface.el;
  }

  setLabel(label: string): void {
    this.surface.canvas.setAttribute('aria-label', label);
  }

  /** Shows the framebuffer as it is now (show(false): an empty figure, after a failed derive). */
  show(on = true): void {
    this.shown = on;
    this.draw();
  }

  private draw(): void {
    const { width, height } = this.fb;
    const cssW = Math.min(this.maxWidth, Math.max(120, this.surface.width(width)));
    const cssH = Math.round((cssW * height) / width);
    const f = this.surface.frame(cssW, cssH);
    if (f === null) return;
    const g = f.ctx;
    g.clearRect(0, 0, cssW, cssH);
    if (!this.shown) return;
    const sg = this.small.getContext('2d');
    if (sg !== null) present(sg, this.fb);
    g.imageSmoothingEnabled = false;
    g.drawImage(this.small, 0, 0, cssW, cssH);
  }

  destroy(): void {
    this.surface.destroy();
  }
}
