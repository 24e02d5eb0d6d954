// The "camera" model: eye, target and up as parameters, the lecture's basis u, v, w and the viewing matrix.
import { defaults, num, type ParamValues } from '../../services/params';
import { lookAt } from '../../core';

export const params = {
  ex: num(4, -10, 10, 'ex', 0.01),
  ey: num(2.5, -10, 10, 'ey', 0.01),
  ez: num(5, -10, 10, 'ez', 0.01),
  tx: num(0, -10, 10, 'tx', 0.01),
  ty: num(0, -10, 10, 'ty', 0.01),
  tz: num(0, -10, 10, 'tz', 0.01),
  upx: num(0, -5, 5, 'upx', 0.01),
  upy: num(1, -5, 5, 'upy', 0.01),
  upz: num(0, -5, 5, 'upz', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type V3 = [number, number, number];

export type Action =
  | { type: 'eye'; p: V3 }
  | { type: 'target'; p: V3 }
  /** The tip of the up vector drawn at e + t. */
  | { type: 'upTip'; p: V3 }
  | { type: 'set'; key: keyof Params; value: number }
  | { type: 'reset' };

const clamp = (v: number, lo: number, hi: number): number =>
  Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : lo;
const r2 = (v: number): number => Math.round(v * 100) / 100;

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'eye':
      return {
        ...p,
        ex: clamp(r2(a.p[0]), -10, 10),
        ey: clamp(r2(a.p[1]), -10, 10),
        ez: clamp(r2(a.p[2]), -10, 10),
      };
    case 'target':
      return {
        ...p,
        tx: clamp(r2(a.p[0]), -10, 10),
        ty: clamp(r2(a.p[1]), -10, 10),
        tz: clamp(r2(a.p[2]), -10, 10),
      };
    case 'upTip':
      return {
        ...p,
        upx: clamp(r2(a.p[0] - p.ex), -5, 5),
        upy: clamp(r2(a.p[1] - p.ey), -5, 5),
        upz: clamp(r2(a.p[2] - p.ez), -5, 5),
      };
    case 'set': {
      const spec = params[a.key];
      return { ...p, [a.key]: clamp(a.value, spec.min ?? -10, spec.max ?? 10) };
    }
    case 'reset':
      return defaults(params);
  }
}

export const eyeOf = (p: Params): V3 => [p.ex, p.ey, p.ez];
export const targetOf = (p: Params): V3 => [p.tx, p.ty, p.tz];
export const upOf = (p: Params): V3 => [p.upx, p.upy, p.upz];

export interface CameraResult {
  ok: true;
  u: V3;
  v: V3;
  w: V3;
  g: V3;
  /** The viewing matrix as rows (the lecture writes it so). */
  rows: number[][];
  view: Float64Array | Float32Array;
}

/** The lecture's camera, or which degenerate case it is. */
export function camera(p: Params): CameraResult | { ok: false; why: 'eye' | 'up' } {
  const e = eyeOf(p);
  const t = targetOf(p);
  const g: V3 = [t[0] - e[0], t[1] - e[1], t[2] - e[2]];
  if (Math.hypot(...g) === 0) return { ok: false, why: 'eye' };
  try {
    const la = lookAt(e, t, upOf(p));
    const u = [...la.u] as V3;
    const v = [...la.v] as V3;
    const w = [...la.w] as V3;
    const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => la.view[c * 4 + r] ?? 0));
    return { ok: true, u, v, w, g, rows, view: la.view as Float64Array };
  } catch {
    return { ok: false, why: 'up' };
  }
}
