// Gouraud shading along the scanline: vertex colours interpolated down the edges, then across each span, per pixel.
import { scanlineSteps, type Polygon } from './scanline';

export type VertexColour = readonly [number, number, number];

/** Where a span ends: the edge, its intersection x, the parameter s along the edge and the colour there. */
export interface GouraudEnd {
  edge: number;
  x: number;
  /** s in [0, 1] from the edge's first vertex (vertex `edge`) to its second (vertex `edge + 1`). */
  s: number;
  rgb: [number, number, number];
}

/** One filled pixel with its interpolated colour. */
export interface GouraudPixel {
  index: number;
  x: number;
  y: number;
  left: GouraudEnd;
  right: GouraudEnd;
  /** u = (x − x_left) / (x_right − x_left), the pixel's place across the span. */
  u: number;
  rgb: [number, number, number];
}

function lerp3(a: VertexColour, b: VertexColour, t: number): [number, number, number] {
  return [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];
}

/**
 * The pixels of scanlineFill(polygon) in scanline order, each with Gouraud's colour: on scanline y the
 * colour at an edge's intersection is the linear blend of its two vertex colours by s = (y − y_a)/(y_b − y_a),
 * and across the span the blend of the two ends by u. `colours[i]` belongs to polygon[i] (RangeError when the
 * counts differ or a colour is not three finite numbers).
 */
export function* gouraudSteps(polygon: Polygon, colours: readonly VertexColour[]): Generator<GouraudPixel> {
  if (colours.length !== polygon.length) {
    throw new RangeError(
      `gouraudSteps needs one colour per vertex: ${polygon.length} vertices, ${colours.length} colours`,
    );
  }
  for (const c of colours) {
    if (c.length !== 3 || !c.every((v) => Number.isFinite(v)))
      throw new RangeError('a vertex colour must be three finite numbers [r, g, b]');
  }
  const n = polygon.length;
  const end = (edge: number, y: number, x: number): GouraudEnd => {
    const a = polygon[edge] ?? [0, 0];
    const b = polygon[(edge + 1) % n] ?? [0, 0];
    const s = (y - a[1]) / (b[1] - a[1]);
    return { edge, x, s, rgb: lerp3(colours[edge] ?? [0, 0, 0], colours[(edge + 1) % n] ?? [0, 0, 0], s) };
  };
  let index = 0;
  for (const st of scanlineSteps(polygon)) {
    for (const q of st.pairs) {
      if (q.empty) continue;
      const left = end(q.leftEdge, st.y, q.x_left);
      const right = end(q.rightEdge, st.y, q.x_right);
      const w = q.x_right - q.x_left;
      for (let x = q.x0; x <= q.x1; x++) {
        const u = w === 0 ? 0 : (x - q.x_left) / w;
        yield { index: index++, x, y: st.y, left, right, u, rgb: lerp3(left.rgb, right.rgb, u) };
      }
    }
  }
}
