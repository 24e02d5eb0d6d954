import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { scanlineFill } from '../../src/core';
import { setLang } from '../../src/services/i18n';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { msg } from '../../src/widgets/raster-scanline/messages';
import {
  deleteVertex,
  derive,
  init,
  model,
  params,
  reduce,
  ruleTex,
  toParams,
  type State,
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

describe('raster-scanline reducer and derive', () => {
  const lecture = (): State => init(defaults(params));
  // The lecture's polygon A(0, 5), B(4, 6), C(6, 2), D(2, 1): scanlines y = 1 … 5 (ceil(1) … the last below 6).
  const atY = (y: number): State => reduce(lecture(), { type: 'seek', to: y - 1 });

  it('seek clamps into the five scanlines; the presenter steps and resets through the same reducer', () => {
    expect(reduce(lecture(), { type: 'seek', to: 99 }).s).toBe(4);
    expect(reduce(lecture(), { type: 'seek', to: -3 }).s).toBe(0);
    const s0 = lecture();
    expect(reduce(s0, { type: 'seek', to: 0 })).toBe(s0);
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    const s1 = reduce(s0, p.step(s0, 1));
    expect(s1.s).toBe(1);
    expect(reduce(s1, p.step(s1, -1)).s).toBe(0);
    expect(reduce(atY(4), p.reset(atY(4))).s).toBe(0);
  });

  it('the link round-trips; a scanline past the polygon is clamped on init', () => {
    const st = reduce(reduce(lecture(), { type: 'preset', name: 'star' }), { type: 'seek', to: 3 });
    const back = init(decodeParams(params, encodeParams(params, toParams(st))).values);
    expect(toParams(back)).toEqual(toParams(st));
    expect(init({ ...defaults(params), s: 60 }).s).toBe(4);
  });

  it('add inserts the midpoint of the selected edge (AB: (2, 5.5)) and selects it; delete at 3 vertices is refused', () => {
    const s = reduce(lecture(), { type: 'add' });
    expect(s.poly[1]).toEqual([2, 5.5]);
    expect(s.poly).toHaveLength(5);
    expect(s.selected).toBe(1);
    const tri = reduce(lecture(), { type: 'preset', name: 'triangle' });
    const refused = reduce(tri, { type: 'delete' });
    expect(refused.poly).toEqual(tri.poly);
    expect(refused.notice).toBe('tooFew');
    // The next action clears the notice.
    expect(reduce(refused, { type: 'select', i: 2 }).notice).toBeNull();
    const d = reduce(s, { type: 'delete', i: 4 });
    expect(d.poly).toHaveLength(4);
    expect(d.selected).toBe(3);
  });

  it('a click near an edge inserts a vertex there (rounded), far from every edge nothing changes', () => {
    const sq = reduce(lecture(), { type: 'apply', text: '1,1;12,1;12,9;1,9' });
    const s = reduce(sq, { type: 'insertAt', x: 6.2, y: 9.1 });
    expect(s.poly[3]).toEqual([6, 9]);
    expect(s.selected).toBe(3);
    expect(reduce(sq, { type: 'insertAt', x: 6, y: 5 })).toBe(sq);
    let big = sq;
    for (let k = 0; k < 8; k++) big = reduce(big, { type: 'add' });
    expect(big.poly).toHaveLength(12);
    expect(reduce(big, { type: 'add' }).notice).toBe('tooMany');
  });

  it('moving a vertex clamps it into the grid and selects it; a bad typed list keeps the polygon', () => {
    const m = reduce(lecture(), { type: 'move', i: 2, x: 40, y: -1 });
    expect(m.poly[2]).toEqual([15, 0]);
    expect(m.selected).toBe(2);
    const bad = reduce(lecture(), { type: 'apply', text: '1,1;NaN,2;3,3' });
    expect(bad.poly).toEqual(lecture().poly);
    expect(bad.fieldError).toContain('"NaN,2" is not a vertex');
    expect(reduce(bad, { type: 'apply', text: ' 1,1;8,2;5,7 ' })).toMatchObject({
      fieldError: null,
      poly: [
        [1, 1],
        [8, 2],
        [5, 7],
      ],
    });
  });

  it('derive at y = 3 of the lecture: AET DA → BC → NULL, pixels 1 … 5, and the AET-order watch-out applies', () => {
    setLang('en');
    const v = derive(atY(3));
    expect(v.aet.map((r) => [r.r.name, r.next])).toEqual([
      ['DA', 'BC'],
      ['BC', 'NULL'],
    ]);
    expect(v.spans).toEqual(['[1, 5.5): pixels ⌈1⌉ … ⌈5.5⌉ − 1 = 1 … 5']);
    expect(v.et.find((r) => r.e.name === 'AB')?.status).toBe('still in the ET');
    expect(v.aetOrderHere).toBe(true);
    expect(derive(atY(2)).aetOrderHere).toBe(false);
    expect(derive(reduce(atY(3), { type: 'move', i: 0, x: 0, y: 4 })).aetOrderHere).toBe(false);
  });

  it("the AET-order watch-out names the summary's order and the app's, in both languages", () => {
    for (const lang of ['de', 'en'] as const) {
      setLang(lang);
      const t = msg.t('watchAet');
      expect(t).toMatch(/BC .*DA/);
      expect(t).toContain('DA (x_{inters} = 1)');
    }
    setLang('en');
  });

  it('the pixel rule breaks onto two lines: the interval, then the pixels it gives', () => {
    const st = scanTrace(presetPolygon('lecture')).steps.find((s) => s.y === 3);
    if (st === undefined) throw new Error('no y = 3');
    const tex = ruleTex(st).replace(/[{}]/g, '');
    const [first, second] = tex.split('\\\\');
    expect(first).toContain('1 \\le x < 5.5');
    expect(second).toContain('\\lceil 5.5\\rceil - 1 = 5');
    expect(tex).toContain('\\begin{aligned}'.replace(/[{}]/g, ''));
  });

  it('a collapsed polygon fails derive with the collapsed message (the runtime shows it)', () => {
    setLang('en');
    const s = reduce(lecture(), { type: 'apply', text: '1,1;3,3;5,5' });
    expect(s.poly).toHaveLength(3);
    expect(() => derive(s)).toThrow(/collapsed/);
  });
});
