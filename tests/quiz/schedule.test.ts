import { describe, expect, it } from 'vitest';
import {
  DAY_MS,
  dueAt,
  dueToday,
  emptyProgress,
  recordAttempt,
  schedule,
  suggestDue,
  validateProgress,
  type Progress,
} from '../../src/quiz/progress';

const IDS = ['a', 'b', 'c', 'd'];
const T0 = Date.UTC(2026, 0, 5, 9, 0); // a fake clock: a Monday morning, UTC

/** Plays a scripted history: [day offset, id, score, level]. */
function play(events: Array<[number, string, number, number]>): Progress {
  return events.reduce(
    (p, [day, id, score, level]) => recordAttempt(p, id, score, level, T0 + day * DAY_MS),
    emptyProgress(),
  );
}

describe('spaced repetition on a fake clock', () => {
  it('keeps when a type was last right and how often in a row', () => {
    const p = play([
      [0, 'a', 1, 1],
      [1, 'a', 1, 2],
      [2, 'a', 0.5, 2],
      [3, 'a', 1, 1],
    ]);
    expect(p.skills.a).toMatchObject({
      attempts: 4,
      correct: 3,
      lastRight: T0 + 3 * DAY_MS,
      lastWrong: T0 + 2 * DAY_MS,
      streak: 1,
      passedLevel: 1,
      bestLevel: 2,
    });
  });

  it('intervals grow with the run of right answers: due 1, then 3, then 7 days after the last right one', () => {
    let p = play([[0, 'a', 1, 1]]);
    expect(dueAt(p.skills.a)).toBe(T0 + DAY_MS);
    p = recordAttempt(p, 'a', 1, 1, T0 + DAY_MS);
    expect(dueAt(p.skills.a)).toBe(T0 + 4 * DAY_MS);
    p = recordAttempt(p, 'a', 1, 1, T0 + 4 * DAY_MS);
    expect(dueAt(p.skills.a)).toBe(T0 + 11 * DAY_MS);
    // A wrong answer makes it due at once and resets the run.
    p = recordAttempt(p, 'a', 0, 1, T0 + 5 * DAY_MS);
    expect(dueAt(p.skills.a)).toBe(T0 + 5 * DAY_MS);
    p = recordAttempt(p, 'a', 1, 1, T0 + 5 * DAY_MS + 1000);
    expect(dueAt(p.skills.a)).toBe(T0 + 6 * DAY_MS + 1000);
  });

  it('orders a scripted history: wrong (most recent first), due reviews (most overdue first), new, then later', () => {
    const p = play([
      [0, 'a', 1, 2], // right on day 0: due day 1
      [0, 'b', 0, 1], // wrong on day 0
      [2, 'c', 0.5, 3], // partly right on day 2: wrong, more recent than b
      [2, 'a', 1, 2], // a again right: streak 2, due day 5
    ]);
    const ids = [...IDS, 'e'];
    const now = T0 + 3 * DAY_MS;
    expect(schedule(p, ids, now).map((d) => [d.id, d.reason])).toEqual([
      ['c', 'wrong'],
      ['b', 'wrong'],
      ['d', 'new'],
      ['e', 'new'],
      ['a', 'later'],
    ]);
    // On day 6 a is overdue, and the reviews come before the new types.
    const later = recordAttempt(recordAttempt(p, 'b', 1, 1, T0 + 6 * DAY_MS), 'c', 1, 2, T0 + 6 * DAY_MS);
    expect(schedule(later, ids, T0 + 6 * DAY_MS).map((d) => d.id)).toEqual(['a', 'd', 'e', 'b', 'c']);
    // Two overdue reviews: the more overdue first.
    const two = play([
      [0, 'a', 1, 1],
      [1, 'b', 1, 1],
    ]);
    expect(schedule(two, ['b', 'a'], T0 + 10 * DAY_MS).map((d) => d.id)).toEqual(['a', 'b']);
  });

  it('suggests the level last passed (1 when never passed)', () => {
    const p = play([
      [0, 'a', 1, 3],
      [0, 'a', 0, 3],
      [0, 'b', 0, 2],
    ]);
    expect(suggestDue(p, ['a'], T0)).toMatchObject({ id: 'a', level: 3, reason: 'wrong' });
    expect(suggestDue(p, ['b'], T0)).toMatchObject({ id: 'b', level: 1, reason: 'wrong' });
    expect(suggestDue(emptyProgress(), [], T0)).toBeUndefined();
  });

  it('counts what is due today per chapter', () => {
    const p = play([
      [0, 'a', 1, 1], // due day 1
      [0, 'b', 0, 1], // wrong: due
      [0, 'c', 1, 1],
      [1, 'c', 1, 1], // due day 4
    ]);
    const chapters = [
      { id: 'a', chapter: 'raster' },
      { id: 'b', chapter: 'raster' },
      { id: 'c', chapter: 'colour' },
      { id: 'd', chapter: 'colour' },
    ];
    expect(dueToday(p, chapters, T0)).toEqual({ raster: 1, colour: 0 });
    expect(dueToday(p, chapters, T0 + DAY_MS)).toEqual({ raster: 2, colour: 0 });
    expect(dueToday(p, chapters, T0 + 4 * DAY_MS)).toEqual({ raster: 2, colour: 1 });
  });

  it('an old record without the schedule still reads and counts as due; bad schedule fields are dropped', () => {
    const old = validateProgress(
      { version: 1, skills: { a: { attempts: 3, correct: 3, last: 1, bestLevel: 2 } } },
      IDS,
    );
    expect(old?.skills.a).toEqual({ attempts: 3, correct: 3, last: 1, bestLevel: 2 });
    expect(suggestDue(old!, ['a', 'b'], T0)).toMatchObject({ id: 'a', level: 2, reason: 'review' });
    const mixed = validateProgress(
      {
        version: 1,
        skills: {
          a: { attempts: 1, correct: 1, last: 1, bestLevel: 1, lastRight: 'x', streak: -2, passedLevel: 2 },
        },
      },
      IDS,
    );
    expect(mixed?.skills.a).toEqual({ attempts: 1, correct: 1, last: 1, bestLevel: 1, passedLevel: 2 });
    // What recordAttempt writes survives the validator unchanged.
    const p = play([
      [0, 'a', 1, 2],
      [1, 'a', 0, 2],
    ]);
    expect(validateProgress(JSON.parse(JSON.stringify(p)) as unknown, IDS)).toEqual(p);
  });
});
