// Persistent settings through one guarded door: corrupt JSON, wrong types, prototype keys and a throwing
// or full localStorage all fall back to defaults instead of breaking the app.

/** A validator turns unknown stored data into a value of T, or undefined when it does not fit. */
type Validate<T> = (raw: unknown) => T | undefined;

/** The part of the Web Storage API we use, so tests can pass a fake. */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

const PREFIX = 'cgc:';

function defaultStore(): KeyValueStore | null {
  try {
    // Reading the property itself can throw (storage disabled, sandboxed frames).
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

/** Parses JSON without letting `__proto__`/`constructor`/`prototype` keys through. */
export function safeParse(text: string): unknown {
  try {
    return JSON.parse(text, (key, value: unknown) =>
      key === '__proto__' || key === 'constructor' || key === 'prototype' ? undefined : value,
    );
  } catch {
    return undefined;
  }
}

export class Storage {
  private readonly store: KeyValueStore | null;
  /** What we keep when the real store refuses (full, disabled): the session still behaves. */
  private readonly memory = new Map<string, string>();
  private refusedOnce = false;
  private readonly refusedListeners: (() => void)[] = [];

  constructor(store: KeyValueStore | null = defaultStore()) {
    this.store = store;
  }

  /** True once the store refused a write: what was set since lives only as long as this page. */
  get refused(): boolean {
    return this.refusedOnce;
  }

  /** `listener` runs once, at the first refused write (at once if that has happened). */
  onRefused(listener: () => void): void {
    if (this.refusedOnce) listener();
    else this.refusedListeners.push(listener);
  }

  /** The parsed JSON under `key` (the session's copy first), unvalidated; undefined when absent or corrupt. */
  read(key: string): unknown {
    let text: string | null | undefined = this.memory.get(key);
    if (text === undefined) {
      try {
        text = this.store?.getItem(PREFIX + key) ?? null;
      } catch {
        text = null;
      }
    }
    return text === null || text === undefined ? undefined : safeParse(text);
  }

  /** The stored value under `key` if it validates, else `fallback`. Never throws. */
  get<T>(key: string, validate: Validate<T>, fallback: T): T {
    const parsed = this.read(key);
    if (parsed === undefined) return fallback;
    try {
      const v = validate(parsed);
      return v === undefined ? fallback : v;
    } catch {
      return fallback;
    }
  }

  /** Stores `value` as JSON; returns false where the store refused (the value is kept for this session). */
  set(key: string, value: unknown): boolean {
    let text: string;
    try {
      text = JSON.stringify(value);
    } catch {
      return false;
    }
    try {
      if (this.store === null) throw new Error('no store');
      this.store.setItem(PREFIX + key, text);
      this.memory.delete(key);
      return true;
    } catch {
      this.memory.set(key, text);
      if (!this.refusedOnce) {
        this.refusedOnce = true;
        for (const l of this.refusedListeners.splice(0)) l();
      }
      return false;
    }
  }

  remove(key: string): void {
    this.memory.delete(key);
    try {
      this.store?.removeItem(PREFIX + key);
    } catch {
      // Nothing more to do: the in-memory copy is gone.
    }
  }
}

/** A validator that accepts one of a fixed list of strings. */
export function oneOf<T extends string>(choices: readonly T[]): Validate<T> {
  return (raw) =>
    typeof raw === 'string' && (choices as readonly string[]).includes(raw) ? (raw as T) : undefined;
}

/** The app's one storage instance. */
export const storage = new Storage();
