// The "Additive vs subtractive mixing" model: light and ink strengths, disc layout, the colour of every overlap
// region, the pure actions (fields, presets, the spread drag, the presenter) and derive.
import { num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { cmyToRgb, toHex, type RGB } from '../../core';
import { paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** The pictures' side in pixels (both are SIZE × SIZE). */
export const SIZE = 300;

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
function regionColour(p: Params, mode: Mode, mask: number): RGB {
  if (mode === 'additive') {
    return { r: mask & 1 ? p.lr : 0, g: mask & 2 ? p.lg : 0, b: mask & 4 ? p.lb : 0 };
  }
  return cmyToRgb({ c: mask & 1 ? p.ic : 0, m: mask & 2 ? p.im : 0, y: mask & 4 ? p.iy : 0 });
}

interface Region {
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

export type State = Params;
type Key = keyof Params;
const KEYS = Object.keys(params) as Key[];

export type Action =
  /** A field, or the presenter: the given values, each clamped into its range. */
  | { type: 'set'; patch: Partial<Params> }
  /** The presets: every light and every ink at one strength. */
  | { type: 'strength'; value: number }
  /** A drag at picture pixel (x, y): the discs' distance from the centre follows the pointer's. */
  | { type: 'drag'; x: number; y: number };

export function reduce(s: State, a: Action): State {
  let patch: Partial<Params>;
  switch (a.type) {
    case 'set':
      patch = a.patch;
      break;
    case 'strength': {
      const v = a.value;
      patch = { lr: v, lg: v, lb: v, ic: v, im: v, iy: v };
      break;
    }
    case 'drag': {
      const d = Math.hypot(a.x - SIZE / 2, a.y - SIZE / 2);
      patch = { spread: Math.round((d / discLayout(SIZE, s.spread).r) * 100) / 100 };
      break;
    }
  }
  const next: Params = { ...s };
  let changed = false;
  for (const k of KEYS) {
    const v = params[k].coerce(Object.hasOwn(patch, k) ? (patch[k] ?? s[k]) : s[k]);
    if (v !== s[k]) changed = true;
    next[k] = v;
  }
  return changed ? next : s;
}

function resultName(r: Region): string {
  const [a, b, c] = r.rgb8;
  const corner = [a, b, c].every((v) => v === 0 || v === 255);
  if (!corner) return msg.t('n_mixed');
  const idx = (a === 255 ? 1 : 0) + (b === 255 ? 2 : 0) + (c === 255 ? 4 : 0);
  return msg.t(`n_${CORNER_NAMES[idx] ?? 'black'}`);
}
const CORNER_NAMES = ['black', 'red', 'green', 'yellow', 'blue', 'magenta', 'cyan', 'white'] as const;

function regionName(mode: Mode, mask: number): string {
  const k = `${mode === 'additive' ? 'r' : 's'}${mask}` as Parameters<typeof msg.t>[0];
  return msg.t(k);
}

/** A table row: the region with its name and the name of its colour. */
export interface Row extends Region {
  name: string;
  result: string;
}

/** One picture: the colour of each mask (0 = the ground: black for light, white paper for ink) and its labels. */
export interface Picture {
  mode: Mode;
  /** Index = mask; 0 is the ground. */
  colours: RGB[];
  rows: Row[];
  /** A point inside each non-empty region, with the region's name and whether its label reads dark on it. */
  labels: Array<{ mask: number; x: number; y: number; name: string; dark: boolean }>;
}

export interface View {
  layout: { cx: number[]; cy: number[]; r: number };
  additive: Picture;
  subtractive: Picture;
  texAdd: string;
  texSub: string;
  say: string;
}

function picture(p: Params, mode: Mode, pts: Map<number, [number, number]>): Picture {
  const ground: RGB = mode === 'additive' ? { r: 0, g: 0, b: 0 } : { r: 1, g: 1, b: 1 };
  const colours = [ground];
  for (let m = 1; m < 8; m++) colours.push(regionColour(p, mode, m));
  const rows = regions(p, mode).map((r) => ({ ...r, name: regionName(mode, r.mask), result: resultName(r) }));
  const labels = [...pts].map(([mask, [x, y]]) => {
    const c = colours[mask] ?? ground;
    return {
      mask,
      x,
      y,
      name: regionName(mode, mask),
      dark: 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b > 0.5,
    };
  });
  return { mode, colours, rows, labels };
}

export function derive(p: State): View {
  const pts = regionPoints(SIZE, p.spread);
  const additive = picture(p, 'additive', pts);
  const subtractive = picture(p, 'subtractive', pts);
  const n = (v: number): string => fmt(v, 2);
  const all = (r: Row[]): string => {
    const last = r[r.length - 1];
    return last === undefined ? '' : `${last.result} (${last.rgb8.join(', ')})`;
  };
  return {
    layout: discLayout(SIZE, p.spread),
    additive,
    subtractive,
    texAdd: `\\text{RGB}_{R+G+B}=(${n(p.lr)},\\,0,\\,0)+(0,\\,${n(p.lg)},\\,0)+(0,\\,0,\\,${n(p.lb)})=(${n(p.lr)},\\,${n(p.lg)},\\,${n(p.lb)})`,
    texSub: `\\text{RGB}_{C+M+Y}=(1,1,1)-(${n(p.ic)},\\,${n(p.im)},\\,${n(p.iy)})=(${n(1 - p.ic)},\\,${n(1 - p.im)},\\,${n(1 - p.iy)})`,
    say: msg.t('say', { add: all(additive.rows), sub: all(subtractive.rows) }),
  };
}

/** What is under the pointer at picture pixel (x, y): the region (or the ground) and its colour, as a sentence. */
export function probe(p: Params, mode: Mode, x: number, y: number): string {
  const m = maskAt(discLayout(SIZE, p.spread), x, y);
  const c =
    m === 0 ? (mode === 'additive' ? { r: 0, g: 0, b: 0 } : { r: 1, g: 1, b: 1 }) : regionColour(p, mode, m);
  return msg.t('under', {
    mode: msg.t(mode === 'additive' ? 'modeAdd' : 'modeSub'),
    region: m === 0 ? msg.t('none') : regionName(mode, m),
    r: Math.round(c.r * 255),
    g: Math.round(c.g * 255),
    b: Math.round(c.b * 255),
    hex: toHex(c),
  });
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  // Presenter steps: the discs move apart and together in tenths.
  presenter: {
    step: (s, d) => ({ type: 'set', patch: { spread: Math.round((s.spread + d * 0.1) * 100) / 100 } }),
    reset: () => ({ type: 'set', patch: { spread: params.spread.default } }),
  },
});
