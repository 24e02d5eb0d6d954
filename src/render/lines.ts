// Fast path for lines: the lecture's all-octant Bresenham written straight into a framebuffer, clipped, no allocation.
import type { Framebuffer } from './framebuffer';

/** drawLine's coordinate limit: with |v| <= 2^20 every quantity in the clipping jump stays an exact integer. */
const DRAW_LINE_LIMIT = 2 ** 20;

function requireLineCoord(name: string, v: number): void {
  if (!Number.isInteger(v) || Math.abs(v) > DRAW_LINE_LIMIT) {
    throw new RangeError(
      `${name} must be an integer framebuffer coordinate with |${name}| <= 2^20, got ${String(v)}`,
    );
  }
}

/**
 * Sets the pixels of the line (x0, row0)–(x1, row1) to the packed colour `rgba`. The coordinates are the
 * framebuffer's own (x to the right, row down, row 0 at the top), and the pixels are exactly
 * bresenhamLine(x0, row0, x1, row1) with those numbers, the part outside the framebuffer left out. A
 * y-up teaching grid should call bresenhamLine and plot its pixels: mirroring a steep line can move a
 * D == 0 tie to the other pixel, so drawLine(x0, H-1-y0, …) is not always the mirror image.
 */
export function drawLine(
  fb: Framebuffer,
  x0: number,
  row0: number,
  x1: number,
  row1: number,
  rgba: number,
): void {
  requireLineCoord('x0', x0);
  requireLineCoord('row0', row0);
  requireLineCoord('x1', x1);
  requireLineCoord('row1', row1);
  const w = fb.width;
  const h = fb.height;
  const color = fb.color;
  // The lecture's normalisation: major axis a (swap x/y when |m| > 1), ends swapped so that a increases.
  const steep = Math.abs(row1 - row0) > Math.abs(x1 - x0);
  let a0 = steep ? row0 : x0;
  let b0 = steep ? x0 : row0;
  let a1 = steep ? row1 : x1;
  let b1 = steep ? x1 : row1;
  if (a0 > a1) {
    let t = a0;
    a0 = a1;
    a1 = t;
    t = b0;
    b0 = b1;
    b1 = t;
  }
  const yStep = b1 < b0 ? -1 : 1;
  const dx = a1 - a0;
  const dy = Math.abs(b1 - b0);
  const dDE = -2 * dy;
  const dDNE = 2 * (dx - dy);
  const majorLimit = steep ? h : w;
  const minorLimit = steep ? w : h;
  // Clip the major axis: jump straight to the first visible step k0 (pixels k0..k1 have 0 <= a < majorLimit).
  const k0 = a0 < 0 ? -a0 : 0;
  const k1 = Math.min(dx, majorLimit - 1 - a0);
  if (k0 > k1) return;
  // After k steps the minor offset is k·dy/dx rounded to nearest, a half rounded down (the 'E' at D == 0),
  // and D = dx·(2j + 1) - 2·dy·(k + 1): the loop's invariant, so the jump lands on the loop's own state.
  const j = dx === 0 ? 0 : Math.floor((2 * k0 * dy + dx - 1) / (2 * dx));
  let D = dx * (2 * j + 1) - 2 * dy * (k0 + 1);
  let b = b0 + yStep * j;
  const majorInc = steep ? w : 1;
  const minorInc = steep ? yStep : yStep * w;
  let i = steep ? (a0 + k0) * w + b : b * w + a0 + k0;
  let n = k1 - k0 + 1;
  const bEnd = b0 + yStep * (dy === 0 ? 0 : Math.floor((2 * k1 * dy + dx - 1) / (2 * dx)));
  if (b >= 0 && b < minorLimit && bEnd >= 0 && bEnd < minorLimit) {
    // Both ends of the visible part are inside, so every pixel between is: no test per pixel. The
    // decision D < 0 is taken without a branch (its sign as a mask), since for most slopes it
    // alternates unpredictably. |D| <= 2(dx + dy) < 2^23, so D stays an int32 and >> 31 is its sign.
    // Everything as int32 (| 0), so that the loop runs on integer registers.
    const dE = dDE | 0;
    const dNE = (dDNE - dDE) | 0;
    const incE = majorInc | 0;
    const incNE = minorInc | 0;
    let d = D | 0;
    let k = i | 0;
    for (let left = n | 0; left > 0; left--) {
      color[k] = rgba;
      const ne = d >> 31;
      k = (k + incE + (incNE & ne)) | 0;
      d = (d + dE + (dNE & ne)) | 0;
    }
    return;
  }
  for (; n > 0; n--) {
    if (b >= 0 && b < minorLimit) color[i] = rgba;
    if (D < 0) {
      i += majorInc + minorInc;
      b += yStep;
      D += dDNE;
    } else {
      i += majorInc;
      D += dDE;
    }
  }
}

/**
 * A depth-tested line for 3D views: from (x0, row0, z0) to (x1, row1, z1) in framebuffer pixels (centres at
 * integers, row down) with z in the depth buffer's units (the pipeline's, smaller is nearer). A pixel is
 * written where the line's z is at most the stored depth plus `bias` (so a line on a face stays visible),
 * and the depth buffer is left alone: a ghost outline hides behind solids without hiding anything itself.
 * `width` pixels across the minor axis; dashes of `dash` pixels on and `dash` off (0: solid). Non-finite
 * input draws nothing; the part outside the framebuffer is skipped. Allocates nothing.
 */
export function drawLineDepth(
  fb: Framebuffer,
  x0: number,
  row0: number,
  z0: number,
  x1: number,
  row1: number,
  z1: number,
  rgba: number,
  width = 1,
  dash = 0,
  bias = 1e-4,
): void {
  const dx = x1 - x0;
  const dy = row1 - row0;
  const steps = Math.ceil(Math.max(Math.abs(dx), Math.abs(dy)));
  // Also rejects NaN and ±Infinity (and absurdly long lines, which only a broken projection makes).
  if (!(steps <= 1 << 16) || !Number.isFinite(z0) || !Number.isFinite(z1)) return;
  const W = fb.width;
  const H = fb.height;
  const color = fb.color;
  const depth = fb.depth;
  const xMajor = Math.abs(dx) >= Math.abs(dy);
  const wpx = Math.max(1, Math.round(width));
  const kLo = -((wpx - 1) >> 1);
  const kHi = kLo + wpx - 1;
  const n = Math.max(1, steps);
  for (let i = 0; i <= steps; i++) {
    if (dash > 0 && Math.floor(i / dash) % 2 === 1) continue;
    const t = i / n;
    const x = Math.round(x0 + t * dx);
    const y = Math.round(row0 + t * dy);
    const z = z0 + t * (z1 - z0);
    for (let k = kLo; k <= kHi; k++) {
      const px = xMajor ? x : x + k;
      const py = xMajor ? y + k : y;
      if (px < 0 || py < 0 || px >= W || py >= H) continue;
      const j = py * W + px;
      if (z <= (depth[j] as number) + bias) color[j] = rgba;
    }
  }
}
