// Anaglyphs: the left and right images mixed into one by two 3×3 matrices (colour, half-colour, Dubois), the
// red and cyan filters of the glasses with their leak, and what each eye receives (its image and the ghost).
import { requireFinite } from './errors';

export const ANAGLYPH_KINDS = ['colour', 'half', 'dubois'] as const;
export type AnaglyphKind = (typeof ANAGLYPH_KINDS)[number];

/** A 3×3 matrix, row-major: out_i = Σ_j m[3i + j] · in_j (rows r, g, b). */
export type Mat3Rows = readonly [number, number, number, number, number, number, number, number, number];

export interface AnaglyphMatrices {
  left: Mat3Rows;
  right: Mat3Rows;
}

/**
 * out = M_L · left + M_R · right. Colour: red from the left image, green and blue from the right. Half-colour:
 * the left image's luminance (0.299, 0.587, 0.114) in red, less retinal rivalry for saturated reds. Dubois
 * (2001): the least-squares projection for red–cyan filters, whose negative entries take out some of what the
 * filters let through from the other image.
 */
export const ANAGLYPH: Readonly<Record<AnaglyphKind, AnaglyphMatrices>> = {
  colour: {
    left: [1, 0, 0, 0, 0, 0, 0, 0, 0],
    right: [0, 0, 0, 0, 1, 0, 0, 0, 1],
  },
  half: {
    left: [0.299, 0.587, 0.114, 0, 0, 0, 0, 0, 0],
    right: [0, 0, 0, 0, 1, 0, 0, 0, 1],
  },
  dubois: {
    left: [
      0.4561, 0.500484, 0.176381, -0.0400822, -0.0378246, -0.0157589, -0.0152161, -0.0205971, -0.00546856,
    ],
    right: [
      -0.0434706, -0.0879388, -0.00155529, 0.378476, 0.73364, -0.0184503, -0.0721527, -0.112961, 1.2264,
    ],
  },
};

export function anaglyphMatrices(kind: AnaglyphKind): AnaglyphMatrices {
  const m = (ANAGLYPH as Record<string, AnaglyphMatrices | undefined>)[kind];
  if (m === undefined || !Object.hasOwn(ANAGLYPH, kind))
    throw new RangeError(`anaglyph kind must be one of ${ANAGLYPH_KINDS.join(', ')}, got ${String(kind)}`);
  return m;
}

/** M · c for a row-major 3×3 matrix (a new array). */
export function applyMat3(m: Mat3Rows, c: readonly number[]): [number, number, number] {
  const r = c[0] ?? 0;
  const g = c[1] ?? 0;
  const b = c[2] ?? 0;
  return [m[0] * r + m[1] * g + m[2] * b, m[3] * r + m[4] * g + m[5] * b, m[6] * r + m[7] * g + m[8] * b];
}

const clamp01 = (v: number): number => (v > 0 ? (v < 1 ? v : 1) : 0);

/** One anaglyph pixel: M_L · left + M_R · right, clamped to [0, 1] (the display cannot show more). */
export function anaglyphPixel(
  kind: AnaglyphKind,
  left: readonly number[],
  right: readonly number[],
): [number, number, number] {
  const m = anaglyphMatrices(kind);
  const a = applyMat3(m.left, left);
  const b = applyMat3(m.right, right);
  return [clamp01(a[0] + b[0]), clamp01(a[1] + b[1]), clamp01(a[2] + b[2])];
}

/**
 * The glasses' filters as the diagonal transmissions (r, g, b): the red (left) filter passes red and `leak` of
 * green and blue, the cyan (right) filter green and blue and `leak` of red. Leak 0 is an ideal filter.
 */
export function eyeFilter(eye: 'left' | 'right', leak: number): [number, number, number] {
  requireFinite('leak', leak);
  if (leak < 0 || leak > 1) throw new RangeError(`leak must lie in [0, 1], got ${leak}`);
  return eye === 'left' ? [1, leak, leak] : [leak, 1, 1];
}

/**
 * Crosstalk (ghosting) for one eye: for a white pixel in both images, the light the eye receives from the
 * other eye's image divided by the light from its own, F·M_other·1 / F·M_own·1 (sums over r, g, b, before the
 * display's clamping). Colour anaglyph with ideal filters: 0; with leak λ: 2λ for the left eye, λ for the
 * right. Dubois' negative entries make it negative where the filters are ideal (it subtracts a leak that is
 * not there).
 */
export function anaglyphCrosstalk(kind: AnaglyphKind, eye: 'left' | 'right', leak: number): number {
  const m = anaglyphMatrices(kind);
  const f = eyeFilter(eye, leak);
  const own = applyMat3(eye === 'left' ? m.left : m.right, [1, 1, 1]);
  const other = applyMat3(eye === 'left' ? m.right : m.left, [1, 1, 1]);
  const sum = (c: readonly number[]): number => f[0] * (c[0] ?? 0) + f[1] * (c[1] ?? 0) + f[2] * (c[2] ?? 0);
  return sum(other) / sum(own);
}
