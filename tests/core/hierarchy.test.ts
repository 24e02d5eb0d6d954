import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  applyMat3ToPoint,
  chainOf,
  compose2,
  rotate2,
  translate2,
  worldMatrices,
  type SceneNode,
} from '../../src/core';

describe('transformation hierarchy', () => {
  it('a two-link arm by hand: the elbow sits at the end of the upper arm, turned with it', () => {
    const nodes: SceneNode[] = [
      { parent: -1, local: rotate2(Math.PI / 2) }, // shoulder: 90°
      { parent: 0, local: compose2(translate2(2, 0), rotate2(-Math.PI / 2)) }, // elbow after a 2-long upper arm
    ];
    const [shoulder, elbow] = worldMatrices(nodes);
    // The elbow is at (0, 2); the forearm points along +x again (90° − 90°).
    expect(
      Array.from(applyMat3ToPoint(elbow ?? rotate2(0), [0, 0])).map((v) => Math.round(v * 1e12) / 1e12),
    ).toEqual([0, 2]);
    expect(
      Array.from(applyMat3ToPoint(elbow ?? rotate2(0), [1, 0])).map((v) => Math.round(v * 1e12) / 1e12),
    ).toEqual([1, 2]);
    expect(shoulder).toBeDefined();
    expect(chainOf(nodes, 1)).toEqual([0, 1]);
  });

  it('the world matrix is the product of the chain’s local matrices, root first', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.nat(),
            fc.double({ min: -3, max: 3, noNaN: true }),
            fc.double({ min: -3, max: 3, noNaN: true }),
          ),
          { minLength: 1, maxLength: 8 },
        ),
        (spec) => {
          const nodes: SceneNode[] = spec.map(([p, a, t], i) => ({
            parent: i === 0 ? -1 : p % i,
            local: compose2(translate2(t, -t), rotate2(a)),
          }));
          const world = worldMatrices(nodes);
          nodes.forEach((_, i) => {
            const chain = chainOf(nodes, i);
            const prod = compose2(...chain.map((k) => nodes[k]?.local ?? rotate2(0)));
            const w = world[i] ?? rotate2(0);
            for (let j = 0; j < 9; j++) expect(Math.abs((w[j] ?? 0) - (prod[j] ?? 0))).toBeLessThan(1e-9);
          });
        },
      ),
      { seed: 61 },
    );
  });

  it('rejects parents after their children (and so cycles)', () => {
    expect(() =>
      worldMatrices([
        { parent: 1, local: rotate2(0) },
        { parent: -1, local: rotate2(0) },
      ]),
    ).toThrow(RangeError);
    expect(() => chainOf([{ parent: -1, local: rotate2(0) }], 3)).toThrow(RangeError);
  });
});
