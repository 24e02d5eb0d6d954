// Allocation-free drawing for the colour chapter: HSV into scratch, the hue ring with its S-V square, discs, lines and markers.
import { degToRad, radToDeg } from '../core';
import { packColor, type Framebuffer } from './framebuffer';

/**
 * HSV -> RGB into `out` (r, g, b at 0, 1, 2), the same six-sector formula as core `hsvToRgb` (tests compare
 * the two on a dense lattice); it exists so that per-pixel loops allocate no colour object.
 */
export function hsvInto(out: Float64Array, h: number, s: number, v: number): Float64Array {
  let hh = ((h % 360) + 360) % 360;
  if (hh >= 360) hh = 0;
  const ss = s < 0 ? 0 : s > 1 ? 1 : s;
  const vv = v < 0 ? 0 : v > 1 ? 1 : v;
  const hi = hh / 60;
  const sector = Math.min(5, Math.floor(hi));
  const f = hi - sector;
  const p = vv * (1 - ss);
  const q = vv * (1 - ss * f);
  const t = vv * (1 - ss * (1 - f));
  let r: number;
  let g: number;
  let b: number;
  switch (sector) {
    case 0:
      r = vv;
      g = t;
      b = p;
      break;
    case 1:
      r = q;
      g = vv;
      b = p;
      break;
    case 2:
      r = p;
      g = vv;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = vv;
      break;
    case 4:
      r = t;
      g = p;
      b = vv;
      break;
    default:
      r = vv;
      g = p;
      b = q;
  }
  out[0] = r;
  out[1] = g;
  out[2] = b;
  return out;
}

/** Where the hue ring and the S-V square sit in a square picture of `size` pixels (all in pixels). */
interface WheelLayout {
  size: number;
  cx: number;
  cy: number;
  outer: number;
  inner: number;
  /** The S-V square: left, top and side length; s grows to the right, v upwards. */
  sqLeft: number;
  sqTop: number;
  sqSide: number;
}

export function wheelLayout(size: number): WheelLayout {
  const cx = size / 2;
  const outer = size / 2 - 2;
  const inner = outer * 0.78;
  // The square fits inside the inner circle with a small gap.
  const sqSide = Math.floor((inner - 6) * Math.SQRT2);
  return { size, cx, cy: cx, outer, inner, sqLeft: cx - sqSide / 2, sqTop: cx - sqSide / 2, sqSide };
}

/** Hue in degrees of the point (x, y) (pixel coordinates, y down); 0° to the right, counter-clockwise. */
export function hueAtPoint(l: WheelLayout, x: number, y: number): number {
  const a = radToDeg(Math.atan2(l.cy - y, x - l.cx));
  return a < 0 ? a + 360 : a;
}

/** The ring's middle at hue `h`. */
export function huePoint(l: WheelLayout, h: number): [number, number] {
  const a = degToRad(h);
  const r = (l.outer + l.inner) / 2;
  return [l.cx + r * Math.cos(a), l.cy - r * Math.sin(a)];
}

/** Saturation and value at (x, y), clamped into the square. */
export function svAtPoint(l: WheelLayout, x: number, y: number): [number, number] {
  const s = (x - l.sqLeft) / l.sqSide;
  const v = 1 - (y - l.sqTop) / l.sqSide;
  return [s < 0 ? 0 : s > 1 ? 1 : s, v < 0 ? 0 : v > 1 ? 1 : v];
}

export function svPoint(l: WheelLayout, s: number, v: number): [number, number] {
  return [l.sqLeft + s * l.sqSide, l.sqTop + (1 - v) * l.sqSide];
}

/** Which part of the picture (x, y) is on: the ring (with a few pixels of slack), the square, or neither. */
export function wheelPart(l: WheelLayout, x: number, y: number): 'ring' | 'square' | null {
  const d = Math.hypot(x - l.cx, y - l.cy);
  if (d >= l.inner - 4 && d <= l.outer + 6) return 'ring';
  if (x >= l.sqLeft && x <= l.sqLeft + l.sqSide && y >= l.sqTop && y <= l.sqTop + l.sqSide) return 'square';
  return null;
}

const scratch = new Float64Array(3);

/** The hue ring (full saturation and value) and the S-V square of hue `h`, on background `bg`. */
export function drawWheel(fb: Framebuffer, l: WheelLayout, h: number, bg: number): void {
  const { width, height, color } = fb;
  const out2 = l.outer * l.outer;
  const in2 = l.inner * l.inner;
  const x1 = l.sqLeft + l.sqSide;
  const y1 = l.sqTop + l.sqSide;
  for (let row = 0; row < height; row++) {
    const py = row + 0.5;
    const dy = l.cy - py;
    for (let x = 0; x < width; x++) {
      const px = x + 0.5;
      const dx = px - l.cx;
      const d2 = dx * dx + dy * dy;
      let c = bg;
      if (d2 <= out2 && d2 >= in2) {
        let a = radToDeg(Math.atan2(dy, dx));
        if (a < 0) a += 360;
        hsvInto(scratch, a, 1, 1);
        c = packColor(scratch[0] ?? 0, scratch[1] ?? 0, scratch[2] ?? 0);
      } else if (px >= l.sqLeft && px < x1 && py >= l.sqTop && py < y1) {
        hsvInto(scratch, h, (px - l.sqLeft) / l.sqSide, 1 - (py - l.sqTop) / l.sqSide);
        c = packColor(scratch[0] ?? 0, scratch[1] ?? 0, scratch[2] ?? 0);
      }
      color[row * width + x] = c;
    }
  }
}

/** A circle outline of radius r and thickness w around (cx, cy) in colour `c`. */
export function ringMarker(fb: Framebuffer, cx: number, cy: number, r: number, w: number, c: number): void {
  const { width, height, color } = fb;
  const lo = r - w / 2;
  const hi = r + w / 2;
  const x0 = Math.max(0, Math.floor(cx - hi - 1));
  const x1 = Math.min(width - 1, Math.ceil(cx + hi + 1));
  const y0 = Math.max(0, Math.floor(cy - hi - 1));
  const y1 = Math.min(height - 1, Math.ceil(cy + hi + 1));
  for (let y = y0; y <= y1; y++) {
    for (let x = x0; x <= x1; x++) {
      const d = Math.hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (d >= lo && d <= hi) color[y * width + x] = c;
    }
  }
}

/** A two-tone marker (dark inside light) that shows on any colour. */
export function marker(
  fb: Framebuffer,
  cx: number,
  cy: number,
  r: number,
  dark: number,
  light: number,
): void {
  ringMarker(fb, cx, cy, r + 1.5, 2, light);
  ringMarker(fb, cx, cy, r, 2, dark);
  ringMarker(fb, cx, cy, r - 1.5, 1.5, light);
}

/** A line of thickness ~w from (x0, y0) to (x1, y1) by stamping squares along it (no allocation). */
export function line(
  fb: Framebuffer,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  w: number,
  c: number,
): void {
  const n = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0)));
  const half = Math.max(0, Math.floor(w / 2));
  const { width, height, color } = fb;
  for (let k = 0; k <= n; k++) {
    const x = Math.floor(x0 + ((x1 - x0) * k) / n);
    const y = Math.floor(y0 + ((y1 - y0) * k) / n);
    for (let yy = y - half; yy <= y + half; yy++) {
      if (yy < 0 || yy >= height) continue;
      for (let xx = x - half; xx <= x + half; xx++) {
        if (xx >= 0 && xx < width) color[yy * width + xx] = c;
      }
    }
  }
}

/** A filled axis-aligned rectangle [x0, x1) × [y0, y1). */
export function rect(fb: Framebuffer, x0: number, y0: number, x1: number, y1: number, c: number): void {
  const { width, height, color } = fb;
  const xa = Math.max(0, Math.floor(x0));
  const xb = Math.min(width, Math.floor(x1));
  const ya = Math.max(0, Math.floor(y0));
  const yb = Math.min(height, Math.floor(y1));
  for (let y = ya; y < yb; y++) color.fill(c, y * width + xa, y * width + xb);
}

/** A CSS colour custom property of the document as a packed pixel (hex or rgb() forms; `fallback` otherwise). */
export function cssPixel(name: string, fallback: number): number {
  if (typeof getComputedStyle !== 'function') return fallback;
  const v = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  // The production build minifies '#000000' to '#000': read both forms.
  let m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(v);
  if (m?.[1] !== undefined) {
    const d = m[1].length === 3 ? m[1].replace(/./g, (c) => c + c) : m[1];
    const n = parseInt(d, 16);
    return packColor(((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255);
  }
  m = /^rgba?\((\d+),\s*(\d+),\s*(\d+)/.exec(v);
  if (m !== null) return packColor(Number(m[1]) / 255, Number(m[2]) / 255, Number(m[3]) / 255);
  return fallback;
}
