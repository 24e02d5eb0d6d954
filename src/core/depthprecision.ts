// Depth precision: the perspective map from eye distance to window depth, its quantisation in the usual depth
// formats, the smallest eye-distance step each format resolves at a distance, and z-fighting counted on two
// nearly coplanar surfaces (a wall and a poster on it) drawn through a small z-buffer.
//
// Convention: d is the eye distance along the viewing direction (−z_eye, not the Euclidean distance), the
// projection is OpenGL's with glDepthRange(0, 1): z_w(d) = f/(f − n)·(1 − n/d), 0 at the near plane, 1 at the
// far plane, smaller is nearer. Reversed-Z stores 1 − z_w = n/(f − n)·(f/d − 1): 1 at near, 0 at far, larger is
// nearer. The depth is computed exactly (float64) and then stored: that isolates the storage's rounding.
import { requireFinite } from './errors';
import type { DepthRange } from './zbuffer';

export const DEPTH_FORMATS = ['unorm16', 'unorm24', 'float32', 'float32rev'] as const;
/** 16- and 24-bit fixed point (unsigned normalised), 32-bit float, and 32-bit float with reversed Z. */
export type DepthFormat = (typeof DEPTH_FORMATS)[number];

/** Throws a RangeError unless 0 < near < far, both finite. */
export function checkDepthRange(range: DepthRange): void {
  requireFinite('near', range.near);
  requireFinite('far', range.far);
  if (!(range.near > 0)) throw new RangeError(`near must be greater than 0, got ${range.near}`);
  if (!(range.far > range.near))
    throw new RangeError(`far must be greater than near (${range.near}), got ${range.far}`);
}

function checkFormat(format: DepthFormat): void {
  if (!(DEPTH_FORMATS as readonly string[]).includes(format))
    throw new RangeError(`depth format must be one of ${DEPTH_FORMATS.join(', ')}, got ${String(format)}`);
}

/** Whether the format stores reversed Z (larger is nearer; the depth test is GREATER). */
export const isReversedDepth = (format: DepthFormat): boolean => format === 'float32rev';

/** The fixed-point formats' bit count, or 0 for a float format. */
export function depthBits(format: DepthFormat): number {
  return format === 'unorm16' ? 16 : format === 'unorm24' ? 24 : 0;
}

// Unchecked forms for the pixel loop (the range is checked once by the caller).
function zOf(d: number, n: number, f: number, reversed: boolean): number {
  // Reversed: n (f − d) / (d (f − n)) directly, not 1 − z_w, so that nothing cancels near the far plane.
  return reversed ? (n * (f - d)) / (d * (f - n)) : (f * (d - n)) / (d * (f - n));
}

function quantize(z: number, format: DepthFormat): number {
  const bits = depthBits(format);
  if (bits === 0) return Math.fround(z);
  const m = 2 ** bits - 1;
  return Math.round(Math.min(1, Math.max(0, z)) * m) / m;
}

/**
 * Window depth of eye distance d: z_w = f/(f − n)·(1 − n/d) (standard), or 1 − z_w = n/(f − n)·(f/d − 1)
 * (reversed). d outside [near, far] gives a value outside [0, 1] (it would be clipped).
 */
export function windowDepth(d: number, range: DepthRange, reversed = false): number {
  checkDepthRange(range);
  requireFinite('d', d);
  if (!(d > 0)) throw new RangeError(`the eye distance d must be greater than 0, got ${d}`);
  return zOf(d, range.near, range.far, reversed);
}

/** The inverse of `windowDepth`: d = n f / (f − z (f − n)) (standard), d = n f / (n + z (f − n)) (reversed). */
export function eyeDistance(z: number, range: DepthRange, reversed = false): number {
  checkDepthRange(range);
  requireFinite('z', z);
  const { near: n, far: f } = range;
  return reversed ? (n * f) / (n + z * (f - n)) : (n * f) / (f - z * (f - n));
}

/**
 * The value a depth buffer of the format stores for window depth z: fixed point with n bits keeps the integer
 * round(z · (2ⁿ − 1)) (returned here divided by 2ⁿ − 1, i.e. in [0, 1]); float32 rounds to the nearest float
 * (Math.fround, ties to even).
 */
export function quantizeDepth(z: number, format: DepthFormat): number {
  checkFormat(format);
  requireFinite('z', z);
  return quantize(z, format);
}

/** The integer a fixed-point format stores for z, round(z · (2ⁿ − 1)); for a float format the float32 bits. */
export function depthCode(z: number, format: DepthFormat): number {
  checkFormat(format);
  requireFinite('z', z);
  const bits = depthBits(format);
  if (bits > 0) return Math.round(Math.min(1, Math.max(0, z)) * (2 ** bits - 1));
  F32[0] = z;
  return U32[0] ?? 0;
}

/** The stored depth of eye distance d (in [near, far]) in the format, reversed where the format is. */
export function bufferDepth(d: number, range: DepthRange, format: DepthFormat): number {
  checkFormat(format);
  const z = windowDepth(d, range, isReversedDepth(format));
  if (d < range.near || d > range.far)
    throw new RangeError(`d must lie in [near, far] = [${range.near}, ${range.far}], got ${d}`);
  return quantize(z, format);
}

// Scratch for the float32 neighbours (module scope: no allocation per call).
const F32 = new Float32Array(1);
const U32 = new Uint32Array(F32.buffer);

/**
 * The representable stored value next to q (itself representable, in [0, 1]) upwards (dir 1) or downwards
 * (dir −1): (code ± 1)/(2ⁿ − 1) for fixed point, the adjacent float32 for float. May leave [0, 1].
 */
export function depthNeighbour(q: number, format: DepthFormat, dir: 1 | -1): number {
  checkFormat(format);
  requireFinite('q', q);
  const bits = depthBits(format);
  if (bits > 0) {
    const m = 2 ** bits - 1;
    return (Math.round(q * m) + dir) / m;
  }
  F32[0] = q;
  if (F32[0] === 0) return dir > 0 ? 2 ** -149 : -(2 ** -149);
  // q > 0: the bits count up with the value.
  U32[0] = (U32[0] ?? 0) + dir;
  return F32[0];
}

/**
 * The smallest resolvable eye-distance step at d: the stored value q of d and the next representable value
 * towards larger d (above q for standard depth, below for reversed), both mapped back to eye distance,
 * |d(q') − d(q)|. At the end of the range (no next value in [0, 1]) the one on the other side is taken.
 * To first order Δd ≈ Δz / |dz_w/dd| = d² (f − n) / (f n) · Δz, with Δz the format's spacing at q.
 */
export function depthStep(d: number, range: DepthRange, format: DepthFormat): number {
  const q = bufferDepth(d, range, format);
  const rev = isReversedDepth(format);
  const dir = rev ? -1 : 1;
  let q2 = depthNeighbour(q, format, dir);
  if (q2 < 0 || q2 > 1) q2 = depthNeighbour(q, format, dir > 0 ? -1 : 1);
  const { near: n, far: f } = range;
  // d(q') − d(q) as one fraction, so that a step far below d's own float64 spacing (float32 near 0) survives:
  // standard n f (f − n)(q' − q) / ((f − q (f − n))(f − q' (f − n))), reversed with n + q (f − n) instead.
  const g = f - n;
  const den = rev ? (n + q * g) * (n + q2 * g) : (f - q * g) * (f - q2 * g);
  return Math.abs((n * f * g * (q2 - q)) / den);
}

/** The depth test between an incoming stored value and the buffer's: LESS for standard depth, GREATER reversed. */
export function formatDepthPasses(incoming: number, stored: number, format: DepthFormat): boolean {
  return isReversedDepth(format) ? incoming > stored : incoming < stored;
}

// ---------------------------------------------------------------------------------------------------------------
// Two nearly coplanar surfaces through a small z-buffer.

/** The wall's yaw: tan α = 1.5, so the view's columns meet it between 0.53 and 10 times `dist`. */
const TAN_YAW = 1.5;
const YAW = Math.atan(TAN_YAW);
/** The image plane's half width at distance 1 (a horizontal field of view of 2 atan 0.6 ≈ 62°). */
export const FIGHT_HALF_WIDTH = 0.6;
/** The wall's and the poster's half heights, as multiples of `dist`. */
const WALL_HALF = 0.3;
const POSTER_HALF = 0.15;

export interface FightScene {
  range: DepthRange;
  format: DepthFormat;
  /** The eye distance at which the view's centre meets the wall (the poster is offset `sep` there). */
  dist: number;
  /** The poster's offset from the wall towards the eye, along the wall's normal (world units, ≥ 0). */
  sep: number;
  /** The poster's angle against the wall (radians), about the vertical line through the centre point. */
  tilt: number;
  width: number;
  height: number;
}

export interface FightImage {
  width: number;
  height: number;
  /** Per pixel (row 0 at the top): 0 nothing, 1 wall, 2 poster: what the z-buffer shows. */
  shown: Uint8Array;
  /** 1 where both surfaces cover the pixel and their stored depths are equal or in the wrong order. */
  fight: Uint8Array;
  /** Pixels where both surfaces are drawn (inside [near, far]). */
  overlap: number;
  /** Of those, the pixels that fight (equal stored depths or the wrong order). */
  fights: number;
  /** Of those, the pixels that show the farther surface. */
  wrong: number;
  /** Along the middle row, per column: the wall's eye distance and |d_wall − d_poster| (NaN where one misses). */
  rowDistance: Float64Array;
  rowGap: Float64Array;
}

/**
 * The eye-distance gap between wall and poster on the view's centre line (where the wall is at `dist`):
 * the poster meets that ray at dist − sep·cos(tilt)/cos(α + tilt), α = atan 1.5 the wall's yaw.
 */
export function fightCentreGap(sep: number, tilt: number): number {
  requireFinite('sep', sep);
  requireFinite('tilt', tilt);
  return (sep * Math.cos(tilt)) / Math.cos(YAW + tilt);
}

/** The eye distance where the ray (x, y, −1) meets the plane n·p = c (n = (sin β, 0, cos β)), or NaN. */
function hit(x: number, sinB: number, cosB: number, c: number): number {
  const den = x * sinB - cosB;
  const t = c / den;
  return t > 0 && Number.isFinite(t) ? t : NaN;
}

/**
 * A wall and a poster on it seen from the origin looking down −z: the wall (drawn first, red in the widget)
 * is the vertical plane through (0, 0, −dist) turned by atan 1.5 about the vertical axis, so it recedes from
 * about 0.53·dist on the left to 10·dist on the right; the poster (a strip of half the wall's height) lies
 * `sep` in front of it and is turned by `tilt` more. Each pixel's two depths are stored in the format; the
 * poster passes the format's strict depth test (LESS, or GREATER reversed); on equal stored values the wall
 * stays.
 */
export function depthFight(scene: FightScene): FightImage {
  const { range, format, dist, sep, tilt, width: W, height: H } = scene;
  checkDepthRange(range);
  checkFormat(format);
  requireFinite('dist', dist);
  requireFinite('sep', sep);
  requireFinite('tilt', tilt);
  if (!(dist > 0)) throw new RangeError(`dist must be greater than 0, got ${dist}`);
  if (sep < 0) throw new RangeError(`sep must be at least 0, got ${sep}`);
  if (Math.abs(tilt) >= Math.PI / 4) throw new RangeError(`|tilt| must be below π/4, got ${tilt}`);
  if (!Number.isInteger(W) || !Number.isInteger(H) || W < 1 || H < 1 || W * H > 1 << 20)
    throw new RangeError(`the image must be 1 to 2^20 pixels, got ${W}×${H}`);
  const shown = new Uint8Array(W * H);
  const fight = new Uint8Array(W * H);
  const rowDistance = new Float64Array(W).fill(NaN);
  const rowGap = new Float64Array(W).fill(NaN);
  const sinA = Math.sin(YAW);
  const cosA = Math.cos(YAW);
  const beta = YAW + tilt;
  const sinB = Math.sin(beta);
  const cosB = Math.cos(beta);
  // n·p = c for both planes: the wall through (0, 0, −dist), the poster through that point moved sep along n_wall.
  const cWall = -dist * cosA;
  const cPoster = -dist * cosB + sep * Math.cos(tilt);
  const halfH = (FIGHT_HALF_WIDTH * H) / W;
  const rev = isReversedDepth(format);
  const { near: n, far: f } = range;
  let overlap = 0;
  let fights = 0;
  let wrong = 0;
  for (let i = 0; i < W; i++) {
    const x = ((i + 0.5) / W) * 2 * FIGHT_HALF_WIDTH - FIGHT_HALF_WIDTH;
    // Both planes are vertical: a column's depths do not depend on the row.
    const tw = hit(x, sinA, cosA, cWall);
    const tp = hit(x, sinB, cosB, cPoster);
    const wIn = tw >= n && tw <= f;
    const pIn = tp >= n && tp <= f;
    const sw = wIn ? quantize(zOf(tw, n, f, rev), format) : NaN;
    const sp = pIn ? quantize(zOf(tp, n, f, rev), format) : NaN;
    const passes = pIn && (!wIn || (rev ? sp > sw : sp < sw));
    const fightsHere = wIn && pIn && (sp === sw || passes !== tp < tw);
    if (wIn && pIn) {
      rowDistance[i] = tw;
      rowGap[i] = Math.abs(tw - tp);
    }
    for (let j = 0; j < H; j++) {
      const y = halfH - ((j + 0.5) / H) * 2 * halfH;
      const onWall = wIn && Math.abs(y * tw) <= WALL_HALF * dist;
      const onPoster = pIn && Math.abs(y * tp) <= POSTER_HALF * dist;
      const p = j * W + i;
      if (onWall && onPoster) {
        overlap++;
        shown[p] = passes ? 2 : 1;
        if (fightsHere) {
          fight[p] = 1;
          fights++;
        }
        if (passes !== tp < tw) wrong++;
      } else shown[p] = onPoster ? 2 : onWall ? 1 : 0;
    }
  }
  return { width: W, height: H, shown, fight, overlap, fights, wrong, rowDistance, rowGap };
}
