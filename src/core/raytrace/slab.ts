// The slab test of a ray against an axis-aligned box, and a small bounding-volume tree's traversal as a trace
// (front to back, early exit), in 2D or 3D: the lecture's view of what the BVH widget's traversal does.
import { requireFinite } from '../errors';

/** One axis of the slab test: the ray's parameters at the two planes of the slab, ordered. */
export interface SlabAxis {
  /** t where the ray crosses the nearer plane of this slab (−∞ / +∞ for a ray parallel to the slab and inside). */
  t0: number;
  t1: number;
  /** The ray runs parallel to this slab (d_i = 0). */
  parallel: boolean;
}

export interface SlabDetail {
  axes: SlabAxis[];
  /** max over the axes of t0 (and tMin). */
  tEnter: number;
  /** min over the axes of t1. */
  tExit: number;
  /** tEnter <= tExit: the ray meets the box (at t >= tMin). */
  hit: boolean;
}

function readVec(name: string, v: ArrayLike<number>, n: number): number[] {
  if (v.length !== n) throw new RangeError(`${name} must have ${n} components, got ${v.length}`);
  return Array.from({ length: n }, (_, i) => requireFinite(`${name}[${i}]`, v[i] ?? NaN));
}

/**
 * The slab test (Kay and Kajiya): per axis t = (min_i − o_i)/d_i and (max_i − o_i)/d_i, ordered; the ray is in
 * the box for t in [max t0, min t1]. A ray parallel to a slab is inside it for every t when o_i lies between
 * min_i and max_i, else never. Any dimension (o, d, min, max of the same length); tMin clips the start (0: a ray).
 */
export function slabDetail(
  o: ArrayLike<number>,
  d: ArrayLike<number>,
  min: ArrayLike<number>,
  max: ArrayLike<number>,
  tMin = 0,
): SlabDetail {
  const n = o.length;
  const oo = readVec('o', o, n);
  const dd = readVec('d', d, n);
  const lo = readVec('min', min, n);
  const hi = readVec('max', max, n);
  requireFinite('tMin', tMin);
  if (dd.every((v) => v === 0)) throw new RangeError('the ray direction d must not be zero');
  const axes: SlabAxis[] = [];
  let tEnter = tMin;
  let tExit = Infinity;
  for (let i = 0; i < n; i++) {
    const a = lo[i] ?? 0;
    const b = hi[i] ?? 0;
    if (a > b) throw new RangeError(`min[${i}] must not exceed max[${i}]`);
    const oi = oo[i] ?? 0;
    const di = dd[i] ?? 0;
    let t0: number;
    let t1: number;
    if (di === 0) {
      const inside = oi >= a && oi <= b;
      t0 = inside ? -Infinity : Infinity;
      t1 = inside ? Infinity : -Infinity;
    } else {
      const ta = (a - oi) / di;
      const tb = (b - oi) / di;
      t0 = Math.min(ta, tb);
      t1 = Math.max(ta, tb);
    }
    axes.push({ t0, t1, parallel: di === 0 });
    tEnter = Math.max(tEnter, t0);
    tExit = Math.min(tExit, t1);
  }
  return { axes, tEnter, tExit, hit: tEnter <= tExit };
}

/** A node of a small tree: a box, and either two children (indices) or the objects it holds (a leaf). */
export interface TreeNode {
  min: readonly number[];
  max: readonly number[];
  children?: readonly [number, number];
  /** Leaf objects, as indices into the caller's object list. */
  objects?: readonly number[];
}

/** One visited node of the traversal. */
interface TraversalVisit {
  node: number;
  slab: SlabDetail;
  /**
   * 'miss': the ray misses the box; 'skipped': the box starts behind the nearest hit so far (early exit);
   * 'inner': children pushed, the nearer first; 'leaf': its objects tested.
   */
  action: 'miss' | 'skipped' | 'inner' | 'leaf';
  /** For a leaf: the objects tested and the t of each (null: no hit). */
  tests: Array<{ object: number; t: number | null }>;
  /** Nearest hit so far after this visit. */
  best: { object: number; t: number } | null;
}

/**
 * The traversal of a tree rooted at node 0: a box test per visited node; an inner node's children are visited
 * nearer box first (by t_enter), the farther one afterwards; a box whose t_enter is beyond the nearest hit
 * found so far is skipped without visiting its subtree. `hitObject` gives an object's hit t or null.
 */
export function* traversalSteps(
  nodes: readonly TreeNode[],
  o: ArrayLike<number>,
  d: ArrayLike<number>,
  hitObject: (object: number) => number | null,
): Generator<TraversalVisit> {
  if (nodes.length === 0) return;
  let best: { object: number; t: number } | null = null;
  const stack: number[] = [0];
  let guard = 0;
  while (stack.length > 0) {
    if (++guard > 4 * nodes.length + 4) throw new RangeError('the tree must not contain cycles');
    const i = stack.pop() ?? 0;
    const node = nodes[i];
    if (node === undefined) throw new RangeError(`node ${i} does not exist`);
    const slab = slabDetail(o, d, node.min, node.max);
    if (!slab.hit) {
      yield { node: i, slab, action: 'miss', tests: [], best };
      continue;
    }
    if (best !== null && slab.tEnter > best.t) {
      yield { node: i, slab, action: 'skipped', tests: [], best };
      continue;
    }
    if (node.children !== undefined) {
      const [a, b] = node.children;
      const na = nodes[a];
      const nb = nodes[b];
      if (na === undefined || nb === undefined) throw new RangeError(`node ${i} has a missing child`);
      const ta = slabDetail(o, d, na.min, na.max);
      const tb = slabDetail(o, d, nb.min, nb.max);
      // A missed child sorts last; the nearer one is popped first.
      const ka = ta.hit ? ta.tEnter : Infinity;
      const kb = tb.hit ? tb.tEnter : Infinity;
      if (ka <= kb) stack.push(b, a);
      else stack.push(a, b);
      yield { node: i, slab, action: 'inner', tests: [], best };
      continue;
    }
    const tests: TraversalVisit['tests'] = [];
    for (const obj of node.objects ?? []) {
      const t = hitObject(obj);
      tests.push({ object: obj, t });
      if (t !== null && (best === null || t < best.t)) best = { object: obj, t };
    }
    yield { node: i, slab, action: 'leaf', tests, best };
  }
}
