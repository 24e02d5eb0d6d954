// Head-mounted displays and AR: each eye's field of view through its lens, the binocular overlap and the total
// field of two (canted) eyes seen from above, one eye's camera, and the see-through display's mix.
//
// Top view convention: the head at the origin looking down −z, x to the right, the eyes at x = ∓ipd/2. An
// angle "from straight ahead" is positive towards the eye's outer (temporal) side. Canting κ ≥ 0 turns each
// eye's optical axis outwards by κ (the left eye's to the left, the right eye's to the right).
import { mat4 } from 'gl-matrix';
import { requireFinite } from './errors';

/** What limits one eye's field through its lens: the display's edge or the lens's rim. */
export interface LensFov {
  /** The eye's horizontal field of view, radians: 2·min(atan(w/f), atan(r/e)). */
  fov: number;
  /** The display's share: 2·atan(halfWidth / focal) (the display at the lens's focal plane). */
  displayFov: number;
  /** The lens rim's share: 2·atan(lensRadius / eyeRelief). */
  rimFov: number;
  limitedBy: 'display' | 'lens';
}

function positive(name: string, v: number): void {
  requireFinite(name, v);
  if (!(v > 0)) throw new RangeError(`${name} must be positive, got ${v}`);
}

/**
 * One eye's horizontal field of view through a magnifier lens with the display in its focal plane (the virtual
 * image at infinity): a display point at height y is seen at the angle atan(y/f) from the axis, wherever the
 * eye is behind the lens, so the display gives 2·atan(w/f). The ray of the edge reaches the eye only if it
 * passes inside the rim: at the eye relief e it met the lens at height e·tan θ ≤ r, so the rim gives
 * 2·atan(r/e). The smaller one is the field. All lengths in the same unit.
 */
export function lensFov(halfWidth: number, focal: number, lensRadius: number, eyeRelief: number): LensFov {
  positive('halfWidth', halfWidth);
  positive('focal', focal);
  positive('lensRadius', lensRadius);
  positive('eyeRelief', eyeRelief);
  const displayFov = 2 * Math.atan(halfWidth / focal);
  const rimFov = 2 * Math.atan(lensRadius / eyeRelief);
  return displayFov <= rimFov
    ? { fov: displayFov, displayFov, rimFov, limitedBy: 'display' }
    : { fov: rimFov, displayFov, rimFov, limitedBy: 'lens' };
}

/** The two eyes' fields from above (angles in radians, lengths in the unit of `ipd`). */
export interface BinocularFov {
  /** Inner (nasal) half-angle of each eye from straight ahead: fov/2 − κ (negative: it looks away from the middle). */
  inner: number;
  /** Outer (temporal) half-angle of each eye from straight ahead: fov/2 + κ. */
  outer: number;
  /** The binocular overlap far away: the wedge both eyes see, 2·inner (0 when inner ≤ 0). */
  overlap: number;
  /** The angle the two eyes see together (the union): 2·outer less a gap straight ahead when inner < 0; total + overlap = 2·fov. */
  total: number;
  /** Straight ahead seen by neither eye far away: −2·inner when inner < 0, else 0. */
  gap: number;
  /**
   * The distance in front of the eyes where the inner edges cross and the overlap begins: (ipd/2)/tan(inner);
   * Infinity when inner ≤ 0 (the edges never meet in front).
   */
  overlapStart: number;
}

/**
 * The binocular overlap and the total field of two eyes with the same horizontal field `fov`, each canted
 * outwards by `cant`, `ipd` apart. Far away the eyes' separation does not count, so the overlap is the angle
 * between the two inner edges, 2·(fov/2 − κ), and the total is from one outer edge to the other, 2·(fov/2 + κ).
 */
export function binocularFov(fov: number, cant: number, ipd: number): BinocularFov {
  requireFinite('fov', fov);
  requireFinite('cant', cant);
  requireFinite('ipd', ipd);
  if (!(fov > 0 && fov < Math.PI)) throw new RangeError(`fov must lie in (0, π), got ${fov}`);
  if (ipd < 0) throw new RangeError(`ipd must not be negative, got ${ipd}`);
  const inner = fov / 2 - cant;
  const outer = fov / 2 + cant;
  // Canting inwards would let the outer edges bound the overlap far away: not modelled (HMDs cant outwards).
  if (cant < 0) throw new RangeError(`cant must not be negative (outwards only), got ${cant}`);
  if (!(outer < Math.PI))
    throw new RangeError(
      `fov/2 + cant must be less than π (the outer edge in front of the ear), got ${outer}`,
    );
  if (!(inner > -Math.PI / 2)) throw new RangeError(`fov/2 − cant must exceed −π/2, got ${inner}`);
  const overlap = inner > 0 ? 2 * inner : 0;
  const gap = inner < 0 ? -2 * inner : 0;
  const overlapStart = inner > 0 ? ipd / 2 / Math.tan(inner) : Infinity;
  return { inner, outer, overlap, total: 2 * outer - gap, gap, overlapStart };
}

/**
 * The overlap's width across at distance `d` in front of the eyes: 2·(d·tan(inner) − ipd/2), 0 before it starts.
 * Seen from the head's centre it spans 2·atan(tan(inner) − ipd/(2d)), which tends to the overlap angle 2·inner.
 */
export function overlapWidth(fov: number, cant: number, ipd: number, d: number): number {
  requireFinite('d', d);
  if (d < 0) throw new RangeError(`d must not be negative, got ${d}`);
  const b = binocularFov(fov, cant, ipd);
  if (b.inner <= 0) return 0;
  return Math.max(0, 2 * (d * Math.tan(b.inner) - ipd / 2));
}

export interface HmdEyeParams {
  /** Interocular distance. */
  ipd: number;
  /** The eye's horizontal field of view, radians. */
  fov: number;
  /** The image's width / height (default 1, a square: the vertical field is the horizontal one). */
  aspect?: number;
  /** Outward canting of each eye, radians. */
  cant: number;
  near: number;
  far: number;
}

/**
 * One eye's camera of an HMD: at x = ∓ipd/2, its axis turned outwards by `cant` (the left eye's yaw +cant, i.e.
 * towards −x; the right eye's −cant), a symmetric frustum of `fov` across the image's width.
 * view = R_y(−yaw) · T(−eye) (column vectors, the last factor acts first).
 */
export function hmdEyeCamera(eye: 'left' | 'right', p: HmdEyeParams): { view: mat4; projection: mat4 } {
  requireFinite('ipd', p.ipd);
  requireFinite('cant', p.cant);
  requireFinite('near', p.near);
  requireFinite('far', p.far);
  if (eye !== 'left' && eye !== 'right')
    throw new RangeError(`eye must be 'left' or 'right', got ${String(eye)}`);
  if (!(p.fov > 0 && p.fov < Math.PI)) throw new RangeError(`fov must lie in (0, π), got ${p.fov}`);
  if (!(p.near > 0 && p.far > p.near)) throw new RangeError(`need 0 < near < far, got ${p.near}, ${p.far}`);
  const ex = eye === 'left' ? -p.ipd / 2 : p.ipd / 2;
  const yaw = eye === 'left' ? p.cant : -p.cant;
  const view = mat4.fromYRotation(mat4.create(), -yaw);
  mat4.translate(view, view, [-ex, 0, 0]);
  const aspect = p.aspect ?? 1;
  requireFinite('aspect', aspect);
  if (!(aspect > 0)) throw new RangeError(`aspect must be positive, got ${aspect}`);
  // The horizontal field is given: the vertical one follows from the aspect, tan(fovY/2) = tan(fov/2)/aspect.
  const fovY = 2 * Math.atan(Math.tan(p.fov / 2) / aspect);
  const projection = mat4.perspective(mat4.create(), fovY, aspect, p.near, p.far);
  return { view, projection };
}

/**
 * Where the far-away overlap lies across one eye's image, in NDC x ∈ [−1, 1]: the directions both eyes see,
 * from −inner to +inner from straight ahead, turned into the eye's canted frame. Null when there is no overlap.
 */
export function overlapInImage(eye: 'left' | 'right', fov: number, cant: number): [number, number] | null {
  const b = binocularFov(fov, cant, 0);
  if (b.inner <= 0) return null;
  const t = Math.tan(fov / 2);
  // The left eye looks κ to the left: a direction φ (positive to the right) is φ + κ right of its axis.
  const shift = eye === 'left' ? cant : -cant;
  // Clamp the angle, not the tangent: an inward cant would turn an edge past the image (and tan past ±π/2).
  const x = (a: number): number => Math.tan(Math.max(-fov / 2, Math.min(fov / 2, a))) / t;
  return [x(-b.inner + shift), x(b.inner + shift)];
}

/** How a see-through display mixes its image with the world behind it. */
export type ArMix = 'additive' | 'occlusion';

/**
 * One pixel of an optical see-through display, channels in [0, 1]. The display passes the fraction
 * `transmission` of the world's light B and shows its image C with coverage a = opacity · α.
 * 'additive' (a plain combiner, most AR glasses): out = T·B + a·C, clamped at 1: it can only add light, so
 * black is transparent. 'occlusion' (a dimming layer behind the image, "over"): out = a·C + (1 − a)·T·B.
 */
export function arMix(
  rendered: readonly [number, number, number, number],
  background: readonly [number, number, number],
  transmission: number,
  opacity: number,
  mode: ArMix,
): [number, number, number] {
  requireFinite('transmission', transmission);
  requireFinite('opacity', opacity);
  if (transmission < 0 || transmission > 1)
    throw new RangeError(`transmission must lie in [0, 1], got ${transmission}`);
  if (opacity < 0 || opacity > 1) throw new RangeError(`opacity must lie in [0, 1], got ${opacity}`);
  if (mode !== 'additive' && mode !== 'occlusion')
    throw new RangeError(`mode must be 'additive' or 'occlusion', got ${String(mode)}`);
  const a = opacity * rendered[3];
  const keep = mode === 'additive' ? transmission : (1 - a) * transmission;
  const ch = (k: 0 | 1 | 2): number => Math.min(1, a * rendered[k] + keep * background[k]);
  return [ch(0), ch(1), ch(2)];
}
