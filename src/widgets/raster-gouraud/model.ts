// The "Gouraud along the scanline" model: a triangle with vertex colours, its pixels with their interpolated
// colours, the pure state machine (init, reduce) and derive, which computes what the current pixel shows.
import { choice, custom, int, type ParamValues } from '../../services/params';
import { gouraudSteps, orientSign, type GouraudEnd, type GouraudPixel, type VertexColour } from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { seekPresenter } from '../kit/seek';
import { msg } from './messages';

export const W = 16;
export const H = 12;
export const COLOURS = {
  red: [1, 0, 0],
  green: [0, 1, 0],
  blue: [0, 0, 1],
  yellow: [1, 1, 0],
  cyan: [0, 1, 1],
  magenta: [1, 0, 1],
  white: [1, 1, 1],
  black: [0, 0, 0],
} as const satisfies Record<string, VertexColour>;
export type ColourName = keyof typeof COLOURS;
export const COLOUR_NAMES = Object.keys(COLOURS) as ColourName[];

export const params = {
  ax: int(1, 0, W - 1, 'ax'),
  ay: int(1, 0, H - 1, 'ay'),
  bx: int(14, 0, W - 1, 'bx'),
  by: int(4, 0, H - 1, 'by'),
  cx: int(5, 0, W - 1, 'cx'),
  cy: int(10, 0, H - 1, 'cy'),
  ca: choice(COLOUR_NAMES, 'red', 'ca'),
  cb: choice(COLOUR_NAMES, 'green', 'cb'),
  cc: choice(COLOUR_NAMES, 'blue', 'cc'),
  // The current pixel (its index in scanline order); the stepper is its control.
  s: custom<number, 'pixel'>(0, 'pixel', {
    parse: (t) =>
      /^\d{1,3}$/.test(t) ? { ok: true, value: Number(t) } : { ok: false, reason: 'not a pixel number' },
    format: (v) => String(v),
    equals: (a, b) => a === b,
  }),
} as const;
export type Params = ParamValues<typeof params>;

/** All pixels of the triangle with their Gouraud colours, in scanline order (RangeError from the core). */
function gouraudPixels(p: Params): GouraudPixel[] {
  return [
    ...gouraudSteps(
      [
        [p.ax, p.ay],
        [p.bx, p.by],
        [p.cx, p.cy],
      ],
      [COLOURS[p.ca], COLOURS[p.cb], COLOURS[p.cc]],
    ),
  ];
}

/** A colour in 0…1 as the 0…255 bytes the framebuffer stores (rounded, clamped). */
function toBytes(c: readonly number[]): [number, number, number] {
  const b = (v: number): number => Math.max(0, Math.min(255, Math.round(v * 255)));
  return [b(c[0] ?? 0), b(c[1] ?? 0), b(c[2] ?? 0)];
}

/** The state is the link's parameters: the corners, their colours and the current pixel. */
export type State = Params;

export type Vertex = 'a' | 'b' | 'c';
type ColourKey = 'ca' | 'cb' | 'cc';
type CoordKey = 'ax' | 'ay' | 'bx' | 'by' | 'cx' | 'cy';

/** A corner dragged or typed, a colour chosen, or the stepper moved to a pixel. */
export type Action =
  | { type: 'vertex'; v: Vertex; x?: number; y?: number }
  | { type: 'coord'; key: CoordKey; value: number }
  | { type: 'colour'; key: ColourKey; colour: ColourName }
  | { type: 'seek'; to: number };

/** The pixel index clamped into the triangle's pixels (0 when the triangle has none or is refused). */
function clampPixel(p: State, s: number): number {
  let n = 1;
  try {
    n = Math.max(1, gouraudPixels(p).length);
  } catch {
    n = 1;
  }
  const k = Number.isFinite(s) ? Math.round(s) : 0;
  return Math.max(0, Math.min(n - 1, k));
}

/** A changed triangle keeps the current pixel where it still exists. */
function withTriangle(state: State, next: State): State {
  const keys = ['ax', 'ay', 'bx', 'by', 'cx', 'cy', 'ca', 'cb', 'cc'] as const;
  if (keys.every((k) => next[k] === state[k])) return state;
  return { ...next, s: clampPixel(next, state.s) };
}

export function reduce(state: State, a: Action): State {
  switch (a.type) {
    case 'vertex': {
      const kx = `${a.v}x` as const;
      const ky = `${a.v}y` as const;
      const x = params[kx].coerce(a.x ?? state[kx]);
      const y = params[ky].coerce(a.y ?? state[ky]);
      return withTriangle(state, { ...state, [kx]: x, [ky]: y });
    }
    case 'coord':
      return withTriangle(state, { ...state, [a.key]: params[a.key].coerce(a.value) });
    case 'colour':
      return withTriangle(state, { ...state, [a.key]: params[a.key].coerce(a.colour) });
    case 'seek': {
      const s = clampPixel(state, a.to);
      return s === state.s ? state : { ...state, s };
    }
  }
}

const EDGE_NAMES = ['AB', 'BC', 'CA'];

function texRGB(c: readonly number[]): string {
  const [r, g, b] = toBytes(c);
  return `(${r}, ${g}, ${b})`;
}

function endLine(e: GouraudEnd, y: number): string {
  const [r, g, b] = toBytes(e.rgb);
  return msg.t('endText', { e: EDGE_NAMES[e.edge] ?? '?', y, x: fmt(e.x), s: fmt(e.s), r, g, b });
}

function endTex(e: GouraudEnd, side: string): string {
  const from = String.fromCharCode(65 + e.edge);
  const to = String.fromCharCode(65 + ((e.edge + 1) % 3));
  return `c_{${side}} &= (1 - s)\\,c_${from} + s\\,c_${to},\\ s = ${texNum(e.s)}:\\ ${texRGB(e.rgb)}`;
}

/** What the view writes for the current pixel. */
export interface View {
  pixels: GouraudPixel[];
  /** The framebuffer bytes of each pixel, in the order of `pixels`. */
  bytes: [number, number, number][];
  frame: number;
  count: number;
  cur: GouraudPixel;
  curBytes: [number, number, number];
  current: string;
  leftText: string;
  rightText: string;
  texEdges: string;
  texSpan: string;
  gridLabel: string;
  say: string;
}

/** The pixels and the current one's numbers (RangeError for a flat triangle or one that covers no centre). */
export function derive(p: State): View {
  if (orientSign(p.ax, p.ay, p.bx, p.by, p.cx, p.cy) === 0) throw new RangeError(msg.t('degenerate'));
  const pixels = gouraudPixels(p);
  const frame = Math.max(0, Math.min(pixels.length - 1, p.s));
  const cur = pixels[frame];
  if (cur === undefined) throw new RangeError(msg.t('none'));
  const curBytes = toBytes(cur.rgb);
  const [r, g, b] = curBytes;
  const current = msg.t('current', { x: cur.x, y: cur.y, r, g, b });
  const leftText = endLine(cur.left, cur.y);
  const rightText = endLine(cur.right, cur.y);
  return {
    pixels,
    bytes: pixels.map((q) => toBytes(q.rgb)),
    frame,
    count: pixels.length,
    cur,
    curBytes,
    current,
    leftText,
    rightText,
    texEdges: `\\begin{aligned}${endTex(cur.left, 'L')} \\\\ ${endTex(cur.right, 'R')}\\end{aligned}`,
    texSpan:
      `u = \\frac{x - x_L}{x_R - x_L} = \\frac{${texNum(cur.x)} - ${texNum(cur.left.x)}}{${texNum(cur.right.x)} - ${texNum(cur.left.x)}} = ${texNum(cur.u)},\\quad ` +
      `c = (1 - u)\\,c_L + u\\,c_R = ${texRGB(cur.rgb)}`,
    gridLabel: msg.t('gridLabel', { ...p, x: cur.x, y: cur.y }),
    say: `${current}. ${leftText}. ${rightText}.`,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, s: clampPixel(values, values.s) }),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: seekPresenter,
};
