// The practice widgets' progress, read and written through the app's guarded storage, so that nothing is lost:
// a record of another version stays untouched, and entries of exercise types this build does not know stay.
import { storage as appStorage, type Storage } from '../../services/storage';
import { EXERCISE_IDS } from '../../quiz';
import { emptyProgress, type Progress } from '../../quiz/progress';
import { readProgress } from '../../quiz/progress-import';
import { noteOnce } from '../../services/notify';
import { shellMsg } from '../../services/messages';
import { msg } from './messages';

const KEY = 'progress';

interface ProgressStore {
  load(): Progress;
  /** Writes `p`; false when it is kept only for this page (storage refused, or a foreign record is stored). */
  save(p: Progress): boolean;
  /** Deletes all progress this build can read (a foreign record stays). */
  reset(): boolean;
  /** The version of a stored record this build cannot read, which it therefore leaves alone. */
  foreignVersion(): string | null;
}

export function progressStore(storage: Storage, ids: readonly string[] = EXERCISE_IDS): ProgressStore {
  // While a foreign record is stored, this page's progress lives here and the stored one is not touched.
  let session: Progress | null = null;
  const foreign = (): string | null => {
    const r = readProgress(storage.read(KEY), ids);
    return r.kind === 'foreign' ? r.version : null;
  };
  return {
    load() {
      if (foreign() !== null) return session ?? emptyProgress();
      const r = readProgress(storage.read(KEY), ids);
      return r.kind === 'ok' ? r.progress : emptyProgress();
    },
    save(p) {
      if (foreign() !== null) {
        session = p;
        return false;
      }
      return storage.set(KEY, withUnknownKept(p, storage.read(KEY), ids));
    },
    reset() {
      if (foreign() !== null) {
        session = null;
        return false;
      }
      return storage.set(KEY, emptyProgress());
    },
    foreignVersion: foreign,
  };
}

/**
 * `p` plus the stored entries of ids this build does not know: another tab on a newer build (more exercise
 * types) keeps its progress when this one saves.
 */
function withUnknownKept(p: Progress, stored: unknown, ids: readonly string[]): unknown {
  if (typeof stored !== 'object' || stored === null) return p;
  const skills = (stored as { skills?: unknown }).skills;
  if (typeof skills !== 'object' || skills === null || Array.isArray(skills)) return p;
  const extra = Object.entries(skills).filter(([id]) => !ids.includes(id) && !Object.hasOwn(p.skills, id));
  if (extra.length === 0) return p;
  return { ...p, skills: { ...Object.fromEntries(extra), ...p.skills } };
}

const store = progressStore(appStorage);

/** The app's own store says once, in the shell's notices, that a foreign record is left alone. */
function noteForeign(): void {
  const v = store.foreignVersion();
  if (v === null) return;
  noteOnce({
    id: 'progress-foreign',
    text: msg.t('foreignStored', { v }),
    link: { href: '#/practice/overview', text: shellMsg.t('exportProgressLink') },
  });
}

export function loadProgress(): Progress {
  noteForeign();
  return store.load();
}

export function saveProgress(p: Progress): boolean {
  return store.save(p);
}

export function resetProgress(): boolean {
  return store.reset();
}

export function foreignProgressVersion(): string | null {
  return store.foreignVersion();
}
