// The presenter's pen: strokes drawn over the page on an overlay canvas, kept per widget step, never in the link.
import { fitCanvas } from '../render/surface';
import { stageMsg as m } from './stage-messages';
import { h } from '../widgets/kit/dom';

type PenTool = 'pen' | 'highlighter' | 'eraser';

/** One stroke: its tool, colour and points as (x, y, pressure) triples in fractions of the window. */
export interface Stroke {
  readonly tool: 'pen' | 'highlighter';
  readonly colour: string;
  readonly points: number[];
}

/** What undo takes back: a stroke added, strokes erased (with their places), or a clear. */
type Edit =
  | { kind: 'add'; stroke: Stroke }
  | { kind: 'erase'; strokes: Stroke[]; at: number[] }
  | { kind: 'clear'; strokes: Stroke[] };

/** The strokes of one page (widget step) and its undo list: pure, so it is tested without a DOM. */
export class StrokeBook {
  private readonly pages = new Map<string, { strokes: Stroke[]; edits: Edit[] }>();

  private page(key: string): { strokes: Stroke[]; edits: Edit[] } {
    let p = this.pages.get(key);
    if (p === undefined) {
      p = { strokes: [], edits: [] };
      this.pages.set(key, p);
    }
    return p;
  }

  strokes(key: string): readonly Stroke[] {
    return this.pages.get(key)?.strokes ?? [];
  }

  add(key: string, stroke: Stroke): void {
    const p = this.page(key);
    p.strokes.push(stroke);
    p.edits.push({ kind: 'add', stroke });
  }

  /** Removes every stroke with a point within `radius` of (x, y) (window fractions); true if one went. */
  erase(key: string, x: number, y: number, radius: number): boolean {
    const p = this.page(key);
    const gone: Stroke[] = [];
    const at: number[] = [];
    p.strokes.forEach((s, i) => {
      for (let k = 0; k < s.points.length; k += 3) {
        if (Math.hypot((s.points[k] ?? 0) - x, (s.points[k + 1] ?? 0) - y) <= radius) {
          gone.push(s);
          at.push(i);
          return;
        }
      }
    });
    if (gone.length === 0) return false;
    p.strokes = p.strokes.filter((s) => !gone.includes(s));
    p.edits.push({ kind: 'erase', strokes: gone, at });
    return true;
  }

  clear(key: string): void {
    const p = this.page(key);
    if (p.strokes.length === 0) return;
    p.edits.push({ kind: 'clear', strokes: p.strokes });
    p.strokes = [];
  }

  /** Takes back the last edit of the page; false when there is none. */
  undo(key: string): boolean {
    const p = this.pages.get(key);
    const e = p?.edits.pop();
    if (p === undefined || e === undefined) return false;
    if (e.kind === 'add') p.strokes = p.strokes.filter((s) => s !== e.stroke);
    else if (e.kind === 'clear') p.strokes = e.strokes;
    else e.strokes.forEach((s, i) => p.strokes.splice(Math.min(e.at[i] ?? 0, p.strokes.length), 0, s));
    return true;
  }

  /** Forgets every page (leaving presenter mode keeps them; a new sequence or a reload does not). */
  reset(): void {
    this.pages.clear();
  }
}

const COLOURS = ['#ffd60a', '#ff5c8a', '#5ee7ff', '#7dff9a', '#ffffff'] as const;

/**
 * The overlay and its toolbar. While the pen is on, the overlay takes the pointer (mouse, pen with pressure,
 * touch); while it is off, strokes stay visible but the page underneath gets the pointer.
 */
export class Pen {
  readonly el: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly toolbar: HTMLElement;
  private readonly book = new StrokeBook();
  private tool: PenTool = 'pen';
  private colour: string = COLOURS[0];
  private drawing: { id: number; stroke: Stroke } | null = null;
  private on = false;
  private readonly buttons = new Map<string, HTMLButtonElement>();

  constructor(
    private readonly pageKey: () => string,
    private readonly announce: (text: string) => void,
  ) {
    this.canvas = h('canvas', { class: 'pen-canvas', 'aria-hidden': 'true' });
    this.toolbar = h('div', { class: 'pen-toolbar', role: 'toolbar', 'aria-label': m.t('penToolbar') });
    this.buildToolbar();
    this.el = h('div', { class: 'pen-layer' }, this.canvas, this.toolbar);
    this.wire();
    window.addEventListener('resize', () => this.redraw());
  }

  get active(): boolean {
    return this.on;
  }

  private button(id: string, label: string, text: string, act: () => void): HTMLButtonElement {
    const b = h('button', { type: 'button', 'aria-label': label, title: label }, text);
    b.addEventListener('click', act);
    this.buttons.set(id, b);
    return b;
  }

  private buildToolbar(): void {
    const tools: [PenTool, string, string][] = [
      ['pen', m.t('penPen'), '✎'],
      ['highlighter', m.t('penHighlighter'), '▮'],
      ['eraser', m.t('penEraser'), '⌫'],
    ];
    for (const [tool, label, text] of tools)
      this.toolbar.append(this.button(tool, label, text, () => this.setTool(tool)));
    for (const c of COLOURS)
      this.toolbar.append(
        this.button(`c${c}`, m.t('penColour', { c }), '●', () => {
          this.colour = c;
          this.sync();
        }),
      );
    this.toolbar.append(
      this.button('undo', m.t('penUndo'), '↶', () => this.undo()),
      this.button('clear', m.t('penClear'), '🗑', () => this.clear()),
      this.button('done', m.t('penDone'), '✓', () => this.setOn(false)),
    );
    for (const c of COLOURS) {
      const b = this.buttons.get(`c${c}`);
      if (b !== undefined) b.dataset.colour = c;
    }
  }

  private sync(): void {
    for (const t of ['pen', 'highlighter', 'eraser'] as const)
      this.buttons.get(t)?.setAttribute('aria-pressed', String(this.tool === t));
    for (const c of COLOURS)
      this.buttons.get(`c${c}`)?.setAttribute('aria-pressed', String(this.colour === c));
    this.el.classList.toggle('drawing', this.on);
    this.el.dataset.tool = this.tool;
  }

  setTool(tool: PenTool): void {
    this.tool = tool;
    this.sync();
  }

  setOn(on: boolean): void {
    this.on = on;
    this.drawing = null;
    this.sync();
    this.announce(m.t(on ? 'penOn' : 'penOff'));
    this.redraw();
  }

  undo(): void {
    if (this.book.undo(this.pageKey())) this.redraw();
  }

  clear(): void {
    this.book.clear(this.pageKey());
    this.redraw();
  }

  /** The strokes of the page now shown (after a step or a route change). */
  redraw(): void {
    const w = window.innerWidth;
    const hgt = window.innerHeight;
    const fit = fitCanvas(this.canvas, w, hgt);
    const ctx = this.canvas.getContext('2d');
    if (ctx === null) return;
    ctx.setTransform(fit.sx, 0, 0, fit.sy, 0, 0);
    ctx.clearRect(0, 0, w, hgt);
    for (const s of this.book.strokes(this.pageKey())) drawStroke(ctx, s, w, hgt, 0);
  }

  private point(e: PointerEvent): [number, number, number] {
    // Mouse and touch report 0.5 (or 0) without a pressure sensor: draw those at the full width.
    const p = e.pointerType === 'pen' && e.pressure > 0 ? e.pressure : 1;
    return [e.clientX / window.innerWidth, e.clientY / window.innerHeight, p];
  }

  private wire(): void {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (!this.on || e.button > 0) return;
      e.preventDefault();
      try {
        c.setPointerCapture(e.pointerId);
      } catch {
        // A synthetic event has no pointer to capture.
      }
      const [x, y, p] = this.point(e);
      if (this.tool === 'eraser') {
        this.drawing = { id: e.pointerId, stroke: { tool: 'pen', colour: '', points: [] } };
        if (this.book.erase(this.pageKey(), x, y, 0.02)) this.redraw();
        return;
      }
      const stroke: Stroke = { tool: this.tool, colour: this.colour, points: [x, y, p] };
      this.drawing = { id: e.pointerId, stroke };
    });
    c.addEventListener('pointermove', (e) => {
      const d = this.drawing;
      if (d === null || d.id !== e.pointerId) return;
      const events = typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [e];
      for (const ev of events.length > 0 ? events : [e]) {
        const [x, y, p] = this.point(ev);
        if (this.tool === 'eraser') {
          if (this.book.erase(this.pageKey(), x, y, 0.02)) this.redraw();
        } else d.stroke.points.push(x, y, p);
      }
      if (this.tool !== 'eraser') this.paintLast(d.stroke);
    });
    const end = (e: PointerEvent): void => {
      const d = this.drawing;
      if (d === null || d.id !== e.pointerId) return;
      this.drawing = null;
      if (this.tool !== 'eraser') {
        this.book.add(this.pageKey(), d.stroke);
        this.redraw();
      }
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
  }

  /** Draws the stroke being made without redrawing the others (one segment per move). */
  private paintLast(s: Stroke): void {
    const ctx = this.canvas.getContext('2d');
    if (ctx === null) return;
    const n = s.points.length / 3;
    if (n < 2) return;
    drawStroke(ctx, s, window.innerWidth, window.innerHeight, n - 2);
  }
}

/** Draws a stroke's segments from point `from` on, each as wide as its pressure says. */
function drawStroke(ctx: CanvasRenderingContext2D, s: Stroke, w: number, hgt: number, from: number): void {
  const base = s.tool === 'highlighter' ? 22 : 4;
  ctx.save();
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.strokeStyle = s.colour;
  ctx.globalAlpha = s.tool === 'highlighter' ? 0.35 : 1;
  const pts = s.points;
  if (pts.length === 3) {
    ctx.fillStyle = s.colour;
    ctx.beginPath();
    ctx.arc((pts[0] ?? 0) * w, (pts[1] ?? 0) * hgt, (base * (pts[2] ?? 1)) / 2, 0, 2 * Math.PI);
    ctx.fill();
  }
  for (let k = from * 3; k + 5 < pts.length; k += 3) {
    ctx.lineWidth = base * (0.5 + 0.5 * (pts[k + 5] ?? 1));
    ctx.beginPath();
    ctx.moveTo((pts[k] ?? 0) * w, (pts[k + 1] ?? 0) * hgt);
    ctx.lineTo((pts[k + 3] ?? 0) * w, (pts[k + 4] ?? 0) * hgt);
    ctx.stroke();
  }
  ctx.restore();
}
