// The pixel grid: a small framebuffer drawn enlarged, y up as in the lecture's figures, with cell borders, axis
// labels, highlighted cells, vector overlays and draggable handles (mouse, touch, pen, and arrow keys).
import { liftToContrast } from './contrast';
import { drawLabel, labelWidth, MAX_LABELS, placeLabels } from './labels';
import { Framebuffer, unpackRGBA } from './framebuffer';
import { parseColor } from './scene2d';
import { present } from './present';
import { canvasFont, clamp, FigureSurface, readPalette, snap, type Palette } from './surface';

export type Pt = readonly [number, number];
export type OverlayStyle = 'ideal' | 'edge' | 'accent' | 'muted' | 'scan' | 'good' | 'bad';
export type Overlay =
  | { kind: 'segment'; a: Pt; b: Pt; style?: OverlayStyle; dashed?: boolean }
  | { kind: 'polygon'; points: readonly Pt[]; style?: OverlayStyle; closed?: boolean }
  | { kind: 'point'; p: Pt; style?: OverlayStyle; label?: string }
  | { kind: 'arrow'; from: Pt; to: Pt; style?: OverlayStyle; label?: string }
  | { kind: 'label'; at: Pt; text: string; style?: OverlayStyle }
  | { kind: 'hline'; y: number; style?: OverlayStyle };
export type HighlightKind = 'current' | 'mark' | 'diff' | 'cursor';
export interface Highlight {
  x: number;
  y: number;
  kind: HighlightKind;
}
interface Handle {
  id: string;
  x: number;
  y: number;
  label: string;
  /** Grid step the handle snaps to (1 = cell centres). */
  step?: number;
}

interface GridOptions {
  cols: number;
  rows: number;
  /** Lecture coordinates of the lower-left cell. */
  x0?: number;
  y0?: number;
  /** What the canvas shows, for screen readers (the live region says the details). */
  label: string;
  /** Largest cell size in CSS pixels. */
  maxCell?: number;
  /** Help text for handles (keyboard use). */
  handleHelp?: string;
  /** The file name for "Save as PNG". */
  png?: () => string;
}

type CellPointer = (x: number, y: number, phase: 'down' | 'move' | 'up') => void;

// The left and bottom margins hold the axis labels: they grow with the canvas font scale (presenter mode).
const MARGIN_LEFT_1 = 34;
const MARGIN_BOTTOM_1 = 26;
const MARGIN_TOP = 8;
const MARGIN_RIGHT = 8;

// The overlay labels of one render, placed together once the overlays are drawn (scratch: no allocation per frame).
const LX = new Float64Array(MAX_LABELS);
const LY = new Float64Array(MAX_LABELS);
const LW = new Float64Array(MAX_LABELS);
const LH = new Float64Array(MAX_LABELS);
const LG = new Float64Array(MAX_LABELS);
const OUT_X = new Float64Array(MAX_LABELS);
const OUT_Y = new Float64Array(MAX_LABELS);
const LTEXT: string[] = [];
const HX = new Float64Array(MAX_LABELS);
const HY = new Float64Array(MAX_LABELS);

export class PixelGrid {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private labelCount = 0;
  private handleAt: (readonly [number, number])[] = [];
  /** Cell colours: column x − x0, row (y0 + rows − 1 − y): row 0 is the top row, as in ImageData. */
  fb: Framebuffer;
  cols: number;
  rows: number;
  private marginLeft = MARGIN_LEFT_1;
  /** The cells as the projector shows them (faint colours lifted to the palette's contrast), reused. */
  private liftedFb: Framebuffer | null = null;
  private readonly liftCache = new Map<number, number>();
  private liftKey = '';
  x0: number;
  y0: number;
  highlights: Highlight[] = [];
  overlays: Overlay[] = [];
  onHandleMove: ((id: string, x: number, y: number) => void) | null = null;
  onCellPointer: CellPointer | null = null;

  private readonly surface: FigureSurface;
  private readonly small: HTMLCanvasElement;
  private cell = 20;
  private cssW = 0;
  private cssH = 0;

  constructor(private readonly opts: GridOptions) {
    this.cols = opts.cols;
    this.rows = opts.rows;
    this.x0 = opts.x0 ?? 0;
    this.y0 = opts.y0 ?? 0;
    this.fb = new Framebuffer(this.cols, this.rows);
    this.small = document.createElement('canvas');
    this.surface = new FigureSurface({
      label: opts.label,
      className: 'pixel-grid',
      canvasClass: 'grid-canvas',
      handleClass: 'grid-handle',
      handleHelp: opts.handleHelp,
      keyStep: 1,
      bigStep: 5,
      png: opts.png,
      toCss: (p) => this.toCss(p[0] ?? 0, p[1] ?? 0),
      fromCss: (px, py) => this.fromCss(px, py),
      // Snapped to the handle's step and kept on the grid.
      constrain: (p, hd) => {
        const step = hd.step ?? 1;
        return [
          clamp(snap(p[0] ?? 0, step), this.x0, this.x0 + this.cols - 1),
          clamp(snap(p[1] ?? 0, step), this.y0, this.y0 + this.rows - 1),
        ];
      },
      onHandleMove: (id, p) => this.onHandleMove?.(id, p[0] ?? 0, p[1] ?? 0),
      onCanvasDrag: (phase, px, py) => {
        if (this.onCellPointer === null) return;
        const [fx, fy] = this.fromCss(px, py);
        const x = Math.round(fx);
        const y = Math.round(fy);
        if (this.inGrid(x, y)) this.onCellPointer(x, y, phase);
      },
      redraw: () => this.render(),
    });
    this.el = this.surface.el;
    this.canvas = this.surface.canvas;
  }

  /** Changes the grid's size or origin (the cell framebuffer is remade only when the size changes). */
  setSize(cols: number, rows: number, x0 = this.x0, y0 = this.y0): void {
    if (cols !== this.cols || rows !== this.rows) {
      this.cols = cols;
      this.rows = rows;
      this.fb = new Framebuffer(cols, rows);
    }
    this.x0 = x0;
    this.y0 = y0;
  }

  /** The framebuffer row of lecture y. */
  rowOf(y: number): number {
    return this.y0 + this.rows - 1 - y;
  }

  /** Sets the colour of cell (x, y) in lecture coordinates. */
  setCell(x: number, y: number, rgba: number): void {
    this.fb.set(x - this.x0, this.rowOf(y), rgba);
  }

  getCell(x: number, y: number): number {
    return this.fb.get(x - this.x0, this.rowOf(y));
  }

  /** CSS-pixel position (relative to the canvas) of the lecture point (x, y). */
  toCss(x: number, y: number): [number, number] {
    return [
      this.marginLeft + (x - this.x0 + 0.5) * this.cell,
      MARGIN_TOP + (this.y0 + this.rows - 1 - y + 0.5) * this.cell,
    ];
  }

  /** Lecture coordinates (unrounded) of a CSS-pixel position relative to the canvas. */
  fromCss(px: number, py: number): [number, number] {
    return [
      (px - this.marginLeft) / this.cell - 0.5 + this.x0,
      this.y0 + this.rows - 1 - ((py - MARGIN_TOP) / this.cell - 0.5),
    ];
  }

  /** The cell under a client position, or null outside the grid. */
  cellAt(clientX: number, clientY: number): [number, number] | null {
    const r = this.canvas.getBoundingClientRect();
    const [fx, fy] = this.fromCss(clientX - r.left, clientY - r.top);
    const x = Math.round(fx);
    const y = Math.round(fy);
    return this.inGrid(x, y) ? [x, y] : null;
  }

  inGrid(x: number, y: number): boolean {
    return x >= this.x0 && x < this.x0 + this.cols && y >= this.y0 && y < this.y0 + this.rows;
  }

  /** Replaces the handles; their focusable buttons are kept by id so focus survives a drag or key move. */
  setHandles(handles: Handle[]): void {
    this.handleAt = handles.map((hd) => [hd.x, hd.y] as const);
    this.surface.setHandles(
      handles.map((hd) => ({ id: hd.id, pos: [hd.x, hd.y], label: hd.label, step: hd.step })),
    );
  }

  /** Draws cells, grid, labels, highlights and overlays. Cheap enough to call on every input event. */
  render(): void {
    const fontScale = readPalette(this.el).fontScale;
    const MARGIN_LEFT = (this.marginLeft = Math.round(MARGIN_LEFT_1 * fontScale));
    const MARGIN_BOTTOM = Math.round(MARGIN_BOTTOM_1 * fontScale);
    const avail = this.surface.width(480);
    const maxCell = this.opts.maxCell ?? 48;
    const cell = Math.max(8, Math.min(maxCell, Math.floor((avail - MARGIN_LEFT - MARGIN_RIGHT) / this.cols)));
    this.cell = cell;
    this.cssW = MARGIN_LEFT + MARGIN_RIGHT + cell * this.cols;
    this.cssH = MARGIN_TOP + MARGIN_BOTTOM + cell * this.rows;
    this.canvas.dataset.cell = String(cell);
    this.canvas.dataset.left = String(MARGIN_LEFT);
    this.canvas.dataset.top = String(MARGIN_TOP);
    this.canvas.dataset.x0 = String(this.x0);
    this.canvas.dataset.y0 = String(this.y0);
    this.canvas.dataset.rows = String(this.rows);
    const f = this.surface.frame(this.cssW, this.cssH);
    if (f === null) return;
    const { ctx, palette: p } = f;
    ctx.clearRect(0, 0, this.cssW, this.cssH);
    ctx.fillStyle = p.gridBg;
    ctx.fillRect(MARGIN_LEFT, MARGIN_TOP, cell * this.cols, cell * this.rows);

    // Cells: the framebuffer 1:1 into a small canvas, then enlarged without smoothing.
    if (this.small.width !== this.cols) this.small.width = this.cols;
    if (this.small.height !== this.rows) this.small.height = this.rows;
    const sctx = this.small.getContext('2d');
    if (sctx !== null) {
      present(sctx, p.cellContrast > 1 ? this.lifted(p) : this.fb);
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(this.small, MARGIN_LEFT, MARGIN_TOP, cell * this.cols, cell * this.rows);
    }

    // Cell borders.
    ctx.strokeStyle = p.gridLine;
    ctx.lineWidth = p.gridLineWidth;
    ctx.beginPath();
    for (let i = 0; i <= this.cols; i++) {
      const x = MARGIN_LEFT + i * cell;
      ctx.moveTo(x, MARGIN_TOP);
      ctx.lineTo(x, MARGIN_TOP + this.rows * cell);
    }
    for (let j = 0; j <= this.rows; j++) {
      const y = MARGIN_TOP + j * cell;
      ctx.moveTo(MARGIN_LEFT, y);
      ctx.lineTo(MARGIN_LEFT + this.cols * cell, y);
    }
    ctx.stroke();

    // Integer axis labels at the cell centres (y up).
    ctx.fillStyle = p.muted;
    ctx.font = canvasFont(p, Math.max(12.5, Math.min(14, cell * 0.5)));
    // Every label, every second or every fifth: as many as fit side by side at this font size.
    const every = cell < 16 * p.fontScale ? 5 : cell < 22 * p.fontScale ? 2 : 1;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = this.x0; x < this.x0 + this.cols; x++) {
      if (x % every !== 0) continue;
      const [px] = this.toCss(x, this.y0);
      ctx.fillText(String(x), px, MARGIN_TOP + this.rows * cell + 4);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let y = this.y0; y < this.y0 + this.rows; y++) {
      if (y % every !== 0) continue;
      const [, py] = this.toCss(this.x0, y);
      ctx.fillText(String(y), MARGIN_LEFT - 5, py);
    }

    for (const hl of this.highlights) this.drawHighlight(ctx, hl, p);
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN_LEFT, MARGIN_TOP, cell * this.cols, cell * this.rows);
    ctx.clip();
    this.labelCount = 0;
    for (const o of this.overlays) this.drawOverlay(ctx, o, p);
    this.drawLabels(ctx, p);
    ctx.restore();
    this.surface.placeHandles();
  }

  private colorOf(style: OverlayStyle | undefined, p: Palette): string {
    switch (style) {
      case 'accent':
        return p.accent2;
      case 'muted':
        return p.muted;
      case 'good':
        return p.good;
      case 'bad':
        return p.bad;
      case 'scan':
        return p.accent2;
      case 'edge':
        return p.fg;
      default:
        return p.accent;
    }
  }

  private drawHighlight(ctx: CanvasRenderingContext2D, hl: Highlight, p: Palette): void {
    if (!this.inGrid(hl.x, hl.y)) return;
    const [cx, cy] = this.toCss(hl.x, hl.y);
    const c = this.cell;
    ctx.save();
    ctx.lineWidth = Math.max(2, c * 0.12);
    ctx.strokeStyle =
      hl.kind === 'diff' ? p.bad : hl.kind === 'mark' ? p.good : hl.kind === 'cursor' ? p.fg : p.accent2;
    if (hl.kind === 'cursor') ctx.setLineDash([c * 0.2, c * 0.12]);
    const inset = ctx.lineWidth / 2 + 1;
    ctx.strokeRect(cx - c / 2 + inset, cy - c / 2 + inset, c - 2 * inset, c - 2 * inset);
    if (hl.kind === 'diff') {
      ctx.beginPath();
      ctx.moveTo(cx - c / 3, cy - c / 3);
      ctx.lineTo(cx + c / 3, cy + c / 3);
      ctx.moveTo(cx + c / 3, cy - c / 3);
      ctx.lineTo(cx - c / 3, cy + c / 3);
      ctx.stroke();
    }
    ctx.restore();
  }

  private drawOverlay(ctx: CanvasRenderingContext2D, o: Overlay, p: Palette): void {
    const col = this.colorOf(o.style, p);
    ctx.strokeStyle = col;
    ctx.fillStyle = col;
    ctx.lineWidth = Math.max(1.5, this.cell * 0.08) * (p.gridLineWidth > 1 ? 1.5 : 1);
    ctx.setLineDash([]);
    switch (o.kind) {
      case 'segment': {
        if (o.dashed === true) ctx.setLineDash([6, 4]);
        const [ax, ay] = this.toCss(o.a[0], o.a[1]);
        const [bx, by] = this.toCss(o.b[0], o.b[1]);
        ctx.beginPath();
        ctx.moveTo(ax, ay);
        ctx.lineTo(bx, by);
        ctx.stroke();
        break;
      }
      case 'polygon': {
        ctx.beginPath();
        o.points.forEach((q, i) => {
          const [x, y] = this.toCss(q[0], q[1]);
          if (i === 0) ctx.moveTo(x, y);
          else ctx.lineTo(x, y);
        });
        if (o.closed !== false) ctx.closePath();
        ctx.stroke();
        break;
      }
      case 'point': {
        const [x, y] = this.toCss(o.p[0], o.p[1]);
        ctx.beginPath();
        ctx.arc(x, y, Math.max(3, this.cell * 0.14), 0, Math.PI * 2);
        ctx.fill();
        if (o.label !== undefined) this.queueLabel(o.label, x, y, 6);
        break;
      }
      case 'arrow': {
        const [ax, ay] = this.toCss(o.from[0], o.from[1]);
        const [bx, by] = this.toCss(o.to[0], o.to[1]);
        ctx.beginPath();
        ctx.moveTo(ax, ay);
        ctx.lineTo(bx, by);
        ctx.stroke();
        const ang = Math.atan2(by - ay, bx - ax);
        const len = Math.max(8, this.cell * 0.35);
        ctx.beginPath();
        ctx.moveTo(bx, by);
        ctx.lineTo(bx - len * Math.cos(ang - 0.4), by - len * Math.sin(ang - 0.4));
        ctx.lineTo(bx - len * Math.cos(ang + 0.4), by - len * Math.sin(ang + 0.4));
        ctx.closePath();
        ctx.fill();
        if (o.label !== undefined) this.queueLabel(o.label, bx, by, 6);
        break;
      }
      case 'label': {
        const [x, y] = this.toCss(o.at[0], o.at[1]);
        this.queueLabel(o.text, x, y, 0);
        break;
      }
      case 'hline': {
        const [, y] = this.toCss(this.x0, o.y);
        ctx.setLineDash([8, 5]);
        ctx.beginPath();
        ctx.moveTo(this.marginLeft, y);
        ctx.lineTo(this.marginLeft + this.cols * this.cell, y);
        ctx.stroke();
        break;
      }
    }
  }

  /** The framebuffer with every colour lifted to the palette's cell contrast over the grid's ground. */
  private lifted(p: Palette): Framebuffer {
    const src = this.fb;
    let dst = this.liftedFb;
    if (dst === null || dst.width !== src.width || dst.height !== src.height) {
      dst = new Framebuffer(src.width, src.height);
      this.liftedFb = dst;
    }
    const key = `${p.gridBg}|${p.cellContrast}`;
    if (key !== this.liftKey) {
      this.liftCache.clear();
      this.liftKey = key;
    }
    const bg = parseColor(p.gridBg, { r: 0, g: 0, b: 0, a: 1 });
    const ground: [number, number, number] = [bg.r * 255, bg.g * 255, bg.b * 255];
    const from = src.color;
    const to = dst.color;
    for (let i = 0; i < from.length; i++) {
      const c = from[i] ?? 0;
      let out = this.liftCache.get(c);
      if (out === undefined) {
        const [r, g, b, a] = unpackRGBA(c);
        out = liftToContrast(r, g, b, a, ground, p.cellContrast);
        this.liftCache.set(c, out);
      }
      to[i] = out;
    }
    return dst;
  }

  private queueLabel(text: string, x: number, y: number, gap: number): void {
    const k = this.labelCount;
    if (k >= MAX_LABELS) return;
    LTEXT[k] = text;
    LX[k] = x;
    LY[k] = y;
    LG[k] = gap;
    this.labelCount = k + 1;
  }

  /** The queued labels, placed so that none sits on another, on a labelled point or on a handle. */
  private drawLabels(ctx: CanvasRenderingContext2D, p: Palette): void {
    const n = this.labelCount;
    if (n === 0) return;
    const size = Math.max(12.5, Math.min(16, this.cell * 0.5));
    const font = canvasFont(p, size, '600');
    const subFont = canvasFont(p, size * 0.72, '600');
    const px = Math.round(size * p.fontScale);
    for (let k = 0; k < n; k++) {
      LW[k] = labelWidth(ctx, LTEXT[k] ?? '', font, subFont);
      LH[k] = px * 1.15;
    }
    const handles = Math.min(this.handleAt.length, MAX_LABELS);
    for (let k = 0; k < handles; k++) {
      const at = this.handleAt[k];
      if (at === undefined) continue;
      const [x, y] = this.toCss(at[0], at[1]);
      HX[k] = x;
      HY[k] = y;
    }
    const mark = Math.max(4, this.cell * 0.2);
    placeLabels(
      n,
      LX,
      LY,
      LW,
      LH,
      LG,
      { ax: HX, ay: HY, n: handles },
      mark,
      this.cssW,
      this.cssH,
      OUT_X,
      OUT_Y,
    );
    for (let k = 0; k < n; k++)
      drawLabel(ctx, LTEXT[k] ?? '', OUT_X[k] ?? 0, OUT_Y[k] ?? 0, px, font, subFont, p.fg, p.gridBg);
  }

  destroy(): void {
    this.surface.destroy();
  }
}
