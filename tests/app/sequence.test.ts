import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  addEntry,
  EMPTY_SEQUENCE,
  LIMITS,
  moveEntry,
  nextEntry,
  parseSequence,
  removeEntry,
  sequenceFromQuery,
  sequenceToJson,
  sequenceToQuery,
  setNote,
  type Sequence,
} from '../../src/app/sequence';
import { safeParse } from '../../src/services/storage';

const e = (link: string, note = ''): Sequence['entries'][number] => ({ link, note, picture: '' });
const three: Sequence = {
  title: 'Rasterisierung',
  entries: [
    e('#/raster/bresenham?x0=1', 'Oktant 1'),
    e('#/raster/scanline'),
    e('#/viewing/pipeline', 'ÄÖÜ ✓'),
  ],
};
const known = new Set(['/raster/bresenham', '/raster/scanline', '/viewing/pipeline']);
const exists = (p: string): boolean => known.has(p);

describe('lecture sequences', () => {
  it('survive the file and the link unchanged (pictures stay out of the link)', () => {
    expect(parseSequence(safeParse(sequenceToJson(three)))).toEqual(three);
    const withPic = {
      ...three,
      entries: [{ ...e('#/raster/scanline'), picture: 'data:image/jpeg;base64,AAAA' }],
    };
    expect(parseSequence(safeParse(sequenceToJson(withPic)))).toEqual(withPic);
    expect(sequenceFromQuery(sequenceToQuery(withPic), safeParse)?.entries[0]?.picture).toBe('');
    expect(sequenceFromQuery(`x=1&${sequenceToQuery(three)}`, safeParse)).toEqual(three);
    fc.assert(
      fc.property(
        fc.string(),
        fc.array(fc.tuple(fc.string({ minLength: 1 }), fc.string()), { maxLength: 8 }),
        (t, es) => {
          const s: Sequence = { title: t, entries: es.map(([l, n]) => e(`#/${l}`, n)) };
          expect(sequenceFromQuery(sequenceToQuery(s), safeParse)).toEqual(s);
        },
      ),
    );
  });

  it('take only what fits from hostile data: no foreign fields, cut strings, no script pictures', () => {
    expect(parseSequence(null)).toBeNull();
    expect(parseSequence([1, 2])).toBeNull();
    expect(parseSequence({ entries: 'x' })).toBeNull();
    const s = parseSequence({
      title: 'x'.repeat(5000),
      entries: [
        { link: '#/a', note: 'n'.repeat(5000), picture: 'javascript:alert(1)', extra: 1 },
        { link: 42 },
        null,
        { link: 'https://evil.example/' },
      ],
    });
    expect(s?.title).toHaveLength(LIMITS.title);
    expect(s?.entries).toHaveLength(2);
    expect(s?.entries[0]).toEqual({ link: '#/a', note: 'n'.repeat(LIMITS.note), picture: '' });
    expect(Object.keys(s?.entries[0] ?? {}).sort()).toEqual(['link', 'note', 'picture']);
    expect(
      parseSequence({ entries: Array.from({ length: 500 }, () => ({ link: '#/a' })) })?.entries,
    ).toHaveLength(LIMITS.entries);
    for (const q of ['s=%%%', 's=!!', 's=' + btoa('not json'), 's=' + btoa('{"e":3}'), 'nothing=1'])
      expect(sequenceFromQuery(q, safeParse)).toBeNull();
  });

  it('are edited by pure steps', () => {
    const s = addEntry(EMPTY_SEQUENCE, e('#/raster/scanline'));
    expect(s.entries).toHaveLength(1);
    expect(moveEntry(three, 0, 1).entries.map((x) => x.link)).toEqual([
      '#/raster/scanline',
      '#/raster/bresenham?x0=1',
      '#/viewing/pipeline',
    ]);
    expect(moveEntry(three, 0, -1)).toBe(three);
    expect(moveEntry(three, 2, 1)).toBe(three);
    expect(removeEntry(three, 1).entries.map((x) => x.link)).toEqual([
      '#/raster/bresenham?x0=1',
      '#/viewing/pipeline',
    ]);
    expect(setNote(three, 1, 'neu').entries[1]?.note).toBe('neu');
    const full = { title: '', entries: Array.from({ length: LIMITS.entries }, () => e('#/a')) };
    expect(addEntry(full, e('#/b'))).toBe(full);
  });

  it('are walked through, skipping (and naming) entries that cannot be opened', () => {
    const s: Sequence = {
      title: '',
      entries: [three.entries[0]!, e('#/gone/widget'), e('javascript:1'), three.entries[2]!],
    };
    expect(nextEntry(s, -1, 1, exists)).toEqual({ index: 0, skipped: [] });
    expect(nextEntry(s, 0, 1, exists)).toEqual({ index: 3, skipped: [1, 2] });
    expect(nextEntry(s, 3, 1, exists)).toBeNull();
    expect(nextEntry(s, 3, -1, exists)).toEqual({ index: 0, skipped: [2, 1] });
    expect(nextEntry(s, 0, -1, exists)).toBeNull();
  });
});
