// The tone-mapping widgets' shared view parts: an HDR picture (tone-mapped bytes) with a draggable probe, the
// log-luminance histogram with the display's range, the curve plot, and the source picker with its file input.
import { Framebuffer } from '../../render/framebuffer';
import { present } from '../../render/present';
import { FigureSurface, type Palette } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { h, replace, uid } from './dom';
import { rich, spoken } from './richtext';
import { Plane2D } from './plane2d';
import { hdrMsg } from './hdr-messages';
import { fileAction, isExrFile, type SourceAction, type SourceState } from './hdr';
import { ParamControls } from './controls';
import type { ParamTable, ParamValues } from '../../services/params';
import './hdr.css';

/** RGBA bytes of a tone-mapped picture, with its size. */
export interface Picture {
  width: number;
  height: number;
  bytes: Uint8ClampedArray;
}

/** A tone-mapped picture on a Plane2D over pixel coordinates (x right, y up), with the probe as a handle. */
export class PictureFigure {
  readonly el: HTMLElement;
  private readonly plane: Plane2D;
  private fb: Framebuffer | null = null;
  private readonly image = document.createElement('canvas');
  private size: [number, number] = [1, 1];
  private marker = true;
  private readonly caption: HTMLElement;
  private title: string;

  constructor(title: string, png: string, onProbe: ((pu: number, pv: number) => void) | null) {
    this.plane = new Plane2D({ x0: 0, x1: 1, y0: 0, y1: 1 }, title, 1, { png: () => png, bigStep: 8 });
    this.plane.onHandleMove = (_id, x, y) =>
      onProbe?.(Math.min(1, Math.max(0, x / this.size[0])), Math.min(1, Math.max(0, y / this.size[1])));
    this.plane.onDraw = (g, p) => {
      const [w, hh] = this.size;
      // Smooth when the picture is shrunk on screen; magnified, each pixel stays a square.
      g.imageSmoothingEnabled = p.pxPerUnit < 1;
      g.drawImage(this.image, p.toX(0), p.toY(hh), p.toX(w) - p.toX(0), p.toY(0) - p.toY(hh));
    };
    this.caption = h('figcaption', {}, ...rich(title));
    this.title = title;
    this.el = h('figure', { class: 'hdr-figure' }, this.caption, this.plane.el);
    this.marker = onProbe !== null;
  }

  /** A new caption (a widget whose figures change their role). */
  setTitle(title: string): void {
    if (this.title === title) return;
    this.title = title;
    replace(this.caption, ...rich(title));
  }

  /** Shows the picture; the probe at (u, v) (fractions of the width and height, v up) with its label. */
  render(pic: Picture, pu: number, pv: number, probeLabel: string, label: string): void {
    const { width: w, height: hh } = pic;
    if (this.fb === null || this.fb.width !== w || this.fb.height !== hh) {
      this.fb = new Framebuffer(w, hh);
      this.image.width = w;
      this.image.height = hh;
      this.plane.setWindow({ x0: 0, x1: w, y0: 0, y1: hh });
      this.size = [w, hh];
    }
    this.fb.bytes.set(pic.bytes.subarray(0, w * hh * 4));
    const ctx = this.image.getContext('2d');
    if (ctx !== null) present(ctx, this.fb);
    this.plane.canvas.setAttribute('aria-label', spoken(label));
    if (this.marker) {
      this.plane.setHandles([{ id: 'probe', x: pu * w, y: pv * hh, label: probeLabel }]);
    }
    this.plane.render();
  }

  destroy(): void {
    this.plane.destroy();
  }
}

/** x from log10 L = lo … hi across a plot of width w with margins. */
interface Axis {
  lo: number;
  hi: number;
  left: number;
  right: number;
}

const toPx = (a: Axis, e: number): number => a.left + ((e - a.lo) / (a.hi - a.lo)) * (a.right - a.left);

function decadeTicks(g: CanvasRenderingContext2D, a: Axis, y: number, pal: Palette): void {
  g.fillStyle = pal.muted;
  g.strokeStyle = pal.muted;
  g.font = '12px system-ui, sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'top';
  const step = a.hi - a.lo > 10 ? 2 : 1;
  for (let e = Math.ceil(a.lo); e <= a.hi; e += step) {
    const x = toPx(a, e);
    g.beginPath();
    g.moveTo(x, y);
    g.lineTo(x, y + 4);
    g.stroke();
    g.fillText(fmt(e, 0), x, y + 5);
  }
}

export interface HistogramView {
  lo: number;
  hi: number;
  counts: number[];
  /** The display's luminance range as log10 values, and the probe's log10 L (null: black). */
  dlo: number;
  dhi: number;
  probe: number | null;
}

/** The luminance histogram on a log10 axis with the display range shaded and the probe marked. */
export class HistogramFigure {
  readonly el: HTMLElement;
  private readonly surface: FigureSurface;
  private shown: HistogramView | null = null;

  constructor(png: string) {
    this.surface = new FigureSurface({
      label: hdrMsg.t('histTitle'),
      className: 'hdr-plot',
      png: () => png,
      toCss: () => null,
      fromCss: () => null,
      redraw: () => this.draw(),
    });
    this.el = h(
      'figure',
      { class: 'hdr-figure' },
      h('figcaption', {}, hdrMsg.t('histTitle')),
      this.surface.el,
    );
  }

  render(v: HistogramView): void {
    this.shown = v;
    this.surface.canvas.setAttribute(
      'aria-label',
      hdrMsg.t('histLabel', {
        lo: fmt(v.lo, 1),
        hi: fmt(v.hi, 1),
        dlo: fmt(v.dlo, 2),
        dhi: fmt(v.dhi, 2),
        p: v.probe === null ? '−∞' : fmt(v.probe, 2),
      }),
    );
    this.draw();
  }

  private draw(): void {
    const v = this.shown;
    if (v === null) return;
    const w = this.surface.width(480);
    const hh = 170;
    const f = this.surface.frame(w, hh);
    if (f === null) return;
    const g = f.ctx;
    const pal = f.palette;
    g.fillStyle = pal.bg;
    g.fillRect(0, 0, w, hh);
    const a: Axis = { lo: v.lo, hi: v.hi, left: 10, right: w - 10 };
    const base = hh - 30;
    const top = 14;
    // The display's range as a band.
    const x0 = Math.max(a.left, toPx(a, v.dlo));
    const x1 = Math.min(a.right, toPx(a, v.dhi));
    if (x1 > x0) {
      g.fillStyle = pal.bg2;
      g.fillRect(x0, top - 10, x1 - x0, base - top + 10);
      g.strokeStyle = pal.good;
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(x0, top - 10);
      g.lineTo(x0, base);
      g.moveTo(x1, top - 10);
      g.lineTo(x1, base);
      g.stroke();
      g.fillStyle = pal.good;
      g.font = '12px system-ui, sans-serif';
      g.textAlign = 'center';
      g.textBaseline = 'top';
      g.fillText(hdrMsg.t('displayBand'), (x0 + x1) / 2, top - 9);
    }
    const max = Math.max(1, ...v.counts);
    const bw = (a.right - a.left) / v.counts.length;
    g.fillStyle = pal.accent;
    v.counts.forEach((c, i) => {
      if (c === 0) return;
      const bh = ((base - top - 6) * Math.sqrt(c)) / Math.sqrt(max);
      g.fillRect(a.left + i * bw, base - bh, Math.max(1, bw - 1), bh);
    });
    g.strokeStyle = pal.fg;
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(a.left, base);
    g.lineTo(a.right, base);
    g.stroke();
    decadeTicks(g, a, base, pal);
    g.textAlign = 'right';
    g.fillText(hdrMsg.t('histAxis'), a.right, base + 16);
    if (v.probe !== null && v.probe >= v.lo && v.probe <= v.hi) {
      const x = toPx(a, v.probe);
      g.strokeStyle = pal.accent2;
      g.lineWidth = 2;
      g.setLineDash([4, 3]);
      g.beginPath();
      g.moveTo(x, top);
      g.lineTo(x, base);
      g.stroke();
      g.setLineDash([]);
    }
  }

  destroy(): void {
    this.surface.destroy();
  }
}

export interface CurveLine {
  /** (log10 L, display value) pairs. */
  points: readonly (readonly [number, number])[];
  ink: 'accent' | 'accent2' | 'muted' | 'good';
  dashed: boolean;
}

export interface CurveView {
  lo: number;
  hi: number;
  lines: CurveLine[];
  /** The probe on the main curve (null: black). */
  probe: readonly [number, number] | null;
  label: string;
}

/** Tone curves: log10 L in, display value (0 … 1) out. */
export class CurveFigure {
  readonly el: HTMLElement;
  private readonly surface: FigureSurface;
  private shown: CurveView | null = null;

  constructor(title: string, png: string) {
    this.surface = new FigureSurface({
      label: title,
      className: 'hdr-plot',
      png: () => png,
      toCss: () => null,
      fromCss: () => null,
      redraw: () => this.draw(),
    });
    this.el = h('figure', { class: 'hdr-figure' }, h('figcaption', {}, title), this.surface.el);
  }

  render(v: CurveView): void {
    this.shown = v;
    this.surface.canvas.setAttribute('aria-label', v.label);
    this.draw();
  }

  private draw(): void {
    const v = this.shown;
    if (v === null) return;
    const w = this.surface.width(480);
    const hh = Math.round(Math.min(280, Math.max(180, w * 0.55)));
    const f = this.surface.frame(w, hh);
    if (f === null) return;
    const g = f.ctx;
    const pal = f.palette;
    g.fillStyle = pal.bg;
    g.fillRect(0, 0, w, hh);
    const a: Axis = { lo: v.lo, hi: v.hi, left: 40, right: w - 10 };
    const top = 10;
    const base = hh - 36;
    const py = (d: number): number => base - d * (base - top);
    g.strokeStyle = pal.gridLine;
    g.lineWidth = 0.5;
    g.beginPath();
    for (const d of [0.25, 0.5, 0.75, 1]) {
      g.moveTo(a.left, py(d));
      g.lineTo(a.right, py(d));
    }
    g.stroke();
    g.strokeStyle = pal.fg;
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(a.left, top);
    g.lineTo(a.left, base);
    g.lineTo(a.right, base);
    g.stroke();
    g.fillStyle = pal.muted;
    g.font = '12px system-ui, sans-serif';
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const d of [0, 0.5, 1]) g.fillText(fmt(d, 1), a.left - 4, py(d));
    decadeTicks(g, a, base, pal);
    g.textAlign = 'right';
    g.textBaseline = 'top';
    g.fillText(hdrMsg.t('curveAxisX'), a.right, base + 18);
    g.textAlign = 'left';
    g.fillText(hdrMsg.t('curveAxisY'), a.left + 4, top);
    const inks: Record<CurveLine['ink'], string> = {
      accent: pal.accent,
      accent2: pal.accent2,
      muted: pal.muted,
      good: pal.good,
    };
    for (const line of v.lines) {
      g.strokeStyle = inks[line.ink];
      g.lineWidth = line.dashed ? 1.5 : 2.5;
      g.setLineDash(line.dashed ? [6, 4] : []);
      g.beginPath();
      line.points.forEach(([e, d], i) => {
        const x = toPx(a, e);
        if (i === 0) g.moveTo(x, py(d));
        else g.lineTo(x, py(d));
      });
      g.stroke();
    }
    g.setLineDash([]);
    if (v.probe !== null && v.probe[0] >= v.lo && v.probe[0] <= v.hi) {
      const x = toPx(a, v.probe[0]);
      const y = py(v.probe[1]);
      g.strokeStyle = pal.accent2;
      g.lineWidth = 1;
      g.setLineDash([3, 3]);
      g.beginPath();
      g.moveTo(x, base);
      g.lineTo(x, y);
      g.lineTo(a.left, y);
      g.stroke();
      g.setLineDash([]);
      g.fillStyle = pal.accent2;
      g.beginPath();
      g.arc(x, y, 5, 0, Math.PI * 2);
      g.fill();
    }
  }

  destroy(): void {
    this.surface.destroy();
  }
}

/**
 * The file input (Radiance .hdr, OpenEXR .exr) with its note; the source select and sun slider come from the param
 * controls. Only the last file chosen reaches the widget, and none once the input has left the page.
 */
class FileInput {
  readonly el: HTMLElement;
  private readonly note: HTMLElement;
  private chosen = 0;

  constructor(onFile: (a: SourceAction) => void) {
    const id = uid('hdr');
    const input = h('input', {
      type: 'file',
      id,
      accept: '.hdr,.pic,.rgbe,.exr',
      'aria-describedby': `${id}-hint`,
    });
    const read = (n: number, name: string, bytes: Uint8Array): void => {
      // An .exr is decoded asynchronously: the note says so meanwhile.
      if (isExrFile(name, bytes)) onFile({ type: 'reading', name });
      void fileAction(name, bytes).then((a) => {
        if (n === this.chosen && this.el.isConnected) onFile(a);
      });
    };
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file === undefined) return;
      const n = ++this.chosen;
      void file.arrayBuffer().then(
        (buf) => read(n, file.name, new Uint8Array(buf)),
        () => read(n, file.name, new Uint8Array(0)),
      );
      // The same file again fires "change" again.
      input.value = '';
    });
    this.note = h('p', { class: 'hdr-file-note', role: 'status' });
    this.el = h(
      'div',
      { class: 'hdr-file' },
      h('label', { for: id }, hdrMsg.t('fileLabel')),
      input,
      h('p', { class: 'hint', id: `${id}-hint` }, hdrMsg.t('fileHint')),
      this.note,
    );
  }

  render(s: SourceState): void {
    this.note.textContent = s.fileNote;
    this.note.classList.toggle('bad', s.fileFailed);
  }
}

/** The help line under a picture with a probe. */
export function probeHint(): HTMLElement {
  return h('p', { class: 'hint' }, `${hdrMsg.t('probeHelp')} ${shellMsg.t('handleHelp')}`);
}

/** A widget's own catalogue, looked up by a key made at run time (a missing key shows as itself). */
type Lookup = (key: string) => string;

/**
 * The controls of a tone-mapping widget and its file input: the source's and the sun's labels come from the
 * kit's catalogue, every other label and choice from the widget's own (`own`).
 */
export function hdrControls<T extends ParamTable>(
  params: T,
  own: Lookup,
  values: ParamValues<T>,
  dispatch: (a: { type: 'set'; values: Partial<ParamValues<T>> } | SourceAction) => void,
): { controls: ParamControls<T>; file: FileInput } {
  const kit = (key: string): string => hdrMsg.t(key as Parameters<typeof hdrMsg.t>[0]);
  const controls = new ParamControls(
    params,
    (k) => (k === 'source' || k === 'sun' ? kit(k) : own(k)),
    values,
    (key, value) => dispatch({ type: 'set', values: { [key]: value } as Partial<ParamValues<T>> }),
    (key, c) => (key === 'source' ? kit(`source.${c}`) : own(`${key}.${c}`)),
  );
  const file = new FileInput(dispatch);
  return { controls, file };
}
