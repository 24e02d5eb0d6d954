// A 3D view for widgets: an orbiting camera, the software pipeline's image, 2D overlays (lines, arrows, labels) and draggable 3D handles.
import type { ReadonlyVec3 } from 'gl-matrix';
import { lookAt, perspective } from '../../core';
import { Framebuffer, packColor } from '../../render/framebuffer';
import { projectPoint, projectSegment, type Camera } from '../../render/pipeline';
import { present } from '../../render/present';
import { h } from './dom';
import './view3d.css';

export type V3 = [number, number, number];
export type Ink = 'fg' | 'muted' | 'accent' | 'accent2' | 'good' | 'u' | 'v' | 'w';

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

function cssVar(name: string, fallback: string): string {
  const v = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return v === '' ? fallback : v;
}

export function inkColor(ink: Ink): string {
  switch (ink) {
    case 'fg':
      return cssVar('--fg', '#111111');
    case 'muted':
      return cssVar('--fg-muted', '#3f3f46');
    case 'accent':
      return cssVar('--accent', '#0b57d0');
    case 'accent2':
      return cssVar('--accent-2', '#b3261e');
    case 'good':
      return cssVar('--good', '#146c2e');
    case 'u':
      return cssVar('--axis-u', '#c62828');
    case 'v':
      return cssVar('--axis-v', '#2e7d32');
    case 'w':
      return cssVar('--axis-w', '#1565c0');
  }
}

/** The background colour of the 3D views as the framebuffer's packed value. */
export function backgroundPacked(): number {
  const raw = cssVar('--bg-2', '#f3f4f6');
  // The minifier shortens #111111 to #111: expand the three-digit form first.
  const s = /^#[0-9a-f]{3}$/i.test(raw) ? `#${[...raw.slice(1)].map((c) => c + c).join('')}` : raw;
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(s);
  if (m === null) return packColor(0.95, 0.95, 0.96);
  return packColor(
    parseInt(m[1] ?? '0', 16) / 255,
    parseInt(m[2] ?? '0', 16) / 255,
    parseInt(m[3] ?? '0', 16) / 255,
  );
}

/** Device pixels per CSS pixel for a canvas this wide: the screen's ratio, capped so a frame stays cheap. */
export function backingScale(cssW: number): number {
  const dpr = typeof devicePixelRatio === 'number' && devicePixelRatio > 0 ? devicePixelRatio : 1;
  return Math.max(0.25, Math.min(dpr, 2, 1600 / cssW));
}

export interface View3DOptions {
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
  private fb: Framebuffer | null = null;
  private yaw: number;
  private pitch: number;
  private dist: number;
  private readonly center: V3;
  private readonly aspect: number;
  private handles: Handle3[] = [];
  private readonly layer: HTMLElement;
  private buttons = new Map<string, HTMLButtonElement>();
  private fixedCamera: Camera | null = null;
  private cssW = 320;
  private cssH = 240;
  private drag: {
    id: string | null;
    x: number;
    y: number;
    yaw: number;
    pitch: number;
    pointer: number;
  } | null = null;
  /** Touch points on the canvas, for the two-finger pinch (zoom). */
  private readonly touches = new Map<number, { x: number; y: number }>();
  private pinch: { span: number; dist: number } | null = null;
  /** The start distance: zoom stays within a quarter and four times it. */
  private readonly dist0: number;
  private readonly ro: ResizeObserver | null;
  private readonly onTheme = (): void => this.redraw();
  draw: (fb: Framebuffer, camera: Camera, overlay: Overlay) => void = () => {};
  onHandleMove: (id: string, pos: V3) => void = () => {};

  constructor(private readonly opts: View3DOptions) {
    this.yaw = opts.yaw ?? 0.7;
    this.pitch = opts.pitch ?? 0.45;
    this.dist = opts.dist ?? 12;
    this.dist0 = this.dist;
    this.center = opts.center ?? [0, 0, 0];
    this.aspect = opts.aspect ?? 4 / 3;
    this.canvas = h('canvas', {
      role: 'img',
      'aria-label': opts.label,
      tabindex: opts.fixed === true ? undefined : 0,
    });
    this.layer = h('div', { class: 'view3d-handles' });
    this.el = h('div', { class: 'view3d' }, this.canvas, this.layer);
    if (opts.fixed !== true) {
      this.canvas.addEventListener('pointerdown', (e) => this.down(e, null));
      this.canvas.addEventListener('keydown', (e) => this.orbitKey(e));
      // Ctrl + wheel (a trackpad's pinch arrives so too) zooms; a plain wheel keeps scrolling the page.
      this.canvas.addEventListener(
        'wheel',
        (e) => {
          if (!e.ctrlKey && !e.metaKey) return;
          e.preventDefault();
          this.zoomBy(Math.exp(e.deltaY * 0.002));
        },
        { passive: false },
      );
    }
    this.canvas.addEventListener('pointermove', (e) => this.move(e));
    this.canvas.addEventListener('pointerup', (e) => this.up(e));
    this.canvas.addEventListener('pointercancel', (e) => this.up(e));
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
        b = h('button', {
          type: 'button',
          class: `handle3 ink-${hd.ink}`,
          'data-handle': hd.id,
          title: this.opts.handleHelp,
        });
        const id = hd.id;
        b.addEventListener('pointerdown', (e) => this.down(e, id));
        b.addEventListener('pointermove', (e) => this.move(e));
        b.addEventListener('pointerup', () => (this.drag = null));
        b.addEventListener('keydown', (e) => this.handleKey(e, id));
        this.buttons.set(hd.id, b);
        this.layer.append(b);
      }
      b.setAttribute('aria-label', `${hd.label}. ${this.opts.handleHelp}`);
    }
  }

  private handleKey(e: KeyboardEvent, id: string): void {
    const hd = this.handles.find((x) => x.id === id);
    if (hd === undefined) return;
    const s = e.shiftKey ? 1 : 0.1;
    const p: V3 = [...hd.pos];
    if (e.key === 'ArrowLeft') p[0] -= s;
    else if (e.key === 'ArrowRight') p[0] += s;
    else if (e.key === 'ArrowUp') p[2] -= s;
    else if (e.key === 'ArrowDown') p[2] += s;
    else if (e.key === 'PageUp') p[1] += s;
    else if (e.key === 'PageDown') p[1] -= s;
    else return;
    e.preventDefault();
    e.stopPropagation();
    this.onHandleMove(id, p.map((v) => Math.round(v * 100) / 100) as V3);
  }

  private orbitKey(e: KeyboardEvent): void {
    const s = e.shiftKey ? 0.3 : 0.08;
    if (e.key === 'ArrowLeft') this.yaw -= s;
    else if (e.key === 'ArrowRight') this.yaw += s;
    else if (e.key === 'ArrowUp') this.pitch = Math.min(1.5, this.pitch + s);
    else if (e.key === 'ArrowDown') this.pitch = Math.max(-1.5, this.pitch - s);
    else if (e.key === '+' || e.key === '=') return this.keyZoom(e, 1 / 1.15);
    else if (e.key === '-' || e.key === '_') return this.keyZoom(e, 1.15);
    else return;
    e.preventDefault();
    e.stopPropagation();
    this.redraw();
  }

  private keyZoom(e: KeyboardEvent, factor: number): void {
    e.preventDefault();
    e.stopPropagation();
    this.zoomBy(factor);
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

  private down(e: PointerEvent, id: string | null): void {
    e.preventDefault();
    if (id === null && e.pointerType === 'touch') {
      this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (this.touches.size === 2) {
        // A second finger: pinch instead of orbit.
        this.drag = null;
        this.pinch = { span: this.span(), dist: this.dist };
        (e.currentTarget as Element).setPointerCapture?.(e.pointerId);
        return;
      }
    }
    (e.currentTarget as Element).setPointerCapture?.(e.pointerId);
    this.drag = { id, x: e.clientX, y: e.clientY, yaw: this.yaw, pitch: this.pitch, pointer: e.pointerId };
  }

  private span(): number {
    const [a, b] = [...this.touches.values()];
    return a === undefined || b === undefined ? 0 : Math.hypot(a.x - b.x, a.y - b.y);
  }

  private up(e: PointerEvent): void {
    this.drag = null;
    this.touches.delete(e.pointerId);
    if (this.touches.size < 2) this.pinch = null;
  }

  private move(e: PointerEvent): void {
    const t = this.touches.get(e.pointerId);
    if (t !== undefined) {
      t.x = e.clientX;
      t.y = e.clientY;
      const p = this.pinch;
      if (p !== null) {
        const span = this.span();
        if (span > 0 && p.span > 0) this.setDistance((p.dist * p.span) / span);
        return;
      }
    }
    const d = this.drag;
    if (d === null || d.pointer !== e.pointerId) return;
    if (d.id === null) {
      this.yaw = d.yaw - (e.clientX - d.x) * 0.01;
      this.pitch = Math.max(-1.5, Math.min(1.5, d.pitch + (e.clientY - d.y) * 0.01));
      this.redraw();
      return;
    }
    const hd = this.handles.find((x) => x.id === d.id);
    if (hd === undefined) return;
    const r = this.canvas.getBoundingClientRect();
    const p = this.unproject(e.clientX - r.left, e.clientY - r.top, hd.pos);
    if (p !== null) this.onHandleMove(hd.id, p.map((v) => Math.round(v * 100) / 100) as V3);
  }

  /** The point under CSS pixel (sx, sy) on the plane through `through` that faces the orbit camera. */
  private unproject(sx: number, sy: number, through: V3): V3 | null {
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
    return [0, 1, 2].map((k) => (eye[k] ?? 0) + s * (d[k] ?? 0)) as V3;
  }

  redraw(): void {
    this.cssW = Math.max(120, this.el.clientWidth || 480);
    this.cssH = this.cssW / this.aspect;
    const dpr = backingScale(this.cssW);
    const W = Math.max(1, Math.round(this.cssW * dpr));
    const H = Math.max(1, Math.round(this.cssH * dpr));
    if (this.canvas.width !== W) this.canvas.width = W;
    if (this.canvas.height !== H) this.canvas.height = H;
    if (this.fb === null || this.fb.width !== W || this.fb.height !== H) this.fb = new Framebuffer(W, H);
    const fb = this.fb;
    fb.clear(backgroundPacked());
    const cam = this.camera();
    const ctx = this.canvas.getContext('2d');
    const overlayCalls: Array<(c: CanvasRenderingContext2D) => void> = [];
    const seg = (a: ReadonlyVec3, b: ReadonlyVec3) => projectSegment(cam, a, b, this.cssW, this.cssH);
    const pt = (p: ReadonlyVec3) => projectPoint(cam, p, this.cssW, this.cssH);
    const overlay: Overlay = {
      line: (a, b, ink, dashed = false, width = 1.5) => {
        const s = seg(a, b);
        if (s === null) return;
        overlayCalls.push((c) => {
          c.strokeStyle = inkColor(ink);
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
          const col = inkColor(ink);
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
          if (label !== undefined) {
            c.font = 'bold 14px system-ui, sans-serif';
            c.fillText(label, s[2] + 6, s[3] - 6);
          }
        });
      },
      label: (p, text, ink) => {
        const s = pt(p);
        if (s === null) return;
        overlayCalls.push((c) => {
          c.fillStyle = inkColor(ink);
          c.font = '13px system-ui, sans-serif';
          c.fillText(text, s[0] + 6, s[1] - 6);
        });
      },
      dot: (p, ink, r = 4) => {
        const s = pt(p);
        if (s === null) return;
        overlayCalls.push((c) => {
          c.fillStyle = inkColor(ink);
          c.beginPath();
          c.arc(s[0] + 0.5, s[1] + 0.5, r, 0, 2 * Math.PI);
          c.fill();
        });
      },
    };
    this.draw(fb, cam, overlay);
    if (ctx === null) return;
    present(ctx, fb);
    ctx.save();
    ctx.scale(W / this.cssW, H / this.cssH);
    for (const f of overlayCalls) f(ctx);
    ctx.restore();
    for (const hd of this.handles) {
      const b = this.buttons.get(hd.id);
      const s = pt(hd.pos);
      if (b === undefined) continue;
      b.hidden = s === null;
      if (s !== null) {
        b.style.left = `${s[0]}px`;
        b.style.top = `${s[1]}px`;
      }
    }
  }

  destroy(): void {
    window.removeEventListener('cgc-theme', this.onTheme);
    this.ro?.disconnect();
  }
}
