import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { applyMat4ToPoint, eulerXYZ, quatFromMat4, quatToMat4 } from '../../src/core';
import { decodeParams, encodeParams } from '../../src/services/params';
import * as rot from '../../src/widgets/transform-rotations/model';
import * as itp from '../../src/widgets/transform-interpolate/model';

function close(a: ArrayLike<number>, b: ArrayLike<number>, eps = 1e-9): void {
  for (let i = 0; i < a.length; i++) expect(Math.abs((a[i] ?? 0) - (b[i] ?? 0))).toBeLessThan(eps);
}

describe('rotations model', () => {
  it('the gimbal axes are x, Rx(α)·y and Rx(α)·Ry(β)·z; at β = 90° the inner one is x again', () => {
    let s = rot.defaultsState();
    const [outer, middle, inner] = rot.gimbalAxes(s.p);
    expect(outer).toEqual([1, 0, 0]);
    // Rx(30°)·y = (0, cos 30°, sin 30°), by hand.
    close(middle ?? [], [0, Math.cos(Math.PI / 6), Math.sin(Math.PI / 6)]);
    expect(inner).toHaveLength(3);
    s = rot.reduce(s, { type: 'gimbal', sign: 1 });
    expect(s.p.be).toBe(90);
    close(rot.gimbalAxes(s.p)[2] ?? [], [1, 0, 0], 1e-12);
    expect(rot.gimbalState(s.p)).toEqual({ locked: true, combined: 40 });
    expect(rot.gimbalState(rot.reduce(s, { type: 'gimbal', sign: -1 }).p)).toEqual({
      locked: true,
      combined: 20,
    });
    expect(rot.gimbalState(rot.defaultsState().p).locked).toBe(false);
  });

  it('in gimbal lock, changing α by d and γ by −d gives the same rotation (one degree of freedom lost)', () => {
    fc.assert(
      fc.property(fc.integer({ min: -90, max: 90 }), (d) => {
        const p = { ...rot.defaultsState().p, be: 90 };
        close(rot.eulerOf({ ...p, al: p.al + d, ga: p.ga - d }), rot.eulerOf(p), 1e-9);
      }),
      { seed: 51 },
    );
  });

  it('values are clamped, and a link round-trips', () => {
    const s = rot.reduce(rot.defaultsState(), { type: 'set', key: 'be', value: 120 });
    expect(s.p.be).toBe(90);
    const q = encodeParams(rot.params, s.p);
    expect(decodeParams(rot.params, q).values).toEqual(s.p);
  });
});

describe('rotations: the runtime model', () => {
  it('an action that changes nothing returns the same state; gimbal and reset set β and the angles', () => {
    const s = rot.defaultsState();
    expect(rot.reduce(s, { type: 'set', key: 'al', value: s.p.al })).toBe(s);
    const z = rot.reduce(s, { type: 'resetEuler' });
    expect([z.p.al, z.p.be, z.p.ga]).toEqual([0, 0, 0]);
    expect(rot.reduce(z, { type: 'resetEuler' })).toBe(z);
    expect(rot.reduce(s, { type: 'gimbal', sign: -1 }).p.be).toBe(-90);
    expect(rot.reduce(s, { type: 'set', key: 'nx', value: NaN }).p.nx).toBe(rot.params.nx.default);
  });

  it('derive: a quarter turn about z gives q = (cos 45°; 0, 0, sin 45°) in both notations, by hand', () => {
    let s = rot.defaultsState();
    for (const [key, value] of [
      ['nx', 0],
      ['ny', 0],
      ['nz', 1],
      ['th', 90],
    ] as const)
      s = rot.reduce(s, { type: 'set', key, value });
    const v = rot.derive(s);
    expect(v.axis?.lecture).toBe('(0.7071; 0, 0, 0.7071)');
    expect(v.axis?.glm).toBe('[0, 0, 0.7071, 0.7071]');
    // Rz(90°) turns x onto y: the first column of R is (0, 1, 0).
    close(Array.from(v.axis?.R ?? []).slice(0, 3), [0, 1, 0], 1e-12);
  });

  it('a zero axis is refused by the core: the Euler half still derives, the axis half says why', () => {
    let s = rot.defaultsState();
    for (const key of ['nx', 'ny', 'nz'] as const) s = rot.reduce(s, { type: 'set', key, value: 0 });
    const v = rot.derive(s);
    expect(v.axis).toBeNull();
    expect(v.axisProblem).toBeInstanceOf(RangeError);
    close(v.eulerR, rot.eulerOf(s.p));
    expect(v.say).toMatch(/^Euler|^Euler-Winkel|α = 30°/);
  });

  it('the Euler formula breaks before the matrix, the Rodrigues one puts one matrix on each line (#21.1)', () => {
    const v = rot.derive(rot.defaultsState());
    // R = Rx Ry Rz on the first line, the matrix on the second.
    expect(v.texEuler).toMatch(/R_z\([^)]*\) \\\\ &= \\begin\{bmatrix\}/);
    const lines = (v.axis?.texRod ?? '').split('\\\\ ');
    for (const line of lines) expect(line.split('\\begin{bmatrix}').length - 1).toBeLessThanOrEqual(1);
  });

  it('the link round-trips through init', () => {
    const s = rot.reduce(rot.reduce(rot.defaultsState(), { type: 'gimbal', sign: 1 }), {
      type: 'set',
      key: 'th',
      value: -45,
    });
    const back = rot.model.init(
      decodeParams(rot.params, encodeParams(rot.params, rot.model.toParams(s))).values,
    );
    expect(back).toEqual(s);
  });
});

describe('interpolation model', () => {
  it('both paths start at the start orientation and end at the end orientation', () => {
    const p = itp.defaultsState().p;
    const l = itp.tipPath(p, 'lerp', 5);
    const s = itp.tipPath(p, 'slerp', 5);
    close(l.slice(0, 3), [1.7, 0, 0]);
    close(s.slice(0, 3), [1.7, 0, 0]);
    const end = applyMat4ToPoint(eulerXYZ(...itp.endAngles(p)), [1.7, 0, 0]);
    close(l.slice(12, 15), end);
    close(s.slice(12, 15), end, 1e-7);
  });

  it('slerp’s path of the x tip is an arc: every point is at the same distance from the end points’ axis', () => {
    const p = itp.defaultsState().p;
    const q = quatFromMat4(eulerXYZ(...itp.endAngles(p)));
    const n = Math.hypot(q[0] ?? 0, q[1] ?? 0, q[2] ?? 0);
    const axis = [(q[0] ?? 0) / n, (q[1] ?? 0) / n, (q[2] ?? 0) / n];
    const path = itp.tipPath(p, 'slerp', 33);
    const heights: number[] = [];
    for (let i = 0; i < 33; i++)
      heights.push(
        (path[3 * i] ?? 0) * (axis[0] ?? 0) +
          (path[3 * i + 1] ?? 0) * (axis[1] ?? 0) +
          (path[3 * i + 2] ?? 0) * (axis[2] ?? 0),
      );
    for (const hgt of heights) expect(hgt).toBeCloseTo(heights[0] ?? 0, 9);
    // Check quatToMat4 sanity of that end point too.
    close(quatToMat4(q), eulerXYZ(...itp.endAngles(p)), 1e-9);
  });

  it('slerp turns t·θ from the start; lerp of the angles does not (default orientations)', () => {
    const p = itp.defaultsState().p;
    const total = itp.turnedFromStart(p, eulerXYZ(...itp.endAngles(p)));
    expect(itp.turnedFromStart(p, itp.orientationAt(p, 'slerp', 0.5))).toBeCloseTo(total / 2, 9);
    expect(Math.abs(itp.turnedFromStart(p, itp.orientationAt(p, 'lerp', 0.5)) - total / 2)).toBeGreaterThan(
      0.3,
    );
  });

  it('swap exchanges the orientations', () => {
    const s = itp.reduce(itp.defaultsState(), { type: 'swap' });
    expect([s.p.a1, s.p.b1, s.p.c1, s.p.a2, s.p.b2, s.p.c2]).toEqual([-120, 60, -150, 0, 0, 0]);
  });
});
