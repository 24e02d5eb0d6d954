// The one figure surface: a canvas in a wrapper with handles as data, pointer and key input, device-pixel sizing,
// theme colours, zoom and pinch, and "Save as PNG"; PixelGrid, Plane2D, Plot2D and View3D are built on it.
//
// Usage (a view that draws on a canvas of its own and wants drags, zoom or a save button):
//
//   const s = new FigureSurface({
//     label: msg.t('figureLabel'),                 // the canvas' accessible name
//     png: () => 'my-figure.png',                   // "Save as PNG" (every figure has one; false only for a copy)
//     toCss: (p) => [mapX(p[0]), mapY(p[1])],       // figure coordinates -> CSS px over the canvas (null hides)
//     fromCss: (px, py) => [unmapX(px), unmapY(py)],// a drag's pointer -> figure coordinates
//     constrain: (p) => p.map(round2),              // snap / clamp / round what a drag or a key proposes
//     onHandleMove: (id, p) => dispatch({ kind: 'move', id, p }),
//     redraw: () => draw(),                          // called on resize and on the 'cgc-theme' event
//   });
//   s.setHandles([{ id: 'a', pos: [1, 2], label: 'Point A (1, 2)', step: 0.1 }]);
//   function draw() { const f = s.frame(480, 320); if (f) { f.ctx.fillStyle = f.palette.bg; ... } s.placeHandles(); }
//
// - A drag on the canvas itself (colour pickers, painting cells, a 3D orbit): `onCanvasDrag(phase, px, py, e)`;
//   the surface captures the pointer (mouse, pen, touch) and reports CSS px relative to the canvas.
// - Zoom: give `onZoom(factor)` (factor > 1 magnifies): +/− keys on the focused canvas, Ctrl+wheel, two-finger pinch.
// - Canvas keys (an orbit with the arrow keys): `onCanvasKey(e)` returns true when it used the key.
// - A handle over any positioned element (an SVG plot): `new DragHandle(container, …)` below.
// - Sizing alone: `fitCanvas(canvas, cssW, cssH)` is the app's one devicePixelRatio function.
import { shellMsg } from '../services/messages';

// ---------------------------------------------------------------------------------------------------------------
// Pure parts (tested in tests/render/surface.test.ts).

/** Which axis of a handle's position a key moves, and in which direction. */
export type KeyMap = Readonly<Record<string, readonly [axis: number, sign: 1 | -1]>>;

/** Arrow keys move x and y (up is +y, as in the lecture's figures). */
export const PLANE_KEYS: KeyMap = {
  ArrowLeft: [0, -1],
  ArrowRight: [0, 1],
  ArrowUp: [1, 1],
  ArrowDown: [1, -1],
};

/** Arrow keys move x and z (up goes away from the viewer, −z), Page Up / Page Down move y. */
export const SPACE_KEYS: KeyMap = {
  ArrowLeft: [0, -1],
  ArrowRight: [0, 1],
  ArrowUp: [2, -1],
  ArrowDown: [2, 1],
  PageUp: [1, 1],
  PageDown: [1, -1],
};

/**
 * The position a key moves a handle to: `step` along the key's axis, `step · big` with Shift; null for a key that
 * does not move handles. A new array; `pos` is left as it is.
 */
export function keyMove(
  pos: readonly number[],
  key: string,
  shift: boolean,
  step: number,
  big: number,
  keys: KeyMap = PLANE_KEYS,
): number[] | null {
  const m = Object.hasOwn(keys, key) ? keys[key] : undefined;
  if (m === undefined || m[0] >= pos.length) return null;
  const out = pos.slice();
  out[m[0]] = (out[m[0]] ?? 0) + m[1] * step * (shift ? big : 1);
  return out;
}

/** `v` on the nearest multiple of `step`, without the float tail (0.1 + 0.2 gives 0.3). */
export function snap(v: number, step: number): number {
  return Number((Math.round(v / step) * step).toFixed(6));
}

/** Hundredths, the precision the figures show. */
export function round2(v: number): number {
  return Math.round(v * 100) / 100;
}

export function clamp(v: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, v));
}

interface Sizing {
  /** Largest device pixels per CSS pixel (a software-rendered frame wants fewer). */
  maxScale?: number;
  /** Largest backing-store width in device pixels. */
  maxWidth?: number;
}

/**
 * Device pixels per CSS pixel for a canvas `cssW` wide on a screen of ratio `dpr`: the screen's ratio, capped by
 * `maxScale` and by `maxWidth / cssW`, never below a quarter (a huge canvas stays legible).
 */
export function canvasScale(dpr: number, cssW: number, sizing: Sizing = {}): number {
  const d = Number.isFinite(dpr) && dpr > 0 ? dpr : 1;
  const byWidth = cssW > 0 ? (sizing.maxWidth ?? Infinity) / cssW : Infinity;
  return Math.max(0.25, Math.min(d, sizing.maxScale ?? 4, byWidth));
}

/** A software-rendered frame (the 3D views): a frame costs its pixels, so the scale stops at 2 and 1600 px. */
export const SOFTWARE_FRAME: Sizing = { maxScale: 2, maxWidth: 1600 };

/** The backing store's size in device pixels for a CSS size and a scale (at least 1 × 1). */
export function backingSize(cssW: number, cssH: number, scale: number): [width: number, height: number] {
  return [Math.max(1, Math.round(cssW * scale)), Math.max(1, Math.round(cssH * scale))];
}

/** Zoom factor (> 1 magnifies) for a key, or null: + and = zoom in, − and _ zoom out. */
export function zoomKeyFactor(key: string): number | null {
  if (key === '+' || key === '=') return 1.15;
  if (key === '-' || key === '_' || key === '−') return 1 / 1.15;
  return null;
}

/** Zoom factor for a Ctrl+wheel step (a trackpad's pinch arrives as one): wheel up magnifies. */
export function wheelZoomFactor(deltaY: number): number {
  return Number.isFinite(deltaY) ? Math.exp(-deltaY * 0.002) : 1;
}

/** A world window mapped onto CSS pixels with one scale for x and y, centred, y up. */
export class WindowMap {
  scale = 1;
  private ox = 0;
  private oy = 0;

  constructor(
    public x0: number,
    public x1: number,
    public y0: number,
    public y1: number,
  ) {}

  /** Fits the window into `cssW × cssH` (keeping its aspect, centred). */
  fit(cssW: number, cssH: number): void {
    const w = this.x1 - this.x0;
    const hh = this.y1 - this.y0;
    this.scale = Math.min(cssW / w, cssH / hh);
    this.ox = (cssW - w * this.scale) / 2;
    this.oy = (cssH - hh * this.scale) / 2;
  }

  /** The CSS height that shows the window at `cssW` wide with no margin. */
  heightFor(cssW: number): number {
    return (cssW * (this.y1 - this.y0)) / (this.x1 - this.x0);
  }

  toX(x: number): number {
    return (x - this.x0) * this.scale + this.ox;
  }
  toY(y: number): number {
    return (this.y1 - y) * this.scale + this.oy;
  }
  fromX(px: number): number {
    return (px - this.ox) / this.scale + this.x0;
  }
  fromY(py: number): number {
    return this.y1 - (py - this.oy) / this.scale;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Theme colours.

/** The palette's colours as CSS strings, read from the CSS variables once per frame. */
export interface Palette {
  bg: string;
  bg2: string;
  gridBg: string;
  gridLine: string;
  gridLineWidth: number;
  border: string;
  fg: string;
  muted: string;
  accent: string;
  accent2: string;
  good: string;
  bad: string;
  axisU: string;
  axisV: string;
  axisW: string;
  /** Canvas text is this many times its desk size (presenter mode: large enough to read from the back). */
  fontScale: number;
  /** The least contrast a cell colour gets against the grid's ground (presenter mode: 4.5; else 0, as drawn). */
  cellContrast: number;
}

/** A canvas font of `px` CSS pixels at the palette's scale (labels, ticks, numbers in cells, legends). */
export function canvasFont(p: Palette, px: number, weight = ''): string {
  return `${weight === '' ? '' : `${weight} `}${Math.round(px * p.fontScale)}px system-ui, sans-serif`;
}

/** The palette's named inks, as the figures' overlays and handles name them. */
export type Ink = 'fg' | 'muted' | 'accent' | 'accent2' | 'good' | 'bad' | 'u' | 'v' | 'w';

export function inkOf(p: Palette, ink: Ink): string {
  switch (ink) {
    case 'fg':
      return p.fg;
    case 'muted':
      return p.muted;
    case 'accent':
      return p.accent;
    case 'accent2':
      return p.accent2;
    case 'good':
      return p.good;
    case 'bad':
      return p.bad;
    case 'u':
      return p.axisU;
    case 'v':
      return p.axisV;
    case 'w':
      return p.axisW;
  }
}

/** Reads the palette from the CSS variables in force at `el` (light, dark and presenter themes alike). */
export function readPalette(el: Element = document.documentElement): Palette {
  const s = getComputedStyle(el);
  const v = (name: string, fallback: string): string => {
    const t = s.getPropertyValue(name).trim();
    return t === '' ? fallback : t;
  };
  return {
    bg: v('--bg', '#ffffff'),
    bg2: v('--bg-2', '#f3f4f6'),
    gridBg: v('--grid-bg', '#ffffff'),
    gridLine: v('--grid-line', '#b8b8b8'),
    gridLineWidth: Number(v('--grid-line-width', '1')) || 1,
    border: v('--border', '#a1a1aa'),
    fg: v('--fg', '#111111'),
    muted: v('--fg-muted', '#3f3f46'),
    accent: v('--accent', '#0b57d0'),
    accent2: v('--accent-2', '#b3261e'),
    good: v('--good', '#146c2e'),
    bad: v('--bad', '#b3261e'),
    axisU: v('--axis-u', '#c62828'),
    axisV: v('--axis-v', '#2e7d32'),
    axisW: v('--axis-w', '#1565c0'),
    fontScale: Math.max(0.5, Math.min(4, Number(v('--canvas-font-scale', '1')) || 1)),
    cellContrast: Math.max(0, Math.min(21, Number(v('--cell-min-contrast', '0')) || 0)),
  };
}

// ---------------------------------------------------------------------------------------------------------------
// Sizing.

function screenRatio(): number {
  return typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
}

/** How `fitCanvas` treats the canvas' CSS size. */
export interface FitOptions extends Sizing {
  /** Set style.width and style.height (default), only the height, or neither (CSS sizes the canvas). */
  style?: 'both' | 'height' | 'none';
}

/** What a fitted canvas has: the device pixels per CSS pixel along x and y (they differ by the rounding). */
export interface Fit {
  width: number;
  height: number;
  /** The scale asked for (device pixels per CSS pixel). */
  scale: number;
  sx: number;
  sy: number;
}

/**
 * The app's one devicePixelRatio sizing: sets a canvas' backing store to its CSS size times the screen's ratio
 * (capped by `sizing`), so that it is crisp on a projector and a phone. Only resizes when the size changed.
 */
export function fitCanvas(canvas: HTMLCanvasElement, cssW: number, cssH: number, opts: FitOptions = {}): Fit {
  const scale = canvasScale(screenRatio(), cssW, opts);
  const [w, hgt] = backingSize(cssW, cssH, scale);
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== hgt) canvas.height = hgt;
  const style = opts.style ?? 'both';
  if (style === 'both') canvas.style.width = `${cssW}px`;
  if (style !== 'none') canvas.style.height = `${cssH}px`;
  return { width: w, height: hgt, scale, sx: w / Math.max(1e-9, cssW), sy: hgt / Math.max(1e-9, cssH) };
}

// ---------------------------------------------------------------------------------------------------------------
// Save as PNG.

/** A button that downloads the canvas' current picture as `filename()`. */
export function savePngButton(canvas: HTMLCanvasElement, filename: () => string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'secondary save-png';
  b.textContent = shellMsg.t('savePng');
  b.addEventListener('click', () => {
    canvas.toBlob((blob) => {
      if (blob === null) return;
      const url = URL.createObjectURL(blob);
      const a = document.createElement('a');
      a.href = url;
      a.download = filename();
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    }, 'image/png');
  });
  return b;
}

// ---------------------------------------------------------------------------------------------------------------
// Handles.

/** Captures a pointer; one that is already gone (or a synthetic event's) cannot be, and that is harmless. */
function capture(el: Element, pointerId: number): void {
  try {
    el.setPointerCapture?.(pointerId);
  } catch {
    // InvalidPointerId: nothing to capture.
  }
}

interface ButtonInput {
  /** An arrow (or Page) key: the key, and whether Shift was held. Returns whether it used the key. */
  onKey: (key: string, shift: boolean) => boolean;
  /** A drag's pointer, in client pixels. */
  onDrag: (clientX: number, clientY: number) => void;
}

/**
 * Wires a handle button: pointer capture while dragged (mouse, pen, touch), focus on press so the keys follow,
 * keys that move it. The one place a handle's input is written.
 */
function wireHandle(b: HTMLButtonElement, input: ButtonInput): void {
  b.addEventListener('keydown', (e) => {
    if (!input.onKey(e.key, e.shiftKey)) return;
    e.preventDefault();
    e.stopPropagation();
  });
  let pointer: number | null = null;
  b.addEventListener('pointerdown', (e) => {
    pointer = e.pointerId;
    capture(b, e.pointerId);
    b.focus();
    e.preventDefault();
  });
  // Pointer moves come faster than frames: only the last one before each frame is applied (one redraw per frame).
  const move = coalesced((x: number, y: number) => input.onDrag(x, y));
  b.addEventListener('pointermove', (e) => {
    if (pointer === e.pointerId) move.push(e.clientX, e.clientY);
  });
  const end = (): void => {
    move.flush();
    pointer = null;
  };
  b.addEventListener('pointerup', end);
  b.addEventListener('pointercancel', end);
}

/**
 * A pointer-move handler that runs at most once per animation frame, with the latest position; `flush` runs a
 * pending move at once (on pointer up, so the last position is never lost).
 */
function coalesced(apply: (x: number, y: number) => void): {
  push(x: number, y: number): void;
  flush(): void;
} {
  let px = 0;
  let py = 0;
  let frame: number | null = null;
  const run = (): void => {
    frame = null;
    apply(px, py);
  };
  return {
    push(x, y) {
      px = x;
      py = y;
      if (frame === null) frame = requestAnimationFrame(run);
    },
    flush() {
      if (frame === null) return;
      cancelAnimationFrame(frame);
      run();
    },
  };
}

function handleButton(className: string, describedBy: string | undefined): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = className;
  if (describedBy !== undefined) b.setAttribute('aria-describedby', describedBy);
  return b;
}

/** A handle as data: where it is (figure coordinates, 2 or 3 numbers), what it is called, how far a key moves it. */
export interface SurfaceHandle {
  id: string;
  pos: readonly number[];
  label: string;
  /** Key step in figure units (the surface's `keyStep` when left out); Shift moves `bigStep` times as far. */
  step?: number;
  /** Extra classes for the handle's look (e.g. 'ink-accent'). */
  className?: string;
  title?: string;
}

let nextHelp = 0;

interface SurfaceOptions {
  /** The canvas' accessible name (what it shows; the live region says the details). */
  label: string;
  /** Wrapper class (the look and the layout); the wrapper also has 'figure-surface'. */
  className?: string;
  canvasClass?: string;
  /** The handles' base class. */
  handleClass?: string;
  /** How the keys move a handle: a sentence for screen readers (aria-describedby). */
  handleHelp?: string;
  keyStep?: number;
  /** Shift multiplies the key step by this. */
  bigStep?: number;
  keys?: KeyMap;
  /** The PNG's file name; false: no save button (a figure that is a copy of another). */
  png?: (() => string) | false;
  /** A figure position -> CSS px over the canvas, or null to hide the handle (behind a camera). */
  toCss: (pos: readonly number[]) => readonly number[] | null;
  /** A drag's pointer (CSS px relative to the canvas) -> the handle's new figure position, or null. */
  fromCss: (px: number, py: number, handle: SurfaceHandle) => number[] | null;
  /** Snaps, clamps or rounds a proposed position. */
  constrain?: (pos: number[], handle: SurfaceHandle) => number[];
  onHandleMove?: (id: string, pos: number[]) => void;
  /** Draws the figure again (resize, theme). */
  redraw: () => void;
  /** A drag on the canvas (not on a handle), CSS px relative to the canvas. */
  onCanvasDrag?: (phase: 'down' | 'move' | 'up', px: number, py: number, e: PointerEvent) => void;
  /** A key on the focused canvas; returns whether it used it. Makes the canvas focusable. */
  onCanvasKey?: (e: KeyboardEvent) => boolean;
  /** Zoom by a factor (> 1 magnifies): +/− on the canvas, Ctrl+wheel, two-finger pinch. */
  onZoom?: (factor: number) => void;
}

/** One frame to draw: the context in CSS pixels, the device scale, the palette read for this frame. */
export interface Frame {
  ctx: CanvasRenderingContext2D;
  fit: Fit;
  palette: Palette;
}

export class FigureSurface {
  readonly el: HTMLDivElement;
  readonly canvas: HTMLCanvasElement;
  /** The layer the handles sit in: over the canvas, its origin the canvas' top-left corner. */
  readonly layer: HTMLDivElement;
  readonly saveButton: HTMLButtonElement | null;
  /** The palette of the last frame (read again by every `frame`). */
  palette: Palette | null = null;
  private handles: SurfaceHandle[] = [];
  private readonly buttons = new Map<string, HTMLButtonElement>();
  private readonly helpId: string | undefined;
  private readonly ro: ResizeObserver | null;
  private lastWidth = -1;
  private readonly onTheme = (): void => this.opts.redraw();
  /** Touch points on the canvas, for the pinch. */
  private readonly touches = new Map<number, { x: number; y: number }>();
  private pinchSpan = 0;
  private dragPointer: number | null = null;

  constructor(private readonly opts: SurfaceOptions) {
    this.canvas = document.createElement('canvas');
    if (opts.canvasClass !== undefined) this.canvas.className = opts.canvasClass;
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', opts.label);
    this.layer = document.createElement('div');
    this.layer.className = 'surface-handles';
    this.el = document.createElement('div');
    this.el.className = `figure-surface ${opts.className ?? ''}`.trim();
    this.el.append(this.canvas, this.layer);
    if (opts.handleHelp !== undefined && opts.handleHelp !== '') {
      nextHelp += 1;
      this.helpId = `surface-help-${nextHelp}`;
      const help = document.createElement('p');
      help.id = this.helpId;
      help.className = 'visually-hidden';
      help.textContent = opts.handleHelp;
      this.el.append(help);
    }
    this.saveButton =
      opts.png === false ? null : savePngButton(this.canvas, opts.png ?? (() => 'figure.png'));
    if (this.saveButton !== null) {
      const tools = document.createElement('div');
      tools.className = 'figure-tools';
      tools.append(this.saveButton);
      this.el.append(tools);
    }
    this.wireCanvas();
    window.addEventListener('cgc-theme', this.onTheme);
    // Redraw only when the width changed: a redraw may set the canvas' height, which must not feed back.
    this.ro =
      typeof ResizeObserver === 'function'
        ? new ResizeObserver(() => {
            if (this.el.clientWidth !== this.lastWidth) opts.redraw();
          })
        : null;
    this.ro?.observe(this.el);
  }

  /** The width the figure may take (CSS px), or `fallback` before the wrapper is laid out. */
  width(fallback = 480): number {
    const w = this.el.clientWidth;
    this.lastWidth = w;
    return w > 0 ? w : fallback;
  }

  /**
   * Starts a frame: fits the canvas to `cssW × cssH`, reads the palette, sets the context to CSS pixels. Null
   * where the canvas has no 2D context.
   */
  frame(cssW: number, cssH: number, fitOpts: FitOptions = {}): Frame | null {
    const fit = fitCanvas(this.canvas, cssW, cssH, fitOpts);
    const palette = readPalette(this.el);
    this.palette = palette;
    const ctx = this.canvas.getContext('2d');
    if (ctx === null) return null;
    ctx.setTransform(fit.sx, 0, 0, fit.sy, 0, 0);
    return { ctx, fit, palette };
  }

  /** Replaces the handles; their buttons are kept by id, so focus survives a drag or a key move. */
  setHandles(handles: SurfaceHandle[]): void {
    this.handles = handles;
    const keep = new Set(handles.map((hd) => hd.id));
    for (const [id, b] of this.buttons) {
      if (!keep.has(id)) {
        b.remove();
        this.buttons.delete(id);
      }
    }
    for (const hd of handles) {
      let b = this.buttons.get(hd.id);
      if (b === undefined) {
        b = this.makeButton(hd.id);
        this.buttons.set(hd.id, b);
        this.layer.append(b);
      }
      const cls = `${this.opts.handleClass ?? 'surface-handle'} ${hd.className ?? ''}`.trim();
      if (b.className !== cls) b.className = cls;
      if (b.getAttribute('aria-label') !== hd.label) b.setAttribute('aria-label', hd.label);
      if (hd.title !== undefined) b.title = hd.title;
    }
    this.placeHandles();
  }

  handle(id: string): SurfaceHandle | undefined {
    return this.handles.find((hd) => hd.id === id);
  }

  /** The button of a handle (for a view that marks one as selected). */
  button(id: string): HTMLButtonElement | undefined {
    return this.buttons.get(id);
  }

  /** Puts every handle's button where its position maps to now (after a redraw changed the mapping). */
  placeHandles(): void {
    for (const hd of this.handles) {
      const b = this.buttons.get(hd.id);
      if (b === undefined) continue;
      const at = this.opts.toCss(hd.pos);
      b.hidden = at === null;
      if (at === null) continue;
      b.style.left = `${at[0] ?? 0}px`;
      b.style.top = `${at[1] ?? 0}px`;
    }
  }

  private makeButton(id: string): HTMLButtonElement {
    const b = handleButton(this.opts.handleClass ?? 'surface-handle', this.helpId);
    b.dataset.handle = id;
    wireHandle(b, {
      onKey: (key, shift) => {
        const hd = this.handle(id);
        if (hd === undefined) return false;
        const step = hd.step ?? this.opts.keyStep ?? 1;
        const next = keyMove(hd.pos, key, shift, step, this.opts.bigStep ?? 5, this.opts.keys);
        if (next === null) return false;
        this.propose(hd, next);
        return true;
      },
      onDrag: (cx, cy) => {
        const hd = this.handle(id);
        if (hd === undefined) return;
        const r = this.canvas.getBoundingClientRect();
        const next = this.opts.fromCss(cx - r.left, cy - r.top, hd);
        if (next !== null) this.propose(hd, next);
      },
    });
    return b;
  }

  private propose(hd: SurfaceHandle, pos: number[]): void {
    const next = this.opts.constrain?.(pos, hd) ?? pos;
    if (!next.every(Number.isFinite)) return;
    if (next.length === hd.pos.length && next.every((v, i) => v === hd.pos[i])) return;
    this.opts.onHandleMove?.(hd.id, next);
  }

  private wireCanvas(): void {
    const { onCanvasDrag, onCanvasKey, onZoom } = this.opts;
    const c = this.canvas;
    if (onCanvasKey !== undefined || onZoom !== undefined) {
      c.tabIndex = 0;
      c.addEventListener('keydown', (e) => {
        const f = onZoom !== undefined ? zoomKeyFactor(e.key) : null;
        if (f !== null) onZoom?.(f);
        else if (onCanvasKey?.(e) !== true) return;
        e.preventDefault();
        e.stopPropagation();
      });
    }
    if (onZoom !== undefined) {
      // Ctrl + wheel zooms; a plain wheel keeps scrolling the page.
      c.addEventListener(
        'wheel',
        (e) => {
          if (!e.ctrlKey && !e.metaKey) return;
          e.preventDefault();
          onZoom(wheelZoomFactor(e.deltaY));
        },
        { passive: false },
      );
    }
    if (onCanvasDrag === undefined && onZoom === undefined) return;
    const local = (e: PointerEvent): [number, number] => {
      const r = c.getBoundingClientRect();
      return [e.clientX - r.left, e.clientY - r.top];
    };
    let lastMove: PointerEvent | null = null;
    const dragMove = coalesced(() => {
      const e = lastMove;
      lastMove = null;
      if (e !== null && this.dragPointer === e.pointerId) onCanvasDrag?.('move', ...local(e), e);
    });
    c.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      if (e.pointerType === 'touch') this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      capture(c, e.pointerId);
      if (onZoom !== undefined && this.touches.size === 2) {
        // A second finger: pinch instead of dragging.
        if (this.dragPointer !== null) onCanvasDrag?.('up', ...local(e), e);
        this.dragPointer = null;
        this.pinchSpan = this.span();
        return;
      }
      if (this.touches.size > 2 || onCanvasDrag === undefined) return;
      this.dragPointer = e.pointerId;
      onCanvasDrag('down', ...local(e), e);
    });
    c.addEventListener('pointermove', (e) => {
      const t = this.touches.get(e.pointerId);
      if (t !== undefined) {
        t.x = e.clientX;
        t.y = e.clientY;
      }
      if (this.touches.size === 2 && this.pinchSpan > 0 && t !== undefined) {
        const span = this.span();
        if (span > 0) onZoom?.(span / this.pinchSpan);
        this.pinchSpan = span;
        return;
      }
      if (this.dragPointer === e.pointerId) {
        // One drag step per frame, with the latest position (the moves in between are not drawn anyway).
        lastMove = e;
        dragMove.push(0, 0);
      }
    });
    const end = (e: PointerEvent): void => {
      this.touches.delete(e.pointerId);
      if (this.touches.size < 2) this.pinchSpan = 0;
      if (this.dragPointer !== e.pointerId) return;
      dragMove.flush();
      this.dragPointer = null;
      onCanvasDrag?.('up', ...local(e), e);
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
  }

  private span(): number {
    const [a, b] = [...this.touches.values()];
    return a === undefined || b === undefined ? 0 : Math.hypot(a.x - b.x, a.y - b.y);
  }

  destroy(): void {
    this.ro?.disconnect();
    window.removeEventListener('cgc-theme', this.onTheme);
  }
}

// ---------------------------------------------------------------------------------------------------------------
// A free handle over any positioned element (an SVG plot): the same input as the surface's handles.

interface DragHandleOptions {
  /** The accessible name (updated with `setLabel`). */
  label: string;
  /** Id of an element that explains the keys (aria-describedby). */
  describedBy?: string;
  /** A drag: the pointer's position as fractions (0..1) of the container's width and height, y down. */
  onDrag: (fx: number, fy: number) => void;
  /** An arrow key: dx, dy in {−1, 0, 1} (dy = +1 is up), big with Shift. */
  onKey: (dx: number, dy: number, big: boolean) => void;
  /** Extra class (the look: 'grid-handle' plus this). */
  className?: string;
}

export class DragHandle {
  readonly el: HTMLButtonElement;

  constructor(
    private readonly container: HTMLElement,
    opts: DragHandleOptions,
  ) {
    this.el = handleButton(`grid-handle drag-handle ${opts.className ?? ''}`.trim(), opts.describedBy);
    this.el.setAttribute('aria-label', opts.label);
    container.append(this.el);
    wireHandle(this.el, {
      onKey: (key, shift) => {
        const d = keyMove([0, 0], key, false, 1, 1);
        if (d === null) return false;
        opts.onKey(d[0] ?? 0, d[1] ?? 0, shift);
        return true;
      },
      onDrag: (cx, cy) => {
        const r = this.container.getBoundingClientRect();
        if (r.width <= 0 || r.height <= 0) return;
        opts.onDrag((cx - r.left) / r.width, (cy - r.top) / r.height);
      },
    });
  }

  /** Places the handle's centre at fractions of the container (clamped to it). */
  place(fx: number, fy: number): void {
    const c = (v: number): number => (Number.isFinite(v) ? clamp(v, 0, 1) : 0.5);
    this.el.style.left = `${(c(fx) * 100).toFixed(3)}%`;
    this.el.style.top = `${(c(fy) * 100).toFixed(3)}%`;
  }

  setLabel(label: string): void {
    if (this.el.getAttribute('aria-label') !== label) this.el.setAttribute('aria-label', label);
  }
}
