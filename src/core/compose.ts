// The steps of a matrix product M1·M2·…·Mk read two ways: the object moving in fixed axes (right to left) or the axes moving (left to right).
//
// Convention: column vectors, p' = M·p; in M1·M2·…·Mk the last factor acts first. Both readings end in the
// same matrix; they differ in which partial products they pass through.
import type { mat3, mat4, ReadonlyMat3, ReadonlyMat4 } from 'gl-matrix';
import { compose2, compose3 } from './transform';

export type Reading = 'object' | 'axes';

export interface ComposeStep<M> {
  /** How many factors act in this step's partial product (0 … k). */
  count: number;
  /** Indices (0-based into M1…Mk) of the factors in the partial product, left to right. */
  factors: number[];
  /** The factor this step added (0-based), or −1 at step 0 (the identity). */
  added: number;
  /** The partial product. */
  product: M;
}

function factorsOf(k: number, count: number, reading: Reading): number[] {
  const out: number[] = [];
  // Object reading: the last `count` factors (they act first); axes reading: the first `count`.
  const from = reading === 'object' ? k - count : 0;
  for (let i = 0; i < count; i++) out.push(from + i);
  return out;
}

function* steps<M, R>(
  ms: readonly R[],
  reading: Reading,
  compose: (...f: R[]) => M,
): Generator<ComposeStep<M>> {
  const k = ms.length;
  for (let count = 0; count <= k; count++) {
    const factors = factorsOf(k, count, reading);
    const added = count === 0 ? -1 : reading === 'object' ? k - count : count - 1;
    const picked: R[] = [];
    for (const i of factors) {
      const m = ms[i];
      if (m !== undefined) picked.push(m);
    }
    yield { count, factors, added, product: compose(...picked) };
  }
}

/** k + 1 steps for a product of k homogeneous 2D transforms; step 0 is the identity, step k the whole product. */
export function* compose2Steps(ms: readonly ReadonlyMat3[], reading: Reading): Generator<ComposeStep<mat3>> {
  yield* steps(ms, reading, compose2);
}

/** The same for 3D transforms (mat4). */
export function* compose3Steps(ms: readonly ReadonlyMat4[], reading: Reading): Generator<ComposeStep<mat4>> {
  yield* steps(ms, reading, compose3);
}
