// The z-buffer widget's model: the final picture against a per-pixel nearest search, the same picture in
// both conventions at every frame, triangle steps on the boundaries, moves, clamping and the link.
import { describe, expect, it } from 'vitest';
import { rasterizeTriangle } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  H,
  model,
  params,
  reduce,
  triangles,
  W,
  type State,
} from '../../src/widgets/visibility-zbuffer/model';

const start = model.init(defaults(params));
const toEnd = (s: State): State => reduce(s, { type: 'seek', to: 9999 });

/** Per pixel the nearest covering triangle by its plane's distance (first on a tie), or −1. */
function nearest(s: State): number[] {
  const tris = triangles(s);
  const out: number[] = [];
  const best: number[] = [];
  for (let p = 0; p < W * H; p++) {
    out.push(-1);
    best.push(Infinity);
  }
  tris.forEach((t, k) => {
    for (const [x, y] of rasterizeTriangle(t.a, t.b, t.c)) {
      if (x < 0 || y < 0 || x >= W || y >= H) continue;
      // The distance from the plane through the three vertices (Cramer's rule).
      const [a, b, c] = [t.a, t.b, t.c];
      const det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
      const u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
      const v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
      const d = a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]);
      if (d < best[y * W + x]! - 1e-9) {
        best[y * W + x] = d;
        out[y * W + x] = k;
      }
    }
  });
  return out;
}

describe('visibility-zbuffer model', () => {
  it('the finished buffer shows the nearest triangle at every pixel, for every scene and convention', () => {
    for (const scene of ['overlap', 'pierce', 'nearfirst'] as const) {
      for (const conv of ['summary', 'opengl'] as const) {
        const s = toEnd(reduce(start, { type: 'set', values: { scene, conv } }));
        expect(derive(s).cells.map((c) => c.owner)).toEqual(nearest(s));
      }
    }
  });

  it('both conventions show the same picture and grey at every frame; only the numbers differ', () => {
    const a = reduce(start, { type: 'set', values: { scene: 'pierce' } });
    const b = reduce(a, { type: 'set', values: { conv: 'opengl' } });
    const n = derive(a).tally.total;
    expect(derive(b).tally.total).toBe(n);
    for (let f = 0; f <= n; f += 7) {
      const va = derive(reduce(a, { type: 'seek', to: f }));
      const vb = derive(reduce(b, { type: 'seek', to: f }));
      expect(va.cells.map((c) => c.owner)).toEqual(vb.cells.map((c) => c.owner));
      expect(va.cells.map((c) => c.grey)).toEqual(vb.cells.map((c) => c.grey));
      va.cells.forEach((c, i) => {
        const d = vb.cells[i]!.depth;
        if (c.owner < 0) expect([c.depth, d]).toEqual([-Infinity, 1]);
        else expect(d).toBeCloseTo(-c.depth / 10, 12);
      });
    }
  });

  it('drawn near first, the later farther fragments fail; drawn far first, they all pass', () => {
    const far = derive(toEnd(start));
    expect(far.tally.failed).toBe(0);
    const near = derive(toEnd(reduce(start, { type: 'set', values: { scene: 'nearfirst' } })));
    expect(near.tally.failed).toBeGreaterThan(0);
    expect(near.tally.passed + near.tally.failed).toBe(near.tally.total);
    // The same triangles: the same picture.
    expect(near.cells.map((c) => c.owner).filter((o) => o >= 0).length).toBe(
      far.cells.map((c) => c.owner).filter((o) => o >= 0).length,
    );
    expect(far.say).toMatch(/Fragment|Fragment/);
  });

  it('triangle steps land on the triangles’ boundaries; the presenter keys step in the unit', () => {
    let s = reduce(start, { type: 'set', values: { unit: 'triangle' } });
    expect(derive(s).count).toBe(4);
    const p = model.presenter!;
    s = reduce(s, p.step(s, 1));
    const v = derive(s);
    expect(v.frame).toBe(1);
    // After the first triangle every fragment so far belongs to it, and the next one is triangle 2's.
    expect(v.steps.slice(0, s.s).every((st) => st.tri === 0)).toBe(true);
    expect(v.steps[s.s]?.tri).toBe(1);
    s = reduce(s, p.step(s, 1));
    s = reduce(s, p.step(s, 1));
    s = reduce(s, p.step(s, 1));
    expect(s.s).toBe(v.tally.total);
    expect(reduce(s, p.reset(s)).s).toBe(0);
    const px = reduce(start, p.step(start, 1));
    expect(px.s).toBe(1);
  });

  it('moving a triangle by its corner, clamping and the link round trip', () => {
    const moved = reduce(start, { type: 'move', tri: 1, x: 7, y: 2 });
    expect([moved.dx1, moved.dy1]).toEqual([2, 2]);
    expect(triangles(moved)[1]!.a).toEqual([7, 2, 5]);
    expect(reduce(moved, { type: 'move', tri: 1, x: 7, y: 2 })).toBe(moved);
    const far = reduce(start, { type: 'set', values: { dz0: 9, dx2: 99 } });
    expect([far.dz0, far.dx2]).toEqual([1.5, 15]);
    const s = reduce(reduce(moved, { type: 'set', values: { conv: 'opengl', dz2: -1 } }), {
      type: 'seek',
      to: 40,
    });
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    // A hostile link: every bad value falls back to its default with a notice.
    const bad = decodeParams(params, 'scene=evil&s=-3&dx0=NaN&conv=<b>');
    expect(bad.notices).toHaveLength(4);
    expect(model.init(bad.values)).toEqual(start);
    // A scene change starts from the preset and the cleared buffer.
    const other = reduce(s, { type: 'set', values: { scene: 'pierce' } });
    expect([other.s, other.dx1, other.dz2]).toEqual([0, 0, 0]);
  });
});
