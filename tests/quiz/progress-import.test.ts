// Importing progress never replaces it with less unasked; a record of another version is not ours to read.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { emptyProgress, recordAttempt, type Progress } from '../../src/quiz/progress';
import { decideImport, mergeProgress, planImport, readProgress } from '../../src/quiz/progress-import';
import { safeParse } from '../../src/services/storage';

const IDS = ['a', 'b', 'c'];
const rec = (attempts: number, correct = attempts) => ({ attempts, correct, last: 1, bestLevel: 1 });
const three: Progress = { version: 1, skills: { a: rec(5), b: rec(3, 1), c: rec(2) } };

describe('reading a progress file', () => {
  // The five files of issue 22 that replaced all progress with "0 exercise types imported".
  const useless: [string, string][] = [
    ['empty', '{"version":1,"skills":{}}'],
    ['unknown ids only', '{"version":1,"skills":{"zzz":{"attempts":1,"correct":1,"last":1,"bestLevel":1}}}'],
    ['a garbage entry', '{"version":1,"skills":{"a":"lots"}}'],
    ['correct > attempts', '{"version":1,"skills":{"a":{"attempts":1,"correct":5,"last":1,"bestLevel":1}}}'],
    ['__proto__', '{"version":1,"skills":{"__proto__":{"attempts":9,"correct":9,"last":1,"bestLevel":1}}}'],
  ];
  for (const [name, text] of useless) {
    it(`a file in the right envelope with no usable entry (${name}) changes nothing`, () => {
      expect(readProgress(safeParse(text), IDS).kind).toBe('empty');
      expect(decideImport(three, safeParse(text), IDS).action).toBe('none');
    });
  }

  it('tells another version and junk apart from a file with no usable entry', () => {
    expect(readProgress({ version: 2, skills: {} }, IDS)).toEqual({ kind: 'foreign', version: '2' });
    for (const raw of [undefined, null, 'x', [], { skills: {} }, { version: 1 }, { version: 1, skills: [] }])
      expect(readProgress(raw, IDS).kind).toBe('unreadable');
  });

  it('counts the entries it skips', () => {
    const raw = { version: 1, skills: { a: rec(2), zzz: rec(1), b: 'junk' } };
    expect(readProgress(raw, IDS)).toMatchObject({ kind: 'ok', skipped: 2 });
  });
});

describe('importing over stored progress', () => {
  it('a partial file does not replace 3 types with 1 unasked: it asks, and says what replacing loses', () => {
    const d = decideImport(three, { version: 1, skills: { b: rec(4, 4) } }, IDS);
    expect(d.action).toBe('ask');
    if (d.action !== 'ask') return;
    expect(d.plan.inFile).toEqual([{ id: 'b', attempts: 4 }]);
    expect(d.plan.lostByReplace).toEqual(['a', 'c']);
    expect(d.plan.takenByMerge).toEqual(['b']);
  });

  it('takes the file at once when nothing is stored', () => {
    const file = { version: 1, skills: { b: rec(4) } };
    expect(decideImport(emptyProgress(), file, IDS)).toEqual({ action: 'take', progress: file });
  });

  it('merging keeps per type the entry with more attempts, the stored one on a tie', () => {
    const theirs: Progress = { version: 1, skills: { a: rec(1), b: rec(3, 3), c: rec(7, 0) } };
    expect(mergeProgress(three, theirs).skills).toEqual({ a: rec(5), b: rec(3, 1), c: rec(7, 0) });
  });

  it('merging never loses an attempt of either side, and merging twice changes nothing', () => {
    const arbProgress = fc
      .array(fc.tuple(fc.constantFrom(...IDS), fc.nat(3), fc.constantFrom(0, 1)), { maxLength: 12 })
      .map((list) =>
        list.reduce((p, [id, level, score]) => recordAttempt(p, id, score, level), emptyProgress()),
      );
    fc.assert(
      fc.property(arbProgress, arbProgress, (mine, theirs) => {
        const m = mergeProgress(mine, theirs);
        for (const id of IDS) {
          const got = m.skills[id]?.attempts ?? 0;
          expect(got).toBeGreaterThanOrEqual(mine.skills[id]?.attempts ?? 0);
          expect(got).toBeGreaterThanOrEqual(theirs.skills[id]?.attempts ?? 0);
        }
        expect(mergeProgress(m, theirs)).toEqual(m);
        // Replacing loses exactly the types the plan names.
        const lost = planImport(mine, theirs, IDS).lostByReplace;
        for (const id of IDS) {
          const drops = (theirs.skills[id]?.attempts ?? 0) < (mine.skills[id]?.attempts ?? 0);
          expect(lost.includes(id)).toBe(drops);
        }
      }),
      { seed: 22, numRuns: 300 },
    );
  });
});
