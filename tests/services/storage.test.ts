import { describe, expect, it } from 'vitest';
import { oneOf, safeParse, Storage, type KeyValueStore } from '../../src/services/storage';

class MapStore implements KeyValueStore {
  readonly map = new Map<string, string>();
  getItem(k: string): string | null {
    return this.map.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    this.map.set(k, v);
  }
  removeItem(k: string): void {
    this.map.delete(k);
  }
}

const lang = oneOf(['de', 'en'] as const);

describe('storage', () => {
  it('stores and reads back a valid value', () => {
    const s = new Storage(new MapStore());
    expect(s.set('lang', 'en')).toBe(true);
    expect(s.get('lang', lang, 'de')).toBe('en');
  });

  it('falls back on corrupt JSON and on wrong types', () => {
    const store = new MapStore();
    const s = new Storage(store);
    store.setItem('cgc:lang', '{not json');
    expect(s.get('lang', lang, 'de')).toBe('de');
    store.setItem('cgc:lang', '42');
    expect(s.get('lang', lang, 'de')).toBe('de');
    store.setItem('cgc:lang', '"fr"');
    expect(s.get('lang', lang, 'de')).toBe('de');
  });

  it('drops __proto__, constructor and prototype keys', () => {
    const v = safeParse(
      '{"__proto__": {"polluted": 1}, "constructor": {"prototype": {"x": 1}}, "ok": 2}',
    ) as Record<string, unknown>;
    expect(v).toEqual({ ok: 2 });
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(v)).toBe(Object.prototype);
  });

  it('survives a localStorage that throws on every call, keeping values for the session', () => {
    const throwing: KeyValueStore = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceededError');
      },
      removeItem: () => {
        throw new Error('SecurityError');
      },
    };
    const s = new Storage(throwing);
    expect(s.get('lang', lang, 'de')).toBe('de');
    expect(s.set('lang', 'en')).toBe(false);
    expect(s.get('lang', lang, 'de')).toBe('en');
    expect(() => s.remove('lang')).not.toThrow();
    expect(s.get('lang', lang, 'de')).toBe('de');
  });

  it('works with no localStorage at all', () => {
    const s = new Storage(null);
    expect(s.set('theme', 'dark')).toBe(false);
    expect(s.get('theme', oneOf(['auto', 'light', 'dark'] as const), 'auto')).toBe('dark');
  });

  it('a validator that throws counts as invalid', () => {
    const store = new MapStore();
    store.setItem('cgc:x', '1');
    const s = new Storage(store);
    expect(
      s.get(
        'x',
        () => {
          throw new Error('boom');
        },
        'fallback',
      ),
    ).toBe('fallback');
  });

  it('does not throw on values JSON cannot write', () => {
    const s = new Storage(new MapStore());
    const cyclic: Record<string, unknown> = {};
    cyclic.self = cyclic;
    expect(s.set('c', cyclic)).toBe(false);
  });
});
