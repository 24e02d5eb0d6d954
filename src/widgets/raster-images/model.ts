// The "Raster images" model: the parameter table, the painted cells, pure actions on them, and derive (the brush
// cell's address in ImageData).
import { choice, custom, defaults, int, type ParamValues } from '../../services/params';
import { pixelAddress } from '../../core';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** The paint palette; index 0 is "empty" (transparent black). Letters a…i encode the cells in a link. */
export const PALETTE = [
  { name: 'empty', rgba: [0, 0, 0, 0] },
  { name: 'black', rgba: [0, 0, 0, 255] },
  { name: 'white', rgba: [255, 255, 255, 255] },
  { name: 'red', rgba: [220, 38, 38, 255] },
  { name: 'green', rgba: [22, 163, 74, 255] },
  { name: 'blue', rgba: [37, 99, 235, 255] },
  { name: 'yellow', rgba: [250, 204, 21, 255] },
  { name: 'cyan', rgba: [6, 182, 212, 255] },
  { name: 'magenta', rgba: [192, 38, 211, 255] },
] as const;
export type ColourName = (typeof PALETTE)[number]['name'];
const INKS = PALETTE.map((p) => p.name);

const LETTERS = 'abcdefghi';
const MAX_CELLS = 64 * 64;

/**
 * Cells as run lengths in lecture order (y = 0 first, x increasing): "a40d3" is 40 empty cells, then 3 red.
 * The list is a flat array of palette indices; the model pads or cuts it to width × height.
 */
export function encodeCells(cells: readonly number[]): string {
  let out = '';
  let i = 0;
  // Trailing empty cells need not be written.
  let end = cells.length;
  while (end > 0 && cells[end - 1] === 0) end--;
  while (i < end) {
    const c = cells[i] ?? 0;
    let n = 1;
    while (i + n < end && cells[i + n] === c) n++;
    out += (LETTERS[c] ?? 'a') + (n > 1 ? String(n) : '');
    i += n;
  }
  return out;
}

export function decodeCells(text: string): number[] | undefined {
  if (!/^([a-i]\d{0,4})*$/.test(text)) return undefined;
  const out: number[] = [];
  for (const m of text.matchAll(/([a-i])(\d{0,4})/g)) {
    const c = LETTERS.indexOf(m[1] ?? 'a');
    const n = m[2] === undefined || m[2] === '' ? 1 : Number(m[2]);
    if (n < 1 || out.length + n > MAX_CELLS) return undefined;
    for (let k = 0; k < n; k++) out.push(c);
  }
  return out;
}

export const params = {
  w: int(16, 8, 64, 'width'),
  h: int(12, 8, 64, 'height'),
  ink: choice(INKS, 'red', 'ink'),
  // The selected cell (the brush); clamped to the image by the model.
  x: int(0, 0, 63, 'brushX'),
  y: int(0, 0, 63, 'brushY'),
  cells: custom<number[], 'cells'>([], 'cells', {
    parse(text) {
      const v = decodeCells(text);
      return v === undefined ? { ok: false, reason: 'not a cell pattern' } : { ok: true, value: v };
    },
    format: encodeCells,
    equals: (a, b) => encodeCells(a) === encodeCells(b),
  }),
} as const;

export type Params = ParamValues<typeof params>;

export interface State {
  /** Everything the link carries; p.x, p.y is the brush / selected cell in lecture coordinates. */
  p: Params;
  /** The link's cells did not fit the size and were cut (said until the first action). */
  cut?: boolean;
}

export type Action =
  | { type: 'paint'; x: number; y: number }
  | { type: 'erase'; x: number; y: number }
  | { type: 'move'; x: number; y: number }
  | { type: 'ink'; ink: ColourName }
  | { type: 'resize'; w?: number; h?: number }
  | { type: 'clear' }
  | { type: 'fill' }
  | { type: 'seekIndex'; pixel: number };

/** Cells fitted to the size; returns whether the given list had to be changed to fit. */
function fitCells(cells: readonly number[], w: number, h: number): { cells: number[]; changed: boolean } {
  const n = w * h;
  const out = cells.slice(0, n);
  const changed = cells.length > n;
  while (out.length < n) out.push(0);
  return { cells: out, changed };
}

function inkIndex(ink: string): number {
  const i = INKS.indexOf(ink as ColourName);
  return i < 0 ? 0 : i;
}

function clampInt(v: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(hi, Math.round(v)));
}

/** Every user action as a pure function of the state. */
export function reduce(s: State, a: Action): State {
  const { w, h } = s.p;
  switch (a.type) {
    case 'paint':
    case 'erase': {
      if (a.x < 0 || a.x >= w || a.y < 0 || a.y >= h) return s;
      const cells = fitCells(s.p.cells, w, h).cells;
      cells[a.y * w + a.x] = a.type === 'paint' ? inkIndex(s.p.ink) : 0;
      return { p: { ...s.p, cells, x: a.x, y: a.y } };
    }
    case 'move':
      return { p: { ...s.p, x: clampInt(a.x, 0, w - 1), y: clampInt(a.y, 0, h - 1) } };
    case 'ink':
      return { ...s, p: { ...s.p, ink: a.ink } };
    case 'resize': {
      // Keep each painted cell at its (x, y) when the size changes.
      const nw = clampInt(a.w ?? w, 8, 64);
      const nh = clampInt(a.h ?? h, 8, 64);
      const old = fitCells(s.p.cells, w, h).cells;
      const cells: number[] = new Array<number>(nw * nh).fill(0);
      for (let y = 0; y < Math.min(h, nh); y++) {
        for (let x = 0; x < Math.min(w, nw); x++) cells[y * nw + x] = old[y * w + x] ?? 0;
      }
      return { p: { ...s.p, w: nw, h: nh, cells, x: Math.min(s.p.x, nw - 1), y: Math.min(s.p.y, nh - 1) } };
    }
    case 'clear':
      return { ...s, p: { ...s.p, cells: [] } };
    case 'fill':
      return { ...s, p: { ...s.p, cells: new Array<number>(w * h).fill(inkIndex(s.p.ink)) } };
    case 'seekIndex': {
      // Memory order: pixel index k is row floor(k / w) from the top, i.e. y = h − 1 − row.
      const k = clampInt(a.pixel, 0, w * h - 1);
      const row = Math.floor(k / w);
      return { p: { ...s.p, x: k - row * w, y: h - 1 - row } };
    }
  }
}

/** The state of a fresh widget (the table's defaults, cells fitted to the size). */
export function defaultsState(): State {
  const p = defaults(params);
  return { p: { ...p, cells: fitCells(p.cells, p.w, p.h).cells } };
}

/** The state for a link's values: cells fitted to the size, a brush outside a smaller image moved inside it. */
function init(values: Params): State {
  const fitted = fitCells(values.cells, values.w, values.h);
  const s = reduce({ p: { ...values, cells: fitted.cells } }, { type: 'move', x: values.x, y: values.y });
  return fitted.changed ? { ...s, cut: true } : s;
}

/** What the view writes for the brush cell. */
export interface View {
  w: number;
  h: number;
  cells: readonly number[];
  x: number;
  y: number;
  /** The cell's index in memory order (the stepper's cursor) and its first byte. */
  pixel: number;
  byte: number;
  colour: ColourName;
  coords: string;
  row: string;
  index: string;
  bytes: string;
  tex: string;
  painted: string;
  cut: boolean;
  say: string;
}

/** The brush cell's address in ImageData (RangeError from the core for a cell outside the image). */
export function derive(s: State): View {
  const { w, h, cells, x, y } = s.p;
  const addr = pixelAddress(x, y, w, h);
  const idx = cells[y * w + x] ?? 0;
  const [r, g, b, a] = PALETTE[idx]?.rgba ?? [0, 0, 0, 0];
  const colour = PALETTE[idx]?.name ?? 'empty';
  const n = cells.reduce((acc, c) => acc + (c !== 0 ? 1 : 0), 0);
  const painted = msg.t('painted', { n, total: w * h });
  return {
    w,
    h,
    cells,
    x,
    y,
    pixel: addr.pixel,
    byte: addr.byte,
    colour,
    coords: `(${x}, ${y})`,
    row: `${h} − 1 − ${y} = ${addr.row}`,
    index: `4 · (${addr.row} · ${w} + ${x}) = ${addr.byte}`,
    bytes: `[${addr.byte}…${addr.byte + 3}] = ${r}, ${g}, ${b}, ${a}`,
    tex: `i = 4\\cdot(\\underbrace{(h-1-y)}_{\\text{${msg.t('texRow')}}}\\cdot w + x) = 4\\cdot((${h}-1-${y})\\cdot ${w} + ${x}) = ${addr.byte}`,
    painted,
    cut: s.cut === true,
    say: msg.t('say', {
      x,
      y,
      color: msg.t(`c_${colour}`),
      r,
      g,
      b,
      a,
      i: addr.byte,
      j: addr.byte + 3,
      painted,
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams: (s) => s.p,
  derive,
  presenter: {
    step: (s, d) => ({ type: 'seekIndex', pixel: pixelAddress(s.p.x, s.p.y, s.p.w, s.p.h).pixel + d }),
    reset: () => ({ type: 'seekIndex', pixel: 0 }),
    start: () => ({ type: 'seekIndex', pixel: 0 }),
  },
};
