// The "Additive vs subtractive mixing" model: light and ink strengths, disc layout, and the colour of every overlap region.
import { num, type ParamValues } from '../../services/params';
import { cmyToRgb, toHex, type RGB } from '../../core';

export const params = {
  lr: num(1, 0, 1, 'lightR', 0.01),
  lg: num(1, 0, 1, 'lightG', 0.01),
  lb: num(1, 0, 1, 'lightB', 0.01),
  ic: num(1, 0, 1, 'inkC', 0.01),
  im: num(1, 0, 1, 'inkM', 0.01),
  iy: num(1, 0, 1, 'inkY', 0.01),
  spread: num(0.62, 0.2, 1.2, 'spread', 0.01),
} as const;
export type Params = ParamValues<typeof params>;
export type Mode = 'additive' | 'subtractive';

/** A region is the set of discs that cover it, as a bit mask: bit 0 = first disc (R or C), 1 = G or M, 2 = B or Y. */
export const MASKS = [1, 2, 4, 3, 5, 6, 7] as const;

/**
 * Additive: each light adds its own primary, so the region's RGB is each covering light's strength in its
 * channel. Subtractive: each ink removes its complement from white paper; the region's CMY is each covering
 * ink's density, and RGB = 1 − CMY (the core's cmyToRgb).
 */
export function regionColour(p: Params, mode: Mode, mask: number): RGB {
  if (mode === 'additive') {
    return { r: mask & 1 ? p.lr : 0, g: mask & 2 ? p.lg : 0, b: mask & 4 ? p.lb : 0 };
  }
  return cmyToRgb({ c: mask & 1 ? p.ic : 0, m: mask & 2 ? p.im : 0, y: mask & 4 ? p.iy : 0 });
}

export interface Region {
  mask: number;
  rgb: RGB;
  rgb8: [number, number, number];
  hex: string;
}

export function regions(p: Params, mode: Mode): Region[] {
  return MASKS.map((mask) => {
    const rgb = regionColour(p, mode, mask);
    return {
      mask,
      rgb,
      rgb8: [Math.round(rgb.r * 255), Math.round(rgb.g * 255), Math.round(rgb.b * 255)],
      hex: toHex(rgb),
    };
  });
}

/** Disc k's centre in a size×size picture (pixels, y down) and the common radius. */
export function discLayout(size: number, spread: number): { cx: number[]; cy: number[]; r: number } {
  const r = size * 0.27;
  const d = r * spread;
  const cx: number[] = [];
  const cy: number[] = [];
  for (let k = 0; k < 3; k++) {
    // First disc at the top, the others 120° on, counter-clockwise.
    const a = Math.PI / 2 + (k * 2 * Math.PI) / 3;
    cx.push(size / 2 + d * Math.cos(a));
    cy.push(size / 2 - d * Math.sin(a) + r * 0.08);
  }
  return { cx, cy, r };
}

/** The mask of the point (x, y). */
export function maskAt(l: { cx: number[]; cy: number[]; r: number }, x: number, y: number): number {
  let m = 0;
  for (let k = 0; k < 3; k++) {
    const dx = x - (l.cx[k] ?? 0);
    const dy = y - (l.cy[k] ?? 0);
    if (dx * dx + dy * dy <= l.r * l.r) m |= 1 << k;
  }
  return m;
}

/** A point well inside each region (the average of its pixels), for labels and tests; null where a region is empty. */
export function regionPoints(size: number, spread: number): Map<number, [number, number]> {
  const l = discLayout(size, spread);
  const sum = new Map<number, [number, number, number]>();
  for (let y = 0; y < size; y += 2) {
    for (let x = 0; x < size; x += 2) {
      const m = maskAt(l, x + 0.5, y + 0.5);
      if (m === 0) continue;
      const s = sum.get(m) ?? [0, 0, 0];
      s[0] += x + 0.5;
      s[1] += y + 0.5;
      s[2] += 1;
      sum.set(m, s);
    }
  }
  const out = new Map<number, [number, number]>();
  for (const [m, [sx, sy, n]] of sum) {
    const px = sx / n;
    const py = sy / n;
    // A region that is not convex could have its average outside it; keep only points that are inside.
    if (maskAt(l, px, py) === m) out.set(m, [px, py]);
  }
  return out;
}
