// Local lighting: the Phong model with its intermediate terms, and the Cook-Torrance / Torrance-Sparrow factors D, F, G.
import type { ReadonlyVec3, vec3 } from 'gl-matrix';
import type { RGB } from './colour';
import { requireFinite } from './errors';
import { dot3, normalize3, readVec3, toVec3, type Vec3Tuple } from './linalg';

/** The inputs of `phong`: unit or non-unit vectors from the surface point, reflection coefficients, intensities. */
export interface PhongInput {
  normal: ReadonlyVec3;
  /** From the surface point towards the light. */
  toLight: ReadonlyVec3;
  /** From the surface point towards the viewer. */
  toViewer: ReadonlyVec3;
  ka: RGB;
  kd: RGB;
  ks: RGB;
  /** The exponent n_s, > 0. */
  shininess: number;
  /** Ambient intensity I_a. */
  ambient: RGB;
  /** Light intensity I_in (may exceed 1). */
  light: RGB;
}

/** The contract's result: the three terms and their sum, per channel, not clamped. */
interface PhongResult {
  ambient: RGB;
  diffuse: RGB;
  specular: RGB;
  color: RGB;
}

/** `phong`'s result with the intermediate values a widget shows. */
export interface PhongTerms extends PhongResult {
  /** The normalised vectors. */
  n: vec3;
  l: vec3;
  v: vec3;
  /** r = 2 (n.l) n - l, the mirror direction of l (unit length since n and l are). */
  r: vec3;
  nDotL: number;
  rDotV: number;
  /** max(0, n.l). */
  diffuseFactor: number;
  /** max(0, r.v)^shininess, and 0 where n.l <= 0 (a light behind the surface makes no highlight). */
  specularFactor: number;
}

function nonNegativeRgb(name: string, c: RGB): RGB {
  for (const key of ['r', 'g', 'b'] as const) {
    const v = requireFinite(`${name}.${key}`, c[key]);
    if (v < 0) throw new RangeError(`${name}.${key} must be >= 0, got ${v}`);
  }
  return { r: c.r, g: c.g, b: c.b };
}

const mul = (a: RGB, b: RGB, f: number): RGB => ({ r: a.r * b.r * f, g: a.g * b.g * f, b: a.b * b.b * f });

/**
 * Phong with every intermediate value. Vectors are normalised first (a zero vector throws a RangeError);
 * ambient = ka*Ia (the summary's "k + I" is a typo); diffuse = kd*I*max(0, n.l);
 * specular = ks*I*max(0, r.v)^shininess with r = 2(n.l)n - l (the summary lost the minus), 0 where n.l <= 0.
 * Coefficients and intensities must be finite and >= 0; the sum is not clamped.
 */
export function phongTerms(p: PhongInput): PhongTerms {
  const n = normalize3('normal', readVec3('normal', p.normal));
  const l = normalize3('toLight', readVec3('toLight', p.toLight));
  const v = normalize3('toViewer', readVec3('toViewer', p.toViewer));
  const ka = nonNegativeRgb('ka', p.ka);
  const kd = nonNegativeRgb('kd', p.kd);
  const ks = nonNegativeRgb('ks', p.ks);
  const ia = nonNegativeRgb('ambient', p.ambient);
  const il = nonNegativeRgb('light', p.light);
  const shininess = requireFinite('shininess', p.shininess);
  if (!(shininess > 0)) throw new RangeError(`shininess must be > 0, got ${shininess}`);

  const nDotL = dot3(n, l);
  const r: Vec3Tuple = [2 * nDotL * n[0] - l[0], 2 * nDotL * n[1] - l[1], 2 * nDotL * n[2] - l[2]];
  const rDotV = dot3(r, v);
  const diffuseFactor = Math.max(0, nDotL);
  const specularFactor = nDotL > 0 ? Math.max(0, rDotV) ** shininess : 0;

  const ambient = mul(ka, ia, 1);
  const diffuse = mul(kd, il, diffuseFactor);
  const specular = mul(ks, il, specularFactor);
  const color = {
    r: ambient.r + diffuse.r + specular.r,
    g: ambient.g + diffuse.g + specular.g,
    b: ambient.b + diffuse.b + specular.b,
  };
  return {
    ambient,
    diffuse,
    specular,
    color,
    n: toVec3(n),
    l: toVec3(l),
    v: toVec3(v),
    r: toVec3(r),
    nDotL,
    rDotV,
    diffuseFactor,
    specularFactor,
  };
}

/** The contract's Phong model; the result also carries `phongTerms`' intermediate fields. */
export function phong(p: PhongInput): PhongTerms {
  return phongTerms(p);
}

// ---------------------------------------------------------------------------------------------------------
// Torrance-Sparrow / Cook-Torrance: specular = D F G / (4 (n.l)(n.v))

function requireCos(name: string, c: number): number {
  requireFinite(name, c);
  // Dot products of unit vectors overshoot ±1 by rounding; clamping keeps them usable.
  return Math.max(-1, Math.min(1, c));
}

/**
 * Beckmann microfacet distribution D(n.h) = exp(-tan²θ / m²) / (π m² cos⁴θ), θ the angle between n and h,
 * m the rms slope (roughness) > 0. With the π it is normalised: the integral of D(h) (n.h) over the
 * hemisphere is 1 (Cook and Torrance's 1982 paper prints it without π). 0 for n.h <= 0.
 */
export function beckmannD(nh: number, roughness: number): number {
  const c = requireCos('nh', nh);
  requireFinite('roughness', roughness);
  if (!(roughness > 0)) throw new RangeError(`roughness must be > 0, got ${roughness}`);
  if (c <= 0) return 0;
  const c2 = c * c;
  const m2 = roughness * roughness;
  const tan2 = (1 - c2) / c2;
  return Math.exp(-tan2 / m2) / (Math.PI * m2 * c2 * c2);
}

/** Schlick's approximation F = f0 + (1 - f0)(1 - cosθ)^5; cosθ is clamped to [0, 1], f0 must lie in [0, 1]. */
export function schlickFresnel(cosTheta: number, f0: number): number {
  const c = Math.max(0, requireCos('cosTheta', cosTheta));
  requireFinite('f0', f0);
  if (f0 < 0 || f0 > 1) throw new RangeError(`f0 must lie in [0, 1], got ${f0}`);
  return f0 + (1 - f0) * (1 - c) ** 5;
}

/** Reflectance at normal incidence from the relative index of refraction n > 0: ((n - 1)/(n + 1))². */
export function f0FromIor(n: number): number {
  requireFinite('n', n);
  if (!(n > 0)) throw new RangeError(`the index of refraction must be > 0, got ${n}`);
  return ((n - 1) / (n + 1)) ** 2;
}

/** The relative index of refraction with f0FromIor(n) = f0 and n >= 1; f0 must lie in [0, 1). */
export function iorFromF0(f0: number): number {
  requireFinite('f0', f0);
  if (f0 < 0 || f0 >= 1) throw new RangeError(`f0 must lie in [0, 1), got ${f0}`);
  const s = Math.sqrt(f0);
  return (1 + s) / (1 - s);
}

/**
 * The exact Fresnel reflectance of a dielectric for unpolarised light: the mean of the s- and p-polarised
 * reflectances. cosi is the cosine of the angle of incidence (|cosi| is used, clamped to 1); eta = n_t / n_i
 * > 0. Total internal reflection (eta < 1 beyond the critical angle) gives 1.
 */
export function fresnelDielectric(cosi: number, eta: number): number {
  const ci = Math.abs(requireCos('cosi', cosi));
  requireFinite('eta', eta);
  if (!(eta > 0)) throw new RangeError(`eta (the ratio of refractive indices) must be > 0, got ${eta}`);
  const sin2t = (1 - ci * ci) / (eta * eta);
  if (sin2t >= 1) return 1;
  const ct = Math.sqrt(1 - sin2t);
  const rs = (ci - eta * ct) / (ci + eta * ct);
  const rp = (eta * ci - ct) / (eta * ci + ct);
  return (rs * rs + rp * rp) / 2;
}

/**
 * Torrance-Sparrow's geometric attenuation for V-shaped grooves: G = min(1, 2(n.h)(n.v)/(v.h), 2(n.h)(n.l)/(v.h)),
 * the share of a facet neither shadowed (light side) nor masked (view side); in [0, 1] (negative terms give 0).
 * v.h must be > 0 (it is whenever h is the half vector of l and v with l != -v).
 */
export function geometricAttenuation(nh: number, nv: number, nl: number, vh: number): number {
  const cnh = requireCos('nh', nh);
  const cnv = requireCos('nv', nv);
  const cnl = requireCos('nl', nl);
  const cvh = requireCos('vh', vh);
  if (!(cvh > 0)) throw new RangeError(`vh must be > 0 (h between l and v), got ${vh}`);
  return Math.max(0, Math.min(1, (2 * cnh * cnv) / cvh, (2 * cnh * cnl) / cvh));
}

interface CookTorranceInput {
  normal: ReadonlyVec3;
  toLight: ReadonlyVec3;
  toViewer: ReadonlyVec3;
  /** Beckmann roughness m > 0 (rms slope of the facets). */
  roughness: number;
  /** Reflectance at normal incidence, in [0, 1]. */
  f0: number;
  /** Schlick's approximation (default) or the exact dielectric formula with n = iorFromF0(f0). */
  fresnel?: 'schlick' | 'dielectric';
}

interface CookTorranceTerms {
  n: vec3;
  l: vec3;
  v: vec3;
  /** The half vector (l + v)/|l + v|: the facet normal that mirrors l into v. */
  h: vec3;
  nDotL: number;
  nDotV: number;
  nDotH: number;
  vDotH: number;
  D: number;
  F: number;
  G: number;
  /** The specular BRDF value D F G / (4 (n.l)(n.v)); 0 where n.l <= 0 or n.v <= 0. */
  specular: number;
  /** specular * max(0, n.l): the reflected radiance for a unit light intensity. */
  radiance: number;
}

/**
 * The Cook-Torrance specular term and its factors. Vectors are normalised first; l = -v (no half vector)
 * throws a RangeError. F is evaluated at v.h, the angle at the facet.
 */
export function cookTorrance(p: CookTorranceInput): CookTorranceTerms {
  const n = normalize3('normal', readVec3('normal', p.normal));
  const l = normalize3('toLight', readVec3('toLight', p.toLight));
  const v = normalize3('toViewer', readVec3('toViewer', p.toViewer));
  const h = normalize3('the half vector l + v (toLight = -toViewer)', [
    l[0] + v[0],
    l[1] + v[1],
    l[2] + v[2],
  ]);
  const nDotL = dot3(n, l);
  const nDotV = dot3(n, v);
  const nDotH = dot3(n, h);
  const vDotH = Math.max(1e-300, dot3(v, h));
  const D = beckmannD(nDotH, p.roughness);
  const mode = p.fresnel ?? 'schlick';
  if (mode !== 'schlick' && mode !== 'dielectric') {
    throw new RangeError(`fresnel must be 'schlick' or 'dielectric', got ${String(mode)}`);
  }
  const F = mode === 'schlick' ? schlickFresnel(vDotH, p.f0) : fresnelDielectric(vDotH, iorFromF0(p.f0));
  const G = geometricAttenuation(nDotH, nDotV, nDotL, vDotH);
  const specular = nDotL > 0 && nDotV > 0 ? (D * F * G) / (4 * nDotL * nDotV) : 0;
  return {
    n: toVec3(n),
    l: toVec3(l),
    v: toVec3(v),
    h: toVec3(h),
    nDotL,
    nDotV,
    nDotH,
    vDotH,
    D,
    F,
    G,
    specular,
    radiance: specular * Math.max(0, nDotL),
  };
}

/** What becomes of light meeting matter (the summary: absorbed, reflected, scattered, refracted, passed on). */
interface MatterShares {
  /** Mirrored at the surface (specular). */
  reflected: number;
  /** Scattered into every direction above the surface (diffuse). */
  scattered: number;
  /** Refracted into the material at the surface and passed on through it. */
  transmitted: number;
  /** Turned into heat: what is left, 1 − the other three. */
  absorbed: number;
}

/**
 * The shares of the incoming light: each of reflected, scattered, transmitted in [0, 1] and their sum at most 1
 * (energy is conserved); absorbed is the rest. Anything else throws a RangeError that names the problem.
 */
export function matterShares(reflected: number, scattered: number, transmitted: number): MatterShares {
  const parts = { reflected, scattered, transmitted };
  for (const [name, v] of Object.entries(parts)) {
    requireFinite(name, v);
    if (v < 0 || v > 1) throw new RangeError(`${name} must lie in [0, 1], got ${v}`);
  }
  const sum = reflected + scattered + transmitted;
  if (sum > 1 + 1e-12)
    throw new RangeError(`reflected + scattered + transmitted must be at most 1 (energy), got ${sum}`);
  return { reflected, scattered, transmitted, absorbed: Math.max(0, 1 - sum) };
}

/**
 * The diffuse factor max(0, n · l) as the summary's formula takes it: with `normalise` the cosine of the angle
 * between n and l (n · l / (|n| |l|)), without it the raw dot product, which grows with both lengths — the
 * mistake the summary warns of ("Vektoren sollten vor dem Einsetzen in die Formeln normiert werden"). A zero
 * vector gives 0 when normalising.
 */
export function diffuseFactor(n: ReadonlyVec3, l: ReadonlyVec3, normalise: boolean): number {
  const a = readVec3('n', n);
  const b = readVec3('l', l);
  const d = dot3(a, b);
  if (!normalise) return Math.max(0, d);
  const len = Math.hypot(a[0], a[1], a[2]) * Math.hypot(b[0], b[1], b[2]);
  return len === 0 ? 0 : Math.max(0, d / len);
}

/** The BRDFs the lecture names: Lambert, Phong (the lecture's model, and its normalised modified form), Torrance-Sparrow. */
export type BrdfKind = 'lambert' | 'phong' | 'mphong' | 'torrance';

interface BrdfParams {
  /** Diffuse albedo ρ_d in [0, 1]: the Lambert part is ρ_d / π. */
  kd: number;
  /** Specular coefficient in [0, 1]. */
  ks: number;
  /** Phong exponent n_s > 0. */
  shininess: number;
  /** Beckmann rms slope m > 0 (Torrance-Sparrow). */
  roughness: number;
  /** Relative index of refraction > 0 (the exact dielectric Fresnel term of Torrance-Sparrow). */
  ior: number;
}

/**
 * The BRDF f_s(l → v) in 1/sr: how much of the irradiance arriving from l leaves as radiance towards v, so that
 * a point light of intensity I gives L_out = f_s · I · (n · l). All vectors point away from the surface and are
 * normalised here. 0 where n · l ≤ 0 or n · v ≤ 0.
 * - 'lambert': ρ_d / π.
 * - 'phong': the lecture's Phong terms as a BRDF, (ρ_d (n·l) + k_s max(0, r·v)^n) / (π (n·l)) — the division by
 *   n · l makes it non-reciprocal: f_s(l → v) ≠ f_s(v → l) in general.
 * - 'mphong': the modified Phong BRDF ρ_d / π + k_s (n + 2) / (2π) max(0, r·v)^n (reciprocal, energy-bounded).
 * - 'torrance': ρ_d / π + k_s D F G / (4 (n·l)(n·v)) with Beckmann's D, the exact dielectric F(v·h) and the
 *   V-groove G.
 */
export function brdfValue(
  kind: BrdfKind,
  n: ReadonlyVec3,
  l: ReadonlyVec3,
  v: ReadonlyVec3,
  p: BrdfParams,
): number {
  for (const name of ['kd', 'ks', 'shininess', 'roughness', 'ior'] as const) requireFinite(name, p[name]);
  if (p.kd < 0 || p.kd > 1 || p.ks < 0 || p.ks > 1) throw new RangeError('kd and ks must lie in [0, 1]');
  if (!(p.shininess > 0) || !(p.roughness > 0) || !(p.ior > 0))
    throw new RangeError('shininess, roughness and ior must be > 0');
  const nn = normalize3('n', readVec3('n', n));
  const ll = normalize3('l', readVec3('l', l));
  const vv = normalize3('v', readVec3('v', v));
  const nl = dot3(nn, ll);
  const nv = dot3(nn, vv);
  if (nl <= 0 || nv <= 0) return 0;
  const diffuse = p.kd / Math.PI;
  if (kind === 'lambert') return diffuse;
  if (kind === 'torrance') {
    const hx = ll[0] + vv[0];
    const hy = ll[1] + vv[1];
    const hz = ll[2] + vv[2];
    const hl = Math.hypot(hx, hy, hz);
    const h: Vec3Tuple = [hx / hl, hy / hl, hz / hl];
    const nh = Math.min(1, dot3(nn, h));
    const vh = Math.min(1, dot3(vv, h));
    const spec =
      (beckmannD(nh, p.roughness) * fresnelDielectric(vh, p.ior) * geometricAttenuation(nh, nv, nl, vh)) /
      (4 * nl * nv);
    return diffuse + p.ks * spec;
  }
  // r = 2 (n·l) n − l, the mirror direction of l.
  const r: Vec3Tuple = [2 * nl * nn[0] - ll[0], 2 * nl * nn[1] - ll[1], 2 * nl * nn[2] - ll[2]];
  const lobe = Math.max(0, dot3(r, vv)) ** p.shininess;
  if (kind === 'mphong') return diffuse + (p.ks * (p.shininess + 2) * lobe) / (2 * Math.PI);
  return diffuse + (p.ks * lobe) / (Math.PI * nl);
}
