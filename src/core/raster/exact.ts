// Exact orientation sign for the rasterisers: which side of an edge a sample lies on, never changed by rounding.

/** The pixel type of the core: pixel (x, y) is the unit cell centred on the integer point (x, y). */
export type Pixel = [x: number, y: number];

/** Coordinates beyond this magnitude are refused: pixel indices must stay exact integers in a double. */
export const MAX_COORD = 2 ** 31;

// Shewchuk's bound for the plain floating-point evaluation of orient2d ("ccwerrboundA"): if |det| exceeds
// it times |detleft| + |detright|, the computed sign is the true sign.
const EPS = 2 ** -53;
const CCW_ERR_BOUND = (3 + 16 * EPS) * EPS;
// Below this the products may have lost digits to underflow, where the bound above no longer holds.
const TINY = 2 ** -900;
// Integers up to 2^25: differences fit in 26 bits, products in 52, so the float evaluation is exact.
const SMALL_INT = 2 ** 25;

/**
 * The sign (-1, 0, +1) of (bx - ax)(cy - ay) - (by - ay)(cx - ax): +1 when c lies to the left of the
 * directed line a→b (counter-clockwise with y up), exactly, for any finite doubles.
 */
export function orientSign(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const detLeft = (ax - cx) * (by - cy);
  const detRight = (ay - cy) * (bx - cx);
  const det = detLeft - detRight;
  const detSum = Math.abs(detLeft) + Math.abs(detRight);
  if (detSum < Infinity && detSum > TINY && Math.abs(det) > CCW_ERR_BOUND * detSum) return det > 0 ? 1 : -1;
  if (
    isSmallInt(ax) &&
    isSmallInt(ay) &&
    isSmallInt(bx) &&
    isSmallInt(by) &&
    isSmallInt(cx) &&
    isSmallInt(cy)
  ) {
    return det > 0 ? 1 : det < 0 ? -1 : 0;
  }
  return orientSignExact(ax, ay, bx, by, cx, cy);
}

function isSmallInt(v: number): boolean {
  return Number.isInteger(v) && v <= SMALL_INT && v >= -SMALL_INT;
}

/** The slow path: every double is m·2^e with integer m, so scaling all six by one power of two makes them BigInts. */
function orientSignExact(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  const vs = [ax, ay, bx, by, cx, cy].map(toScaled);
  let eMin = 0;
  for (const v of vs) eMin = Math.min(eMin, v.e);
  const [A, B, C, D, E, F] = vs.map((v) => v.m << BigInt(v.e - eMin)) as [
    bigint,
    bigint,
    bigint,
    bigint,
    bigint,
    bigint,
  ];
  const det = (C - A) * (F - B) - (D - B) * (E - A);
  return det > 0n ? 1 : det < 0n ? -1 : 0;
}

function toScaled(v: number): { m: bigint; e: number } {
  // Doubling is exact for a non-integer double (it is below 2^53), so this ends with an exact integer.
  let e = 0;
  while (!Number.isInteger(v)) {
    v *= 2;
    e--;
  }
  return { m: BigInt(v), e };
}

/** Throws a RangeError unless `v` is finite and within ±MAX_COORD. */
export function requireCoord(name: string, v: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || Math.abs(v) > MAX_COORD) {
    throw new RangeError(`${name} must be a finite number with |${name}| <= 2^31, got ${String(v)}`);
  }
  return v;
}

/** Throws a RangeError unless `v` is an integer within ±MAX_COORD. */
export function requireIntCoord(name: string, v: number): number {
  if (typeof v !== 'number' || !Number.isInteger(v) || Math.abs(v) > MAX_COORD) {
    throw new RangeError(`${name} must be an integer with |${name}| <= 2^31, got ${String(v)}`);
  }
  // -0 would make the lecture's m = dy / dx come out as -Infinity where +Infinity is meant.
  return v + 0;
}
