// The stored progress: another version's record is kept untouched, a refusing store keeps the session's copy.
import { describe, expect, it } from 'vitest';
import { Storage, type KeyValueStore } from '../../src/services/storage';
import { recordAttempt } from '../../src/quiz/progress';
import { progressStore } from '../../src/widgets/practice/store';

const IDS = ['a', 'b'];

function memoryStore(init: Record<string, string> = {}): KeyValueStore & { data: Map<string, string> } {
  const data = new Map(Object.entries(init));
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}

describe('the progress store', () => {
  it('keeps a stored record of another version untouched and says which version it is', () => {
    const v2 = '{"version":2,"skills":{"a":{"tries":[1,0,1]}}}';
    const kv = memoryStore({ 'cgc:progress': v2 });
    const s = progressStore(new Storage(kv), IDS);
    expect(s.foreignVersion()).toBe('2');
    expect(s.load().skills).toEqual({});
    const p = recordAttempt(s.load(), 'a', 1, 1);
    expect(s.save(p)).toBe(false);
    expect(s.reset()).toBe(false);
    expect(kv.data.get('cgc:progress')).toBe(v2);
    // This page still has what was practised since.
    s.save(p);
    expect(s.load()).toEqual(p);
  });

  it('saves and loads its own version', () => {
    const kv = memoryStore();
    const s = progressStore(new Storage(kv), IDS);
    const p = recordAttempt(s.load(), 'b', 1, 2);
    expect(s.save(p)).toBe(true);
    expect(progressStore(new Storage(kv), IDS).load()).toEqual(p);
  });

  it('keeps the entries of exercise types it does not know (a newer build in another tab)', () => {
    const newer = {
      version: 1,
      skills: {
        a: { attempts: 1, correct: 1, last: 1, bestLevel: 0 },
        z: { attempts: 4, correct: 2, last: 0, bestLevel: 1 },
      },
    };
    const kv = memoryStore({ 'cgc:progress': JSON.stringify(newer) });
    const s = progressStore(new Storage(kv), IDS);
    s.save(recordAttempt(s.load(), 'a', 0, 1));
    const stored = JSON.parse(kv.data.get('cgc:progress') ?? '{}') as typeof newer;
    expect(stored.skills.z).toEqual(newer.skills.z);
    expect(stored.skills.a.attempts).toBe(2);
  });

  it('when the store refuses writes it says so once and keeps the progress for this page', () => {
    const kv = memoryStore();
    kv.setItem = () => {
      throw new DOMException('full', 'QuotaExceededError');
    };
    const storage = new Storage(kv);
    let said = 0;
    storage.onRefused(() => said++);
    const s = progressStore(storage, IDS);
    const p1 = recordAttempt(s.load(), 'a', 1, 1);
    expect(s.save(p1)).toBe(false);
    const p2 = recordAttempt(s.load(), 'a', 1, 1);
    s.save(p2);
    expect(said).toBe(1);
    expect(storage.refused).toBe(true);
    expect(s.load().skills.a?.attempts).toBe(2);
    let late = 0;
    storage.onRefused(() => late++);
    expect(late).toBe(1);
  });
});
