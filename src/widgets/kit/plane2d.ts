// A 2D figure in world coordinates (y up) on a canvas, with focusable draggable handles (pointer and arrow keys) and CSS-variable colours.
import { h } from './dom';

export interface Handle2D {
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

export class Plane2D {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** Called with the new world position while a handle is dragged or moved by a key. */
  onHandleMove: ((id: string, x: number, y: number) => void) | null = null;
  /** Redraw hook: called with the context already set to world coordinates via toX/toY. */
  onDraw: ((g: CanvasRenderingContext2D, p: Plane2D) => void) | null = null;
  private handles: Handle2D[] = [];
  private readonly handleEls = new Map<string, HTMLButtonElement>();
  private scale = 1;
  private cssW = 1;
  private cssH = 1;
  private readonly ro: ResizeObserver | null;
  private readonly onTheme = (): void => this.render();

  constructor(
    /** World window: x from x0 to x1, y from y0 to y1 (kept in aspect, centred). */
    private readonly win: { x0: number; x1: number; y0: number; y1: number },
    label: string,
    private readonly keyStep = 0.1,
  ) {
    this.canvas = h('canvas', { class: 'plane2d-canvas', role: 'img', 'aria-label': label });
    this.el = h('div', { class: 'plane2d' }, this.canvas);
    this.ro = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.render()) : null;
    this.ro?.observe(this.el);
    window.addEventListener('cgc-theme', this.onTheme);
  }

  toX(x: number): number {
    return (x - this.win.x0) * this.scale + (this.cssW - (this.win.x1 - this.win.x0) * this.scale) / 2;
  }
  toY(y: number): number {
    return (this.win.y1 - y) * this.scale + (this.cssH - (this.win.y1 - this.win.y0) * this.scale) / 2;
  }
  fromX(px: number): number {
    return (px - (this.cssW - (this.win.x1 - this.win.x0) * this.scale) / 2) / this.scale + this.win.x0;
  }
  fromY(py: number): number {
    return this.win.y1 - (py - (this.cssH - (this.win.y1 - this.win.y0) * this.scale) / 2) / this.scale;
  }
  /** Screen pixels per world unit. */
  get pxPerUnit(): number {
    return this.scale;
  }

  setHandles(handles: Handle2D[]): void {
    this.handles = handles;
    const keep = new Set(handles.map((hd) => hd.id));
    for (const [id, el] of this.handleEls) {
      if (!keep.has(id)) {
        el.remove();
        this.handleEls.delete(id);
      }
    }
    for (const hd of handles) {
      let b = this.handleEls.get(hd.id);
      if (b === undefined) {
        b = this.makeHandle(hd.id);
        this.handleEls.set(hd.id, b);
        this.el.append(b);
      }
      b.setAttribute('aria-label', hd.label);
      b.title = hd.label;
    }
    this.placeHandles();
  }

  private makeHandle(id: string): HTMLButtonElement {
    const b = h('button', { type: 'button', class: 'plane2d-handle' });
    b.dataset.handle = id;
    const find = (): Handle2D | undefined => this.handles.find((hd) => hd.id === id);
    b.addEventListener('keydown', (e) => {
      const hd = find();
      if (hd === undefined) return;
      const s = e.shiftKey ? this.keyStep * 5 : this.keyStep;
      let dx = 0;
      let dy = 0;
      if (e.key === 'ArrowLeft') dx = -s;
      else if (e.key === 'ArrowRight') dx = s;
      else if (e.key === 'ArrowUp') dy = s;
      else if (e.key === 'ArrowDown') dy = -s;
      else return;
      e.preventDefault();
      e.stopPropagation();
      this.onHandleMove?.(id, round(hd.x + dx), round(hd.y + dy));
    });
    let dragging = false;
    b.addEventListener('pointerdown', (e) => {
      dragging = true;
      b.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    b.addEventListener('pointermove', (e) => {
      if (!dragging) return;
      const r = this.canvas.getBoundingClientRect();
      this.onHandleMove?.(id, round(this.fromX(e.clientX - r.left)), round(this.fromY(e.clientY - r.top)));
    });
    const end = (): void => {
      dragging = false;
    };
    b.addEventListener('pointerup', end);
    b.addEventListener('pointercancel', end);
    return b;
  }

  private placeHandles(): void {
    for (const hd of this.handles) {
      const b = this.handleEls.get(hd.id);
      if (b === undefined) continue;
      b.style.left = `${this.toX(hd.x)}px`;
      b.style.top = `${this.toY(hd.y)}px`;
    }
  }

  render(): void {
    const w = Math.max(1, this.el.clientWidth || 480);
    const hh = Math.round(w * ((this.win.y1 - this.win.y0) / (this.win.x1 - this.win.x0)));
    const dpr = window.devicePixelRatio || 1;
    if (this.canvas.width !== Math.round(w * dpr) || this.canvas.height !== Math.round(hh * dpr)) {
      this.canvas.width = Math.round(w * dpr);
      this.canvas.height = Math.round(hh * dpr);
      this.canvas.style.height = `${hh}px`;
    }
    this.cssW = w;
    this.cssH = hh;
    this.scale = Math.min(w / (this.win.x1 - this.win.x0), hh / (this.win.y1 - this.win.y0));
    const g = this.canvas.getContext('2d');
    if (g === null) return;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = cssColour('--grid-bg', '#fff');
    g.fillRect(0, 0, w, hh);
    // Unit grid lines, so the numbers in the formulas can be read off the figure.
    g.strokeStyle = cssColour('--grid-line', '#aaa');
    g.lineWidth = 0.5;
    g.beginPath();
    for (let x = Math.ceil(this.win.x0); x <= this.win.x1; x++) {
      g.moveTo(this.toX(x), 0);
      g.lineTo(this.toX(x), hh);
    }
    for (let y = Math.ceil(this.win.y0); y <= this.win.y1; y++) {
      g.moveTo(0, this.toY(y));
      g.lineTo(w, this.toY(y));
    }
    g.stroke();
    this.onDraw?.(g, this);
    this.placeHandles();
  }

  destroy(): void {
    this.ro?.disconnect();
    window.removeEventListener('cgc-theme', this.onTheme);
  }
}

function round(v: number): number {
  return Math.round(v * 100) / 100;
}
