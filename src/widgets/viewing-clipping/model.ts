// The "clipping" model: the window, the line, the polygon and the near-plane triangle; the traces of the three clippers.
import { choice, custom, num, type ParamValues } from '../../services/params';
import {
  cohenSutherlandSteps,
  nearClipSteps,
  perspective,
  sutherlandHodgmanSteps,
  type ClipRect,
  type CohenSutherlandStep,
  type HodgmanStep,
  type NearCase,
} from '../../core';

export const MODES = ['line', 'polygon', 'near'] as const;
export type Mode = (typeof MODES)[number];
export const WINDOW: ClipRect = { xmin: -3, xmax: 3, ymin: -2, ymax: 2 };
export type P2 = [number, number];

/** Points as "x,y;x,y;…": 3 to 12 of them, each coordinate finite with |v| <= 20. */
export function parsePoints(text: string): P2[] | undefined {
  const parts = text.split(';');
  if (parts.length < 3 || parts.length > 12) return undefined;
  const out: P2[] = [];
  for (const part of parts) {
    const m = /^(-?\d{1,2}(?:\.\d{1,3})?),(-?\d{1,2}(?:\.\d{1,3})?)$/.exec(part);
    if (m === null) return undefined;
    const x = Number(m[1]);
    const y = Number(m[2]);
    if (Math.abs(x) > 20 || Math.abs(y) > 20) return undefined;
    out.push([x, y]);
  }
  return out;
}

export const formatPoints = (ps: readonly P2[]): string => ps.map(([x, y]) => `${x},${y}`).join(';');

const points = <K extends string>(def: P2[], label: K) =>
  custom<P2[], K>(def, label, {
    parse(text) {
      const v = parsePoints(text);
      return v === undefined ? { ok: false, reason: 'not a point list' } : { ok: true, value: v };
    },
    format: formatPoints,
    equals: (a, b) => formatPoints(a) === formatPoints(b),
  });

export const params = {
  mode: choice(MODES, 'line', 'mode'),
  ax: num(-5, -8, 8, 'ax', 0.1),
  ay: num(-1, -6, 6, 'ay', 0.1),
  bx: num(4.5, -8, 8, 'bx', 0.1),
  by: num(3.2, -6, 6, 'by', 0.1),
  nearN: num(1, 0.2, 5, 'nearZ', 0.1),
  poly: points(
    [
      [-4.5, -1],
      [0.5, -3.5],
      [4.5, 0.5],
      [1.5, 3.5],
      [-2, 2.8],
    ],
    'poly',
  ),
  /** The triangle of the near-plane view, as (z, y) points in camera space. */
  tri: points(
    [
      [-6, -1.5],
      [2, 0.5],
      [-3, 2.5],
    ],
    'poly',
  ),
} as const;

export type Params = ParamValues<typeof params>;

export type Trace =
  | { mode: 'line'; steps: CohenSutherlandStep[] }
  | { mode: 'polygon'; steps: HodgmanStep[] }
  | { mode: 'near'; steps: NearCase[]; P: Float64Array | Float32Array };

export function trace(p: Params): Trace {
  if (p.mode === 'line')
    return { mode: 'line', steps: [...cohenSutherlandSteps([p.ax, p.ay], [p.bx, p.by], WINDOW)] };
  if (p.mode === 'polygon') return { mode: 'polygon', steps: [...sutherlandHodgmanSteps(p.poly, WINDOW)] };
  const P = perspective(Math.PI / 3, 1, p.nearN, 10) as Float64Array;
  return { mode: 'near', steps: [...nearClipSteps(p.tri.map(([z, y]) => toClip(P, z, y)))], P };
}

/** Camera-space (0, y, z, 1) → clip space with P. */
export function toClip(P: ArrayLike<number>, z: number, y: number): [number, number, number, number] {
  return [0, (P[5] ?? 0) * y, (P[10] ?? 0) * z + (P[14] ?? 0), (P[11] ?? 0) * z + (P[15] ?? 0)];
}

/** Clip space → camera-space (z, y) for the side view (w = −z for the perspective matrix). */
export function fromClip(P: ArrayLike<number>, c: readonly number[]): P2 {
  return [-(c[3] ?? 0), (c[1] ?? 0) / (P[5] ?? 1)];
}

export function stepCount(t: Trace): number {
  return t.steps.length;
}

const r1 = (v: number): number => Math.round(v * 10) / 10;

/** Moving handle `id` ('a', 'b', 'v3' for polygon vertex 3, 't1' for triangle vertex 1) to (x, y). */
export function moveHandle(p: Params, id: string, x: number, y: number): Params {
  const cx = (v: number, lim: number): number => Math.max(-lim, Math.min(lim, r1(v)));
  if (id === 'a') return { ...p, ax: cx(x, 8), ay: cx(y, 6) };
  if (id === 'b') return { ...p, bx: cx(x, 8), by: cx(y, 6) };
  const k = Number(id.slice(1));
  if (id.startsWith('v'))
    return { ...p, poly: p.poly.map<P2>((q, i) => (i === k ? [cx(x, 8), cx(y, 6)] : q)) };
  if (id.startsWith('t'))
    return {
      ...p,
      tri: p.tri.map<P2>((q, i) => (i === k ? [Math.max(-10, Math.min(3, r1(x))), cx(y, 5)] : q)),
    };
  return p;
}
