// Short labels on a canvas figure: placed so that they do not sit on each other or on the points they name
// (greedy over eight spots around each anchor), and drawn with real subscripts ("E_AB" as E with a lowered AB).

/** The eight spots around an anchor, as signs of the offset: upper right first (where labels usually go). */
const SPOTS: readonly (readonly [number, number])[] = [
  [1, -1],
  [1, 1],
  [-1, -1],
  [-1, 1],
  [0, -1],
  [0, 1],
  [1, 0],
  [-1, 0],
];

/** Scratch for the placed boxes (left, top, right, bottom): at most MAX_LABELS labels are placed per call. */
export const MAX_LABELS = 64;
const placed = new Float64Array(MAX_LABELS * 4);

function overlap(
  l: number,
  t: number,
  r: number,
  b: number,
  L: number,
  T: number,
  R: number,
  B: number,
): number {
  const w = Math.min(r, R) - Math.max(l, L);
  const h = Math.min(b, B) - Math.max(t, T);
  return w > 0 && h > 0 ? w * h : 0;
}

/** What a label at this box covers that it should not: placed labels, the anchors (and obstacles), the outside. */
function cost(
  l: number,
  t: number,
  r: number,
  b: number,
  count: number,
  marks: {
    readonly ax: ArrayLike<number>;
    readonly ay: ArrayLike<number>;
    readonly n: number;
    readonly r: number;
  },
  width: number,
  height: number,
): number {
  let c = 0;
  for (let k = 0; k < count; k++) {
    const o = k * 4;
    c += overlap(l, t, r, b, placed[o] ?? 0, placed[o + 1] ?? 0, placed[o + 2] ?? 0, placed[o + 3] ?? 0);
  }
  for (let k = 0; k < marks.n; k++) {
    const x = marks.ax[k] ?? 0;
    const y = marks.ay[k] ?? 0;
    c += overlap(l, t, r, b, x - marks.r, y - marks.r, x + marks.r, y + marks.r);
  }
  const area = (r - l) * (b - t);
  const inside = overlap(l, t, r, b, 0, 0, width, height);
  return c + 4 * (area - inside);
}

/**
 * Places `n` labels of size w × h at anchors (ax, ay), each `gap` px away from its anchor, inside width × height,
 * and writes each label's top-left corner to (outX, outY). A label with gap 0 stands where it was asked to (its
 * anchor is its top-left corner's lower-left: numbers in cells, names set beside a vertex) and is placed first.
 * The others, greedy in the given order, take the first of eight spots around their anchor that covers no
 * label placed before, no anchor (any label's, or one of the `obstacles`, each a square of `mark` px half-side)
 * and nothing outside; where no spot is free, the one that covers least. Labels past MAX_LABELS keep the first spot.
 */
export function placeLabels(
  n: number,
  ax: ArrayLike<number>,
  ay: ArrayLike<number>,
  w: ArrayLike<number>,
  h: ArrayLike<number>,
  gap: ArrayLike<number>,
  obstacles: { readonly ax: ArrayLike<number>; readonly ay: ArrayLike<number>; readonly n: number },
  mark: number,
  width: number,
  height: number,
  outX: { [i: number]: number },
  outY: { [i: number]: number },
): void {
  const anchors = { ax, ay, n, r: mark };
  const others = { ...obstacles, r: mark };
  let count = 0;
  const keep = (l: number, t: number, wi: number, hi: number): void => {
    if (count >= MAX_LABELS) return;
    const o = count * 4;
    placed[o] = l;
    placed[o + 1] = t;
    placed[o + 2] = l + wi;
    placed[o + 3] = t + hi;
    count++;
  };
  for (let i = 0; i < n; i++) {
    if ((gap[i] ?? 0) !== 0) continue;
    outX[i] = ax[i] ?? 0;
    outY[i] = (ay[i] ?? 0) - (h[i] ?? 0);
    keep(outX[i] ?? 0, outY[i] ?? 0, w[i] ?? 0, h[i] ?? 0);
  }
  for (let i = 0; i < n; i++) {
    const g = gap[i] ?? 0;
    if (g === 0) continue;
    const x = ax[i] ?? 0;
    const y = ay[i] ?? 0;
    const wi = w[i] ?? 0;
    const hi = h[i] ?? 0;
    let best = Infinity;
    let bx = x + g;
    let by = y - g - hi;
    if (count < MAX_LABELS) {
      for (const [sx, sy] of SPOTS) {
        const l = sx > 0 ? x + g : sx < 0 ? x - g - wi : x - wi / 2;
        const t = sy < 0 ? y - g - hi : sy > 0 ? y + g : y - hi / 2;
        const c =
          cost(l, t, l + wi, t + hi, count, anchors, width, height) +
          cost(l, t, l + wi, t + hi, 0, others, width, height);
        if (c < best - 1e-9) {
          best = c;
          bx = l;
          by = t;
          if (c <= 0) break;
        }
      }
    }
    keep(bx, by, wi, hi);
    outX[i] = bx;
    outY[i] = by;
  }
}

/** A label's parts: plain runs and subscripts ("E_AB" → "E", sub "AB"; "k_{ambient}" → "k", sub "ambient"). */
type Part = { readonly text: string; readonly sub: boolean };
const SUB = /([\p{L}\p{N})])_(?:\{([^{}]*)\}|([\p{L}\p{N}]+))/gu;
const partsCache = new Map<string, readonly Part[]>();

export function labelParts(s: string): readonly Part[] {
  const hit = partsCache.get(s);
  if (hit !== undefined) return hit;
  const out: Part[] = [];
  let at = 0;
  for (const m of s.matchAll(SUB)) {
    const start = m.index + (m[1] ?? '').length;
    if (start > at) out.push({ text: s.slice(at, start), sub: false });
    out.push({ text: m[2] ?? m[3] ?? '', sub: true });
    at = m.index + m[0].length;
  }
  if (at < s.length) out.push({ text: s.slice(at), sub: false });
  if (partsCache.size > 500) partsCache.clear();
  partsCache.set(s, out);
  return out;
}

/** The width of a label drawn by drawLabel with fonts `font` and `subFont`. */
export function labelWidth(ctx: CanvasRenderingContext2D, s: string, font: string, subFont: string): number {
  let w = 0;
  for (const p of labelParts(s)) {
    ctx.font = p.sub ? subFont : font;
    w += ctx.measureText(p.text).width;
  }
  return w;
}

/**
 * Draws a label with its top-left corner at (x, y), `px` high: a halo in `halo` under the text in `ink`, and
 * subscripts in `subFont`, lowered by a third of the height.
 */
export function drawLabel(
  ctx: CanvasRenderingContext2D,
  s: string,
  x: number,
  y: number,
  px: number,
  font: string,
  subFont: string,
  ink: string,
  halo: string,
): void {
  ctx.save();
  ctx.textAlign = 'left';
  ctx.textBaseline = 'alphabetic';
  ctx.lineWidth = 3;
  ctx.lineJoin = 'round';
  ctx.strokeStyle = halo;
  ctx.fillStyle = ink;
  const base = y + px * 0.8;
  let cx = x;
  for (const p of labelParts(s)) {
    ctx.font = p.sub ? subFont : font;
    const by = p.sub ? base + px * 0.25 : base;
    ctx.strokeText(p.text, cx, by);
    ctx.fillText(p.text, cx, by);
    cx += ctx.measureText(p.text).width;
  }
  ctx.restore();
}
