// Bounding volume hierarchy over a triangle soup: SAH or median build, flattened depth-first into typed arrays (pbrt LinearBVHNode style), collapsed into a 4-wide tree for single rays (near child first), walked binary by packets.
import type { Vec3 } from './vec';
import {
  type Hit,
  type TraversalStats,
  TRI_WORDS,
  checkPositions,
  checkRay,
  hitTriangle,
  prepareTriangle,
} from './soup';

export type { Hit, TraversalStats } from './soup';

/** One node as the widget draws it. */
export interface BVHNodeInfo {
  /** Index in the depth-first order (the root is 0, a node's first child is the next index). */
  node: number;
  /** 0 for the root. */
  level: number;
  min: Vec3;
  max: Vec3;
  leaf: boolean;
  /** Triangles in this node's subtree. */
  triangleCount: number;
}

export interface BVHOptions {
  /** 'sah' (surface area heuristic, the default) or 'median' (the lecture's: split the objects in halves). */
  strategy?: 'sah' | 'median';
  /** Nodes with at most this many triangles become leaves, larger ones are always split; default 4. */
  maxLeafSize?: number;
}

/** What the BVH and the k-d tree share, so that the ray tracer and the widgets can swap them. */
export interface Accelerator {
  /** Nearest hit with 0 < t < tMax, written into hit (left alone on a miss); no allocation. */
  intersect(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMax: number,
    hit: Hit,
  ): boolean;
  /** 0 for an empty soup. */
  readonly nodeCount: number;
  /** The deepest node's level (the root is level 0). */
  readonly depth: number;
  readonly triangleCount: number;
  /** Accumulated by every intersect call until resetStats(). */
  readonly stats: TraversalStats;
  resetStats(): void;
  /** The nodes of one level (0 = the root) in depth-first order, as the widget draws them. */
  nodeBounds(level: number): BVHNodeInfo[];
}

/** Most rays in one intersectPacket call. */
export const PACKET_MAX = 16;

/** The BVH's boxes from nodeBounds are padded outwards by 2^-16 (relative). */
export interface BVH extends Accelerator {
  /**
   * The same nearest hit as intersect, found by the binary walk over the same tree (the layout the packets
   * walk): the reference the 4-wide intersect is checked against, hit for hit. Slower; counts in stats.
   */
  intersectBinary(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMax: number,
    hit: Hit,
  ): boolean;
  /**
   * The nearest hits of n ≤ PACKET_MAX rays from one origin (camera rays of a pixel block): directions
   * dirs[3i .. 3i + 2]; t[i] is ray i's tMax on entry and its hit's t on return (unchanged on a miss),
   * tri[i] the hit triangle's soup index or -1. The same hit as intersect gives each ray, found by one walk
   * of the tree for the whole packet (an interval test of all its rays against each box); a packet whose
   * directions differ in sign on an axis is traced ray by ray. No allocation.
   */
  intersectPacket(
    ox: number,
    oy: number,
    oz: number,
    dirs: Float64Array,
    n: number,
    t: Float64Array,
    tri: Int32Array,
  ): void;
}

// ------------------------------------------------------------------------------------ the node layout
// One node is 8 32-bit words (32 bytes, two nodes per cache line), read through a Float32Array and a
// Uint32Array view of the same buffer, as pbrt's LinearBVHNode:
//   f32[0..2] box min x, y, z        f32[3..5] box max x, y, z
//   u32[6]    leaf: first triangle (into the reordered triangle arrays); interior: the second child's
//             index (the first child is always the next node: depth-first order)
//   u32[7]    triangle count << 2 | split axis; count 0 means an interior node
// The traversal loop inlines these reads for speed; it uses the constants below, and nothing else
// knows the layout.
const NODE_WORDS = 8;
const NODE_MIN = 0;
const NODE_MAX = 3;
const NODE_LINK = 6;
const NODE_META = 7;

const nodeCountOf = (u32: Uint32Array, node: number): number =>
  (u32[node * NODE_WORDS + NODE_META] ?? 0) >>> 2;
const nodeLinkOf = (u32: Uint32Array, node: number): number => u32[node * NODE_WORDS + NODE_LINK] ?? 0;
const nodeIsLeaf = (u32: Uint32Array, node: number): boolean => nodeCountOf(u32, node) > 0;

function writeNodeBox(f32: Float32Array, node: number, box: Float64Array): void {
  const b = node * NODE_WORDS;
  for (let k = 0; k < 3; k++) {
    // Pad outwards, so that rounding in the slab test or in a grazing triangle test never lets a hit fall
    // just outside its box (the BVH would then miss what the brute force finds).
    const lo = box[k] as number;
    const hi = box[k + 3] as number;
    const pad = (hi - lo + Math.abs(lo) + Math.abs(hi)) * BOX_PAD;
    f32[b + NODE_MIN + k] = lo - pad;
    f32[b + NODE_MAX + k] = hi + pad;
  }
}

function writeNodeLink(u32: Uint32Array, node: number, link: number, count: number, axis: number): void {
  const b = node * NODE_WORDS;
  u32[b + NODE_LINK] = link;
  u32[b + NODE_META] = (count << 2) | axis;
}

/** Relative box padding: far above float32 rounding (6e-8) and the triangle test's error at PARALLEL_EPS. */
const BOX_PAD = 2 ** -16;

// ------------------------------------------------------------------------------------------ traversal

/**
 * The traversal stack, shared (single-threaded) and grown by a deeper build: per entry a child reference
 * (link, count as in the wide layout) and the ray's entry distance into its box, so that an entry farther
 * than the nearest hit found meanwhile is dropped without touching its node. At most one entry per level in the binary walk, three in the 4-wide one.
 */
let stackLink = new Int32Array(64);
let stackCount = new Int32Array(64);
let stackT = new Float64Array(64);

// Packet scratch: per ray |d| and the nearest hit so far; per axis the packet's range of 1/d (lo, hi).
const pLen = new Float64Array(PACKET_MAX);
const pBest = new Float64Array(PACKET_MAX);
const pTri = new Int32Array(PACKET_MAX);
const pInv = new Float64Array(6);
/** Scratch hit for the ray-by-ray fall-back. */
const oneHit: Hit = { t: 0, triangle: -1 };

/**
 * The triangles [link, link + count) against every ray of a packet (pBest, pTri updated); returns the
 * farthest nearest-hit of the packet, the bound beyond which no node can help any of its rays.
 */
function packetLeaf(
  tris: Float32Array,
  triIndex: Uint32Array,
  link: number,
  count: number,
  ox: number,
  oy: number,
  oz: number,
  dirs: Float64Array,
  n: number,
): number {
  const end = link + count;
  let far = 0;
  for (let r = 0; r < n; r++) {
    const dx = dirs[3 * r]!;
    const dy = dirs[3 * r + 1]!;
    const dz = dirs[3 * r + 2]!;
    const dLen = pLen[r]!;
    let best = pBest[r]!;
    let bestTri = pTri[r]!;
    for (let k = link; k < end; k++) {
      const t = hitTriangle(tris, k * TRI_WORDS, ox, oy, oz, dx, dy, dz, dLen);
      // The same rule as intersect: equal t, the lower soup index wins.
      if (t < best || (t === best && triIndex[k]! < bestTri)) {
        best = t;
        bestTri = triIndex[k]!;
      }
    }
    pBest[r] = best;
    pTri[r] = bestTri;
    if (best > far) far = best;
  }
  return far;
}

// ------------------------------------------------------------------------------------ the wide layout
// What the traversal reads: one record per interior node, both children's boxes in the parent (16 words,
// 64 bytes, one cache line), so that a node is fetched once, both children are tested together, the
// nearer one is entered first and a missed child costs no fetch; leaves are referenced from their parent.
//   f32[0..5]  child 0 box (min x y z, max x y z)    f32[6..11] child 1 box
//   u32[12]    child 0 link: an interior record index, or a leaf's first triangle
//   u32[13]    child 0 triangle count (0: interior)  u32[14], u32[15] the same for child 1
// Records are in depth-first order of the interior nodes, so the first child is usually the next record.
const WIDE_WORDS = 16;

/** The wide records of a built tree (see above); a leaf root has none. */
function widen(f32: Float32Array, u32: Uint32Array, nodes: number): { wf: Float32Array; wu: Uint32Array } {
  const wideIndex = new Int32Array(nodes);
  let interior = 0;
  for (let node = 0; node < nodes; node++) wideIndex[node] = nodeIsLeaf(u32, node) ? -1 : interior++;
  const buffer = new ArrayBuffer(interior * WIDE_WORDS * 4);
  const wf = new Float32Array(buffer);
  const wu = new Uint32Array(buffer);
  for (let node = 0; node < nodes; node++) {
    const w = wideIndex[node]!;
    if (w < 0) continue;
    for (let c = 0; c < 2; c++) {
      const child = c === 0 ? node + 1 : nodeLinkOf(u32, node);
      const o = w * WIDE_WORDS;
      for (let k = 0; k < 6; k++) wf[o + c * 6 + k] = f32[child * NODE_WORDS + k]!;
      const count = nodeCountOf(u32, child);
      wu[o + 12 + 2 * c] = count > 0 ? nodeLinkOf(u32, child) : wideIndex[child]!;
      wu[o + 13 + 2 * c] = count;
    }
  }
  return { wf, wu };
}

// ------------------------------------------------------------------------------- the 4-wide layout
// What the single-ray traversal reads: the binary tree collapsed into nodes of up to four children (each
// interior binary node opens its child of largest surface area until four are gathered), the children's
// boxes stored SoA so that one node is 32 words (128 bytes, two cache lines) fetched together, and a
// random ray's walk chases half as many pointers as in the binary tree.
//   f32[0..3] the children's min x, f32[4..7] min y, f32[8..11] min z, f32[12..23] max x, y, z likewise
//   u32[24..27] the children's links (a 4-wide node index, or a leaf's first triangle)
//   u32[28..31] the children's triangle counts (0: interior)
// The children in use come first; quadKids[node] says how many (2 to 4).
const QUAD_WORDS = 32;
const QUAD_LINK = 24;
const QUAD_COUNT = 28;

const boxArea = (f32: Float32Array, node: number): number => {
  const b = node * NODE_WORDS;
  const x = f32[b + 3]! - f32[b]!;
  const y = f32[b + 4]! - f32[b + 1]!;
  const z = f32[b + 5]! - f32[b + 2]!;
  return x * y + y * z + z * x;
};

interface Quads {
  qf: Float32Array;
  qu: Uint32Array;
  qk: Uint8Array;
}

/** Scratch of collapseNode: the binary nodes gathered as one 4-wide node's children. */
const gather = new Int32Array(4);

/** The 4-wide nodes of a built binary tree (see above), the root's first; a leaf root has none. */
function collapse4(f32: Float32Array, u32: Uint32Array, nodes: number): Quads {
  // Every 4-wide node takes at least one binary interior node: an upper bound of their number.
  let interior = 0;
  for (let node = 0; node < nodes; node++) if (!nodeIsLeaf(u32, node)) interior++;
  const buffer = new ArrayBuffer(interior * QUAD_WORDS * 4);
  const q: Quads = {
    qf: new Float32Array(buffer),
    qu: new Uint32Array(buffer),
    qk: new Uint8Array(interior),
  };
  if (interior === 0) return q;
  const used = collapseNode(f32, u32, q, 0, 0);
  const kept = buffer.slice(0, used * QUAD_WORDS * 4);
  return { qf: new Float32Array(kept), qu: new Uint32Array(kept), qk: q.qk.slice(0, used) };
}

/**
 * Writes the 4-wide node w for the binary interior node `node`, then its interior children's subtrees
 * after it (depth-first); returns the next free index. No allocation: the gathered children go through
 * the scratch into the node's own slots before any recursion.
 */
function collapseNode(f32: Float32Array, u32: Uint32Array, q: Quads, node: number, w: number): number {
  const g = gather;
  g[0] = node + 1;
  g[1] = nodeLinkOf(u32, node);
  let n = 2;
  while (n < 4) {
    let open = -1;
    let area = -1;
    for (let i = 0; i < n; i++) {
      const k = g[i]!;
      if (nodeIsLeaf(u32, k)) continue;
      const a = boxArea(f32, k);
      if (a > area) {
        area = a;
        open = i;
      }
    }
    if (open < 0) break;
    const k = g[open]!;
    g[open] = k + 1;
    g[n++] = nodeLinkOf(u32, k);
  }
  const { qf, qu, qk } = q;
  const o = w * QUAD_WORDS;
  qk[w] = n;
  for (let c = 0; c < 4; c++) {
    if (c >= n) {
      // An unused slot: an empty box (never read: quadKids bounds the loop).
      for (let a = 0; a < 3; a++) {
        qf[o + a * 4 + c] = Infinity;
        qf[o + 12 + a * 4 + c] = -Infinity;
      }
      continue;
    }
    const k = g[c]!;
    const kb = k * NODE_WORDS;
    for (let a = 0; a < 3; a++) {
      qf[o + a * 4 + c] = f32[kb + a]!;
      qf[o + 12 + a * 4 + c] = f32[kb + 3 + a]!;
    }
    const count = nodeCountOf(u32, k);
    qu[o + QUAD_COUNT + c] = count;
    // A leaf's first triangle; an interior child's binary index for now, its 4-wide index below.
    qu[o + QUAD_LINK + c] = count > 0 ? nodeLinkOf(u32, k) : k;
  }
  let next = w + 1;
  for (let c = 0; c < n; c++) {
    if (qu[o + QUAD_COUNT + c]! > 0) continue;
    const k = qu[o + QUAD_LINK + c]!;
    qu[o + QUAD_LINK + c] = next;
    next = collapseNode(f32, u32, q, k, next);
  }
  return next;
}

class FlatBVH implements BVH {
  readonly stats: TraversalStats = { rays: 0, nodeVisits: 0, triangleTests: 0 };

  constructor(
    private readonly f32: Float32Array,
    private readonly u32: Uint32Array,
    /** Reordered triangles, TRI_WORDS floats each, leaf ranges contiguous. */
    private readonly tris: Float32Array,
    /** The soup index of each reordered triangle. */
    private readonly triIndex: Uint32Array,
    private readonly level: Uint8Array,
    readonly nodeCount: number,
    readonly depth: number,
    /** The wide layout the traversal reads (see widen). */
    private readonly wf: Float32Array,
    private readonly wu: Uint32Array,
    /** The 4-wide layout the single-ray traversal reads (see collapse4). */
    private readonly qf: Float32Array,
    private readonly qu: Uint32Array,
    private readonly qk: Uint8Array,
  ) {}

  get triangleCount(): number {
    return this.triIndex.length;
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
    const f32 = this.f32;
    const u32 = this.u32;
    const qf = this.qf;
    const qu = this.qu;
    const qk = this.qk;
    const tris = this.tris;
    const triIndex = this.triIndex;
    const stL = stackLink;
    const stC = stackCount;
    const stT = stackT;
    const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
    const ix = 1 / dx;
    const iy = 1 / dy;
    const iz = 1 / dz;
    // The root's own box as in the binary layout (offsets min x y z, max x y z).
    const nx = ix < 0 ? 3 : 0;
    const ny = iy < 0 ? 4 : 1;
    const nz = iz < 0 ? 5 : 2;
    let best = tMax;
    let bestTri = -1;
    let visits = 1;
    let tests = 0;
    let sp = 0;
    let tn = 0;
    let tf = best;
    let s = (f32[nx]! - ox) * ix;
    if (s > tn) tn = s;
    s = (f32[3 - nx]! - ox) * ix;
    if (s < tf) tf = s;
    s = (f32[ny]! - oy) * iy;
    if (s > tn) tn = s;
    s = (f32[5 - ny]! - oy) * iy;
    if (s < tf) tf = s;
    s = (f32[nz]! - oz) * iz;
    if (s > tn) tn = s;
    s = (f32[7 - nz]! - oz) * iz;
    if (s < tf) tf = s;
    if (!(tn <= tf)) return false;
    // The same planes in the SoA layout: each axis's four mins, then its four maxes.
    const qnx = ix < 0 ? 12 : 0;
    const qny = iy < 0 ? 16 : 4;
    const qnz = iz < 0 ? 20 : 8;
    const qfx = 12 - qnx;
    const qfy = 20 - qny;
    const qfz = 28 - qnz;
    let count = u32[NODE_META]! >>> 2;
    let link = count > 0 ? u32[NODE_LINK]! : 0;
    for (;;) {
      if (count > 0) {
        const end = link + count;
        tests += count;
        for (let k = link; k < end; k++) {
          const t = hitTriangle(tris, k * TRI_WORDS, ox, oy, oz, dx, dy, dz, dLen);
          if (t < best || (t === best && triIndex[k]! < bestTri)) {
            best = t;
            bestTri = triIndex[k]!;
          }
        }
      } else {
        const b = link * QUAD_WORDS;
        const nk = qk[link]!;
        visits += nk;
        const sp0 = sp;
        for (let c = 0; c < nk; c++) {
          // The slab test of the binary walk without its branches: tn = max(0, ax, ay, az) <= tf =
          // min(best, bx, by, bz) holds exactly when every entry is at most every exit, the pairs below
          // (ax <= bx and the like hold for any box; 0 <= best is the root's test). A comparison with NaN
          // (0 · Infinity: an axis-parallel ray in a box plane) is false, so it drops out here as it is
          // skipped there. Comparisons turned into numbers and or-ed compile without jumps: a random ray's
          // boxes are hit or missed unpredictably, and the mispredicted branches had cost more than the
          // arithmetic.
          const ax = (qf[b + qnx + c]! - ox) * ix;
          const bx = (qf[b + qfx + c]! - ox) * ix;
          const ay = (qf[b + qny + c]! - oy) * iy;
          const by = (qf[b + qfy + c]! - oy) * iy;
          const az = (qf[b + qnz + c]! - oz) * iz;
          const bz = (qf[b + qfz + c]! - oz) * iz;
          const miss =
            +(ax > by) |
            +(ax > bz) |
            +(ay > bx) |
            +(ay > bz) |
            +(az > bx) |
            +(az > by) |
            +(0 > bx) |
            +(0 > by) |
            +(0 > bz) |
            +(ax > best) |
            +(ay > best) |
            +(az > best);
          if (miss === 0) {
            // Its entry distance (as the binary walk computes it), for the order and the stack.
            let tn0 = 0;
            if (ax > tn0) tn0 = ax;
            if (ay > tn0) tn0 = ay;
            if (az > tn0) tn0 = az;
            // Onto the stack, kept farthest first within this node's entries, so the nearest is on top.
            let j = sp++;
            while (j > sp0 && stT[j - 1]! < tn0) {
              stL[j] = stL[j - 1]!;
              stC[j] = stC[j - 1]!;
              stT[j] = stT[j - 1]!;
              j--;
            }
            stL[j] = qu[b + QUAD_LINK + c]!;
            stC[j] = qu[b + QUAD_COUNT + c]!;
            stT[j] = tn0;
          }
        }
        if (sp > sp0) {
          sp--;
          link = stL[sp]!;
          count = stC[sp]!;
          continue;
        }
      }
      while (sp > 0 && stT[sp - 1]! > best) sp--;
      if (sp === 0) break;
      sp--;
      link = stL[sp]!;
      count = stC[sp]!;
    }
    this.stats.nodeVisits += visits;
    this.stats.triangleTests += tests;
    if (bestTri < 0) return false;
    hit.t = best;
    hit.triangle = bestTri;
    return true;
  }

  /** The binary walk (the wide records of widen), the reference of the 4-wide one. */
  intersectBinary(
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
    const f32 = this.f32;
    const u32 = this.u32;
    const wf = this.wf;
    const wu = this.wu;
    const tris = this.tris;
    const triIndex = this.triIndex;
    const stL = stackLink;
    const stC = stackCount;
    const stT = stackT;
    const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
    // 1/0 = ±Infinity: an axis-parallel ray's slab is then all or nothing; the NaN of 0·Infinity (origin
    // exactly on a box plane) fails the comparisons below and so leaves the interval alone.
    const ix = 1 / dx;
    const iy = 1 / dy;
    const iz = 1 / dz;
    // Which box plane is entered first per axis: its offset within a box (min x y z, max x y z).
    const nx = ix < 0 ? 3 : 0;
    const ny = iy < 0 ? 4 : 1;
    const nz = iz < 0 ? 5 : 2;
    const fx = 3 - nx;
    const fy = 5 - ny;
    const fz = 7 - nz;
    let best = tMax;
    let bestTri = -1;
    let visits = 1;
    let tests = 0;
    let sp = 0;
    // The root's own box (the only one not stored in a parent), clipped to (0, best).
    let tn = 0;
    let tf = best;
    let s = (f32[nx]! - ox) * ix;
    if (s > tn) tn = s;
    s = (f32[fx]! - ox) * ix;
    if (s < tf) tf = s;
    s = (f32[ny]! - oy) * iy;
    if (s > tn) tn = s;
    s = (f32[fy]! - oy) * iy;
    if (s < tf) tf = s;
    s = (f32[nz]! - oz) * iz;
    if (s > tn) tn = s;
    s = (f32[fz]! - oz) * iz;
    if (s < tf) tf = s;
    if (!(tn <= tf)) return false;
    let count = u32[NODE_META]! >>> 2;
    let link = count > 0 ? u32[NODE_LINK]! : 0;
    for (;;) {
      if (count > 0) {
        const end = link + count;
        tests += count;
        for (let k = link; k < end; k++) {
          const t = hitTriangle(tris, k * TRI_WORDS, ox, oy, oz, dx, dy, dz, dLen);
          // Equal t: the lower soup index wins, as in the brute force (which sees them in index order).
          if (t < best || (t === best && triIndex[k]! < bestTri)) {
            best = t;
            bestTri = triIndex[k]!;
          }
        }
      } else {
        // Both children's slabs, each clipped to (0, best).
        const b = link * WIDE_WORDS;
        visits += 2;
        let tn0 = 0;
        let tf0 = best;
        s = (wf[b + nx]! - ox) * ix;
        if (s > tn0) tn0 = s;
        s = (wf[b + fx]! - ox) * ix;
        if (s < tf0) tf0 = s;
        s = (wf[b + ny]! - oy) * iy;
        if (s > tn0) tn0 = s;
        s = (wf[b + fy]! - oy) * iy;
        if (s < tf0) tf0 = s;
        s = (wf[b + nz]! - oz) * iz;
        if (s > tn0) tn0 = s;
        s = (wf[b + fz]! - oz) * iz;
        if (s < tf0) tf0 = s;
        let tn1 = 0;
        let tf1 = best;
        s = (wf[b + 6 + nx]! - ox) * ix;
        if (s > tn1) tn1 = s;
        s = (wf[b + 6 + fx]! - ox) * ix;
        if (s < tf1) tf1 = s;
        s = (wf[b + 6 + ny]! - oy) * iy;
        if (s > tn1) tn1 = s;
        s = (wf[b + 6 + fy]! - oy) * iy;
        if (s < tf1) tf1 = s;
        s = (wf[b + 6 + nz]! - oz) * iz;
        if (s > tn1) tn1 = s;
        s = (wf[b + 6 + fz]! - oz) * iz;
        if (s < tf1) tf1 = s;
        if (tn0 <= tf0) {
          if (tn1 <= tf1) {
            // Both: enter the nearer, keep the other with its entry distance.
            if (tn1 < tn0) {
              stL[sp] = wu[b + 12]!;
              stC[sp] = wu[b + 13]!;
              stT[sp++] = tn0;
              link = wu[b + 14]!;
              count = wu[b + 15]!;
            } else {
              stL[sp] = wu[b + 14]!;
              stC[sp] = wu[b + 15]!;
              stT[sp++] = tn1;
              link = wu[b + 12]!;
              count = wu[b + 13]!;
            }
          } else {
            link = wu[b + 12]!;
            count = wu[b + 13]!;
          }
          continue;
        }
        if (tn1 <= tf1) {
          link = wu[b + 14]!;
          count = wu[b + 15]!;
          continue;
        }
      }
      // Next from the stack, skipping entries that begin beyond the nearest hit (a tie may still win).
      while (sp > 0 && stT[sp - 1]! > best) sp--;
      if (sp === 0) break;
      sp--;
      link = stL[sp]!;
      count = stC[sp]!;
    }
    this.stats.nodeVisits += visits;
    this.stats.triangleTests += tests;
    if (bestTri < 0) return false;
    hit.t = best;
    hit.triangle = bestTri;
    return true;
  }

  intersectPacket(
    ox: number,
    oy: number,
    oz: number,
    dirs: Float64Array,
    n: number,
    t: Float64Array,
    tri: Int32Array,
  ): void {
    if (
      !Number.isInteger(n) ||
      n < 0 ||
      n > PACKET_MAX ||
      dirs.length < 3 * n ||
      t.length < n ||
      tri.length < n
    )
      throw new RangeError(`a packet needs 0 <= n <= ${PACKET_MAX} rays and arrays for them, got n = ${n}`);
    if (this.packetSetup(ox, oy, oz, dirs, n, t)) this.packetWalk(ox, oy, oz, dirs, n);
    else {
      // Mixed signs (or an axis-parallel ray): one ray at a time, with the same hits.
      for (let r = 0; r < n; r++) {
        pTri[r] = -1;
        if (this.intersect(ox, oy, oz, dirs[3 * r]!, dirs[3 * r + 1]!, dirs[3 * r + 2]!, t[r]!, oneHit)) {
          pBest[r] = oneHit.t;
          pTri[r] = oneHit.triangle;
        } else pBest[r] = t[r]!;
      }
      this.stats.rays -= n; // counted below, like a packet
    }
    this.stats.rays += n;
    for (let r = 0; r < n; r++) {
      tri[r] = pTri[r]!;
      if (pTri[r]! >= 0) t[r] = pBest[r]!;
    }
  }

  /** Checks the rays, fills the packet scratch; false when the packet must be traced ray by ray. */
  private packetSetup(
    ox: number,
    oy: number,
    oz: number,
    dirs: Float64Array,
    n: number,
    t: Float64Array,
  ): boolean {
    let same = n > 0 && this.nodeCount > 0;
    pInv[0] = pInv[2] = pInv[4] = Infinity;
    pInv[1] = pInv[3] = pInv[5] = -Infinity;
    for (let r = 0; r < n; r++) {
      const dx = dirs[3 * r]!;
      const dy = dirs[3 * r + 1]!;
      const dz = dirs[3 * r + 2]!;
      checkRay(ox, oy, oz, dx, dy, dz, t[r]!);
      pLen[r] = Math.sqrt(dx * dx + dy * dy + dz * dz);
      pBest[r] = t[r]!;
      pTri[r] = -1;
      const ix = 1 / dx;
      const iy = 1 / dy;
      const iz = 1 / dz;
      if (ix < pInv[0]) pInv[0] = ix;
      if (ix > pInv[1]) pInv[1] = ix;
      if (iy < pInv[2]) pInv[2] = iy;
      if (iy > pInv[3]) pInv[3] = iy;
      if (iz < pInv[4]) pInv[4] = iz;
      if (iz > pInv[5]) pInv[5] = iz;
    }
    // One sign per axis and finite inverses, or the interval arithmetic below does not bound the rays.
    for (let k = 0; k < 6; k += 2) {
      const lo = pInv[k]!;
      const hi = pInv[k + 1]!;
      if (!(lo * hi > 0) || !(hi - lo < Infinity)) same = false;
    }
    return same;
  }

  /**
   * The packet's walk: the wide records as in intersect, each child box tested once for all rays with the
   * range of their 1/d (all rays leave from one origin, so an entry distance (plane − o)·(1/d) over the
   * packet lies between the products with the range's ends). A box that any ray enters passes.
   */
  private packetWalk(ox: number, oy: number, oz: number, dirs: Float64Array, n: number): void {
    const f32 = this.f32;
    const u32 = this.u32;
    const wf = this.wf;
    const wu = this.wu;
    const stL = stackLink;
    const stC = stackCount;
    const stT = stackT;
    const xa = pInv[0]!;
    const xb = pInv[1]!;
    const ya = pInv[2]!;
    const yb = pInv[3]!;
    const za = pInv[4]!;
    const zb = pInv[5]!;
    const nx = xa < 0 ? 3 : 0;
    const ny = ya < 0 ? 4 : 1;
    const nz = za < 0 ? 5 : 2;
    const fx = 3 - nx;
    const fy = 5 - ny;
    const fz = 7 - nz;
    let far = 0;
    for (let r = 0; r < n; r++) if (pBest[r]! > far) far = pBest[r]!;
    let visits = 1;
    let tests = 0;
    let sp = 0;
    let d = 0;
    let tn = 0;
    let tf = far;
    d = f32[nx]! - ox;
    tn = Math.max(tn, Math.min(d * xa, d * xb));
    d = f32[fx]! - ox;
    tf = Math.min(tf, Math.max(d * xa, d * xb));
    d = f32[ny]! - oy;
    tn = Math.max(tn, Math.min(d * ya, d * yb));
    d = f32[fy]! - oy;
    tf = Math.min(tf, Math.max(d * ya, d * yb));
    d = f32[nz]! - oz;
    tn = Math.max(tn, Math.min(d * za, d * zb));
    d = f32[fz]! - oz;
    tf = Math.min(tf, Math.max(d * za, d * zb));
    if (!(tn <= tf)) return;
    let count = u32[NODE_META]! >>> 2;
    let link = count > 0 ? u32[NODE_LINK]! : 0;
    for (;;) {
      if (count > 0) {
        tests += count * n;
        far = packetLeaf(this.tris, this.triIndex, link, count, ox, oy, oz, dirs, n);
      } else {
        const b = link * WIDE_WORDS;
        visits += 2;
        let tn0 = 0;
        let tf0 = far;
        d = wf[b + nx]! - ox;
        tn0 = Math.max(tn0, Math.min(d * xa, d * xb));
        d = wf[b + fx]! - ox;
        tf0 = Math.min(tf0, Math.max(d * xa, d * xb));
        d = wf[b + ny]! - oy;
        tn0 = Math.max(tn0, Math.min(d * ya, d * yb));
        d = wf[b + fy]! - oy;
        tf0 = Math.min(tf0, Math.max(d * ya, d * yb));
        d = wf[b + nz]! - oz;
        tn0 = Math.max(tn0, Math.min(d * za, d * zb));
        d = wf[b + fz]! - oz;
        tf0 = Math.min(tf0, Math.max(d * za, d * zb));
        let tn1 = 0;
        let tf1 = far;
        d = wf[b + 6 + nx]! - ox;
        tn1 = Math.max(tn1, Math.min(d * xa, d * xb));
        d = wf[b + 6 + fx]! - ox;
        tf1 = Math.min(tf1, Math.max(d * xa, d * xb));
        d = wf[b + 6 + ny]! - oy;
        tn1 = Math.max(tn1, Math.min(d * ya, d * yb));
        d = wf[b + 6 + fy]! - oy;
        tf1 = Math.min(tf1, Math.max(d * ya, d * yb));
        d = wf[b + 6 + nz]! - oz;
        tn1 = Math.max(tn1, Math.min(d * za, d * zb));
        d = wf[b + 6 + fz]! - oz;
        tf1 = Math.min(tf1, Math.max(d * za, d * zb));
        if (tn0 <= tf0) {
          if (tn1 <= tf1) {
            if (tn1 < tn0) {
              stL[sp] = wu[b + 12]!;
              stC[sp] = wu[b + 13]!;
              stT[sp++] = tn0;
              link = wu[b + 14]!;
              count = wu[b + 15]!;
            } else {
              stL[sp] = wu[b + 14]!;
              stC[sp] = wu[b + 15]!;
              stT[sp++] = tn1;
              link = wu[b + 12]!;
              count = wu[b + 13]!;
            }
          } else {
            link = wu[b + 12]!;
            count = wu[b + 13]!;
          }
          continue;
        }
        if (tn1 <= tf1) {
          link = wu[b + 14]!;
          count = wu[b + 15]!;
          continue;
        }
      }
      // Entries that begin beyond every ray's nearest hit are dropped (a tie may still win).
      while (sp > 0 && stT[sp - 1]! > far) sp--;
      if (sp === 0) break;
      sp--;
      link = stL[sp]!;
      count = stC[sp]!;
    }
    this.stats.nodeVisits += visits;
    this.stats.triangleTests += tests;
  }

  nodeBounds(level: number): BVHNodeInfo[] {
    if (!Number.isInteger(level) || level < 0)
      throw new RangeError(`level must be an integer >= 0, got ${level}`);
    const out: BVHNodeInfo[] = [];
    for (let node = 0; node < this.nodeCount; node++) {
      if (this.level[node] !== level) continue;
      const b = node * NODE_WORDS;
      const f = this.f32;
      out.push({
        node,
        level,
        min: [f[b + NODE_MIN] ?? 0, f[b + NODE_MIN + 1] ?? 0, f[b + NODE_MIN + 2] ?? 0],
        max: [f[b + NODE_MAX] ?? 0, f[b + NODE_MAX + 1] ?? 0, f[b + NODE_MAX + 2] ?? 0],
        leaf: nodeIsLeaf(this.u32, node),
        triangleCount: this.subtreeCount(node),
      });
    }
    return out;
  }

  private subtreeCount(node: number): number {
    if (nodeIsLeaf(this.u32, node)) return nodeCountOf(this.u32, node);
    return this.subtreeCount(node + 1) + this.subtreeCount(nodeLinkOf(this.u32, node));
  }
}

// ------------------------------------------------------------------------------------------------ build

/** SAH buckets per axis (pbrt uses 12). */
const BUCKETS = 12;

// Build scratch at module scope: per bucket a triangle count and a box (min x y z, max x y z),
// and the forward sweep's left-side costs.
const bucketCount = new Int32Array(BUCKETS);
const bucketMin = new Float64Array(BUCKETS * 3);
const bucketMax = new Float64Array(BUCKETS * 3);
const leftCost = new Float64Array(BUCKETS);

interface BuildState {
  /** Per triangle its box (min x y z, max x y z), reordered in place with ids, so scans stay sequential. */
  box: Float32Array;
  /** The soup index of the triangle at each position of box. */
  ids: Uint32Array;
  f32: Float32Array;
  u32: Uint32Array;
  level: Uint8Array;
  nodes: number;
  depth: number;
  sah: boolean;
  maxLeaf: number;
  /** Scratch: the current node's box (0..5) and its centroids' box (6..11), centroids doubled. */
  nodeBox: Float64Array;
}

function swapTriangles(box: Float32Array, ids: Uint32Array, i: number, j: number): void {
  for (let k = 0; k < 6; k++) {
    const tmp = box[i * 6 + k]!;
    box[i * 6 + k] = box[j * 6 + k]!;
    box[j * 6 + k] = tmp;
  }
  const tmp = ids[i]!;
  ids[i] = ids[j]!;
  ids[j] = tmp;
}

/** Doubled centroid (min + max) of triangle i on an axis: the factor 2 changes no comparison. */
const centroid2 = (box: Float32Array, i: number, axis: number): number =>
  box[i * 6 + axis]! + box[i * 6 + 3 + axis]!;

/** Rearranges [lo, hi) so that position k holds the k-th smallest centroid on `axis` (Hoare's quickselect). */
function selectNth(s: BuildState, axis: number, lo: number, hi: number, k: number): void {
  const { box, ids } = s;
  let l = lo;
  let r = hi - 1;
  while (r > l) {
    const pivot = centroid2(box, (l + r) >>> 1, axis);
    let i = l;
    let j = r;
    while (i <= j) {
      while (centroid2(box, i, axis) < pivot) i++;
      while (centroid2(box, j, axis) > pivot) j--;
      if (i <= j) {
        swapTriangles(box, ids, i, j);
        i++;
        j--;
      }
    }
    if (k <= j) r = j;
    else if (k >= i) l = i;
    else return;
  }
}

/** Bins triangles [start, end) by centroid along axis into the bucket scratch (count and box per bucket). */
function bin(box: Float32Array, start: number, end: number, axis: number, c0: number, sc: number): void {
  // A plain loop: three TypedArray fill calls per node had cost more than these 84 stores.
  for (let q = 0; q < BUCKETS; q++) {
    bucketCount[q] = 0;
    const m = q * 3;
    bucketMin[m] = bucketMin[m + 1] = bucketMin[m + 2] = Infinity;
    bucketMax[m] = bucketMax[m + 1] = bucketMax[m + 2] = -Infinity;
  }
  for (let i = start; i < end; i++) {
    const o = i * 6;
    const lx = box[o]!;
    const ly = box[o + 1]!;
    const lz = box[o + 2]!;
    const hx = box[o + 3]!;
    const hy = box[o + 4]!;
    const hz = box[o + 5]!;
    const q = Math.min(BUCKETS - 1, ((box[o + axis]! + box[o + 3 + axis]! - c0) * sc) | 0);
    bucketCount[q]!++;
    const m = q * 3;
    if (lx < bucketMin[m]!) bucketMin[m] = lx;
    if (ly < bucketMin[m + 1]!) bucketMin[m + 1] = ly;
    if (lz < bucketMin[m + 2]!) bucketMin[m + 2] = lz;
    if (hx > bucketMax[m]!) bucketMax[m] = hx;
    if (hy > bucketMax[m + 1]!) bucketMax[m + 1] = hy;
    if (hz > bucketMax[m + 2]!) bucketMax[m + 2] = hz;
  }
}

/** The sweeps over the buckets: the split after bucket i (0 <= i < BUCKETS - 1) of least SAH cost, or -1. */
function cheapestSplit(n: number): number {
  // Forward sweep: the cost share count · area of buckets [0, i], the left side of split i.
  let mnx = Infinity;
  let mny = Infinity;
  let mnz = Infinity;
  let mxx = -Infinity;
  let mxy = -Infinity;
  let mxz = -Infinity;
  let cnt = 0;
  for (let i = 0; i < BUCKETS - 1; i++) {
    const m = i * 3;
    mnx = Math.min(mnx, bucketMin[m]!);
    mny = Math.min(mny, bucketMin[m + 1]!);
    mnz = Math.min(mnz, bucketMin[m + 2]!);
    mxx = Math.max(mxx, bucketMax[m]!);
    mxy = Math.max(mxy, bucketMax[m + 1]!);
    mxz = Math.max(mxz, bucketMax[m + 2]!);
    cnt += bucketCount[i]!;
    const x = mxx - mnx;
    const y = mxy - mny;
    const z = mxz - mnz;
    leftCost[i] = cnt === 0 ? 0 : cnt * (x * y + y * z + z * x);
  }
  // Backward sweep: add the right side [i + 1, BUCKETS); keep the cheapest split with both sides filled.
  // (Costs are left unscaled by 2 / parent area: only their order matters here.)
  mnx = mny = mnz = Infinity;
  mxx = mxy = mxz = -Infinity;
  cnt = 0;
  let bestCost = Infinity;
  let bestSplit = -1;
  for (let i = BUCKETS - 1; i >= 1; i--) {
    const m = i * 3;
    mnx = Math.min(mnx, bucketMin[m]!);
    mny = Math.min(mny, bucketMin[m + 1]!);
    mnz = Math.min(mnz, bucketMin[m + 2]!);
    mxx = Math.max(mxx, bucketMax[m]!);
    mxy = Math.max(mxy, bucketMax[m + 1]!);
    mxz = Math.max(mxz, bucketMax[m + 2]!);
    cnt += bucketCount[i]!;
    if (cnt === 0 || cnt === n) continue;
    const x = mxx - mnx;
    const y = mxy - mny;
    const z = mxz - mnz;
    const cost = leftCost[i - 1]! + cnt * (x * y + y * z + z * x);
    if (cost < bestCost) {
      bestCost = cost;
      bestSplit = i - 1;
    }
  }
  return bestSplit;
}

/** Partitions [start, end) in place, buckets <= split first (the binning's own arithmetic); the split index. */
function partition(
  box: Float32Array,
  ids: Uint32Array,
  start: number,
  end: number,
  axis: number,
  c0: number,
  sc: number,
  split: number,
): number {
  // Partition: buckets <= bestSplit to the left, with the same arithmetic as the binning above.
  // Hoare's scheme: each triangle is classified once, and only a misplaced pair is swapped.
  let i = start;
  let j = end - 1;
  for (;;) {
    while (i <= j && Math.min(BUCKETS - 1, ((centroid2(box, i, axis) - c0) * sc) | 0) <= split) i++;
    while (i < j && Math.min(BUCKETS - 1, ((centroid2(box, j, axis) - c0) * sc) | 0) > split) j--;
    if (i >= j) return i;
    swapTriangles(box, ids, i, j);
    i++;
    j--;
  }
}

/**
 * Binned SAH over [start, end) on the axis where the centroids spread widest (as pbrt-v4 does: binning all
 * three axes finds a slightly better tree for three times the build work). Counts and boxes per bucket,
 * then a forward and a backward sweep give every split's cost in O(buckets). Partitions the range and
 * returns the split position, or -1 when no split separates the centroids.
 */
function sahSplit(s: BuildState, start: number, end: number, axis: number): number {
  const { box, ids } = s;
  const nb = s.nodeBox;
  const n = end - start;
  const c0 = nb[6 + axis]!;
  const extent = nb[9 + axis]! - c0;
  if (!(extent > 0)) return -1;
  const sc = BUCKETS / extent;
  bin(box, start, end, axis, c0, sc);
  const bestSplit = cheapestSplit(n);
  if (bestSplit < 0) return -1;
  return partition(box, ids, start, end, axis, c0, sc, bestSplit);
}

/**
 * The box of triangles [start, end) into nb[0..5] and their (doubled) centroids' box into nb[6..11], in one
 * sequential pass. A function of its own, like every hot loop of the build: the recursive buildNode then
 * has no loop, so V8 never compiles one of its activations on stack replacement before the code after the
 * loop has run (that had cost thousands of deoptimisations per build).
 */
function measure(box: Float32Array, nb: Float64Array, start: number, end: number): void {
  let mnx = Infinity,
    mny = Infinity,
    mnz = Infinity,
    mxx = -Infinity,
    mxy = -Infinity,
    mxz = -Infinity;
  let cnx = Infinity,
    cny = Infinity,
    cnz = Infinity,
    cxx = -Infinity,
    cxy = -Infinity,
    cxz = -Infinity;
  for (let i = start; i < end; i++) {
    const o = i * 6;
    const lx = box[o]!;
    const ly = box[o + 1]!;
    const lz = box[o + 2]!;
    const hx = box[o + 3]!;
    const hy = box[o + 4]!;
    const hz = box[o + 5]!;
    if (lx < mnx) mnx = lx;
    if (ly < mny) mny = ly;
    if (lz < mnz) mnz = lz;
    if (hx > mxx) mxx = hx;
    if (hy > mxy) mxy = hy;
    if (hz > mxz) mxz = hz;
    const cx = lx + hx;
    const cy = ly + hy;
    const cz = lz + hz;
    if (cx < cnx) cnx = cx;
    if (cy < cny) cny = cy;
    if (cz < cnz) cnz = cz;
    if (cx > cxx) cxx = cx;
    if (cy > cxy) cxy = cy;
    if (cz > cxz) cxz = cz;
  }
  nb[0] = mnx;
  nb[1] = mny;
  nb[2] = mnz;
  nb[3] = mxx;
  nb[4] = mxy;
  nb[5] = mxz;
  nb[6] = cnx;
  nb[7] = cny;
  nb[8] = cnz;
  nb[9] = cxx;
  nb[10] = cxy;
  nb[11] = cxz;
}

/** Builds the subtree over [start, end) at node index s.nodes (depth-first) and returns that index. */
function buildNode(s: BuildState, start: number, end: number, lvl: number): number {
  const node = s.nodes++;
  s.level[node] = lvl;
  if (lvl > s.depth) s.depth = lvl;
  const box = s.box;
  const n = end - start;
  const nb = s.nodeBox;
  measure(box, nb, start, end);
  writeNodeBox(s.f32, node, nb);
  // A depth cap far beyond any sensible tree keeps the stack bounded whatever the input.
  if (n <= s.maxLeaf || lvl >= 250) {
    writeNodeLink(s.u32, node, start, n, 0);
    return node;
  }
  // Split on the axis where the centroids spread widest.
  const ex = nb[9]! - nb[6]!;
  const ey = nb[10]! - nb[7]!;
  const ez = nb[11]! - nb[8]!;
  const axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
  let mid = s.sah ? sahSplit(s, start, end, axis) : -1;
  if (mid < 0) {
    // The median split (and SAH's fallback when all centroids coincide): halves by count.
    mid = (start + end) >>> 1;
    selectNth(s, axis, start, end, mid);
  }
  buildNode(s, start, mid, lvl + 1);
  const second = buildNode(s, mid, end, lvl + 1);
  writeNodeLink(s.u32, node, second, 0, axis);
  return node;
}

function nonFinite(positions: Float32Array, t: number): RangeError {
  let i = t * 9;
  while (i < t * 9 + 8 && Number.isFinite(positions[i])) i++;
  return new RangeError(`positions[${i}] (triangle ${t}) must be finite, got ${positions[i]}`);
}

/**
 * Builds a BVH over a triangle soup (9 floats per triangle: ax ay az bx by bz cx cy cz). The soup is
 * copied: changing positions later does not change the BVH.
 */
export function buildBVH(positions: Float32Array, options: BVHOptions = {}): BVH {
  checkPositions(positions);
  const strategy = options.strategy ?? 'sah';
  if (strategy !== 'sah' && strategy !== 'median') {
    throw new RangeError(`strategy must be 'sah' or 'median', got ${String(strategy)}`);
  }
  const maxLeaf = options.maxLeafSize ?? 4;
  if (!Number.isInteger(maxLeaf) || maxLeaf < 1 || maxLeaf > 1 << 20) {
    throw new RangeError(`maxLeafSize must be an integer in [1, 2^20], got ${maxLeaf}`);
  }
  const n = positions.length / 9;
  if (n === 0) {
    return new FlatBVH(
      new Float32Array(0),
      new Uint32Array(0),
      new Float32Array(0),
      new Uint32Array(0),
      new Uint8Array(0),
      0,
      0,
      new Float32Array(0),
      new Uint32Array(0),
      new Float32Array(0),
      new Uint32Array(0),
      new Uint8Array(0),
    );
  }
  const box = new Float32Array(n * 6);
  for (let t = 0; t < n; t++) {
    for (let k = 0; k < 3; k++) {
      const a = positions[t * 9 + k]!;
      const b = positions[t * 9 + 3 + k]!;
      const c = positions[t * 9 + 6 + k]!;
      let lo = a < b ? a : b;
      let hi = a < b ? b : a;
      if (c < lo) lo = c;
      if (c > hi) hi = c;
      // hi - lo is NaN or infinite exactly when one of a, b, c is: one check covers all three.
      if (!(hi - lo < Infinity)) throw nonFinite(positions, t);
      box[t * 6 + k] = lo;
      box[t * 6 + 3 + k] = hi;
    }
  }
  const ids = new Uint32Array(n);
  for (let t = 0; t < n; t++) ids[t] = t;
  const maxNodes = 2 * n - 1;
  const buffer = new ArrayBuffer(maxNodes * NODE_WORDS * 4);
  const s: BuildState = {
    box,
    ids,
    f32: new Float32Array(buffer),
    u32: new Uint32Array(buffer),
    level: new Uint8Array(maxNodes),
    nodes: 0,
    depth: 0,
    sah: strategy === 'sah',
    maxLeaf,
    nodeBox: new Float64Array(12),
  };
  buildNode(s, 0, n, 0);
  // Copy the triangles in leaf order, so that one leaf's triangles are neighbours in memory.
  const tris = new Float32Array(n * TRI_WORDS);
  for (let k = 0; k < n; k++) prepareTriangle(positions, ids[k]!, tris, k * TRI_WORDS);
  // The 4-wide walk pushes up to three children per node, at most one node per binary level.
  const stackSize = 3 * s.depth + 4;
  if (stackLink.length < stackSize) {
    stackLink = new Int32Array(stackSize);
    stackCount = new Int32Array(stackSize);
    stackT = new Float64Array(stackSize);
  }
  const used = new ArrayBuffer(s.nodes * NODE_WORDS * 4);
  new Uint32Array(used).set(s.u32.subarray(0, s.nodes * NODE_WORDS));
  const f32 = new Float32Array(used);
  const u32 = new Uint32Array(used);
  const { wf, wu } = widen(f32, u32, s.nodes);
  const { qf, qu, qk } = collapse4(f32, u32, s.nodes);
  return new FlatBVH(f32, u32, tris, ids, s.level.slice(0, s.nodes), s.nodes, s.depth, wf, wu, qf, qu, qk);
}
