// Contrast on the projector: WCAG's relative luminance and contrast ratio, and the lift that brings faint cell
// colours (a "still to come" pixel at 20 % alpha, an ambient-only shade) to a readable contrast on their ground.
import { packRGBA } from './framebuffer';

function channel(c8: number): number {
  const c = c8 / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** WCAG 2 relative luminance of an sRGB colour with 8-bit channels. */
export function relativeLuminance(r: number, g: number, b: number): number {
  return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
}

/** WCAG 2 contrast ratio (1 … 21) between two luminances. */
export function contrastRatio(l1: number, l2: number): number {
  return (Math.max(l1, l2) + 0.05) / (Math.min(l1, l2) + 0.05);
}

/**
 * The colour `rgba` (straight alpha) shows over the ground `bg` (opaque), lifted towards white (on a dark
 * ground) or black (on a light one) to at least `min` contrast against the ground; fully transparent cells
 * stay the ground. The contrasts 1 … 21 are mapped onto min … 21 in order, so a faint state stays fainter
 * than a solid one (a "still to come" pixel stays apart from a set one). Returns an opaque packed pixel.
 */
export function liftToContrast(
  r: number,
  g: number,
  b: number,
  a: number,
  bg: readonly [number, number, number],
  min: number,
): number {
  const al = a / 255;
  const cr = bg[0] + (r - bg[0]) * al;
  const cg = bg[1] + (g - bg[1]) * al;
  const cb = bg[2] + (b - bg[2]) * al;
  const lbg = relativeLuminance(bg[0], bg[1], bg[2]);
  const c = contrastRatio(relativeLuminance(cr, cg, cb), lbg);
  const target = min + ((c - 1) * (21 - min)) / 20;
  if (a === 0 || c >= target) return packRGBA(Math.round(cr), Math.round(cg), Math.round(cb), 255);
  const to = lbg < 0.18 ? 255 : 0;
  // Bisection on the mix towards `to`: the contrast grows monotonically along it (away from the ground).
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 12; i++) {
    const t = (lo + hi) / 2;
    const l = relativeLuminance(cr + (to - cr) * t, cg + (to - cg) * t, cb + (to - cb) * t);
    if (contrastRatio(l, lbg) >= target) hi = t;
    else lo = t;
  }
  // Rounded towards `to`, so the 8-bit colour keeps the contrast reached.
  const q = to === 255 ? Math.ceil : Math.floor;
  return packRGBA(q(cr + (to - cr) * hi), q(cg + (to - cg) * hi), q(cb + (to - cb) * hi), 255);
}
