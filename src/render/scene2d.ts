// A small 2D scene renderer: world coordinates (y up) into a Framebuffer — filled polygons (even-odd), thick lines,
// arrows and a grid — with scratch buffers at module scope, so a frame allocates nothing.
import { Framebuffer, packColor } from './framebuffer';

/** A float colour with opacity, as the renderer blends it. */
export interface RGBA {
  r: number;
  g: number;
  b: number;
  a: number;
}

const MAX_POINTS = 512;
// Device-pixel coordinates of the polygon being filled, and the crossings of one scanline with its edges.
const devX = new Float64Array(MAX_POINTS);
const devY = new Float64Array(MAX_POINTS);
const cross = new Float64Array(MAX_POINTS);

/** Parses "#rgb", "#rrggbb" or "rgb(r, g, b)" (as CSS variables hold them); anything else gives the fallback. */
export function parseColor(text: string, fallback: RGBA, alpha = 1): RGBA {
  const t = text.trim();
  let m = /^#([0-9a-f]{3})$/i.exec(t);
  if (m?.[1] !== undefined) {
    const s = m[1];
    const v = (i: number): number => parseInt((s[i] ?? '0') + (s[i] ?? '0'), 16) / 255;
    return { r: v(0), g: v(1), b: v(2), a: alpha };
  }
  m = /^#([0-9a-f]{6})$/i.exec(t);
  if (m?.[1] !== undefined) {
    const s = m[1];
    const v = (i: number): number => parseInt(s.slice(i, i + 2), 16) / 255;
    return { r: v(0), g: v(2), b: v(4), a: alpha };
  }
  m = /^rgba?\(\s*(\d+)[\s,]+(\d+)[\s,]+(\d+)/i.exec(t);
  if (m !== null) return { r: Number(m[1]) / 255, g: Number(m[2]) / 255, b: Number(m[3]) / 255, a: alpha };
  return { ...fallback, a: alpha };
}

/** The same colour with another opacity. */
export function withAlpha(c: RGBA, a: number): RGBA {
  return { r: c.r, g: c.g, b: c.b, a };
}

export class View2D {
  fb: Framebuffer;
  /** Device pixels per world unit. */
  scale = 40;
  /** Device-pixel position of the world origin (x to the right, y up on screen). */
  ox = 0;
  oy = 0;

  constructor(width = 1, height = 1) {
    this.fb = new Framebuffer(width, height);
  }

  /** Remakes the framebuffer only when the size changed. */
  resize(width: number, height: number): void {
    if (width !== this.fb.width || height !== this.fb.height) this.fb = new Framebuffer(width, height);
  }

  /** Chooses scale and origin so that the world box is shown whole and centred (equal scale in x and y). */
  fit(xmin: number, xmax: number, ymin: number, ymax: number): void {
    const w = this.fb.width;
    const h = this.fb.height;
    const sx = w / Math.max(1e-9, xmax - xmin);
    const sy = h / Math.max(1e-9, ymax - ymin);
    this.scale = Math.min(sx, sy);
    this.ox = w / 2 - (this.scale * (xmin + xmax)) / 2;
    this.oy = h / 2 + (this.scale * (ymin + ymax)) / 2;
  }

  /** The world box the framebuffer shows. */
  visible(): { xmin: number; xmax: number; ymin: number; ymax: number } {
    return {
      xmin: -this.ox / this.scale,
      xmax: (this.fb.width - this.ox) / this.scale,
      ymin: (this.oy - this.fb.height) / this.scale,
      ymax: this.oy / this.scale,
    };
  }

  px(x: number): number {
    return this.ox + x * this.scale;
  }

  py(y: number): number {
    return this.oy - y * this.scale;
  }

  clear(c: RGBA): void {
    this.fb.clear(packColor(c.r, c.g, c.b, 1));
  }

  /**
   * Fills the polygon with n vertices (xs[i], ys[i]) in world coordinates, even-odd rule, sampling pixel
   * centres. Non-finite vertices draw nothing (no NaN pixel).
   */
  fillPolygon(xs: ArrayLike<number>, ys: ArrayLike<number>, n: number, c: RGBA): void {
    const m = Math.min(n, MAX_POINTS);
    for (let i = 0; i < m; i++) {
      devX[i] = this.px(xs[i] ?? NaN);
      devY[i] = this.py(ys[i] ?? NaN);
    }
    this.fillDevice(m, c);
  }

  /** Even-odd scanline fill of devX/devY[0 … n): a pixel (x, row) is inside when its centre is. */
  private fillDevice(n: number, c: RGBA): void {
    if (n < 3) return;
    let ymin = Infinity;
    let ymax = -Infinity;
    for (let i = 0; i < n; i++) {
      const y = devY[i] ?? NaN;
      const x = devX[i] ?? NaN;
      if (!Number.isFinite(x) || !Number.isFinite(y)) return;
      if (y < ymin) ymin = y;
      if (y > ymax) ymax = y;
    }
    const fb = this.fb;
    const r0 = Math.max(0, Math.ceil(ymin - 0.5));
    const r1 = Math.min(fb.height - 1, Math.floor(ymax - 0.5));
    const opaque = c.a >= 1;
    const packed = packColor(c.r, c.g, c.b, 1);
    for (let row = r0; row <= r1; row++) {
      const ys = row + 0.5;
      let k = 0;
      for (let i = 0, j = n - 1; i < n; j = i++) {
        const ya = devY[j] ?? 0;
        const yb = devY[i] ?? 0;
        // Half-open in y, so a vertex on the scanline is counted once.
        if ((ya <= ys && ys < yb) || (yb <= ys && ys < ya)) {
          const xa = devX[j] ?? 0;
          const xb = devX[i] ?? 0;
          const x = xa + ((ys - ya) * (xb - xa)) / (yb - ya);
          // Insertion sort: a polygon row has few crossings.
          let p = k++;
          while (p > 0 && (cross[p - 1] ?? 0) > x) {
            cross[p] = cross[p - 1] ?? 0;
            p--;
          }
          cross[p] = x;
        }
      }
      for (let q = 0; q + 1 < k; q += 2) {
        // Pixel centres x + 0.5 in [x_left, x_right).
        const a = Math.max(0, Math.ceil((cross[q] ?? 0) - 0.5));
        const b = Math.min(fb.width, Math.ceil((cross[q + 1] ?? 0) - 0.5));
        const base = row * fb.width;
        if (opaque) for (let x = a; x < b; x++) fb.color[base + x] = packed;
        else for (let x = a; x < b; x++) fb.blend(x, row, c.r, c.g, c.b, c.a);
      }
    }
  }

  /** Fills a polygon given in device pixels (x right, row down), e.g. a projected 3D face. */
  fillDev(xs: ArrayLike<number>, ys: ArrayLike<number>, n: number, c: RGBA): void {
    const m = Math.min(n, MAX_POINTS);
    for (let i = 0; i < m; i++) {
      devX[i] = xs[i] ?? NaN;
      devY[i] = ys[i] ?? NaN;
    }
    this.fillDevice(m, c);
  }

  /** A line between two device-pixel points. */
  lineDev(ax: number, ay: number, bx: number, by: number, c: RGBA, width = 2): void {
    this.lineDevice(ax, ay, bx, by, c, width);
  }

  /** A line of `width` device pixels between two world points (drawn as a filled quad). */
  line(x0: number, y0: number, x1: number, y1: number, c: RGBA, width = 2): void {
    this.lineDevice(this.px(x0), this.py(y0), this.px(x1), this.py(y1), c, width);
  }

  private lineDevice(ax: number, ay: number, bx: number, by: number, c: RGBA, width: number): void {
    const dx = bx - ax;
    const dy = by - ay;
    const len = Math.hypot(dx, dy);
    if (!(len > 1e-9) || !Number.isFinite(len)) return;
    const nx = (-dy / len) * (width / 2);
    const ny = (dx / len) * (width / 2);
    devX[0] = ax + nx;
    devY[0] = ay + ny;
    devX[1] = bx + nx;
    devY[1] = by + ny;
    devX[2] = bx - nx;
    devY[2] = by - ny;
    devX[3] = ax - nx;
    devY[3] = ay - ny;
    this.fillDevice(4, c);
  }

  /** The closed outline of a polygon in world coordinates. */
  outline(xs: ArrayLike<number>, ys: ArrayLike<number>, n: number, c: RGBA, width = 2): void {
    for (let i = 0, j = n - 1; i < n; j = i++) {
      this.line(xs[j] ?? NaN, ys[j] ?? NaN, xs[i] ?? NaN, ys[i] ?? NaN, c, width);
    }
  }

  /** An arrow from a to b (world) with a head of `head` device pixels. */
  arrow(x0: number, y0: number, x1: number, y1: number, c: RGBA, width = 2, head = 10): void {
    const ax = this.px(x0);
    const ay = this.py(y0);
    const bx = this.px(x1);
    const by = this.py(y1);
    const len = Math.hypot(bx - ax, by - ay);
    if (!(len > 1e-9) || !Number.isFinite(len)) return;
    const ux = (bx - ax) / len;
    const uy = (by - ay) / len;
    const hl = Math.min(head, len * 0.6);
    this.lineDevice(ax, ay, bx - ux * hl * 0.8, by - uy * hl * 0.8, c, width);
    devX[0] = bx;
    devY[0] = by;
    devX[1] = bx - ux * hl - uy * hl * 0.45;
    devY[1] = by - uy * hl + ux * hl * 0.45;
    devX[2] = bx - ux * hl + uy * hl * 0.45;
    devY[2] = by - uy * hl - ux * hl * 0.45;
    this.fillDevice(3, c);
  }

  /** A filled disc of radius r device pixels at a world point. */
  dot(x: number, y: number, r: number, c: RGBA): void {
    const cx = this.px(x);
    const cy = this.py(y);
    const n = 20;
    for (let i = 0; i < n; i++) {
      const a = (2 * Math.PI * i) / n;
      devX[i] = cx + r * Math.cos(a);
      devY[i] = cy + r * Math.sin(a);
    }
    this.fillDevice(n, c);
  }

  /** An open polyline through n world points. */
  polyline(xs: ArrayLike<number>, ys: ArrayLike<number>, n: number, c: RGBA, width = 2): void {
    for (let i = 1; i < n; i++)
      this.line(xs[i - 1] ?? NaN, ys[i - 1] ?? NaN, xs[i] ?? NaN, ys[i] ?? NaN, c, width);
  }

  /** A dashed line: dashes and gaps of `dash` device pixels. */
  dashed(x0: number, y0: number, x1: number, y1: number, c: RGBA, width = 2, dash = 6): void {
    const len = Math.hypot(this.px(x1) - this.px(x0), this.py(y1) - this.py(y0));
    if (!(len > 0) || !Number.isFinite(len)) return;
    const n = Math.min(400, Math.ceil(len / (2 * dash)));
    for (let i = 0; i < n; i++) {
      const a = (2 * i * dash) / len;
      const b = Math.min(1, ((2 * i + 1) * dash) / len);
      this.line(x0 + (x1 - x0) * a, y0 + (y1 - y0) * a, x0 + (x1 - x0) * b, y0 + (y1 - y0) * b, c, width);
    }
  }

  /** Grid lines every `step` world units over the visible box, and the two axes on top. */
  grid(step: number, line: RGBA, axis: RGBA, width = 1): void {
    const v = this.visible();
    if (!(step > 0) || (v.xmax - v.xmin) / step > 400) return;
    for (let x = Math.ceil(v.xmin / step) * step; x <= v.xmax; x += step) {
      if (Math.abs(x) > step / 2) this.line(x, v.ymin, x, v.ymax, line, width);
    }
    for (let y = Math.ceil(v.ymin / step) * step; y <= v.ymax; y += step) {
      if (Math.abs(y) > step / 2) this.line(v.xmin, y, v.xmax, y, line, width);
    }
    this.line(v.xmin, 0, v.xmax, 0, axis, width + 1);
    this.line(0, v.ymin, 0, v.ymax, axis, width + 1);
  }
}
