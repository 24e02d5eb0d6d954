// Bounding volume hierarchy over a triangle soup: SAH or median build, flattened depth-first into typed arrays, and the brute force it must agree with.
import { PARALLEL_EPS } from './vec';
import type { Vec3 } from './vec';

/** The nearest hit of a ray: its parameter t and the index of the triangle in the soup. */
export interface Hit {
  t: number;
  triangle: number;
}

/** Work counters for the widget: what a BVH saves over brute force (n triangle tests per ray). */
export interface TraversalStats {
  rays: number;
  /** Nodes whose box was tested against a ray. */
  nodeVisits: number;
  /** Ray-triangle tests done in leaves. */
  triangleTests: number;
}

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
  /** Nodes with more triangles are always split (where the triangles can be told apart); default 4. */
  maxLeafSize?: number;
}

export interface BVH {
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
  /** The boxes of all nodes on one level (0 = the root), in depth-first order. */
  nodeBounds(level: number): BVHNodeInfo[];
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

// ------------------------------------------------------------------------------- the triangle test
// One triangle is 10 doubles: vertex A, the edges E1 = B - A and E2 = C - A, and the parallel threshold
// PARALLEL_EPS·|E1|·|E2| (times |d| per ray). The BVH and the brute force both fill this with
// prepareTriangle and test it with hitTriangle, so they compute bit-identical t for every triangle.
const TRI_WORDS = 10;

function prepareTriangle(positions: Float32Array, i: number, out: Float64Array, o: number): void {
  const p = i * 9;
  const ax = positions[p]!; // typed-array reads inside the length checked by the caller
  const ay = positions[p + 1]!;
  const az = positions[p + 2]!;
  const e1x = positions[p + 3]! - ax;
  const e1y = positions[p + 4]! - ay;
  const e1z = positions[p + 5]! - az;
  const e2x = positions[p + 6]! - ax;
  const e2y = positions[p + 7]! - ay;
  const e2z = positions[p + 8]! - az;
  out[o] = ax;
  out[o + 1] = ay;
  out[o + 2] = az;
  out[o + 3] = e1x;
  out[o + 4] = e1y;
  out[o + 5] = e1z;
  out[o + 6] = e2x;
  out[o + 7] = e2y;
  out[o + 8] = e2z;
  out[o + 9] =
    PARALLEL_EPS *
    Math.sqrt(e1x * e1x + e1y * e1y + e1z * e1z) *
    Math.sqrt(e2x * e2x + e2y * e2y + e2z * e2z);
}

/**
 * Möller-Trumbore: the same system as Cramer's rule on [d, A-B, A-C] (beta = u, gamma = v), solved with
 * the edges precomputed. Both windings hit. Returns t > 0, or NaN for no hit (NaN fails every comparison,
 * so the caller needs no extra branch). dLen = |d|.
 */
function hitTriangle(
  tri: Float64Array,
  o: number,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  dLen: number,
): number {
  const e1x = tri[o + 3]!;
  const e1y = tri[o + 4]!;
  const e1z = tri[o + 5]!;
  const e2x = tri[o + 6]!;
  const e2y = tri[o + 7]!;
  const e2z = tri[o + 8]!;
  const px = dy * e2z - dz * e2y;
  const py = dz * e2x - dx * e2z;
  const pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  const thr = tri[o + 9]! * dLen;
  if (det < thr && det > -thr) return NaN; // parallel, or a degenerate triangle
  const inv = 1 / det;
  const tx = ox - tri[o]!;
  const ty = oy - tri[o + 1]!;
  const tz = oz - tri[o + 2]!;
  const u = (tx * px + ty * py + tz * pz) * inv;
  if (u < 0 || u > 1) return NaN;
  const qx = ty * e1z - tz * e1y;
  const qy = tz * e1x - tx * e1z;
  const qz = tx * e1y - ty * e1x;
  const v = (dx * qx + dy * qy + dz * qz) * inv;
  if (v < 0 || u + v > 1) return NaN;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  return t > 0 ? t : NaN;
}

function checkRay(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  tMax: number,
): void {
  // x - x is 0 exactly for finite x and NaN for NaN and ±Infinity: six cheap checks per ray.
  if (ox - ox !== 0 || oy - oy !== 0 || oz - oz !== 0 || dx - dx !== 0 || dy - dy !== 0 || dz - dz !== 0) {
    throw new RangeError(
      `the ray needs a finite origin and direction, got (${ox}, ${oy}, ${oz}) + t (${dx}, ${dy}, ${dz})`,
    );
  }
  if (dx === 0 && dy === 0 && dz === 0) throw new RangeError('the ray direction must not be the zero vector');
  if (Number.isNaN(tMax)) throw new RangeError('tMax must be a number (Infinity for no limit), got NaN');
}

function checkPositions(positions: Float32Array): void {
  if (!(positions instanceof Float32Array)) throw new RangeError('positions must be a Float32Array');
  if (positions.length % 9 !== 0) {
    throw new RangeError(
      `positions needs 9 floats per triangle (ax ay az bx by bz cx cy cz), got length ${positions.length}`,
    );
  }
}

const bruteTri = new Float64Array(TRI_WORDS);

/**
 * The nearest hit with 0 < t < tMax by testing every triangle: the reference the BVH must equal (same
 * triangle test; on equal t the lower triangle index wins, in both). Writes hit only when it returns true.
 */
export function intersectBruteForce(
  positions: Float32Array,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  tMax: number,
  hit: Hit,
): boolean {
  checkPositions(positions);
  checkRay(ox, oy, oz, dx, dy, dz, tMax);
  const n = positions.length / 9;
  const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
  let best = tMax;
  let bestTri = -1;
  for (let i = 0; i < n; i++) {
    prepareTriangle(positions, i, bruteTri, 0);
    const t = hitTriangle(bruteTri, 0, ox, oy, oz, dx, dy, dz, dLen);
    if (t < best) {
      best = t;
      bestTri = i;
    }
  }
  if (bestTri < 0) return false;
  hit.t = best;
  hit.triangle = bestTri;
  return true;
}

// ------------------------------------------------------------------------------------------ traversal

/** The traversal stack: one entry per level at most, shared (single-threaded), grown by a deeper build. */
let stack = new Int32Array(64);

class FlatBVH implements BVH {
  readonly stats: TraversalStats = { rays: 0, nodeVisits: 0, triangleTests: 0 };

  constructor(
    private readonly f32: Float32Array,
    private readonly u32: Uint32Array,
    /** Reordered triangles, TRI_WORDS doubles each, leaf ranges contiguous. */
    private readonly tris: Float64Array,
    /** The soup index of each reordered triangle. */
    private readonly triIndex: Uint32Array,
    private readonly level: Uint8Array,
    readonly nodeCount: number,
    readonly depth: number,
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
    const tris = this.tris;
    const triIndex = this.triIndex;
    const st = stack;
    const dLen = Math.sqrt(dx * dx + dy * dy + dz * dz);
    // 1/0 = ±Infinity: an axis-parallel ray's slab is then all or nothing; the NaN of 0·Infinity (origin
    // exactly on a box plane) fails the comparisons below and so leaves the interval alone.
    const ix = 1 / dx;
    const iy = 1 / dy;
    const iz = 1 / dz;
    // Which box corner is entered first per axis: the near plane's offset within the node.
    const nx = ix < 0 ? NODE_MAX : NODE_MIN;
    const ny = (iy < 0 ? NODE_MAX : NODE_MIN) + 1;
    const nz = (iz < 0 ? NODE_MAX : NODE_MIN) + 2;
    const fx = NODE_MAX + NODE_MIN - nx;
    const fy = NODE_MAX + NODE_MIN + 2 - ny;
    const fz = NODE_MAX + NODE_MIN + 4 - nz;
    let best = tMax;
    let bestTri = -1;
    let visits = 0;
    let tests = 0;
    let sp = 0;
    let node = 0;
    for (;;) {
      visits++;
      const b = node * NODE_WORDS;
      // Slab test clipped to (0, best): a box behind the ray or beyond the nearest hit so far is skipped.
      let tn = 0;
      let tf = best;
      let s = (f32[b + nx]! - ox) * ix;
      if (s > tn) tn = s;
      s = (f32[b + fx]! - ox) * ix;
      if (s < tf) tf = s;
      s = (f32[b + ny]! - oy) * iy;
      if (s > tn) tn = s;
      s = (f32[b + fy]! - oy) * iy;
      if (s < tf) tf = s;
      s = (f32[b + nz]! - oz) * iz;
      if (s > tn) tn = s;
      s = (f32[b + fz]! - oz) * iz;
      if (s < tf) tf = s;
      if (tn <= tf) {
        const meta = u32[b + NODE_META]!;
        const count = meta >>> 2;
        if (count > 0) {
          const first = u32[b + NODE_LINK]!;
          const end = first + count;
          tests += count;
          for (let k = first; k < end; k++) {
            const t = hitTriangle(tris, k * TRI_WORDS, ox, oy, oz, dx, dy, dz, dLen);
            // Equal t: the lower soup index wins, as in the brute force (which sees them in index order).
            if (t < best || (t === best && triIndex[k]! < bestTri)) {
              best = t;
              bestTri = triIndex[k]!;
            }
          }
          if (sp === 0) break;
          node = st[--sp]!;
        } else {
          // Near child first: the ray runs towards -axis, so the second (upper) child comes first.
          const axis = meta & 3;
          const neg = axis === 0 ? ix < 0 : axis === 1 ? iy < 0 : iz < 0;
          if (neg) {
            st[sp++] = node + 1;
            node = u32[b + NODE_LINK]!;
          } else {
            st[sp++] = u32[b + NODE_LINK]!;
            node = node + 1;
          }
        }
      } else {
        if (sp === 0) break;
        node = st[--sp]!;
      }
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
/** SAH cost of visiting a node, relative to one triangle test. */
const TRAVERSAL_COST = 1;

// Build scratch at module scope: bucket counts and boxes per axis, and the sweep's accumulated costs.
const bucketCount = new Int32Array(3 * BUCKETS);
const bucketBox = new Float64Array(3 * BUCKETS * 6);
const sweepCost = new Float64Array(BUCKETS);
const sweepBox = new Float64Array(6);

interface BuildState {
  /** Per triangle: box (6 floats) and centroid (3). */
  box: Float64Array;
  cen: Float64Array;
  idx: Uint32Array;
  f32: Float32Array;
  u32: Uint32Array;
  level: Uint8Array;
  nodes: number;
  depth: number;
  sah: boolean;
  maxLeaf: number;
  nodeBox: Float64Array;
}

const area = (b: Float64Array, o: number): number => {
  const x = b[o + 3]! - b[o]!;
  const y = b[o + 4]! - b[o + 1]!;
  const z = b[o + 5]! - b[o + 2]!;
  return x < 0 ? 0 : 2 * (x * y + y * z + z * x);
};

function emptyBox(b: Float64Array, o: number): void {
  b[o] = b[o + 1] = b[o + 2] = Infinity;
  b[o + 3] = b[o + 4] = b[o + 5] = -Infinity;
}

function growBox(b: Float64Array, o: number, src: Float64Array, s: number): void {
  for (let k = 0; k < 3; k++) {
    if (src[s + k]! < b[o + k]!) b[o + k] = src[s + k]!;
    if (src[s + k + 3]! > b[o + k + 3]!) b[o + k + 3] = src[s + k + 3]!;
  }
}

/** Rearranges idx[lo, hi) so that idx[k] holds the k-th smallest centroid on `axis` (Hoare's quickselect). */
function selectNth(
  idx: Uint32Array,
  cen: Float64Array,
  axis: number,
  lo: number,
  hi: number,
  k: number,
): void {
  let l = lo;
  let r = hi - 1;
  while (r > l) {
    const pivot = cen[idx[(l + r) >>> 1]! * 3 + axis]!;
    let i = l;
    let j = r;
    while (i <= j) {
      while (cen[idx[i]! * 3 + axis]! < pivot) i++;
      while (cen[idx[j]! * 3 + axis]! > pivot) j--;
      if (i <= j) {
        const tmp = idx[i]!;
        idx[i] = idx[j]!;
        idx[j] = tmp;
        i++;
        j--;
      }
    }
    if (k <= j) r = j;
    else if (k >= i) l = i;
    else return;
  }
}

/** Builds the subtree over idx[start, end) at node index s.nodes (depth-first) and returns that index. */
function buildNode(s: BuildState, start: number, end: number, lvl: number): number {
  const node = s.nodes++;
  s.level[node] = lvl;
  if (lvl > s.depth) s.depth = lvl;
  const { box, cen, idx } = s;
  const n = end - start;
  // The node's box and its centroids' box.
  const nb = s.nodeBox;
  emptyBox(nb, 0);
  emptyBox(nb, 6);
  for (let i = start; i < end; i++) {
    const t = idx[i]!;
    growBox(nb, 0, box, t * 6);
    for (let k = 0; k < 3; k++) {
      const c = cen[t * 3 + k]!;
      if (c < nb[6 + k]!) nb[6 + k] = c;
      if (c > nb[9 + k]!) nb[9 + k] = c;
    }
  }
  const ex = nb[9]! - nb[6]!;
  const ey = nb[10]! - nb[7]!;
  const ez = nb[11]! - nb[8]!;
  const axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
  const extent = axis === 0 ? ex : axis === 1 ? ey : ez;
  // Its box, written now, since the children reuse the scratch.
  writeNodeBox(s.f32, node, nb);
  const parentArea = area(nb, 0);

  let mid = -1;
  let splitAxis = axis;
  // A depth cap far beyond any sensible tree keeps the stack bounded whatever the input.
  const mustLeaf = n <= 1 || lvl >= 250;
  if (!mustLeaf && s.sah && extent > 0) {
    // Binned SAH on all three axes: count triangles and grow boxes per bucket, then sweep from the left and
    // from the right so every split position's cost comes out in O(buckets).
    bucketCount.fill(0);
    for (let q = 0; q < 3 * BUCKETS; q++) emptyBox(bucketBox, q * 6);
    const c0x = nb[6]!;
    const c0y = nb[7]!;
    const c0z = nb[8]!;
    const sx = ex > 0 ? BUCKETS / ex : 0;
    const sy = ey > 0 ? BUCKETS / ey : 0;
    const sz = ez > 0 ? BUCKETS / ez : 0;
    for (let i = start; i < end; i++) {
      const t = idx[i]!;
      const bx = Math.min(BUCKETS - 1, ((cen[t * 3]! - c0x) * sx) | 0);
      const by = BUCKETS + Math.min(BUCKETS - 1, ((cen[t * 3 + 1]! - c0y) * sy) | 0);
      const bz = 2 * BUCKETS + Math.min(BUCKETS - 1, ((cen[t * 3 + 2]! - c0z) * sz) | 0);
      bucketCount[bx]!++;
      bucketCount[by]!++;
      bucketCount[bz]!++;
      growBox(bucketBox, bx * 6, box, t * 6);
      growBox(bucketBox, by * 6, box, t * 6);
      growBox(bucketBox, bz * 6, box, t * 6);
    }
    let bestCost = Infinity;
    let bestAxis = -1;
    let bestSplit = -1;
    const acc = sweepBox;
    for (let a = 0; a < 3; a++) {
      if ((a === 0 ? ex : a === 1 ? ey : ez) <= 0) continue;
      const base = a * BUCKETS;
      // Forward sweep: cost share of buckets [0, i] on the left of split i.
      emptyBox(acc, 0);
      let cnt = 0;
      for (let i = 0; i < BUCKETS - 1; i++) {
        growBox(acc, 0, bucketBox, (base + i) * 6);
        cnt += bucketCount[base + i]!;
        sweepCost[i] = cnt * area(acc, 0);
      }
      // Backward sweep: add the right side [i + 1, BUCKETS) and keep the cheapest split with both sides full.
      emptyBox(acc, 0);
      cnt = 0;
      for (let i = BUCKETS - 1; i >= 1; i--) {
        growBox(acc, 0, bucketBox, (base + i) * 6);
        cnt += bucketCount[base + i]!;
        const cost = sweepCost[i - 1]! + cnt * area(acc, 0);
        if (cnt > 0 && cnt < n && cost < bestCost) {
          bestCost = cost;
          bestAxis = a;
          bestSplit = i - 1;
        }
      }
    }
    const splitCost = TRAVERSAL_COST + (parentArea > 0 ? bestCost / parentArea : 0);
    if (bestAxis >= 0 && (n > s.maxLeaf || splitCost < n)) {
      // Partition by the chosen bucket: left holds buckets <= bestSplit (the same arithmetic as binning).
      const c0 = bestAxis === 0 ? c0x : bestAxis === 1 ? c0y : c0z;
      const sc = bestAxis === 0 ? sx : bestAxis === 1 ? sy : sz;
      let i = start;
      let j = end - 1;
      while (i <= j) {
        const t = idx[i]!;
        if (Math.min(BUCKETS - 1, ((cen[t * 3 + bestAxis]! - c0) * sc) | 0) <= bestSplit) {
          i++;
        } else {
          idx[i] = idx[j]!;
          idx[j] = t;
          j--;
        }
      }
      mid = i;
      splitAxis = bestAxis;
    }
  }
  if (!mustLeaf && mid < 0 && n > s.maxLeaf) {
    // The median split (and the fallback when all centroids coincide): halves by count on the widest axis.
    mid = (start + end) >>> 1;
    selectNth(idx, cen, axis, start, end, mid);
  }
  if (mid < 0) {
    writeNodeLink(s.u32, node, start, n, 0);
    return node;
  }
  buildNode(s, start, mid, lvl + 1);
  const second = buildNode(s, mid, end, lvl + 1);
  writeNodeLink(s.u32, node, second, 0, splitAxis);
  return node;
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
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new RangeError(
        `positions[${i}] (triangle ${Math.floor(i / 9)}) must be finite, got ${positions[i]}`,
      );
    }
  }
  if (n === 0) {
    return new FlatBVH(
      new Float32Array(0),
      new Uint32Array(0),
      new Float64Array(0),
      new Uint32Array(0),
      new Uint8Array(0),
      0,
      0,
    );
  }
  const box = new Float64Array(n * 6);
  const cen = new Float64Array(n * 3);
  for (let t = 0; t < n; t++) {
    for (let k = 0; k < 3; k++) {
      const a = positions[t * 9 + k]!;
      const b = positions[t * 9 + 3 + k]!;
      const c = positions[t * 9 + 6 + k]!;
      const lo = Math.min(a, b, c);
      const hi = Math.max(a, b, c);
      box[t * 6 + k] = lo;
      box[t * 6 + 3 + k] = hi;
      cen[t * 3 + k] = 0.5 * (lo + hi);
    }
  }
  const maxNodes = 2 * n - 1;
  const buffer = new ArrayBuffer(maxNodes * NODE_WORDS * 4);
  const s: BuildState = {
    box,
    cen,
    idx: new Uint32Array(n).map((_, i) => i),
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
  const tris = new Float64Array(n * TRI_WORDS);
  for (let k = 0; k < n; k++) prepareTriangle(positions, s.idx[k]!, tris, k * TRI_WORDS);
  if (stack.length < s.depth + 1) stack = new Int32Array(s.depth + 1);
  const used = new ArrayBuffer(s.nodes * NODE_WORDS * 4);
  new Uint32Array(used).set(s.u32.subarray(0, s.nodes * NODE_WORDS));
  return new FlatBVH(
    new Float32Array(used),
    new Uint32Array(used),
    tris,
    s.idx,
    s.level.slice(0, s.nodes),
    s.nodes,
    s.depth,
  );
}
