import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  decodeCells,
  defaultsState,
  derive,
  encodeCells,
  model,
  params,
  reduce,
} from '../../src/widgets/raster-images/model';

describe('raster-images model', () => {
  it('cell run lengths round-trip (trailing empties dropped)', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 8 }), { maxLength: 400 }), (cells) => {
        const back = decodeCells(encodeCells(cells)) ?? [];
        while (back.length < cells.length) back.push(0);
        expect(back).toEqual(cells);
      }),
      { seed: 11 },
    );
  });

  it('rejects malformed and oversized cell strings', () => {
    expect(decodeCells('a3z')).toBeUndefined();
    expect(decodeCells('a0')).toBeUndefined();
    expect(decodeCells('b9999b9999')).toBeUndefined();
  });

  it('painting puts the ink at y·w + x (lecture order) and moves the brush', () => {
    const s = reduce(defaultsState(), { type: 'paint', x: 3, y: 2 });
    expect(s.p.cells[2 * 16 + 3]).toBe(3); // red
    expect([s.p.x, s.p.y]).toEqual([3, 2]);
    expect(reduce(s, { type: 'erase', x: 3, y: 2 }).p.cells[2 * 16 + 3]).toBe(0);
  });

  it('memory order: pixel index 0 is the top-left cell, (0, h − 1)', () => {
    expect(reduce(defaultsState(), { type: 'seekIndex', pixel: 0 }).p).toMatchObject({ x: 0, y: 11 });
    expect(reduce(defaultsState(), { type: 'seekIndex', pixel: 17 }).p).toMatchObject({ x: 1, y: 10 });
  });

  it('resizing keeps cells at their coordinates and clamps the brush', () => {
    let s = reduce(defaultsState(), { type: 'paint', x: 15, y: 11 });
    s = reduce(s, { type: 'resize', w: 24 });
    expect(s.p.cells[11 * 24 + 15]).toBe(3);
    s = reduce(s, { type: 'resize', w: 8, h: 8 });
    expect(s.p.cells.every((c) => c === 0)).toBe(true);
    expect([s.p.x, s.p.y]).toEqual([7, 7]);
  });
});

describe('raster-images init, link and derive', () => {
  it('init fits the cells to the size, says when it cut them, and moves the brush inside', () => {
    const long = { ...defaults(params), w: 8, h: 8, x: 40, y: 3, cells: new Array<number>(100).fill(1) };
    const s = model.init(long);
    expect(s.p.cells).toHaveLength(64);
    expect(s.cut).toBe(true);
    expect([s.p.x, s.p.y]).toEqual([7, 3]);
    expect(derive(s).cut).toBe(true);
    // The first action drops the notice.
    expect(reduce(s, { type: 'move', x: 1, y: 1 }).cut).toBeUndefined();
    expect(model.init(defaults(params)).cut).toBeUndefined();
  });

  it('the link round-trips a painted state', () => {
    let s = model.init(defaults(params));
    s = reduce(reduce(s, { type: 'paint', x: 3, y: 2 }), { type: 'ink', ink: 'blue' });
    s = reduce(s, { type: 'paint', x: 15, y: 11 });
    const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(back.p).toEqual(s.p);
  });

  it('derive: the worked address of (3, 2) in a 16 × 12 image is row 9, byte 4·(9·16 + 3) = 588', () => {
    const s = reduce(model.init(defaults(params)), { type: 'paint', x: 3, y: 2 });
    const v = derive(s);
    expect(v.row).toBe('12 − 1 − 2 = 9');
    expect(v.byte).toBe(588);
    expect(v.pixel).toBe(147);
    expect(v.bytes).toBe('[588…591] = 220, 38, 38, 255');
    expect(v.colour).toBe('red');
  });

  it('presenter keys walk the cells in memory order and reset to the top-left cell', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    let s = model.init(defaults(params));
    s = reduce(s, p.reset(s));
    expect([s.p.x, s.p.y]).toEqual([0, 11]);
    s = reduce(s, p.step(s, 1));
    expect([s.p.x, s.p.y]).toEqual([1, 11]);
    expect(reduce(s, p.step(s, -1)).p).toMatchObject({ x: 0, y: 11 });
  });
});
