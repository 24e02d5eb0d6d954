import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { emptyProgress, recordAttempt, suggest, summarise, validateProgress } from '../../src/quiz/progress';

const IDS = ['a', 'b', 'c'];

describe('progress', () => {
  it('counts attempts and right answers, keeps the best level', () => {
    let p = emptyProgress();
    p = recordAttempt(p, 'a', 1, 2);
    p = recordAttempt(p, 'a', 0.5, 3);
    expect(p.skills.a).toEqual({ attempts: 2, correct: 1, last: 0.5, bestLevel: 2 });
  });

  it('validation drops unknown ids, malformed entries and prototype keys, and rejects other versions', () => {
    const raw = JSON.parse(
      '{"version":1,"skills":{"a":{"attempts":2,"correct":1,"last":1,"bestLevel":1},"b":{"attempts":-1,"correct":0,"last":0,"bestLevel":0},"zzz":{"attempts":1,"correct":1,"last":1,"bestLevel":1},"__proto__":{"attempts":1}}}',
    ) as unknown;
    expect(validateProgress(raw, IDS)).toEqual({
      version: 1,
      skills: { a: { attempts: 2, correct: 1, last: 1, bestLevel: 1 } },
    });
    expect(validateProgress({ version: 2, skills: {} }, IDS)).toBeUndefined();
    expect(validateProgress('x', IDS)).toBeUndefined();
    expect(
      validateProgress(
        { version: 1, skills: { a: { attempts: 1, correct: 5, last: 1, bestLevel: 1 } } },
        IDS,
      ),
    ).toEqual({ version: 1, skills: {} });
  });

  it('never throws on arbitrary data, and what it accepts is valid', () => {
    fc.assert(
      fc.property(fc.anything(), (raw) => {
        const v = validateProgress(raw, IDS);
        if (v !== undefined)
          for (const s of Object.values(v.skills)) expect(s.correct).toBeLessThanOrEqual(s.attempts);
      }),
      { seed: 5 },
    );
  });

  it('suggests the weakest skill, then a new one', () => {
    let p = emptyProgress();
    p = recordAttempt(p, 'a', 0, 1);
    p = recordAttempt(p, 'b', 1, 1);
    expect(suggest(p, IDS)).toBe('a');
    p = recordAttempt(p, 'a', 1, 1);
    p = recordAttempt(p, 'a', 1, 1);
    expect(summarise(p, IDS).map((s) => s.status)).toEqual(['practising', 'practising', 'new']);
    expect(suggest(p, IDS)).toBe('c');
  });
});
