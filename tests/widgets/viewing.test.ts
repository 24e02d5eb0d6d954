// The viewing widgets' models: the camera basis from the parameters, the projection spaces of a point, the clipping traces and handles.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaults } from '../../src/services/params';
import { camera, params as camParams, reduce } from '../../src/widgets/viewing-camera/model';
import {
  params as projParams,
  pointSpaces,
  projectionMatrix,
  volumeCorners,
} from '../../src/widgets/viewing-projection/model';
import {
  formatPoints,
  fromClip,
  moveHandle,
  params as clipParams,
  parsePoints,
  toClip,
  trace,
} from '../../src/widgets/viewing-clipping/model';

describe('camera model', () => {
  it('gives the lecture basis for the default camera (hand-computed)', () => {
    const c = camera(defaults(camParams));
    expect(c.ok).toBe(true);
    if (!c.ok) return;
    // e = (4, 2.5, 5), target 0: g = −e, w = e/|e|, u = (t × w)/|t × w| with t = y: (w_z, 0, −w_x)/|…|.
    const l = Math.hypot(4, 2.5, 5);
    expect(c.w[0]).toBeCloseTo(4 / l, 12);
    expect(c.u[0]).toBeCloseTo(5 / Math.hypot(5, 4), 12);
    expect(c.u[2]).toBeCloseTo(-4 / Math.hypot(5, 4), 12);
    // The last column is −u·e, −v·e, −w·e: here −w·e = −|e|.
    expect(c.rows[2]?.[3]).toBeCloseTo(-l, 12);
    expect(c.rows[0]?.[3]).toBeCloseTo(0, 12);
  });

  it('names the degenerate cases', () => {
    const p = defaults(camParams);
    expect(camera({ ...p, tx: 4, ty: 2.5, tz: 5 })).toEqual({ ok: false, why: 'eye' });
    expect(camera({ ...p, upx: 0, upy: 0, upz: 0 })).toEqual({ ok: false, why: 'up' });
    expect(camera({ ...p, upx: 4, upy: 2.5, upz: 5 })).toEqual({ ok: false, why: 'up' });
  });

  it('moves the handles within the table ranges; the up tip is relative to the eye', () => {
    const p = defaults(camParams);
    const q = reduce(p, { type: 'upTip', p: [4.5, 4, 5] });
    expect([q.upx, q.upy, q.upz]).toEqual([0.5, 1.5, 0]);
    const r = reduce(p, { type: 'eye', p: [99, -99, NaN] });
    expect([r.ex, r.ey, r.ez]).toEqual([10, -10, -10]);
    expect(reduce(r, { type: 'reset' })).toEqual(p);
  });
});

describe('projection model', () => {
  it('maps the view volume corners to the NDC cube corners', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('perspective' as const, 'orthographic' as const),
        fc.double({ min: 10, max: 150, noNaN: true }),
        (kind, fov) => {
          const p = { ...defaults(projParams), fov };
          const corners = volumeCorners(p, kind);
          corners.forEach(([x, y, z], i) => {
            const s = pointSpaces({ ...p, px: x, py: y, pz: z }, kind);
            const n = s.ndc ?? [NaN, NaN, NaN];
            expect(Math.abs(n[0])).toBeCloseTo(1, 9);
            expect(Math.abs(n[1])).toBeCloseTo(1, 9);
            expect(n[2]).toBeCloseTo(i < 4 ? -1 : 1, 9);
          });
        },
      ),
      { seed: 21, numRuns: 100 },
    );
  });

  it('does not divide a point behind the camera, and the orthographic last row is 0 0 0 1', () => {
    const p = { ...defaults(projParams), pz: 1 };
    const s = pointSpaces(p, 'perspective');
    expect(s.ndc).toBeNull();
    expect(s.inside).toBe(false);
    const O = projectionMatrix(p, 'orthographic');
    expect([O[3], O[7], O[11], O[15]]).toEqual([0, 0, 0, 1]);
    const P = projectionMatrix(p, 'perspective');
    expect([P[3], P[7], P[11], P[15]]).toEqual([0, 0, -1, 0]);
    expect(() => projectionMatrix({ ...p, near: 5, far: 4 }, 'perspective')).toThrow(RangeError);
  });
});

describe('clipping model', () => {
  it('round-trips point lists and rejects hostile ones', () => {
    const ps: [number, number][] = [
      [1, 2],
      [-3.5, 0.25],
      [4, -4],
    ];
    expect(parsePoints(formatPoints(ps))).toEqual(ps);
    expect(parsePoints('1,2;3,4')).toBeUndefined();
    expect(parsePoints('1,2;3,4;x,5')).toBeUndefined();
    expect(parsePoints('1,2;3,4;99,5')).toBeUndefined();
  });

  it('traces the default line (left then right/top cut, then accept) and the default polygon (4 edges)', () => {
    const p = defaults(clipParams);
    const t = trace(p);
    expect(t.mode).toBe('line');
    if (t.mode === 'line') expect(t.steps.map((s) => s.action)).toEqual(['clip', 'clip', 'accept']);
    const q = trace({ ...p, mode: 'polygon' });
    if (q.mode === 'polygon') expect(q.steps.map((s) => s.edge)).toEqual(['left', 'right', 'bottom', 'top']);
  });

  it('near mode: clip space and back are inverse, and the clipped triangle lies at z <= −n', () => {
    const p = { ...defaults(clipParams), mode: 'near' as const };
    const t = trace(p);
    expect(t.mode).toBe('near');
    if (t.mode !== 'near') return;
    const back = fromClip(t.P, toClip(t.P, -3, 1.5));
    expect(back[0]).toBeCloseTo(-3, 12);
    expect(back[1]).toBeCloseTo(1.5, 12);
    for (const v of t.steps.flatMap((s) => s.emitted))
      expect(fromClip(t.P, v)[0]).toBeLessThanOrEqual(-p.nearN + 1e-9);
  });

  it('moves handles by id and clamps them', () => {
    const p = defaults(clipParams);
    expect(moveHandle(p, 'v1', 100, -100).poly[1]).toEqual([8, -6]);
    expect(moveHandle(p, 'a', 1.234, 2.26)).toMatchObject({ ax: 1.2, ay: 2.3 });
  });
});
