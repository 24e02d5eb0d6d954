// A k-d tree over a triangle soup, the lecture's other acceleration structure: space split at the median, cells never overlap, triangles may sit in several cells.
import type { Accelerator, BVHNodeInfo } from './bvh';
import {
  type Hit,
  type TraversalStats,
  checkPositions,
  checkRay,
  hitTriangle,
  prepareTriangle,
  TRI_WORDS,
} from './soup';

export interface KdTreeOptions {
  /** Cells with more triangles are split (until maxDepth); default 4. */
  maxLeafSize?: number;
  /** Default round(8 + 1.3 log2 n), as pbrt's k-d tree. */
  maxDepth?: number;
}

/** The BVH's interface; nodeBounds gives the cells (triangleCount: the triangles overlapping the cell). */
export interface KdTree extends Accelerator {
  /** Triangle references in all leaves: more than triangleCount where triangles straddle split planes. */
  readonly referenceCount: number;
}

// Node layout, two 32-bit words per node, depth-first (the first child is the next node):
//   u32[0]  leaf: first entry in refs; interior: the second child's index
//   u32[1]  leaf: count << 2 | 3; interior: axis (0, 1, 2)
//   split[node] (Float64Array) the plane position of an interior node
const KD_WORDS = 2;
const KD_LEAF = 3;

/**
 * Relative slack in the traversal's plane decisions: a cell is skipped or a side left out only when it is
 * clearly so, so that rounding never loses a hit the brute force finds. Costs a few extra cell visits.
 */
const SLACK = 1e-9;

/** A split may at most copy this share of a cell's triangles into both children. */
const DUPLICATION_LIMIT = 1.5;

let kdNodes = new Int32Array(64);
let kdTMin = new Float64Array(64);
let kdTMax = new Float64Array(64);

class FlatKdTree implements KdTree {
  readonly stats: TraversalStats = { rays: 0, nodeVisits: 0, triangleTests: 0 };

  constructor(
    private readonly u32: Uint32Array,
    private readonly split: Float64Array,
    private readonly refs: Uint32Array,
    /** Prepared triangles in soup order (TRI_WORDS floats each, as the BVH's). */
    private readonly tris: Float32Array,
    private readonly sceneBox: Float64Array,
    private readonly cellBox: Float64Array,
    private readonly level: Uint8Array,
    readonly nodeCount: number,
    readonly depth: number,
    readonly triangleCount: number,
  ) {}

  get referenceCount(): number {
    return this.refs.length;
  }

  resetStats(): void {
    this.stats.rays = 0;
    this.stats.nodeVisits = 0;
    this.stats.triangleTests = 0;
  }

  intersect(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMax: number,
    hit: Hit,
  ): boolean {
    checkRay(ox, oy, oz, dx, dy, dz, tMax);
    this.stats.rays++;
    if (this.nodeCount === 0) return false;
    const { u32, split, refs, tris } = this;
    const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
    // Clip the ray to the scene box (padded as the BVH's boxes are): [t0, t1].
    const sb = this.sceneBox;
    let t0 = 0;
    let t1 = tMax;
    for (let a = 0; a < 3; a++) {
      const o = a === 0 ? ox : a === 1 ? oy : oz;
      const d = a === 0 ? dx : a === 1 ? dy : dz;
      const inv = 1 / d;
      let near = (sb[a]! - o) * inv;
      let far = (sb[a + 3]! - o) * inv;
      if (near > far) [near, far] = [far, near];
      if (near > t0) t0 = near; // NaN (origin on a face of an axis-parallel ray) leaves the interval alone
      if (far < t1) t1 = far;
    }
    if (!(t0 <= t1)) return false;
    let best = tMax;
    let bestTri = -1;
    let visits = 0;
    let tests = 0;
    let sp = 0;
    let node = 0;
    let tMin = t0;
    let tMaxCell = t1;
    for (;;) {
      visits++;
      const meta = u32[node * KD_WORDS + 1]!;
      if ((meta & 3) === KD_LEAF) {
        const first = u32[node * KD_WORDS]!;
        const end = first + (meta >>> 2);
        tests += end - first;
        for (let k = first; k < end; k++) {
          const tri = refs[k]!;
          const t = hitTriangle(tris, tri * TRI_WORDS, ox, oy, oz, dx, dy, dz, dLen);
          if (t < best || (t === best && tri < bestTri)) {
            best = t;
            bestTri = tri;
          }
        }
      } else {
        const axis = meta & 3;
        const o = axis === 0 ? ox : axis === 1 ? oy : oz;
        const d = axis === 0 ? dx : axis === 1 ? dy : dz;
        const plane = split[node]!;
        const below = node + 1;
        const above = u32[node * KD_WORDS]!;
        if (d === 0) {
          // Parallel to the plane: the ray stays on its side (on the plane: in both cells).
          if (o < plane) {
            node = below;
          } else if (o > plane) {
            node = above;
          } else {
            kdNodes[sp] = above;
            kdTMin[sp] = tMin;
            kdTMax[sp++] = tMaxCell;
            node = below;
          }
          continue;
        }
        // The ray is on the `before` side for t < tPlane and on the `after` side (where d points) beyond it;
        // this holds for an origin on the plane too.
        const after = d > 0 ? above : below;
        const before = d > 0 ? below : above;
        const tPlane = (plane - o) / d;
        const slack = SLACK * (Math.abs(tPlane) + Math.abs(tMaxCell - tMin) + 1);
        if (tPlane > tMaxCell + slack) {
          node = before; // the segment ends before the plane
        } else if (tPlane < tMin - slack) {
          node = after; // the plane lies behind the segment's start
        } else {
          kdNodes[sp] = after;
          kdTMin[sp] = Math.max(tMin, tPlane - slack);
          kdTMax[sp++] = tMaxCell;
          tMaxCell = Math.min(tMaxCell, tPlane + slack);
          node = before;
        }
        continue;
      }
      // Next cell from the stack; cells that start clearly beyond the nearest hit so far are skipped.
      let found = false;
      while (sp > 0) {
        sp--;
        if (kdTMin[sp]! > best + SLACK * (Math.abs(best) + 1)) continue;
        node = kdNodes[sp]!;
        tMin = kdTMin[sp]!;
        tMaxCell = kdTMax[sp]!;
        found = true;
        break;
      }
      if (!found) break;
    }
    this.stats.nodeVisits += visits;
    this.stats.triangleTests += tests;
    if (bestTri < 0) return false;
    hit.t = best;
    hit.triangle = bestTri;
    return true;
  }

  nodeBounds(level: number): BVHNodeInfo[] {
    if (!Number.isInteger(level) || level < 0)
      throw new RangeError(`level must be an integer >= 0, got ${level}`);
    const out: BVHNodeInfo[] = [];
    for (let node = 0; node < this.nodeCount; node++) {
      if (this.level[node] !== level) continue;
      const c = this.cellBox;
      const b = node * 6;
      const meta = this.u32[node * KD_WORDS + 1]!;
      out.push({
        node,
        level,
        min: [c[b]!, c[b + 1]!, c[b + 2]!],
        max: [c[b + 3]!, c[b + 4]!, c[b + 5]!],
        leaf: (meta & 3) === KD_LEAF,
        triangleCount: this.cellCount(node),
      });
    }
    return out;
  }

  /** Distinct triangles referenced by the leaves below a node. */
  private cellCount(node: number): number {
    const seen = new Set<number>();
    const walk = (n: number): void => {
      const meta = this.u32[n * KD_WORDS + 1]!;
      if ((meta & 3) === KD_LEAF) {
        const first = this.u32[n * KD_WORDS]!;
        for (let k = first; k < first + (meta >>> 2); k++) seen.add(this.refs[k]!);
      } else {
        walk(n + 1);
        walk(this.u32[n * KD_WORDS]!);
      }
    };
    walk(node);
    return seen.size;
  }
}

interface KdBuild {
  box: Float64Array; // per triangle min x y z, max x y z
  nodes: number[]; // KD_WORDS per node
  split: number[];
  cells: number[]; // 6 per node
  level: number[];
  refs: number[];
  depth: number;
  maxLeaf: number;
  maxDepth: number;
}

function buildKd(s: KdBuild, tris: number[], cell: number[], lvl: number): number {
  const node = s.level.length;
  s.level.push(lvl);
  s.nodes.push(0, 0);
  s.split.push(0);
  s.cells.push(...cell);
  if (lvl > s.depth) s.depth = lvl;
  const leaf = (): number => {
    s.nodes[node * KD_WORDS] = s.refs.length;
    s.nodes[node * KD_WORDS + 1] = (tris.length << 2) | KD_LEAF;
    s.refs.push(...tris);
    return node;
  };
  if (tris.length <= s.maxLeaf || lvl >= s.maxDepth) return leaf();
  // Split the cell's longest axis at the median of the triangles' centres (the lecture's rule: about as
  // many objects on either side), clamped into the cell.
  const ext = [0, 1, 2].map((a) => (cell[a + 3] ?? 0) - (cell[a] ?? 0));
  const axis = ext[0]! >= ext[1]! && ext[0]! >= ext[2]! ? 0 : ext[1]! >= ext[2]! ? 1 : 2;
  const centres = Float64Array.from(
    tris,
    (t) => 0.5 * (s.box[t * 6 + axis]! + s.box[t * 6 + 3 + axis]!),
  ).sort();
  const plane = Math.min(cell[axis + 3]!, Math.max(cell[axis]!, centres[centres.length >> 1]!));
  // A triangle goes to every side its box touches (inclusive), so a hit on the plane is in both cells.
  const below = tris.filter((t) => s.box[t * 6 + axis]! <= plane);
  const above = tris.filter((t) => s.box[t * 6 + 3 + axis]! >= plane);
  // Stop where splitting stops paying: one side keeps every triangle, or straddlers would be copied so
  // often that the references grow faster than the cells shrink (long thin triangles in small cells).
  if (below.length === tris.length || above.length === tris.length) return leaf();
  if (below.length + above.length > DUPLICATION_LIMIT * tris.length) return leaf();
  const cellBelow = cell.slice();
  cellBelow[axis + 3] = plane;
  const cellAbove = cell.slice();
  cellAbove[axis] = plane;
  s.split[node] = plane;
  buildKd(s, below, cellBelow, lvl + 1);
  const second = buildKd(s, above, cellAbove, lvl + 1);
  s.nodes[node * KD_WORDS] = second;
  s.nodes[node * KD_WORDS + 1] = axis;
  return node;
}

/** Builds a k-d tree over a triangle soup (9 floats per triangle), with the BVH's triangle test. */
export function buildKdTree(positions: Float32Array, options: KdTreeOptions = {}): KdTree {
  checkPositions(positions);
  const n = positions.length / 9;
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new RangeError(
        `positions[${i}] (triangle ${Math.floor(i / 9)}) must be finite, got ${positions[i]}`,
      );
    }
  }
  const maxLeaf = options.maxLeafSize ?? 4;
  if (!Number.isInteger(maxLeaf) || maxLeaf < 1)
    throw new RangeError(`maxLeafSize must be an integer >= 1, got ${maxLeaf}`);
  const maxDepth = options.maxDepth ?? Math.round(8 + 1.3 * Math.log2(Math.max(1, n)));
  if (!Number.isInteger(maxDepth) || maxDepth < 0 || maxDepth > 200) {
    throw new RangeError(`maxDepth must be an integer in [0, 200], got ${maxDepth}`);
  }
  const tris = new Float32Array(n * TRI_WORDS);
  const box = new Float64Array(n * 6);
  const scene = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (let t = 0; t < n; t++) {
    prepareTriangle(positions, t, tris, t * TRI_WORDS);
    for (let k = 0; k < 3; k++) {
      const a = positions[t * 9 + k]!;
      const b = positions[t * 9 + 3 + k]!;
      const c = positions[t * 9 + 6 + k]!;
      box[t * 6 + k] = Math.min(a, b, c);
      box[t * 6 + 3 + k] = Math.max(a, b, c);
      scene[k] = Math.min(scene[k]!, box[t * 6 + k]!);
      scene[k + 3] = Math.max(scene[k + 3]!, box[t * 6 + 3 + k]!);
    }
  }
  if (n === 0) {
    return new FlatKdTree(
      new Uint32Array(0),
      new Float64Array(0),
      new Uint32Array(0),
      tris,
      new Float64Array(6),
      new Float64Array(0),
      new Uint8Array(0),
      0,
      0,
      0,
    );
  }
  const s: KdBuild = {
    box,
    nodes: [],
    split: [],
    cells: [],
    level: [],
    refs: [],
    depth: 0,
    maxLeaf,
    maxDepth,
  };
  buildKd(
    s,
    Array.from({ length: n }, (_, i) => i),
    scene,
    0,
  );
  // The clipping box, padded outwards a little so that rounding in the clip never cuts off a hit.
  const sceneBox = new Float64Array(6);
  for (let k = 0; k < 3; k++) {
    const pad = (scene[k + 3]! - scene[k]! + Math.abs(scene[k]!) + Math.abs(scene[k + 3]!)) * 2 ** -16;
    sceneBox[k] = scene[k]! - pad;
    sceneBox[k + 3] = scene[k + 3]! + pad;
  }
  if (kdNodes.length < s.depth + 1) {
    kdNodes = new Int32Array(s.depth + 1);
    kdTMin = new Float64Array(s.depth + 1);
    kdTMax = new Float64Array(s.depth + 1);
  }
  return new FlatKdTree(
    Uint32Array.from(s.nodes),
    Float64Array.from(s.split),
    Uint32Array.from(s.refs),
    tris,
    sceneBox,
    Float64Array.from(s.cells),
    Uint8Array.from(s.level),
    s.level.length,
    s.depth,
    n,
  );
}
