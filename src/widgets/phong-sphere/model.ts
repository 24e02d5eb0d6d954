// The "three terms on a sphere" model: light type and position, material, and pure actions (move, orbit, reset).
import { degToRad } from '../../core';
import { choice, defaults, int, num, type ParamValues } from '../../services/params';
import { rgbParam } from '../kit/colourfield';
import type { PhongMaterial, SphereLight } from '../../render/spheres';

/** Half the view's width in sphere radii: the light can sit a little outside the sphere's silhouette. */
export const EXTENT = 1.6;

export const params = {
  kind: choice(['point', 'directional'], 'point', 'lightKind'),
  lx: num(0.9, -EXTENT, EXTENT, 'lightX', 0.01),
  ly: num(0.8, -EXTENT, EXTENT, 'lightY', 0.01),
  lz: num(2, -3, 3, 'lightZ', 0.05),
  ns: int(30, 1, 256, 'ns'),
  ka: rgbParam('b91c1c', 'ka'),
  kd: rgbParam('dc2626', 'kd'),
  ks: rgbParam('ffffff', 'ks'),
  ia: num(0.2, 0, 1, 'ia', 0.05),
  il: num(1, 0, 2, 'il', 0.05),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'moveLight'; x: number; y: number }
  | { type: 'nudge'; dx: number; dy: number }
  | { type: 'orbit'; deg: number }
  | { type: 'set'; p: Partial<Params> }
  | { type: 'reset' };

const clamp = (v: number, lo: number, hi: number): number =>
  Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : 0;
const round2 = (v: number): number => Math.round(v * 100) / 100;

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'moveLight':
      return { ...p, lx: round2(clamp(a.x, -EXTENT, EXTENT)), ly: round2(clamp(a.y, -EXTENT, EXTENT)) };
    case 'nudge':
      return reduce(p, { type: 'moveLight', x: p.lx + a.dx, y: p.ly + a.dy });
    case 'orbit': {
      // Turns the light about the viewing axis: the highlight travels around the sphere.
      const t = degToRad(a.deg);
      const c = Math.cos(t);
      const s = Math.sin(t);
      return reduce(p, { type: 'moveLight', x: c * p.lx - s * p.ly, y: s * p.lx + c * p.ly });
    }
    case 'set':
      return { ...p, ...a.p };
    case 'reset':
      return defaults(params);
  }
}

export function lightOf(p: Params): SphereLight {
  return { kind: p.kind, x: p.lx, y: p.ly, z: p.lz };
}

export function materialOf(p: Params): PhongMaterial {
  return { ka: p.ka, kd: p.kd, ks: p.ks, shininess: p.ns, ia: p.ia, il: p.il };
}

/**
 * Where a directional light's highlight centre lies: r = v exactly where n is the half vector
 * h = (l + v)/|l + v| with v = (0, 0, 1). Undefined for l = −v.
 */
export function highlightNormal(lx: number, ly: number, lz: number): [number, number, number] | undefined {
  const len = Math.hypot(lx, ly, lz);
  if (!(len > 0)) return undefined;
  const hx = lx / len;
  const hy = ly / len;
  const hz = lz / len + 1;
  const hl = Math.hypot(hx, hy, hz);
  if (!(hl > 1e-9)) return undefined;
  return [hx / hl, hy / hl, hz / hl];
}
