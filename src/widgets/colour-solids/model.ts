// The "RGB cube and HSV cone" model: the colour, the shared camera angles, the cut, and where the colour sits in each solid.
import { bool, num, type ParamValues } from '../../services/params';
import { rgbToHsv, type HSV, type RGB } from '../../core';
import { rgbParam } from '../kit/colourfield';

export const params = {
  c: rgbParam('#e07b39', 'colour'),
  yaw: num(35, -180, 180, 'yaw', 1),
  pitch: num(28, -10, 85, 'pitch', 1),
  cut: bool(true, 'cut'),
} as const;
export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'colour'; rgb: RGB }
  | { type: 'rotate'; dyaw: number; dpitch: number }
  | { type: 'set'; patch: Partial<Params> };

function wrapYaw(y: number): number {
  // Keep the angle in [−180, 180] so the slider and the link stay in range while a drag goes round and round.
  let a = ((((y + 180) % 360) + 360) % 360) - 180;
  if (a === -180 && y > 0) a = 180;
  return a;
}

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'colour':
      return { ...p, c: a.rgb };
    case 'rotate':
      return {
        ...p,
        yaw: Number.isFinite(a.dyaw) ? wrapYaw(p.yaw + a.dyaw) : p.yaw,
        pitch: Number.isFinite(a.dpitch) ? params.pitch.coerce(p.pitch + a.dpitch) : p.pitch,
      };
    case 'set': {
      const next = { ...p, ...a.patch };
      return {
        ...next,
        yaw: params.yaw.coerce(next.yaw),
        pitch: params.pitch.coerce(next.pitch),
        cut: next.cut === true,
      };
    }
  }
}

/** Where the colour sits: the cube point is (r, g, b); the hexcone point is at height v, hue angle h, hexagonal radius s·v. */
export interface Placement {
  hsv: HSV;
  cube: [number, number, number];
  coneRadius: number;
  /** The cut height (the colour's value v): the cube is cut to [0, v]³, the cone at height v. */
  cutAt: number;
}

export function place(p: Params): Placement {
  const hsv = rgbToHsv(p.c);
  return { hsv, cube: [p.c.r, p.c.g, p.c.b], coneRadius: hsv.s * hsv.v, cutAt: p.cut ? hsv.v : 1 };
}
