// The "Gouraud along the scanline" model: a triangle with vertex colours, and its pixels with their interpolated colours.
import { choice, custom, int, type ParamValues } from '../../services/params';
import { gouraudSteps, type GouraudPixel, type VertexColour } from '../../core';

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
export function gouraudPixels(p: Params): GouraudPixel[] {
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
export function toBytes(c: readonly number[]): [number, number, number] {
  const b = (v: number): number => Math.max(0, Math.min(255, Math.round(v * 255)));
  return [b(c[0] ?? 0), b(c[1] ?? 0), b(c[2] ?? 0)];
}
