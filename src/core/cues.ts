// Depth cues in numbers: aerial perspective (the colour mixed towards the sky with distance), the circle of
// confusion of a lens focused at one distance, the image shift of motion parallax, and the matrix that flattens
// an object onto the ground along a directional light (a planar projected shadow).
import { mat4 } from 'gl-matrix';
import { requireFinite } from './errors';

/**
 * How much of the sky colour a point at `distance` takes: t = 1 − e^(−β·d) (light scattered out of and into the
 * line of sight by the air, Koschmieder's law). 0 at the eye, → 1 far away; β in 1/distance units.
 */
export function aerialFactor(beta: number, distance: number): number {
  requireFinite('beta', beta);
  requireFinite('distance', distance);
  if (beta < 0) throw new RangeError(`beta must not be negative, got ${beta}`);
  if (distance < 0) throw new RangeError(`distance must not be negative, got ${distance}`);
  return 1 - Math.exp(-beta * distance);
}

/**
 * Aerial perspective: c′ = (1 − t)·c + t·c_sky with t = aerialFactor(β, d), per channel: a far object turns
 * towards the sky's colour (bluer and paler under a pale blue sky). A new array.
 */
export function aerialPerspective(
  colour: readonly number[],
  sky: readonly number[],
  beta: number,
  distance: number,
): [number, number, number] {
  const t = aerialFactor(beta, distance);
  const mix = (k: number): number => {
    const c = colour[k] ?? 0;
    const s = sky[k] ?? 0;
    requireFinite('colour', c);
    requireFinite('sky', s);
    return (1 - t) * c + t * s;
  };
  return [mix(0), mix(1), mix(2)];
}

/**
 * The circle of confusion of a thin lens (aperture diameter A, focal length f) focused at distance d_f, for a
 * point at distance d: its image is a disc of diameter c = A·f·|d − d_f| / (d·(d_f − f)) on the image plane
 * (same units as the inputs). 0 at the focus distance; → A·f/(d_f − f) far away.
 */
export function circleOfConfusion(
  aperture: number,
  focalLength: number,
  focusDistance: number,
  distance: number,
): number {
  requireFinite('aperture', aperture);
  requireFinite('focalLength', focalLength);
  requireFinite('focusDistance', focusDistance);
  requireFinite('distance', distance);
  if (aperture < 0) throw new RangeError(`aperture must not be negative, got ${aperture}`);
  if (!(focalLength > 0)) throw new RangeError(`focalLength must be positive, got ${focalLength}`);
  if (!(focusDistance > focalLength))
    throw new RangeError(`focusDistance must exceed the focal length ${focalLength}, got ${focusDistance}`);
  if (!(distance > 0)) throw new RangeError(`distance must be positive, got ${distance}`);
  return (
    (aperture * focalLength * Math.abs(distance - focusDistance)) / (distance * (focusDistance - focalLength))
  );
}

/**
 * The same blur as an angle seen from the lens: c / v = A·|1/d − 1/d_f| (radians; v = f·d_f/(d_f − f) is the
 * image distance), i.e. the aperture times the defocus in dioptres. Times the focal length in pixels it is the
 * blur disc's diameter in pixels of the picture. Infinity is allowed for d (the sky): A / d_f.
 */
export function cocAngle(aperture: number, focusDistance: number, distance: number): number {
  requireFinite('aperture', aperture);
  requireFinite('focusDistance', focusDistance);
  if (aperture < 0) throw new RangeError(`aperture must not be negative, got ${aperture}`);
  if (!(focusDistance > 0)) throw new RangeError(`focusDistance must be positive, got ${focusDistance}`);
  if (Number.isNaN(distance) || !(distance > 0))
    throw new RangeError(`distance must be positive, got ${distance}`);
  return aperture * Math.abs(1 / distance - 1 / focusDistance);
}

/**
 * Motion parallax: a head (pinhole camera, looking straight ahead) moved sideways by `headShift` sees a point at
 * depth Z move by Δx = −f·h / Z in the image (f the focal length in pixels, Δx in pixels, against the head's
 * motion): the nearer the point, the larger the shift.
 */
export function motionParallaxShift(headShift: number, depth: number, focalPx: number): number {
  requireFinite('headShift', headShift);
  requireFinite('depth', depth);
  requireFinite('focalPx', focalPx);
  if (!(depth > 0)) throw new RangeError(`depth must be positive, got ${depth}`);
  if (!(focalPx > 0)) throw new RangeError(`focalPx must be positive, got ${focalPx}`);
  return 0 - (focalPx * headShift) / depth;
}

/**
 * The planar projected shadow: the matrix that moves every point along the direction `toLight` (towards a
 * directional light, y up) onto the plane y = planeY: p′ = p − ((p_y − y₀)/l_y)·l. Column vectors,
 * gl-matrix's column-major storage; put it in front of an object's model matrix. The light must be above
 * the plane's horizon (l_y > 0).
 */
export function planarShadowMatrix(toLight: readonly number[], planeY: number): mat4 {
  const [lx = NaN, ly = NaN, lz = NaN] = toLight;
  requireFinite('light x', lx);
  requireFinite('light y', ly);
  requireFinite('light z', lz);
  requireFinite('planeY', planeY);
  if (!(ly > 0)) throw new RangeError(`the light must shine from above (y > 0), got y = ${ly}`);
  const ax = lx / ly;
  const az = lz / ly;
  // prettier-ignore
  return mat4.fromValues(
    1, 0, 0, 0,
    -ax, 0, -az, 0,
    0, 0, 1, 0,
    ax * planeY, planeY, az * planeY, 1,
  );
}
