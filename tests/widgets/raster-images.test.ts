import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeCells, defaultsState, encodeCells, reduce } from '../../src/widgets/raster-images/model';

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
