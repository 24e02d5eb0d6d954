// A transformation hierarchy (scene graph): each node's local matrix relative to its parent, the chain from the root,
// and the accumulated world matrix W = M_root · … · M_parent · M_node (column vectors: the node's own matrix acts first).
import type { mat3, ReadonlyMat3 } from 'gl-matrix';
import { compose2 } from './transform';

export interface SceneNode {
  /** Index of the parent node, or −1 for a root. Parents come before their children. */
  parent: number;
  local: ReadonlyMat3;
}

function check(nodes: readonly SceneNode[]): void {
  nodes.forEach((n, i) => {
    if (!Number.isInteger(n.parent) || n.parent < -1 || n.parent >= i) {
      throw new RangeError(`node ${i}: parent must be −1 or an earlier node (0 … ${i - 1}), got ${n.parent}`);
    }
  });
}

/** The node indices from the root down to node i (inclusive). */
export function chainOf(nodes: readonly SceneNode[], i: number): number[] {
  check(nodes);
  if (!Number.isInteger(i) || i < 0 || i >= nodes.length)
    throw new RangeError(`node index must be 0 … ${nodes.length - 1}, got ${i}`);
  const out: number[] = [];
  for (let k = i; k >= 0; k = nodes[k]?.parent ?? -1) out.unshift(k);
  return out;
}

/** Every node's world matrix, parent before child: W_i = W_parent · M_i. */
export function worldMatrices(nodes: readonly SceneNode[]): mat3[] {
  check(nodes);
  const out: mat3[] = [];
  nodes.forEach((n) => {
    const parent = n.parent < 0 ? undefined : out[n.parent];
    out.push(parent === undefined ? compose2(n.local) : compose2(parent, n.local));
  });
  return out;
}
