import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { scanlineFill } from '../../src/core';
import {
  deleteVertex,
  edgeStatus,
  formatPolygon,
  insertVertex,
  isCollapsed,
  moveVertex,
  nearestEdge,
  parsePolygon,
  PRESET_NAMES,
  presetPolygon,
  scanTrace,
} from '../../src/widgets/raster-scanline/model';

describe('raster-scanline model', () => {
  it('the vertex list round-trips and the parser is strict', () => {
    expect(parsePolygon('1,1;8,2;5,7')).toEqual({
      ok: true,
      value: [
        [1, 1],
        [8, 2],
        [5, 7],
      ],
    });
    expect(parsePolygon('1,1;8.5,2;5,7.5').ok).toBe(true);
    for (const bad of [
      '',
      '1,1;2,2',
      '1,1;2,2;x,3',
      '1,1;2,2;3,3;',
      '1,1;2,2;3.25,3',
      '-1,1;2,2;3,3',
      '1,1;2,2;16,3',
      '1,1;2,2;3,12',
      '1e1,1;2,2;3,3',
      '1,1;2,2;3,3;4,4;5,5;6,6;7,7;8,8;9,9;10,10;11,11;12,11;13,11',
    ]) {
      expect(parsePolygon(bad).ok, bad).toBe(false);
    }
    for (const n of PRESET_NAMES)
      expect(parsePolygon(formatPolygon(presetPolygon(n)))).toEqual({ ok: true, value: presetPolygon(n) });
  });

  it("the lecture preset has the lecture's tables at y = 3: AET DA (1, 5, −0.5) and BC (5.5, 6, −0.5), ET AB waiting", () => {
    const t = scanTrace(presetPolygon('lecture'));
    const st = t.steps.find((s) => s.y === 3);
    expect(st?.aet.map((r) => [r.name, r.x_inters, r.y_upper, r.invM])).toEqual([
      ['DA', 1, 5, -0.5],
      ['BC', 5.5, 6, -0.5],
    ]);
    const ab = t.et.edges.find((e) => e.name === 'AB');
    expect(ab && [ab.y_lower, ab.x_lower, ab.y_upper, ab.invM, edgeStatus(ab, 3)]).toEqual([
      5,
      0,
      6,
      4,
      'waiting',
    ]);
    // Pixels 1 … 5 on y = 3: ⌈1⌉ … ⌈5.5⌉ − 1.
    expect(st?.spans).toEqual([{ y: 3, x0: 1, x1: 5 }]);
  });

  it('edits keep the polygon within 3 … 12 vertices and inside the grid', () => {
    const tri = presetPolygon('triangle');
    expect(deleteVertex(tri, 0)).toEqual(tri);
    const four = insertVertex(tri, 0, [7, 2]);
    expect(four).toHaveLength(4);
    expect(four[1]).toEqual([7, 2]);
    expect(deleteVertex(four, 1)).toEqual(tri);
    expect(moveVertex(tri, 2, 99, -4)[2]).toEqual([15, 0]);
    let big = tri;
    for (let k = 0; k < 20; k++) big = insertVertex(big, 0, [1, 1]);
    expect(big).toHaveLength(12);
  });

  it('a click near an edge finds that edge, far from all edges none', () => {
    const sq: [number, number][] = [
      [1, 1],
      [9, 1],
      [9, 9],
      [1, 9],
    ];
    expect(nearestEdge(sq, 5, 1.3)).toBe(0);
    expect(nearestEdge(sq, 8.8, 5)).toBe(1);
    expect(nearestEdge(sq, 5, 5)).toBe(-1);
  });

  it('collapsed polygons: collinear or repeated vertices', () => {
    expect(
      isCollapsed([
        [1, 1],
        [3, 3],
        [5, 5],
      ]),
    ).toBe(true);
    expect(
      isCollapsed([
        [2, 2],
        [2, 2],
        [2, 2],
      ]),
    ).toBe(true);
    expect(isCollapsed(presetPolygon('star'))).toBe(false);
  });

  it('the trace steps give exactly the lean scanlineFill pixels for any polygon in the grid', () => {
    const v = fc.tuple(
      fc.integer({ min: 0, max: 30 }).map((x) => x / 2),
      fc.integer({ min: 0, max: 22 }).map((y) => y / 2),
    );
    fc.assert(
      fc.property(fc.array(v, { minLength: 3, maxLength: 8 }), (poly) => {
        const t = scanTrace(poly);
        expect(t.steps.flatMap((s) => s.spans)).toEqual(scanlineFill(poly));
      }),
      { seed: 5 },
    );
  });
});
