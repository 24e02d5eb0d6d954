// A 3D view for widgets: an orbiting camera, the software pipeline's image, 2D overlays (lines, arrows, labels) and draggable 3D handles.
import type { ReadonlyVec3 } from 'gl-matrix';
import { lookAt, perspective } from '../../core';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { projectPoint, projectSegment, type Camera } from '../../render/pipeline';
import { drawLabel, labelWidth, placeLabels } from '../../render/labels';
import { present } from '../../render/present';
import { parseColor } from '../../render/scene2d';
import {
  canvasFont,
  FigureSurface,
  inkOf,
  round2,
  SOFTWARE_FRAME,
  SPACE_KEYS,
  type Ink,
  type Palette,
} from '../../render/surface';
import './view3d.css';

export type { Ink } from '../../render/surface';
export type V3 = [number, number, number];

export interface Handle3 {
  id: string;
  pos: V3;
  label: string;
  ink: Ink;
}

/** Draws world-space lines and labels over the rendered image (CSS pixels). */
export interface Overlay {
  line(a: ReadonlyVec3, b: ReadonlyVec3, ink: Ink, dashed?: boolean, width?: number): void;
  arrow(from: ReadonlyVec3, to: ReadonlyVec3, ink: Ink, label?: string): void;
  label(p: ReadonlyVec3, text: string, ink: Ink): void;
  dot(p: ReadonlyVec3, ink: Ink, r?: number): void;
}

const FALLBACK_BG = { r: 0.95, g: 0.95, b: 0.96, a: 1 };

/** A CSS colour (hex or rgb(), as the palette resolves) as the framebuffer's packed value (the background). */
function packedCss(raw: string): number {
  const c = parseColor(raw, FALLBACK_BG);
  return packColor(c.r, c.g, c.b);
}

interface View3DOptions {
  label: string;
  /** Help text for the handles (keyboard). */
  handleHelp: string;
  /** Fixed camera instead of the orbit (the camera's own image). */
  fixed?: boolean;
  yaw?: number;
  pitch?: number;
  dist?: number;
  center?: V3;
  aspect?: number;
  /** The file name for "Save as PNG". */
  png?: () => string;
}

/**
 * A canvas with the pipeline's image and overlays. `draw(fb, camera, overlay)` paints one frame; `camera`
 * is the orbit camera (or, with `fixed`, the one set by setCamera). Handles are focusable buttons over the
 * canvas: drag them (pointer) in the plane facing the viewer, or move them with the arrow keys (x, z) and
 * Page Up / Page Down (y); Shift moves ten times as far. Dragging the background orbits.
 */
export class View3D {
  readonly el: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly surface: FigureSurface;
  private fb: Framebuffer | null = null;
  private yaw: number;
  private pitch: number;
  private dist: number;
  private readonly center: V3;
  private readonly aspect: number;
  private fixedCamera: Camera | null = null;
  /** The camera of the last frame (where the handles are placed). */
  private cam: Camera | null = null;
  private cssW = 320;
  private cssH = 240;
  private orbit: { x: number; y: number; yaw: number; pitch: number } | null = null;
  /** The start distance: zoom stays within a quarter and four times it. */
  private readonly dist0: number;
  draw: (fb: Framebuffer, camera: Camera, overlay: Overlay) => void = () => {};
  onHandleMove: (id: string, pos: V3) => void = () => {};

  constructor(private readonly opts: View3DOptions) {
    this.yaw = opts.yaw ?? 0.7;
    this.pitch = opts.pitch ?? 0.45;
    this.dist = opts.dist ?? 12;
    this.dist0 = this.dist;
    this.center = opts.center ?? [0, 0, 0];
    this.aspect = opts.aspect ?? 4 / 3;
    const orbiting = opts.fixed !== true;
    this.surface = new FigureSurface({
      label: opts.label,
      className: 'view3d',
      handleClass: 'handle3',
      keyStep: 0.1,
      bigStep: 10,
      keys: SPACE_KEYS,
      png: opts.png ?? (() => 'view-3d.png'),
      toCss: (p) => (this.cam === null ? null : projectPoint(this.cam, p, this.cssW, this.cssH)),
      fromCss: (px, py, hd) => this.unproject(px, py, hd.pos),
      constrain: (p) => p.map(round2),
      onHandleMove: (id, p) => this.onHandleMove(id, [p[0] ?? 0, p[1] ?? 0, p[2] ?? 0]),
      redraw: () => this.redraw(),
      // Dragging the background orbits; arrow keys on the canvas orbit too.
      onCanvasDrag: orbiting ? (phase, px, py) => this.orbitDrag(phase, px, py) : undefined,
      onCanvasKey: orbiting ? (e) => this.orbitKey(e) : undefined,
      onZoom: orbiting ? (f) => this.zoomBy(1 / f) : undefined,
    });
    this.el = this.surface.el;
    this.canvas = this.surface.canvas;
  }

  setCamera(c: Camera | null): void {
    this.fixedCamera = c;
  }

  /** The orbit camera (looking at the centre from yaw/pitch/dist). */
  orbitCamera(): Camera {
    const cp = Math.cos(this.pitch);
    const eye: V3 = [
      this.center[0] + this.dist * cp * Math.sin(this.yaw),
      this.center[1] + this.dist * Math.sin(this.pitch),
      this.center[2] + this.dist * cp * Math.cos(this.yaw),
    ];
    return {
      view: lookAt(eye, this.center, [0, 1, 0]).view,
      projection: perspective(Math.PI / 4, this.aspect, 0.1, 200),
    };
  }

  private camera(): Camera {
    return this.fixedCamera ?? this.orbitCamera();
  }

  setHandles(hs: Handle3[]): void {
    const help = this.opts.handleHelp;
    this.surface.setHandles(
      hs.map((hd) => ({
        id: hd.id,
        pos: hd.pos,
        label: `${hd.label}. ${help}`,
        title: help,
        className: `ink-${hd.ink}`,
      })),
    );
  }

  private orbitKey(e: KeyboardEvent): boolean {
    const s = e.shiftKey ? 0.3 : 0.08;
    if (e.key === 'ArrowLeft') this.yaw -= s;
    else if (e.key === 'ArrowRight') this.yaw += s;
    else if (e.key === 'ArrowUp') this.pitch = Math.min(1.5, this.pitch + s);
    else if (e.key === 'ArrowDown') this.pitch = Math.max(-1.5, this.pitch - s);
    else return false;
    this.redraw();
    return true;
  }

  private orbitDrag(phase: 'down' | 'move' | 'up', px: number, py: number): void {
    if (phase === 'down') this.orbit = { x: px, y: py, yaw: this.yaw, pitch: this.pitch };
    const o = this.orbit;
    if (o === null) return;
    if (phase === 'up') {
      this.orbit = null;
      return;
    }
    this.yaw = o.yaw - (px - o.x) * 0.01;
    this.pitch = Math.max(-1.5, Math.min(1.5, o.pitch + (py - o.y) * 0.01));
    if (phase === 'move') this.redraw();
  }

  /** Moves the orbit camera nearer (factor < 1) or farther, within a quarter and four times the start. */
  zoomBy(factor: number): void {
    if (!(factor > 0)) return;
    this.setDistance(this.dist * factor);
  }

  /** The orbit camera's distance from the centre, clamped as in zoomBy; redraws unless told not to. */
  setDistance(d: number, redraw = true): void {
    if (!Number.isFinite(d)) return;
    const next = Math.min(this.dist0 * 4, Math.max(this.dist0 / 4, d));
    if (next === this.dist) return;
    this.dist = next;
    if (redraw) this.redraw();
  }

  get distance(): number {
    return this.dist;
  }

  /** The point under CSS pixel (sx, sy) on the plane through `through` that faces the orbit camera. */
  private unproject(sx: number, sy: number, through: readonly number[]): number[] | null {
    const cp = Math.cos(this.pitch);
    const eye: V3 = [
      this.center[0] + this.dist * cp * Math.sin(this.yaw),
      this.center[1] + this.dist * Math.sin(this.pitch),
      this.center[2] + this.dist * cp * Math.cos(this.yaw),
    ];
    const { u, v, w } = lookAt(eye, this.center, [0, 1, 0]);
    const t = Math.tan(Math.PI / 8);
    const nx = ((sx / this.cssW) * 2 - 1) * t * this.aspect;
    const ny = (1 - (sy / this.cssH) * 2) * t;
    const d = [0, 1, 2].map((k) => -(w[k] ?? 0) + nx * (u[k] ?? 0) + ny * (v[k] ?? 0));
    // Plane through `through` with normal w: (eye + s d - through) · w = 0.
    const den = d.reduce((acc, dk, k) => acc + dk * (w[k] ?? 0), 0);
    if (Math.abs(den) < 1e-9) return null;
    const s = [0, 1, 2].reduce((acc, k) => acc + ((through[k] ?? 0) - (eye[k] ?? 0)) * (w[k] ?? 0), 0) / den;
    return [0, 1, 2].map((k) => (eye[k] ?? 0) + s * (d[k] ?? 0));
  }

  redraw(): void {
    this.cssW = Math.max(120, this.surface.width(480));
    this.cssH = this.cssW / this.aspect;
    // The canvas keeps its aspect through CSS (width 100%, height auto); a software frame caps the scale.
    const f = this.surface.frame(this.cssW, this.cssH, { ...SOFTWARE_FRAME, style: 'none' });
    const W = this.canvas.width;
    const H = this.canvas.height;
    if (this.fb === null || this.fb.width !== W || this.fb.height !== H) this.fb = new Framebuffer(W, H);
    const fb = this.fb;
    const pal: Palette | null = f?.palette ?? null;
    fb.clear(packedCss(pal?.bg2 ?? '#f3f4f6'));
    const colour = (i: Ink): string => (pal === null ? '#000' : inkOf(pal, i));
    const cam = this.camera();
    const ctx = f?.ctx ?? null;
    this.cam = cam;
    const overlayCalls: Array<(c: CanvasRenderingContext2D) => void> = [];
    // Labels are placed together after the overlays, so that none sits on another (render/labels).
    const labels: { text: string; x: number; y: number; ink: Ink; px: number; weight: string }[] = [];
    const seg = (a: ReadonlyVec3, b: ReadonlyVec3) => projectSegment(cam, a, b, this.cssW, this.cssH);
    const pt = (p: ReadonlyVec3) => projectPoint(cam, p, this.cssW, this.cssH);
    const overlay: Overlay = {
      line: (a, b, ink, dashed = false, width = 1.5) => {
        const s = seg(a, b);
        if (s === null) return;
        overlayCalls.push((c) => {
          c.strokeStyle = colour(ink);
          c.lineWidth = width;
          c.setLineDash(dashed ? [5, 4] : []);
          c.beginPath();
          c.moveTo(s[0] + 0.5, s[1] + 0.5);
          c.lineTo(s[2] + 0.5, s[3] + 0.5);
          c.stroke();
        });
      },
      arrow: (from, to, ink, label) => {
        const s = seg(from, to);
        if (s === null) return;
        overlayCalls.push((c) => {
          const col = colour(ink);
          c.strokeStyle = col;
          c.fillStyle = col;
          c.lineWidth = 2.5;
          c.setLineDash([]);
          c.beginPath();
          c.moveTo(s[0] + 0.5, s[1] + 0.5);
          c.lineTo(s[2] + 0.5, s[3] + 0.5);
          c.stroke();
          const ang = Math.atan2(s[3] - s[1], s[2] - s[0]);
          c.beginPath();
          c.moveTo(s[2] + 0.5, s[3] + 0.5);
          c.lineTo(s[2] + 0.5 - 10 * Math.cos(ang - 0.4), s[3] + 0.5 - 10 * Math.sin(ang - 0.4));
          c.lineTo(s[2] + 0.5 - 10 * Math.cos(ang + 0.4), s[3] + 0.5 - 10 * Math.sin(ang + 0.4));
          c.closePath();
          c.fill();
          if (label !== undefined)
            labels.push({ text: label, x: s[2], y: s[3], ink, px: 14, weight: 'bold' });
        });
      },
      label: (p, text, ink) => {
        const s = pt(p);
        if (s === null) return;
        labels.push({ text, x: s[0], y: s[1], ink, px: 13, weight: '' });
      },
      dot: (p, ink, r = 4) => {
        const s = pt(p);
        if (s === null) return;
        overlayCalls.push((c) => {
          c.fillStyle = colour(ink);
          c.beginPath();
          c.arc(s[0] + 0.5, s[1] + 0.5, r, 0, 2 * Math.PI);
          c.fill();
        });
      },
    };
    this.draw(fb, cam, overlay);
    if (ctx === null) return;
    present(ctx, fb);
    for (const fn of overlayCalls) fn(ctx);
    if (pal !== null) this.drawLabels(ctx, pal, labels);
    this.surface.placeHandles();
  }

  private drawLabels(
    ctx: CanvasRenderingContext2D,
    pal: Palette,
    labels: readonly { text: string; x: number; y: number; ink: Ink; px: number; weight: string }[],
  ): void {
    const n = labels.length;
    if (n === 0) return;
    const fonts = labels.map((l) => canvasFont(pal, l.px, l.weight));
    const subs = labels.map((l) => canvasFont(pal, l.px * 0.72, l.weight));
    const heights = labels.map((l) => Math.round(l.px * pal.fontScale) * 1.15);
    const widths = labels.map((l, i) => labelWidth(ctx, l.text, fonts[i] ?? '', subs[i] ?? ''));
    const xs: number[] = [];
    const ys: number[] = [];
    placeLabels(
      n,
      labels.map((l) => l.x),
      labels.map((l) => l.y),
      widths,
      heights,
      labels.map(() => 6),
      { ax: [], ay: [], n: 0 },
      4,
      this.cssW,
      this.cssH,
      xs,
      ys,
    );
    labels.forEach((l, i) => {
      const px = Math.round(l.px * pal.fontScale);
      drawLabel(
        ctx,
        l.text,
        xs[i] ?? 0,
        ys[i] ?? 0,
        px,
        fonts[i] ?? '',
        subs[i] ?? '',
        inkOf(pal, l.ink),
        pal.bg2,
      );
    });
  }

  destroy(): void {
    this.surface.destroy();
  }
}
