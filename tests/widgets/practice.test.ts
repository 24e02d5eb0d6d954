// The practice widgets' models: actions against hand-worked states, the link round trip, bad values clamped,
// the presenter keys, and what derive marks checked against an independent reference.
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { setLang } from '../../src/services/i18n';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { EXERCISE_IDS, EXERCISE_TYPES, exerciseType } from '../../src/quiz';
import { emptyProgress, recordAttempt } from '../../src/quiz/progress';
import * as ex from '../../src/widgets/practice/exercise-model';
import * as ov from '../../src/widgets/practice/overview-model';
import * as exam from '../../src/widgets/practice/exam-model';
import * as sets from '../../src/widgets/practice/sets-model';

// The texts checked below are the English ones.
beforeAll(() => setLang('en'));

const exInit = (q = ''): ex.State => ex.model.init(decodeParams(ex.params, q).values);

/** The lecture's first-octant Bresenham, written out here: D = dx − 2dy, D < 0 steps on both axes. */
function dAfter(x0: number, y0: number, x1: number, y1: number, k: number): number {
  const dx = x1 - x0;
  const dy = y1 - y0;
  let D = dx - 2 * dy;
  for (let i = 0; i < k; i++) D += D < 0 ? 2 * (dx - dy) : -2 * dy;
  return D;
}

describe('exercise model', () => {
  it('starts from the link with nothing typed, checked or shown, and writes the same link back', () => {
    const s = exInit('type=scanline-aet&level=3&seed=42');
    expect(s).toEqual({ type: 'scanline-aet', level: 3, seed: 42, answers: {}, checked: null, shown: 0 });
    expect(encodeParams(ex.params, ex.model.toParams(s))).toBe('type=scanline-aet&level=3&seed=42');
  });

  it('round-trips any link through toParams, encode, decode and init', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EXERCISE_IDS),
        fc.integer({ min: 1, max: 3 }),
        fc.integer({ min: 1, max: 999999 }),
        (type, level, seed) => {
          const s = ex.model.init({ type, level, seed });
          const back = exInit(encodeParams(ex.params, ex.model.toParams(s)));
          expect(ex.model.toParams(back)).toEqual({ type, level, seed });
        },
      ),
    );
  });

  it('clamps a hostile link to the table (unknown type → default, level 9 → 3, seed 0 → 1)', () => {
    const s = exInit('type=nope&level=9&seed=0');
    expect(ex.model.toParams(s)).toEqual({ type: EXERCISE_IDS[0], level: 3, seed: 1 });
    expect(ex.reduce(s, { type: 'param', key: 'level', value: -4 }).level).toBe(1);
  });

  it('typing keeps the answers; check freezes them; a new exercise starts empty', () => {
    let s = exInit('type=bresenham-d&seed=17');
    s = ex.reduce(s, { type: 'answer', id: 'D', value: '3' });
    expect(s.answers).toEqual({ D: '3' });
    expect(ex.reduce(s, { type: 'answer', id: 'D', value: '3' })).toBe(s);
    s = ex.reduce(s, { type: 'check' });
    expect(s.checked).toEqual({ D: '3' });
    s = ex.reduce(s, { type: 'answer', id: 'D', value: '4' });
    expect(s.checked).toEqual({ D: '3' });
    const next = ex.reduce(s, { type: 'next' });
    expect(next).toEqual({
      ...ex.model.toParams(s),
      seed: ex.reduce(s, { type: 'next' }).seed,
      answers: {},
      checked: null,
      shown: 0,
    });
    expect(next.seed).not.toBe(17);
    expect(ex.reduce(s, { type: 'param', key: 'seed', value: 17 })).toBe(s);
    expect(ex.reduce(s, { type: 'param', key: 'seed', value: 18 }).answers).toEqual({});
  });

  it('presenter keys reveal one solution step at a time, clamped; Home hides it; the button toggles all', () => {
    let s = exInit('type=colour-rgb-hsv&seed=3');
    const n = ex.derive(s).total;
    expect(n).toBe(3);
    const step = (st: ex.State, d: 1 | -1): ex.State => ex.reduce(st, ex.model.presenter!.step(st, d));
    s = step(step(s, 1), 1);
    expect(s.shown).toBe(2);
    s = step(step(s, 1), 1);
    expect(s.shown).toBe(3);
    expect(step(exInit('type=colour-rgb-hsv&seed=3'), -1).shown).toBe(0);
    expect(ex.reduce(s, ex.model.presenter!.reset(s)).shown).toBe(0);
    expect(ex.reduce(s, { type: 'toggleSolution' }).shown).toBe(0);
    expect(ex.reduce(exInit('type=colour-rgb-hsv&seed=3'), { type: 'toggleSolution' }).shown).toBe(3);
    expect(ex.derive(s).allShown).toBe(true);
  });

  it('derive marks D against an independent Bresenham and names the step the wrong D comes from', () => {
    for (const seed of [3, 17, 40]) {
      let s = exInit(`type=bresenham-d&level=1&seed=${seed}`);
      const q = ex.derive(s).ex.question.en;
      const [x0, y0, x1, y1] = (/from \((-?\d+), (-?\d+)\) to \((-?\d+), (-?\d+)\)/.exec(q) ?? [])
        .slice(1)
        .map(Number) as [number, number, number, number];
      const k = Number(/after (\d+) steps?/.exec(q)?.[1]);
      const D = dAfter(x0, y0, x1, y1, k);
      s = ex.reduce(ex.reduce(s, { type: 'answer', id: 'D', value: String(D + 2) }), { type: 'check' });
      const wrong = ex.derive(s).marking!;
      expect(wrong.result.correct).toBe(false);
      // The set-up is step 0, so the decision at the k-th pixel is step k, and its text says so.
      expect(wrong.firstWrong?.n).toBe(k);
      expect(wrong.firstWrong?.text.en).toMatch(new RegExp(`^Step ${k}: `));
      s = ex.reduce(ex.reduce(s, { type: 'answer', id: 'D', value: String(D) }), { type: 'check' });
      expect(ex.derive(s).marking?.result.correct).toBe(true);
      expect(ex.derive(s).say).toBe('All right!');
    }
  });

  it('the overview links to an exercise with the link the exercise reads', () => {
    const h = ex.exerciseHash('scanline-aet', 2);
    expect(h).toBe('#/practice/exercise?type=scanline-aet&level=2');
    expect(exInit(h.split('?')[1]).type).toBe('scanline-aet');
  });
});

describe('overview model', () => {
  const rec = (n: number) => ({ attempts: n, correct: n, last: 1, bestLevel: 1 });
  const loaded = (progress = emptyProgress()): ov.State =>
    ov.reduce(ov.init(), { type: 'loaded', progress, now: 0, kept: { foreign: null, refused: false } });

  it('lists every exercise type, in the lecture order', () => {
    const v = ov.derive(loaded());
    expect(v.rows.map((r) => r.id)).toEqual(EXERCISE_IDS);
    expect(v.rows).toHaveLength(EXERCISE_TYPES.length);
  });

  it('an import over nothing is taken; over stored progress it asks, and merge keeps both', () => {
    const file = { version: 1, skills: { 'bresenham-pixels': rec(4) } };
    const took = ov.reduce(loaded(), { type: 'file', raw: file });
    expect(took.progress.skills['bresenham-pixels']?.attempts).toBe(4);
    expect(took.info).toEqual({ key: 'imported', vars: { n: 1 } });
    const mine = recordAttempt(emptyProgress(), 'viewing-ndc', 1, 1, 0);
    const asked = ov.reduce(loaded(mine), { type: 'file', raw: file });
    expect(asked.progress).toBe(mine);
    expect(asked.ask?.plan.lostByReplace).toEqual(['viewing-ndc']);
    const merged = ov.reduce(asked, { type: 'merge' });
    expect(Object.keys(merged.progress.skills).sort()).toEqual(['bresenham-pixels', 'viewing-ndc']);
    expect(merged.ask).toBeNull();
    expect(ov.reduce(asked, { type: 'cancel' })).toMatchObject({
      ask: null,
      progress: mine,
      info: { key: 'importCancelled' },
    });
    expect(Object.keys(ov.reduce(asked, { type: 'replace' }).progress.skills)).toEqual(['bresenham-pixels']);
    expect(ov.reduce(merged, { type: 'merge' })).toBe(merged);
  });

  it('a broken or foreign file changes nothing and says why', () => {
    const s = loaded();
    expect(ov.reduce(s, { type: 'file', raw: undefined })).toMatchObject({
      progress: s.progress,
      error: { key: 'importFailed' },
    });
    expect(ov.reduce(s, { type: 'file', raw: { version: 7, skills: {} } }).error).toEqual({
      key: 'importForeign',
      vars: { v: '7' },
    });
    expect(ov.reduce(s, { type: 'file', raw: { version: 1, skills: { nope: rec(1) } } }).info).toEqual({
      key: 'importEmpty',
      vars: { n: 1 },
    });
  });
});

describe('exam model', () => {
  const examInit = (q: string): exam.State => exam.model.init(decodeParams(exam.params, q).values);
  const chapterOf = (id: string): string => exerciseType(id)?.chapter ?? '?';

  it('a mixed exam draws its types at random from the seed, spread over the chapters', () => {
    const firsts = new Set<string>();
    for (let seed = 1; seed <= 40; seed++) {
      const t = exam.examTypes(EXERCISE_IDS, 2, seed);
      expect(t).toHaveLength(2);
      // Two exercises of a mixed exam come from two chapters.
      expect(chapterOf(t[0]!)).not.toBe(chapterOf(t[1]!));
      expect(exam.examTypes(EXERCISE_IDS, 2, seed)).toEqual(t);
      firsts.add(t[0]!);
    }
    // Not the list order: many different first types over the seeds.
    expect(firsts.size).toBeGreaterThan(8);
  });

  it('every chapter chosen appears once before any repeats; one type alone fills the exam', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 999999 }), fc.integer({ min: 2, max: 12 }), (seed, count) => {
        const t = exam.examTypes(EXERCISE_IDS, count, seed);
        expect(t).toHaveLength(count);
        const chapters = new Set(EXERCISE_TYPES.map((x) => x.chapter));
        const head = t.slice(0, Math.min(count, chapters.size)).map(chapterOf);
        expect(new Set(head).size).toBe(head.length);
      }),
    );
    expect(exam.examTypes(['viewing-ndc'], 3, 5)).toEqual(['viewing-ndc', 'viewing-ndc', 'viewing-ndc']);
  });

  it('start, answer, hand in: the clock stops at the hand-in and says so; the link is the set-up only', () => {
    let s = examInit('count=2&minutes=5&types=colour-cmy-cmyk,viewing-ndc');
    expect(encodeParams(exam.params, exam.model.toParams(s))).toBe(
      'types=colour-cmy-cmyk%2Cviewing-ndc&count=2&minutes=5',
    );
    s = exam.reduce(s, { type: 'start', now: 1000 });
    expect(s).toMatchObject({ phase: 'running', deadline: 301_000 });
    expect(exam.reduce(s, { type: 'param', key: 'count', value: 9 })).toBe(s);
    s = exam.reduce(s, { type: 'tick', now: 61_000 });
    expect(exam.derive(s).clock).toBe('Time left: 4:00');
    s = exam.reduce(s, { type: 'answer', index: 1, id: 'x', value: '0.5' });
    expect(s.answers[1]).toEqual({ x: '0.5' });
    s = exam.reduce(s, { type: 'finish', now: 91_000 });
    expect(s.phase).toBe('done');
    const v = exam.derive(s);
    expect(v.clock).toBe('Handed in – the clock is stopped (3:30 left).');
    expect(v.markings).toHaveLength(2);
    // Ticks after the hand-in change nothing.
    expect(exam.reduce(s, { type: 'tick', now: 400_000 })).toBe(s);
    expect(exam.reduce(s, { type: 'answer', index: 0, id: 'x', value: '1' })).toBe(s);
  });

  it('the time running out hands in by itself', () => {
    let s = exam.reduce(examInit('count=2&minutes=5'), { type: 'start', now: 0 });
    s = exam.reduce(s, { type: 'tick', now: 300_000 });
    expect(s).toMatchObject({ phase: 'done', timeUp: true });
    expect(exam.derive(s).summary).toMatch(/^Time is up\. Handed in: 0 of 2 points/);
    expect(exam.derive(s).clock).toContain('(0:00 left)');
  });

  it('no types chosen: the exam does not start and says why', () => {
    const s = exam.reduce(examInit(''), { type: 'types', ids: [] });
    expect(s.types).toEqual([]);
    expect(exam.reduce(s, { type: 'start', now: 0 })).toBe(s);
    expect(exam.derive(s).problem).toBe('Please choose at least one exercise type.');
  });
});

describe('sets model', () => {
  it('variants of every chosen type; the link round-trips; no type is the widget message', () => {
    const q = 'types=bresenham-pixels%2Craytrace-sphere&variants=2';
    const s = sets.model.init(decodeParams(sets.params, q).values);
    expect(encodeParams(sets.params, sets.model.toParams(s))).toBe(q);
    const v = sets.derive(s);
    expect(v.exercises.map((e) => e.type)).toEqual([
      'bresenham-pixels',
      'raytrace-sphere',
      'bresenham-pixels',
      'raytrace-sphere',
    ]);
    expect(v.moodleNote).toContain('all 4 exercises');
    const none = sets.reduce(s, { type: 'types', ids: [] });
    expect(() => sets.derive(none)).toThrow(RangeError);
    expect(sets.reduce(s, { type: 'types', ids: ['nope', 'raytrace-sphere'] }).types).toEqual([
      'raytrace-sphere',
    ]);
    expect(sets.reduce(s, { type: 'param', key: 'variants', value: 99 }).variants).toBe(20);
    expect(defaults(sets.params).types).toEqual(EXERCISE_IDS);
    expect(defaults(sets.params).variants).toBe(1);
  });
});
