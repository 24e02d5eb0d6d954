// Analytic spheres per pixel: an orthographic view of a unit sphere (the normal at each pixel is exact), lit with
// Phong's terms or Cook-Torrance, written straight into a framebuffer without allocating.
import {
  beckmannD,
  fresnelDielectric,
  geometricAttenuation,
  phongTerms,
  requireFinite,
  type RGB,
} from '../core';
import { packColor, type Framebuffer } from './framebuffer';

/** A light in view space (x right, y up, z towards the viewer; the sphere has radius 1 at the origin). */
export interface SphereLight {
  kind: 'directional' | 'point';
  /** Directional: the direction towards the light. Point: the light's position. */
  x: number;
  y: number;
  z: number;
}

interface SphereView {
  /** Half the framebuffer's width in sphere radii (1 = the sphere touches the edges). */
  extent: number;
}

export interface PhongMaterial {
  ka: RGB;
  kd: RGB;
  ks: RGB;
  shininess: number;
  /** Ambient intensity I_a (grey). */
  ia: number;
  /** Light intensity I (grey). */
  il: number;
}

export type PhongTerm = 'ambient' | 'diffuse' | 'specular' | 'sum';

/** The view-space point and normal under pixel (col, row): false outside the sphere. Writes into `out`. */
export function spherePoint(
  fb: Framebuffer,
  view: SphereView,
  col: number,
  row: number,
  out: Float64Array,
): boolean {
  const half = Math.min(fb.width, fb.height) / 2;
  const s = view.extent / half;
  const x = (col + 0.5 - fb.width / 2) * s;
  const y = (fb.height / 2 - (row + 0.5)) * s;
  const q = 1 - x * x - y * y;
  if (q <= 0) return false;
  out[0] = x;
  out[1] = y;
  out[2] = Math.sqrt(q);
  return true;
}

/** Pixel (col, row) of the view-space point (x, y) (fractional). */
export function sphereToPixel(fb: Framebuffer, view: SphereView, x: number, y: number): [number, number] {
  const half = Math.min(fb.width, fb.height) / 2;
  const s = half / view.extent;
  return [fb.width / 2 + x * s - 0.5, fb.height / 2 - y * s - 0.5];
}

function checkLight(light: SphereLight): void {
  requireFinite('light x', light.x);
  requireFinite('light y', light.y);
  requireFinite('light z', light.z);
  if (light.kind === 'directional' && light.x === 0 && light.y === 0 && light.z === 0) {
    throw new RangeError('a directional light needs a direction other than (0, 0, 0)');
  }
  if (light.kind !== 'directional' && light.kind !== 'point')
    throw new RangeError('light kind must be directional or point');
}

function checkView(view: SphereView): void {
  requireFinite('extent', view.extent);
  if (!(view.extent >= 1)) throw new RangeError(`extent must be >= 1, got ${view.extent}`);
}

const P = new Float64Array(3);

/**
 * The direction towards the light from surface point p (written into out, unit length); false where it is
 * undefined (a point light exactly on the surface).
 */
function toLight(light: SphereLight, px: number, py: number, pz: number, out: Float64Array): boolean {
  let lx = light.x;
  let ly = light.y;
  let lz = light.z;
  if (light.kind === 'point') {
    lx -= px;
    ly -= py;
    lz -= pz;
  }
  const len = Math.sqrt(lx * lx + ly * ly + lz * lz);
  if (!(len > 1e-12)) return false;
  out[0] = lx / len;
  out[1] = ly / len;
  out[2] = lz / len;
  return true;
}

const L = new Float64Array(3);
/** One pixel's Phong terms: [ambient, diffuse, specular] per channel, written into this scratch array. */
export const PHONG_PIXEL = new Float64Array(9);

/**
 * Phong at one sphere point with normal n = p and the orthographic viewer v = (0, 0, 1), the core's formula
 * inlined (r·v = 2(n·l)n_z − l_z): ambient = ka·Ia, diffuse = kd·I·max(0, n·l), specular = ks·I·max(0, r·v)^ns,
 * 0 where n·l <= 0. Result in PHONG_PIXEL (3 × rgb). Tested equal to core phongTerms.
 */
export function phongAtSpherePoint(
  light: SphereLight,
  m: PhongMaterial,
  nx: number,
  ny: number,
  nz: number,
): void {
  const ok = toLight(light, nx, ny, nz, L);
  const lx = L[0] ?? 0;
  const ly = L[1] ?? 0;
  const lz = L[2] ?? 0;
  const nl = ok ? nx * lx + ny * ly + nz * lz : 0;
  const rv = 2 * nl * nz - lz;
  const d = nl > 0 ? nl : 0;
  const s = nl > 0 && rv > 0 ? rv ** m.shininess : 0;
  const o = PHONG_PIXEL;
  o[0] = m.ka.r * m.ia;
  o[1] = m.ka.g * m.ia;
  o[2] = m.ka.b * m.ia;
  o[3] = m.kd.r * m.il * d;
  o[4] = m.kd.g * m.il * d;
  o[5] = m.kd.b * m.il * d;
  o[6] = m.ks.r * m.il * s;
  o[7] = m.ks.g * m.il * s;
  o[8] = m.ks.b * m.il * s;
}

/** Validates the inputs once through the core (it throws a RangeError that names the bad value). */
function checkPhong(light: SphereLight, m: PhongMaterial): void {
  checkLight(light);
  phongTerms({
    normal: [0, 0, 1],
    toLight: [0, 0, 1],
    toViewer: [0, 0, 1],
    ka: m.ka,
    kd: m.kd,
    ks: m.ks,
    shininess: m.shininess,
    ambient: { r: m.ia, g: m.ia, b: m.ia },
    light: { r: m.il, g: m.il, b: m.il },
  });
}

/**
 * Renders one of Phong's terms (or their sum) on the sphere; outside it the pixels become `background`.
 * Colours are clamped to [0, 1] when packed. Returns the number of sphere pixels.
 */
export function renderPhongSphere(
  fb: Framebuffer,
  view: SphereView,
  light: SphereLight,
  m: PhongMaterial,
  term: PhongTerm,
  background = 0,
): number {
  checkView(view);
  checkPhong(light, m);
  const o = PHONG_PIXEL;
  const wa = term === 'ambient' || term === 'sum' ? 1 : 0;
  const wd = term === 'diffuse' || term === 'sum' ? 1 : 0;
  const ws = term === 'specular' || term === 'sum' ? 1 : 0;
  let count = 0;
  const color = fb.color;
  for (let row = 0; row < fb.height; row++) {
    for (let col = 0; col < fb.width; col++) {
      const i = row * fb.width + col;
      if (!spherePoint(fb, view, col, row, P)) {
        color[i] = background;
        continue;
      }
      count++;
      phongAtSpherePoint(light, m, P[0] ?? 0, P[1] ?? 0, P[2] ?? 1);
      color[i] = packColor(
        wa * (o[0] ?? 0) + wd * (o[3] ?? 0) + ws * (o[6] ?? 0),
        wa * (o[1] ?? 0) + wd * (o[4] ?? 0) + ws * (o[7] ?? 0),
        wa * (o[2] ?? 0) + wd * (o[5] ?? 0) + ws * (o[8] ?? 0),
      );
    }
  }
  return count;
}

interface MicrofacetMaterial {
  kd: RGB;
  /** Specular colour (a tint; white for dielectrics). */
  ks: RGB;
  ka: RGB;
  ia: number;
  il: number;
  /** Beckmann roughness m > 0. */
  roughness: number;
  /** Relative index of refraction (> 0), for the exact dielectric Fresnel term. */
  ior: number;
}

/**
 * The Cook-Torrance specular radiance for unit light intensity at one point, scaled by π so that a normalised
 * D makes a highlight of the same peak as Phong's ks when matched (see matchedShininess): π·D·F·G/(4 n·v).
 * (That is π times the BRDF D F G/(4 (n·l)(n·v)) times n·l.) 0 where n·l <= 0 or n·v <= 0.
 */
export function cookTorranceRadiance(
  nx: number,
  ny: number,
  nz: number,
  lx: number,
  ly: number,
  lz: number,
  vx: number,
  vy: number,
  vz: number,
  roughness: number,
  ior: number,
): number {
  const nl = nx * lx + ny * ly + nz * lz;
  const nv = nx * vx + ny * vy + nz * vz;
  if (!(nl > 0) || !(nv > 0)) return 0;
  let hx = lx + vx;
  let hy = ly + vy;
  let hz = lz + vz;
  const hl = Math.sqrt(hx * hx + hy * hy + hz * hz);
  if (!(hl > 1e-12)) return 0;
  hx /= hl;
  hy /= hl;
  hz /= hl;
  const nh = nx * hx + ny * hy + nz * hz;
  const vh = vx * hx + vy * hy + vz * hz;
  if (!(vh > 0)) return 0;
  const D = beckmannD(Math.min(1, nh), roughness);
  const F = fresnelDielectric(Math.min(1, vh), ior);
  const G = geometricAttenuation(Math.min(1, nh), Math.min(1, nv), Math.min(1, nl), Math.min(1, vh));
  return (Math.PI * D * F * G) / (4 * nv);
}

/**
 * Phong's exponent whose lobe matches Beckmann roughness m near the peak. Blinn's (n·h)^k matches Beckmann with
 * k = 2/m² − 2; Phong's r·v measures twice the angle that n·h does (near the peak (r·v)^n ≈ exp(−2nα²) with α
 * the angle between n and h), so n_s = (2/m² − 2)/4, at least 1.
 */
export function matchedShininess(roughness: number): number {
  return Math.max(1, (2 / (roughness * roughness) - 2) / 4);
}

/** Phong's ks that gives the Cook-Torrance highlight's peak at normal incidence: π·D(1)·F(0°)/4 = F0/(4m²). */
export function matchedPhongKs(roughness: number, ior: number): number {
  const f0 = ((ior - 1) / (ior + 1)) ** 2;
  return f0 / (4 * roughness * roughness);
}

/**
 * A sphere lit by a directional light with Lambert diffuse plus either the Cook-Torrance specular term or the
 * matched Phong lobe (same peak at normal incidence, n_s = matchedShininess): ambient + kd·I·max(0, n·l)
 * + ks·I·spec. `specularOnly` leaves out ambient and diffuse. Returns the brightest specular value seen.
 */
export function renderMicrofacetSphere(
  fb: Framebuffer,
  view: SphereView,
  light: SphereLight,
  m: MicrofacetMaterial,
  model: 'cook-torrance' | 'phong',
  specularOnly = false,
  background = 0,
): number {
  checkView(view);
  checkLight(light);
  requireFinite('roughness', m.roughness);
  requireFinite('ior', m.ior);
  if (!(m.roughness > 0)) throw new RangeError(`roughness must be > 0, got ${m.roughness}`);
  if (!(m.ior > 0)) throw new RangeError(`the index of refraction must be > 0, got ${m.ior}`);
  const ns = matchedShininess(m.roughness);
  const kp = matchedPhongKs(m.roughness, m.ior);
  const amb = specularOnly ? 0 : m.ia;
  const dif = specularOnly ? 0 : m.il;
  let peak = 0;
  const color = fb.color;
  for (let row = 0; row < fb.height; row++) {
    for (let col = 0; col < fb.width; col++) {
      const i = row * fb.width + col;
      if (!spherePoint(fb, view, col, row, P)) {
        color[i] = background;
        continue;
      }
      const nx = P[0] ?? 0;
      const ny = P[1] ?? 0;
      const nz = P[2] ?? 1;
      const ok = toLight(light, nx, ny, nz, L);
      const lx = L[0] ?? 0;
      const ly = L[1] ?? 0;
      const lz = L[2] ?? 0;
      const nl = ok ? nx * lx + ny * ly + nz * lz : 0;
      let spec = 0;
      if (ok && nl > 0) {
        if (model === 'cook-torrance')
          spec = cookTorranceRadiance(nx, ny, nz, lx, ly, lz, 0, 0, 1, m.roughness, m.ior);
        else {
          const rv = 2 * nl * nz - lz;
          spec = rv > 0 ? kp * rv ** ns : 0;
        }
      }
      if (spec > peak) peak = spec;
      const d = nl > 0 ? nl * dif : 0;
      const s = spec * m.il;
      color[i] = packColor(
        m.ka.r * amb + m.kd.r * d + m.ks.r * s,
        m.ka.g * amb + m.kd.g * d + m.ks.g * s,
        m.ka.b * amb + m.kd.b * d + m.ks.b * s,
      );
    }
  }
  return peak;
}

/**
 * The diffuse factor on a sphere of `radius` at the origin, lit by a point light at `light`, seen from +z:
 * normalised, max(0, cos φ) of n = p − c and l = L − p; raw, max(0, n · l) as it is without normalising.
 * The surface colour `albedo` is scaled by the factor; a factor above 1 cannot be shown and is painted white.
 * Returns the share of the sphere's pixels above 1 (0 when normalised, up to rounding).
 */
export function renderNormaliseSphere(
  fb: Framebuffer,
  radius: number,
  light: readonly [number, number, number],
  normalise: boolean,
  albedo: RGB,
  background = 0,
): number {
  if (!(radius > 0) || !light.every(Number.isFinite)) throw new RangeError('radius > 0 and a finite light');
  const white = packColor(1, 1, 1);
  const color = fb.color;
  let inside = 0;
  let over = 0;
  for (let row = 0; row < fb.height; row++) {
    for (let col = 0; col < fb.width; col++) {
      const i = row * fb.width + col;
      if (!spherePoint(fb, { extent: 1.1 }, col, row, P)) {
        color[i] = background;
        continue;
      }
      inside++;
      // p = r · (unit point); n = p − c = p; l = L − p.
      const nx = radius * (P[0] ?? 0);
      const ny = radius * (P[1] ?? 0);
      const nz = radius * (P[2] ?? 0);
      const lx = light[0] - nx;
      const ly = light[1] - ny;
      const lz = light[2] - nz;
      const d = nx * lx + ny * ly + nz * lz;
      const f = d <= 0 ? 0 : normalise ? d / (radius * Math.hypot(lx, ly, lz)) : d;
      if (f > 1 + 1e-9) {
        over++;
        color[i] = white;
      } else color[i] = packColor(albedo.r * f, albedo.g * f, albedo.b * f);
    }
  }
  return inside === 0 ? 0 : over / inside;
}
