// Input checks shared by the core: every bad input becomes a RangeError that says what was wrong and what is allowed.

/** Throws a RangeError unless `v` is a finite number. */
export function requireFinite(name: string, v: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new RangeError(`${name} must be a finite number, got ${String(v)}`);
  }
  return v;
}

/** Throws a RangeError unless `v` is a finite integer. */
export function requireInt(name: string, v: number): number {
  if (typeof v !== 'number' || !Number.isInteger(v)) {
    throw new RangeError(`${name} must be an integer, got ${String(v)}`);
  }
  return v;
}

/** Throws a RangeError unless every component of a vector-like is finite. */
export function requireFiniteVec(name: string, v: ArrayLike<number>): void {
  for (let i = 0; i < v.length; i++) {
    const c = v[i];
    if (c === undefined || !Number.isFinite(c)) {
      throw new RangeError(`${name}[${i}] must be a finite number, got ${String(c)}`);
    }
  }
}
