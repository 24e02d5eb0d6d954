// The pipeline's general fragment stage, beside its fast opaque path (triangles.ts fillTriangle): the same
// set-up, fill rule and Gouraud planes, and per fragment a choice of tests and outputs —
//   depth test on or off, depth write on or off, and a peel test (strictly behind a given depth buffer);
//   blend 'opaque' (the colour replaces the pixel's, the opacity goes into the alpha byte) or 'over'
//   (straight alpha: c = α·src + (1 − α)·dst, per channel in 8 bits, as a fixed-function blender does);
//   or, instead of colour, every fragment appended to per-pixel lists (the exact reference sorts them), or
//   accumulated for weighted blended OIT (Σ α·c·w, Σ α·w and the revealage Π (1 − α), core wboitWeight).
// The pipeline selects it per render call (RenderOptions blend, alpha, depthTest, depthWrite, peel, fragments,
// weighted) and leaves the fast path as it was when none of them is given.
import type { Fragment } from '../core/transparency';
import { wboitWeight } from '../core/transparency';
import { LITTLE_ENDIAN, packRGBA, type Framebuffer } from './framebuffer';
import {
  attributePlane,
  barycentricPlanes,
  rowSpan,
  setupTriangle,
  SPAN,
  TRI,
  TRI_BC,
  TRI_PLANES,
  TRI_ROW0,
  TRI_ROW1,
  TRI_X0,
  TRI_Y0,
  TRIANGLE_COORD_LIMIT,
  TRIANGLE_VERTEX_STRIDE,
} from './triangles';

export type BlendMode = 'opaque' | 'over';

/**
 * Every fragment of a frame, per pixel in submission order: linked lists in flat typed arrays (head and tail
 * per pixel, next per fragment), growing when a frame has more fragments than room. Colours are straight,
 * in [0, 1]; depth is the pipeline's window depth (smaller is nearer).
 */
export class FragmentLists {
  readonly width: number;
  readonly height: number;
  readonly head: Int32Array;
  private readonly tail: Int32Array;
  next: Int32Array;
  depth: Float32Array;
  rgb: Float32Array;
  alpha: Float32Array;
  object: Int32Array;
  count = 0;

  constructor(width: number, height: number, capacity = width * height * 2) {
    this.width = width;
    this.height = height;
    this.head = new Int32Array(width * height).fill(-1);
    this.tail = new Int32Array(width * height).fill(-1);
    const n = Math.max(16, capacity);
    this.next = new Int32Array(n);
    this.depth = new Float32Array(n);
    this.rgb = new Float32Array(3 * n);
    this.alpha = new Float32Array(n);
    this.object = new Int32Array(n);
  }

  clear(): void {
    this.head.fill(-1);
    this.tail.fill(-1);
    this.count = 0;
  }

  private grow(): void {
    const n = this.next.length * 2;
    const more = <T extends Int32Array | Float32Array>(a: T, k: number): T => {
      const b = new (a.constructor as new (n: number) => T)(n * k);
      b.set(a);
      return b;
    };
    this.next = more(this.next, 1);
    this.depth = more(this.depth, 1);
    this.rgb = more(this.rgb, 3);
    this.alpha = more(this.alpha, 1);
    this.object = more(this.object, 1);
  }

  /** Appends a fragment to pixel p's list. */
  push(p: number, z: number, r: number, g: number, b: number, a: number, object: number): void {
    if (this.count === this.next.length) this.grow();
    const k = this.count++;
    this.next[k] = -1;
    this.depth[k] = z;
    this.rgb[3 * k] = r;
    this.rgb[3 * k + 1] = g;
    this.rgb[3 * k + 2] = b;
    this.alpha[k] = a;
    this.object[k] = object;
    const t = this.tail[p] ?? -1;
    if (t < 0) this.head[p] = k;
    else this.next[t] = k;
    this.tail[p] = k;
  }

  /** Pixel p's fragments in submission order as the core's Fragments (allocates: for tests and probes). */
  at(p: number): Fragment[] {
    const out: Fragment[] = [];
    for (let k = this.head[p] ?? -1; k >= 0; k = this.next[k] ?? -1) {
      out.push({
        depth: this.depth[k] ?? 0,
        color: { r: this.rgb[3 * k] ?? 0, g: this.rgb[3 * k + 1] ?? 0, b: this.rgb[3 * k + 2] ?? 0 },
        alpha: this.alpha[k] ?? 0,
        object: this.object[k] ?? 0,
      });
    }
    return out;
  }
}

/** The accumulation buffers of weighted blended OIT: Σ α·c·w and Σ α·w (4 floats per pixel), Π (1 − α). */
export class WeightedBuffers {
  readonly accum: Float32Array;
  readonly reveal: Float32Array;
  constructor(
    readonly width: number,
    readonly height: number,
  ) {
    this.accum = new Float32Array(4 * width * height);
    this.reveal = new Float32Array(width * height).fill(1);
  }
  clear(): void {
    this.accum.fill(0);
    this.reveal.fill(1);
  }
}

// The stage of the current render call (set by setFragmentStage, module scope: nothing allocated per call).
let blendOver = false;
let alpha = 1;
let alphaByte = 255;
let depthTest = true;
let depthWrite = true;
/** The summary's depth convention: the buffer holds −z, starts at −∞ and keeps the larger value. */
let greater = false;
let peel: Float32Array | null = null;
let lists: FragmentLists | null = null;
let weighted: WeightedBuffers | null = null;
let objectId = 0;

/**
 * What the general stage does with the fragments of the next triangles (see the file's head): the fragment
 * part of pipeline.ts's RenderOptions.
 */
export interface FragmentStage {
  /** 'opaque' (default) replaces the pixel's colour; 'over' blends with straight alpha `alpha`. */
  blend?: BlendMode;
  /** The mesh's opacity in [0, 1] (default 1): the blend factor of 'over', stored with collected fragments. */
  alpha?: number;
  /** Default true; false draws every covered fragment (the painter's algorithm). */
  depthTest?: boolean;
  /** Default true; false keeps fb.depth as it is (transparent surfaces over an opaque z-buffer). */
  depthWrite?: boolean;
  /**
   * 'opengl' (default): fb.depth holds the NDC depth in [0, 1], cleared to +∞ (or 1), smaller wins.
   * 'summary': the lecture summary's z-buffer, fb.depth holds −depth, cleared to −∞, larger wins (the same
   * picture).
   */
  depthConvention?: 'opengl' | 'summary';
  /** Depth peeling: a fragment passes only strictly behind this buffer's depth (one value per pixel). */
  peel?: Float32Array;
  /** Collects the fragments that pass the tests into per-pixel lists; colour and depth stay untouched. */
  fragments?: FragmentLists;
  /** Accumulates the fragments for weighted blended OIT; colour and depth stay untouched. */
  weighted?: WeightedBuffers;
  /** The object index stored with collected fragments (default 0). */
  object?: number;
}

/**
 * Sets the stage for the following fillFragments calls (the pipeline hands its RenderOptions over as they
 * are: nothing allocated per call); checks the opacity and the buffers' sizes against the framebuffer's.
 */
export function setFragmentStage(fb: Framebuffer, s: FragmentStage): void {
  const a = s.alpha ?? 1;
  if (!(a >= 0 && a <= 1)) throw new RangeError(`alpha must lie in [0, 1], got ${a}`);
  const n = fb.width * fb.height;
  if (s.peel !== undefined && s.peel.length !== n)
    throw new RangeError('the peel buffer must match the framebuffer');
  if (s.fragments !== undefined && s.fragments.width * s.fragments.height !== n)
    throw new RangeError('the fragment lists must match the framebuffer');
  if (s.weighted !== undefined && s.weighted.reveal.length !== n)
    throw new RangeError('the weighted buffers must match the framebuffer');
  blendOver = s.blend === 'over';
  alpha = a;
  alphaByte = Math.round(a * 255);
  depthTest = s.depthTest ?? true;
  depthWrite = s.depthWrite ?? true;
  greater = s.depthConvention === 'summary';
  if (greater && s.peel !== undefined)
    throw new RangeError('depth peeling needs the OpenGL depth convention');
  peel = s.peel ?? null;
  lists = s.fragments ?? null;
  weighted = s.weighted ?? null;
  objectId = s.object ?? 0;
}

/**
 * fillTriangle's contract (vertices ia, ib, ic of `verts`, TRIANGLE_VERTEX_STRIDE floats each; the same
 * covered pixels and the same interpolated z and colour) with the current stage's tests and outputs.
 * Returns the number of covered pixels (before any test).
 */
export function fillFragments(
  fb: Framebuffer,
  verts: ArrayLike<number>,
  ia: number,
  ib: number,
  ic: number,
): number {
  const S = TRIANGLE_VERTEX_STRIDE;
  const oa = ia * S;
  let ob = ib * S;
  let oc = ic * S;
  if (!inLimit(verts, oa) || !inLimit(verts, ob) || !inLimit(verts, oc))
    throw new RangeError('fillFragments: vertex x, y must be finite with |x|, |y| <= 2^14');
  if (setupTriangle(verts, oa, ob, oc, fb.width, fb.height) === 0) return 0;
  ob = TRI_BC[0] as number;
  oc = TRI_BC[1] as number;
  barycentricPlanes();
  attributePlane(0, verts, oa + 2, ob + 2, oc + 2, false);
  attributePlane(3, verts, oa + 3, ob + 3, oc + 3, true);
  attributePlane(6, verts, oa + 4, ob + 4, oc + 4, true);
  attributePlane(9, verts, oa + 5, ob + 5, oc + 5, true);
  return fragmentRows(fb, (TRI[TRI_X0] as number) | 0, (TRI[TRI_Y0] as number) | 0);
}

function inLimit(verts: ArrayLike<number>, o: number): boolean {
  const L = TRIANGLE_COORD_LIMIT;
  return Math.abs(verts[o] ?? NaN) <= L && Math.abs(verts[o + 1] ?? NaN) <= L;
}

/** A colour channel plane value (scaled to 0..255 plus 0.5, as fillTriangle's) back to [0, 1]. */
const unit = (v: number): number => (v <= 0.5 ? 0 : v >= 255.5 ? 1 : (v - 0.5) / 255);

function fragmentRows(fb: Framebuffer, x0: number, y0: number): number {
  const P = TRI_PLANES;
  const dz = P[2] as number;
  const dr = P[5] as number;
  const dg = P[8] as number;
  const db = P[11] as number;
  const depth = fb.depth;
  const w = fb.width;
  let covered = 0;
  for (let dy = (TRI[TRI_ROW0] as number) | 0; dy <= (TRI[TRI_ROW1] as number); dy++) {
    if (rowSpan(dy) === 0) continue;
    const l = SPAN[0] as number;
    const n = SPAN[1] as number;
    covered += n - l + 1;
    let z = (P[0] as number) + dy * (P[1] as number) + l * dz;
    let r = (P[3] as number) + dy * (P[4] as number) + l * dr;
    let g = (P[6] as number) + dy * (P[7] as number) + l * dg;
    let b = (P[9] as number) + dy * (P[10] as number) + l * db;
    const base = (y0 + dy) * w + x0;
    for (let i = base + l; i <= base + n; i++) {
      // The peel test on the stored (float32) value: a layer's own fragment must not pass again.
      if (
        (peel === null || Math.fround(z) > (peel[i] as number)) &&
        (!depthTest || (greater ? -z > (depth[i] as number) : z < (depth[i] as number)))
      ) {
        fragment(fb, i, z, r, g, b);
      }
      z += dz;
      r += dr;
      g += dg;
      b += db;
    }
  }
  return covered;
}

/** One fragment that passed the tests at pixel i (r, g, b as the planes hold them: 0..255 plus 0.5). */
function fragment(fb: Framebuffer, i: number, z: number, r: number, g: number, b: number): void {
  if (lists !== null) {
    lists.push(i, z, unit(r), unit(g), unit(b), alpha, objectId);
    return;
  }
  if (weighted !== null) {
    const aw = alpha * wboitWeight(z, alpha);
    const acc = weighted.accum;
    acc[4 * i] = (acc[4 * i] as number) + unit(r) * aw;
    acc[4 * i + 1] = (acc[4 * i + 1] as number) + unit(g) * aw;
    acc[4 * i + 2] = (acc[4 * i + 2] as number) + unit(b) * aw;
    acc[4 * i + 3] = (acc[4 * i + 3] as number) + aw;
    weighted.reveal[i] = (weighted.reveal[i] as number) * (1 - alpha);
    return;
  }
  const color = fb.color;
  if (!blendOver) {
    const r8 = r > 0 ? (r < 255 ? r | 0 : 255) : 0;
    const g8 = g > 0 ? (g < 255 ? g | 0 : 255) : 0;
    const b8 = b > 0 ? (b < 255 ? b | 0 : 255) : 0;
    color[i] = packRGBA(r8, g8, b8, alphaByte);
  } else {
    const p = color[i] ?? 0;
    const t = alpha;
    // The source unrounded (r − 0.5 is its value in 0..255): one rounding per blend, as a blender's.
    const sr = r <= 0.5 ? 0 : r >= 255.5 ? 255 : r - 0.5;
    const sg = g <= 0.5 ? 0 : g >= 255.5 ? 255 : g - 0.5;
    const sb = b <= 0.5 ? 0 : b >= 255.5 ? 255 : b - 0.5;
    const s = 1 - t;
    const dr = LITTLE_ENDIAN ? p & 255 : p >>> 24;
    const dg = LITTLE_ENDIAN ? (p >>> 8) & 255 : (p >>> 16) & 255;
    const dB = LITTLE_ENDIAN ? (p >>> 16) & 255 : (p >>> 8) & 255;
    const da = LITTLE_ENDIAN ? p >>> 24 : p & 255;
    color[i] = packRGBA(
      Math.round(sr * t + dr * s),
      Math.round(sg * t + dg * s),
      Math.round(sb * t + dB * s),
      Math.round(255 * t + da * s),
    );
  }
  if (depthWrite) fb.depth[i] = greater ? -z : z;
}
