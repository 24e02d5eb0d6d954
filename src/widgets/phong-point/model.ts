// The "Phong at one point" model: the parameter table (angles in degrees, colours, n_s, intensities) and pure actions.
import { defaults, int, num, type ParamValues } from '../../services/params';
import { degToRad, phongTerms, type PhongTerms, radToDeg } from '../../core';
import { rgbParam } from '../kit/colourfield';

export const params = {
  // Angles from the normal in the diagram's plane, positive towards the right; beyond ±90° is behind the surface.
  light: int(40, -180, 180, 'lightAngle'),
  viewer: int(-25, -180, 180, 'viewerAngle'),
  ka: rgbParam('3366cc', 'ka'),
  kd: rgbParam('3b82f6', 'kd'),
  ks: rgbParam('ffffff', 'ks'),
  ns: int(20, 1, 256, 'ns'),
  ia: num(0.25, 0, 1, 'ia', 0.05),
  il: num(1, 0, 2, 'il', 0.05),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'light'; deg: number }
  | { type: 'viewer'; deg: number }
  | { type: 'set'; p: Partial<Params> }
  | { type: 'reset' };

/** An angle in degrees wrapped into [−180, 180] and rounded to a whole degree. */
export function wrapDeg(d: number): number {
  if (!Number.isFinite(d)) return 0;
  let a = Math.round(d) % 360;
  if (a > 180) a -= 360;
  if (a < -180) a += 360;
  return a;
}

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'light':
      return { ...p, light: wrapDeg(a.deg) };
    case 'viewer':
      return { ...p, viewer: wrapDeg(a.deg) };
    case 'set':
      return { ...p, ...a.p };
    case 'reset':
      return defaults(params);
  }
}

/** The unit vector in the diagram's plane at `deg` from the normal (0, 1, 0), as a 3D vector with z = 0. */
export function dirFromAngle(deg: number): [number, number, number] {
  const t = degToRad(deg);
  return [Math.sin(t), Math.cos(t), 0];
}

/** The diagram's angle (degrees from the normal, positive to the right) of a direction (x, y). */
export function angleOf(x: number, y: number): number {
  return radToDeg(Math.atan2(x, y));
}

const GREY = (v: number): { r: number; g: number; b: number } => ({ r: v, g: v, b: v });

/** The core's Phong terms for the widget's setup: the normal is (0, 1, 0). */
export function terms(p: Params, viewerDeg = p.viewer): PhongTerms {
  return phongTerms({
    normal: [0, 1, 0],
    toLight: dirFromAngle(p.light),
    toViewer: dirFromAngle(viewerDeg),
    ka: p.ka,
    kd: p.kd,
    ks: p.ks,
    shininess: p.ns,
    ambient: GREY(p.ia),
    light: GREY(p.il),
  });
}
