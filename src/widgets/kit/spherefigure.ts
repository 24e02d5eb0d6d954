// A captioned canvas showing one framebuffer at a fixed size, with an SVG overlay for markers and room for handles.
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { h, replace } from './dom';
import { rich, spoken } from './richtext';
import { savePngButton } from './savepng';
import { svg } from './svg';
import './shading.css';

export class SphereFigure {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** Positioned over the canvas: handles go here (fractions of it map to the framebuffer). */
  readonly stage: HTMLElement;
  /** Markers drawn over the picture (the canvas pixels stay the rendering only). viewBox = framebuffer pixels. */
  readonly overlay: SVGSVGElement;
  readonly fb: Framebuffer;
  private readonly caption: HTMLElement;

  constructor(size: number, label: string, caption: string, className = '', png = 'shading.png') {
    this.fb = new Framebuffer(size, size);
    this.canvas = h('canvas', {
      width: size,
      height: size,
      class: 'sf-canvas',
      role: 'img',
      'aria-label': spoken(label),
    });
    this.overlay = svg('svg', { viewBox: `0 0 ${size} ${size}`, class: 'sf-overlay', 'aria-hidden': 'true' });
    this.stage = h('div', { class: 'sf-stage' }, this.canvas);
    this.stage.append(this.overlay);
    this.caption = h('figcaption', {}, ...rich(caption));
    this.el = h(
      'figure',
      { class: `sf-figure ${className}`.trim() },
      this.stage,
      this.caption,
      h(
        'div',
        { class: 'figure-tools' },
        savePngButton(this.canvas, () => png),
      ),
    );
  }

  /** Copies the framebuffer into the canvas. */
  present(): void {
    const ctx = this.canvas.getContext('2d');
    if (ctx !== null) present(ctx, this.fb);
  }

  setLabel(label: string): void {
    const said = spoken(label);
    if (this.canvas.getAttribute('aria-label') !== said) this.canvas.setAttribute('aria-label', said);
  }

  setCaption(text: string): void {
    replace(this.caption, ...rich(text));
  }
}

/** The brightest pixel of a framebuffer by luma (Rec. 601 weights on the 8-bit channels); −1 when all are empty. */
export function brightestPixel(fb: Framebuffer): { col: number; row: number; luma: number } {
  let best = -1;
  let at = -1;
  const c = fb.color;
  const bytes = fb.bytes;
  for (let i = 0; i < c.length; i++) {
    const o = i * 4;
    if ((bytes[o + 3] ?? 0) === 0) continue;
    const y = 0.299 * (bytes[o] ?? 0) + 0.587 * (bytes[o + 1] ?? 0) + 0.114 * (bytes[o + 2] ?? 0);
    if (y > best) {
      best = y;
      at = i;
    }
  }
  return at < 0
    ? { col: -1, row: -1, luma: -1 }
    : { col: at % fb.width, row: Math.floor(at / fb.width), luma: best };
}
