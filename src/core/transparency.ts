// Occlusion with transparency, pixel by pixel: every strategy of the lecture (and two beyond it) applied to one
// pixel's fragments, so that each can be compared with the exact answer (all fragments sorted by depth).
//
// A fragment is what rasterisation leaves at a pixel: its depth (window depth, smaller is nearer), its straight
// colour, its opacity (1 for an opaque surface) and the object it came from. The list is in submission order
// (the order in which the objects were drawn). The strategies:
//   compositeExact        the reference: all fragments sorted far to near, each laid "over" what is behind it
//   compositePainter      painter's algorithm for everything: objects painted in a given order, no depth test
//   compositeOpaqueThenBlend  z-buffer for the opaque fragments, then the transparent ones in front of the
//                         nearest opaque one laid over in a given object order (sorted, or the submission
//                         order: "fast but bad"), depth writes off
//   compositePeeled       depth peeling: the opaque z-buffer, then the k nearest transparent layers (peeled
//                         front to back by strictly increasing depth), composited; deeper layers are lost
//   compositeWeighted     weighted blended order-independent transparency (McGuire and Bavoil 2013)
import type { RGB } from './colour';
import { requireFinite, requireInt } from './errors';
import { blendOver } from './visibility';

/** One fragment at a pixel. */
export interface Fragment {
  /** Window depth: smaller is nearer (the pipeline's [0, 1] depth). */
  depth: number;
  /** Straight (not premultiplied) colour. */
  color: RGB;
  /** Opacity in [0, 1]; 1 is an opaque surface. */
  alpha: number;
  /** The object it belongs to (an index; the painter's and the sorted order name objects). */
  object: number;
}

function check(fragments: readonly Fragment[]): void {
  fragments.forEach((f, i) => {
    requireFinite(`fragment ${i} depth`, f.depth);
    requireFinite(`fragment ${i} alpha`, f.alpha);
    if (f.alpha < 0 || f.alpha > 1) throw new RangeError(`fragment ${i} alpha must lie in [0, 1]`);
  });
}

const copy = (c: RGB): RGB => ({ r: c.r, g: c.g, b: c.b });

/**
 * The exact answer: the fragments sorted far to near (of two at equal depth the earlier drawn counts as in
 * front, as the z-buffer's strict test keeps the first), each composited "over" (P = (1 − α)·B + α·O) onto
 * the background and what lies behind it.
 */
export function compositeExact(background: RGB, fragments: readonly Fragment[]): RGB {
  check(fragments);
  const order = fragments
    .map((_, i) => i)
    .sort((i, j) => {
      const d = (fragments[j] as Fragment).depth - (fragments[i] as Fragment).depth;
      return d !== 0 ? d : j - i;
    });
  let c = copy(background);
  for (const i of order) {
    const f = fragments[i] as Fragment;
    c = blendOver(c, f.color, f.alpha);
  }
  return c;
}

/** The rank of each object in a drawing order (first drawn 0); objects not listed come after, by index. */
function ranks(order: readonly number[]): Map<number, number> {
  const rank = new Map<number, number>();
  order.forEach((o, k) => {
    requireInt('order entry', o);
    if (!rank.has(o)) rank.set(o, k);
  });
  return rank;
}

function byRank(fragments: readonly Fragment[], order: readonly number[]): Fragment[] {
  const rank = ranks(order);
  const big = order.length;
  const key = (f: Fragment): number => rank.get(f.object) ?? big + f.object;
  return fragments
    .map((f, i) => ({ f, i }))
    .sort((a, b) => key(a.f) - key(b.f) || a.i - b.i)
    .map((x) => x.f);
}

/**
 * Painter's algorithm for everything: the objects painted in `order` (object indices, first painted first,
 * i.e. back to front by whatever key sorted them), every fragment laid over the pixel with no depth test.
 */
export function compositePainter(
  background: RGB,
  fragments: readonly Fragment[],
  order: readonly number[],
): RGB {
  check(fragments);
  let c = copy(background);
  for (const f of byRank(fragments, order)) c = blendOver(c, f.color, f.alpha);
  return c;
}

/** The opaque pass of a z-buffer: the nearest opaque fragment (the first drawn on a tie) and its depth. */
export function nearestOpaque(
  background: RGB,
  fragments: readonly Fragment[],
): { color: RGB; depth: number } {
  check(fragments);
  let depth = Number.POSITIVE_INFINITY;
  let color = copy(background);
  for (const f of fragments) {
    if (f.alpha >= 1 && f.depth < depth) {
      depth = f.depth;
      color = copy(f.color);
    }
  }
  return { color, depth };
}

/** The transparent fragments that pass the depth test against the opaque pass (strictly in front). */
function inFront(fragments: readonly Fragment[], depth: number): Fragment[] {
  return fragments.filter((f) => f.alpha < 1 && f.depth < depth);
}

/**
 * The z-buffer for the opaque fragments, then the transparent fragments in front of them laid over in the
 * objects' `order` (first drawn first) with depth writes off. With the transparent objects sorted back to
 * front this is the lecture's "sorted" strategy; with the submission order it is "fast but bad".
 */
export function compositeOpaqueThenBlend(
  background: RGB,
  fragments: readonly Fragment[],
  order: readonly number[],
): RGB {
  const base = nearestOpaque(background, fragments);
  let c = base.color;
  for (const f of byRank(inFront(fragments, base.depth), order)) c = blendOver(c, f.color, f.alpha);
  return c;
}

/**
 * Depth peeling with `layers` passes: after the opaque z-buffer, pass k keeps the nearest transparent
 * fragment strictly behind layer k − 1 (the first drawn on a tie; a second fragment at exactly the same depth
 * is peeled away with it, as on a GPU). The layers are composited back to front over the opaque colour; the
 * transparent fragments deeper than the last layer are lost.
 */
export function compositePeeled(background: RGB, fragments: readonly Fragment[], layers: number): RGB {
  requireInt('layers', layers);
  if (layers < 0) throw new RangeError(`layers must be 0 or more, got ${layers}`);
  const base = nearestOpaque(background, fragments);
  const front = inFront(fragments, base.depth);
  const peeled: Fragment[] = [];
  let last = Number.NEGATIVE_INFINITY;
  for (let k = 0; k < layers; k++) {
    let best: Fragment | null = null;
    for (const f of front) if (f.depth > last && (best === null || f.depth < best.depth)) best = f;
    if (best === null) break;
    peeled.push(best);
    last = best.depth;
  }
  let c = base.color;
  for (let k = peeled.length - 1; k >= 0; k--) {
    const f = peeled[k] as Fragment;
    c = blendOver(c, f.color, f.alpha);
  }
  return c;
}

/**
 * The weight of McGuire and Bavoil (2013) for a depth-buffer depth d in [0, 1]:
 * w(d, α) = α · max(10⁻², 3·10³ · (1 − d)³), larger for nearer fragments (the paper's weight in terms of the
 * window depth; its other weights use the camera-space distance instead).
 */
export function wboitWeight(depth: number, alpha: number): number {
  const t = 1 - depth;
  return alpha * Math.max(1e-2, 3e3 * t * t * t);
}

/**
 * Weighted blended order-independent transparency: the opaque z-buffer, then for the transparent fragments
 * in front of it Σ α·c·w, Σ α·w and the revealage Π (1 − α), and the result
 * (Σ α·c·w / Σ α·w) · (1 − Π (1 − α)) + C_opaque · Π (1 − α). Independent of the order; exact for one
 * layer, an approximation for more (the weighted mean of the colours stands for their order).
 */
export function compositeWeighted(
  background: RGB,
  fragments: readonly Fragment[],
  weight: (depth: number, alpha: number) => number = wboitWeight,
): RGB {
  const base = nearestOpaque(background, fragments);
  let r = 0;
  let g = 0;
  let b = 0;
  let a = 0;
  let reveal = 1;
  for (const f of inFront(fragments, base.depth)) {
    const w = weight(f.depth, f.alpha);
    const aw = f.alpha * w;
    r += f.color.r * aw;
    g += f.color.g * aw;
    b += f.color.b * aw;
    a += aw;
    reveal *= 1 - f.alpha;
  }
  const s = (1 - reveal) / Math.max(a, 1e-5);
  const o = base.color;
  return { r: r * s + o.r * reveal, g: g * s + o.g * reveal, b: b * s + o.b * reveal };
}

/** The root mean square of the differences of two equally long lists of numbers (channels, any scale). */
export function rmsError(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) throw new RangeError(`the lists differ in length: ${a.length} and ${b.length}`);
  if (a.length === 0) return 0;
  let s = 0;
  for (let i = 0; i < a.length; i++) {
    const d = (a[i] ?? 0) - (b[i] ?? 0);
    s += d * d;
  }
  return Math.sqrt(s / a.length);
}
