// Test-only reference: exact even-odd coverage of pixel centres by brute force, in BigInt arithmetic.

/** v = m · 2^e exactly, read from the IEEE-754 bits (independent of the code under test). */
function decompose(v: number): { m: bigint; e: number } {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, v);
  const bits = view.getBigUint64(0);
  const negative = bits >> 63n === 1n;
  const exp = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & ((1n << 52n) - 1n);
  const m = exp === 0 ? frac : frac | (1n << 52n);
  const e = exp === 0 ? -1074 : exp - 1075;
  return { m: negative ? -m : m, e };
}

/**
 * The set of pixel centres (X, Y) covered by the polygon under the even-odd rule with the half-open
 * convention: cast a ray from (X, Y) to +x and count the non-horizontal edges with y_lower <= Y < y_upper
 * that it crosses strictly to the right of X. Every comparison is exact.
 */
export function referenceCoverage(polygon: ReadonlyArray<readonly [number, number]>): Set<string> {
  const parts = polygon.flatMap(([x, y]) => [decompose(x), decompose(y)]);
  const E = Math.min(0, ...parts.map((p) => p.e));
  const scaled = parts.map((p) => p.m << BigInt(p.e - E));
  const one = 1n << BigInt(-E);
  const n = polygon.length;
  const xs = polygon.map((p) => p[0]);
  const ys = polygon.map((p) => p[1]);
  const out = new Set<string>();
  for (let Y = Math.floor(Math.min(...ys)) - 1; Y <= Math.ceil(Math.max(...ys)) + 1; Y++) {
    const bY = BigInt(Y) * one;
    for (let X = Math.floor(Math.min(...xs)) - 1; X <= Math.ceil(Math.max(...xs)) + 1; X++) {
      const bX = BigInt(X) * one;
      let crossings = 0;
      for (let i = 0; i < n; i++) {
        const j = (i + 1) % n;
        const xa = scaled[2 * i] ?? 0n;
        const ya = scaled[2 * i + 1] ?? 0n;
        const xb = scaled[2 * j] ?? 0n;
        const yb = scaled[2 * j + 1] ?? 0n;
        if (ya === yb) continue;
        const [xl, yl, xu, yu] = ya < yb ? [xa, ya, xb, yb] : [xb, yb, xa, ya];
        if (!(yl <= bY && bY < yu)) continue;
        // x(Y) > X  <=>  (xl - X)(yu - yl) + (Y - yl)(xu - xl) > 0, as yu - yl > 0.
        if ((xl - bX) * (yu - yl) + (bY - yl) * (xu - xl) > 0n) crossings++;
      }
      if (crossings % 2 === 1) out.add(`${X},${Y}`);
    }
  }
  return out;
}

/** The pixels of a span list as "x,y" keys. */
export function spanPixels(spans: ReadonlyArray<{ y: number; x0: number; x1: number }>): Set<string> {
  const out = new Set<string>();
  for (const s of spans) for (let x = s.x0; x <= s.x1; x++) out.add(`${x},${s.y}`);
  return out;
}

export function sortedKeys(s: Set<string>): string[] {
  return [...s].sort();
}
