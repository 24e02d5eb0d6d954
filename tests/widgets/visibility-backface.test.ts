// The back-face widget's model: walls oriented outwards, visibility against the geometric fact (the eye on the
// wall's outer side), the screen winding agreeing, the fixed direction failing close up, and the link.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, prismWalls, reduce } from '../../src/widgets/visibility-backface/model';

const start = model.init(defaults(params));

describe('visibility-backface model', () => {
  it('every wall’s normal points away from the prism’s axis', () => {
    for (const n of [4, 6, 8, 12]) {
      for (const w of prismWalls(n, 17)) {
        for (const [a, b, c] of w.tris) {
          const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
          const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
          const nx = u[1]! * v[2]! - u[2]! * v[1]!;
          const nz = u[0]! * v[1]! - u[1]! * v[0]!;
          const mx = (w.p[0] + w.q[0]) / 2;
          const mz = (w.p[2] + w.q[2]) / 2;
          expect(nx * mx + nz * mz).toBeGreaterThan(0);
        }
      }
    }
  });

  it('a wall is visible exactly when the eye lies outside its line (seen from above); the winding agrees', () => {
    for (const [ex, ez] of [
      [0, 7],
      [5, -4],
      [-3.3, 2.9],
      [0, 3.2],
    ] as const) {
      const v = derive(reduce(start, { type: 'set', values: { ex, ez, n: '8', rot: 10 } }));
      for (const f of v.faces) {
        // Outside the wall's line: the eye is on the side the outward normal points to (2D cross product).
        const ux = f.q[0] - f.p[0];
        const uz = f.q[1] - f.p[1];
        const side = (ex - f.p[0]) * f.normal[0] + (ez - f.p[1]) * f.normal[2];
        expect(Math.abs(ux * f.normal[0] + uz * f.normal[2])).toBeLessThan(1e-9);
        expect(f.visible).toBe(side > 0);
        expect(f.viewDir).toBeCloseTo(-f.towardsEye, 9);
        if (f.winding !== null && Math.abs(f.towardsEye) > 1e-9) expect(f.winding > 0).toBe(f.visible);
        expect(f.culledTris).toBe(f.visible ? 0 : 2);
      }
      expect(v.culled).toBe(v.faces.filter((f) => !f.visible).length * 2);
    }
  });

  it('far away the fixed viewing direction agrees; in the near preset it misjudges walls', () => {
    expect(derive(start).constWrong).toBe(0);
    const near = reduce(start, { type: 'preset', name: 'near' });
    const v = derive(near);
    expect(v.constWrong).toBeGreaterThan(0);
    for (const f of v.faces.filter((x) => x.visible !== x.constVisible)) {
      // The misjudged walls are side walls: g · n < 0 although the eye is behind their plane.
      expect(f.constDir).toBeLessThan(0);
      expect(f.towardsEye).toBeLessThanOrEqual(0);
    }
  });

  it('refuses an eye on its target; drags round to tenths; the link round trip; hostile values', () => {
    expect(() => derive(reduce(start, { type: 'set', values: { ez: 0 } }))).toThrow(RangeError);
    const s = reduce(start, { type: 'move', id: 'eye', x: 1.234, z: 5.67 });
    expect([s.ex, s.ez]).toEqual([1.2, 5.7]);
    const sel = reduce(reduce(s, { type: 'set', values: { n: '4' } }), { type: 'set', values: { sel: 9 } });
    expect(sel.sel).toBe(3);
    const q = encodeParams(params, model.toParams(sel));
    expect(model.init(decodeParams(params, q).values)).toEqual(sel);
    const bad = decodeParams(params, 'n=5&ex=1e999&sel=x');
    expect(bad.notices).toHaveLength(3);
    expect(model.init(bad.values)).toEqual(start);
    const p = model.presenter!;
    expect(reduce(start, p.step(start, -1)).sel).toBe(5);
  });
});
