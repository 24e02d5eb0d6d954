// The Torrance-Sparrow model widget: roughness, index of refraction, light and probe angles, and the factor curves.
import { bool, defaults, int, num, type ParamValues } from '../../services/params';
import {
  beckmannD,
  degToRad,
  f0FromIor,
  fresnelDielectric,
  geometricAttenuation,
  radToDeg,
  schlickFresnel,
} from '../../core';
import { matchedPhongKs, matchedShininess } from '../../render/spheres';
import { colour } from '../kit/colourfield';

export const params = {
  m: num(0.2, 0.05, 1, 'roughness', 0.01),
  ior: num(1.5, 1.05, 3, 'ior', 0.01),
  light: int(40, 0, 85, 'lightAngle'),
  probe: int(60, 0, 89, 'probeAngle'),
  il: num(2, 0, 5, 'il', 0.1),
  kd: colour('1e3a8a', 'kd'),
  specOnly: bool(false, 'specOnly'),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  { type: 'set'; p: Partial<Params> } | { type: 'light'; delta: number } | { type: 'reset' };

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'set':
      return { ...p, ...a.p };
    case 'light':
      return { ...p, light: Math.max(0, Math.min(85, Math.round(p.light + a.delta))) };
    case 'reset':
      return defaults(params);
  }
}

/**
 * The factors at a point of the sphere's equator at `probeDeg` from the viewer, lit from `lightDeg` in the same
 * plane (l = (sin θl, 0, cos θl), v = (0, 0, 1), n = (sin θp, 0, cos θp)), through the core's D, F, G.
 */
export function factorsAt(p: Params, probeDeg = p.probe) {
  const l = [Math.sin(degToRad(p.light)), 0, Math.cos(degToRad(p.light))] as const;
  const n = [Math.sin(degToRad(probeDeg)), 0, Math.cos(degToRad(probeDeg))] as const;
  const hx = l[0];
  const hz = l[2] + 1;
  const hl = Math.hypot(hx, hz);
  const h = [hx / hl, 0, hz / hl] as const;
  const nl = n[0] * l[0] + n[2] * l[2];
  const nv = n[2];
  const nh = n[0] * h[0] + n[2] * h[2];
  const vh = h[2];
  const D = beckmannD(nh, p.m);
  const F = fresnelDielectric(vh, p.ior);
  const G = geometricAttenuation(nh, nv, nl, vh);
  const brdf = nl > 0 && nv > 0 ? (D * F * G) / (4 * nl * nv) : 0;
  // Phong with the matched lobe at the same point: ks·max(0, r·v)^ns, r·v = 2(n·l)n_z − l_z.
  const rv = 2 * nl * n[2] - l[2];
  const phong = nl > 0 && rv > 0 ? matchedPhongKs(p.m, p.ior) * rv ** matchedShininess(p.m) : 0;
  return {
    nl,
    nv,
    nh,
    vh,
    D,
    F,
    G,
    brdf,
    ct: Math.PI * brdf * Math.max(0, nl),
    phong,
    alphaDeg: radToDeg(Math.acos(Math.min(1, nh))),
  };
}

export interface Curves {
  deg: Float64Array;
  D: Float64Array;
  Fexact: Float64Array;
  Fschlick: Float64Array;
  /** G over the viewer angle θv for the mirror set-up: l at θv on the other side of n. */
  G: Float64Array;
}

/** The factor curves over 0°…90° in one-degree steps (written into `out`, which is reused). */
export function curves(p: Params, out: Curves): Curves {
  const f0 = f0FromIor(p.ior);
  for (let k = 0; k <= 90; k++) {
    const t = degToRad(k);
    const c = Math.cos(t);
    out.deg[k] = k;
    out.D[k] = beckmannD(c, p.m);
    out.Fexact[k] = fresnelDielectric(c, p.ior);
    out.Fschlick[k] = schlickFresnel(c, f0);
    // G for the current light and a viewer at k degrees on the opposite side, with n the macro normal.
    const lx = Math.sin(degToRad(p.light));
    const lz = Math.cos(degToRad(p.light));
    const vx = -Math.sin(t);
    const vz = c;
    const hx = lx + vx;
    const hz = lz + vz;
    const hl = Math.hypot(hx, hz);
    const nh = hl > 0 ? hz / hl : 1;
    const vh = hl > 0 ? (vx * hx + vz * hz) / hl : 1;
    out.G[k] = vh > 0 ? geometricAttenuation(nh, vz, lz, vh) : 0;
  }
  return out;
}

export function newCurves(): Curves {
  return {
    deg: new Float64Array(91),
    D: new Float64Array(91),
    Fexact: new Float64Array(91),
    Fschlick: new Float64Array(91),
    G: new Float64Array(91),
  };
}
