// A small 2D plot for the clipping widget: a world rectangle mapped onto a canvas, drawing helpers, draggable and keyboard-movable handles.
import { h } from '../kit/dom';
import { backingScale, inkColor, type Ink } from '../kit/view3d';

export interface Handle2 {
  id: string;
  x: number;
  y: number;
  label: string;
  ink: Ink;
}

export class Plot2D {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly layer: HTMLElement;
  private buttons = new Map<string, HTMLButtonElement>();
  private handles: Handle2[] = [];
  private cssW = 480;
  private cssH = 320;
  private dragId: string | null = null;
  ctx: CanvasRenderingContext2D | null = null;
  draw: (plot: Plot2D) => void = () => {};
  onHandleMove: (id: string, x: number, y: number) => void = () => {};
  private readonly onTheme = (): void => this.redraw();
  private readonly ro: ResizeObserver | null;

  constructor(
    label: string,
    private readonly help: string,
    private x0: number,
    private x1: number,
    private y0: number,
    private y1: number,
  ) {
    this.canvas = h('canvas', { role: 'img', 'aria-label': label });
    this.layer = h('div', { class: 'view3d-handles' });
    this.el = h('div', { class: 'view3d clip2d' }, this.canvas, this.layer);
    window.addEventListener('cgc-theme', this.onTheme);
    // Redraw only when the width changed: the canvas keeps its aspect through CSS (width 100%, height auto),
    // so a redraw never changes the layout and cannot feed back into the observer.
    this.ro =
      typeof ResizeObserver === 'function'
        ? new ResizeObserver(() => {
            if (Math.abs((this.el.clientWidth || 0) - this.cssW) > 0.5) this.redraw();
          })
        : null;
    this.ro?.observe(this.el);
  }

  setRange(x0: number, x1: number, y0: number, y1: number): void {
    [this.x0, this.x1, this.y0, this.y1] = [x0, x1, y0, y1];
  }

  sx(x: number): number {
    return ((x - this.x0) / (this.x1 - this.x0)) * this.cssW;
  }

  sy(y: number): number {
    return ((this.y1 - y) / (this.y1 - this.y0)) * this.cssH;
  }

  setHandles(hs: Handle2[]): void {
    this.handles = hs;
    const keep = new Set(hs.map((x) => x.id));
    for (const [id, b] of this.buttons) {
      if (!keep.has(id)) {
        b.remove();
        this.buttons.delete(id);
      }
    }
    for (const hd of hs) {
      let b = this.buttons.get(hd.id);
      if (b === undefined) {
        const id = hd.id;
        b = h('button', {
          type: 'button',
          class: `handle3 ink-${hd.ink}`,
          'data-handle': id,
          title: this.help,
        });
        b.addEventListener('pointerdown', (e) => {
          e.preventDefault();
          b?.setPointerCapture?.(e.pointerId);
          this.dragId = id;
        });
        b.addEventListener('pointermove', (e) => {
          if (this.dragId !== id) return;
          const r = this.canvas.getBoundingClientRect();
          const x = this.x0 + ((e.clientX - r.left) / this.cssW) * (this.x1 - this.x0);
          const y = this.y1 - ((e.clientY - r.top) / this.cssH) * (this.y1 - this.y0);
          this.onHandleMove(id, x, y);
        });
        b.addEventListener('pointerup', () => (this.dragId = null));
        b.addEventListener('pointercancel', () => (this.dragId = null));
        b.addEventListener('keydown', (e) => {
          const cur = this.handles.find((q) => q.id === id);
          if (cur === undefined) return;
          const s = e.shiftKey ? 1 : 0.1;
          let { x, y } = cur;
          if (e.key === 'ArrowLeft') x -= s;
          else if (e.key === 'ArrowRight') x += s;
          else if (e.key === 'ArrowUp') y += s;
          else if (e.key === 'ArrowDown') y -= s;
          else return;
          e.preventDefault();
          e.stopPropagation();
          this.onHandleMove(id, x, y);
        });
        this.buttons.set(id, b);
        this.layer.append(b);
      }
      b.setAttribute('aria-label', `${hd.label}. ${this.help}`);
    }
  }

  redraw(): void {
    this.cssW = Math.max(120, this.el.clientWidth || 480);
    this.cssH = (this.cssW * (this.y1 - this.y0)) / (this.x1 - this.x0);
    const dpr = backingScale(this.cssW);
    const W = Math.max(1, Math.round(this.cssW * dpr));
    const H = Math.max(1, Math.round(this.cssH * dpr));
    if (this.canvas.width !== W) this.canvas.width = W;
    if (this.canvas.height !== H) this.canvas.height = H;
    const c = this.canvas.getContext('2d');
    this.ctx = c;
    if (c === null) return;
    c.setTransform(W / this.cssW, 0, 0, H / this.cssH, 0, 0);
    c.fillStyle = getComputedStyle(document.documentElement).getPropertyValue('--bg').trim() || '#ffffff';
    c.fillRect(0, 0, this.cssW, this.cssH);
    // Axes and unit grid.
    c.strokeStyle = inkColor('muted');
    c.globalAlpha = 0.25;
    c.lineWidth = 1;
    for (let x = Math.ceil(this.x0); x <= this.x1; x++) this.seg([x, this.y0], [x, this.y1]);
    for (let y = Math.ceil(this.y0); y <= this.y1; y++) this.seg([this.x0, y], [this.x1, y]);
    c.globalAlpha = 1;
    this.draw(this);
    for (const hd of this.handles) {
      const b = this.buttons.get(hd.id);
      if (b === undefined) continue;
      b.style.left = `${this.sx(hd.x)}px`;
      b.style.top = `${this.sy(hd.y)}px`;
    }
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
    c.strokeStyle = inkColor(ink);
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
      c.fillStyle = inkColor(ink);
      c.globalAlpha = 0.3;
      c.fill();
      c.globalAlpha = 1;
    }
    c.strokeStyle = inkColor(ink);
    c.lineWidth = 2;
    c.setLineDash(dashed ? [6, 4] : []);
    c.stroke();
    c.setLineDash([]);
  }

  dot(p: readonly number[], ink: Ink, r = 5): void {
    const c = this.ctx;
    if (c === null) return;
    c.fillStyle = inkColor(ink);
    c.beginPath();
    c.arc(this.sx(p[0] ?? 0), this.sy(p[1] ?? 0), r, 0, 2 * Math.PI);
    c.fill();
  }

  text(p: readonly number[], s: string, ink: Ink): void {
    const c = this.ctx;
    if (c === null) return;
    c.fillStyle = inkColor(ink);
    c.font = '13px system-ui, sans-serif';
    c.fillText(s, this.sx(p[0] ?? 0) + 7, this.sy(p[1] ?? 0) - 7);
  }

  destroy(): void {
    window.removeEventListener('cgc-theme', this.onTheme);
    this.ro?.disconnect();
  }
}
