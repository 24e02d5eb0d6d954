// The progress overview's model: the progress as read from storage (the view reads and writes it, the model
// only decides), an import waiting for "merge or replace", and the notes shown; derive gives the table, the
// suggestion and what is due today.
import type { ImportPlan } from '../../quiz/progress-import';
import { decideImport, mergeProgress } from '../../quiz/progress-import';
import { EXERCISE_IDS, EXERCISE_TYPES } from '../../quiz';
import {
  dueToday,
  emptyProgress,
  suggestDue,
  summarise,
  type Due,
  type Progress,
  type SkillSummary,
} from '../../quiz/progress';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const params = {} as const;

type Key = Parameters<typeof msg.t>[0];
/** A text of the catalogue with its values (kept as a key, so a language switch shows it in the new language). */
export interface Note {
  key: Key;
  vars?: Readonly<Record<string, string | number>>;
}

export interface State {
  progress: Progress;
  /** The clock the schedule is read at (set when the progress is read). */
  now: number;
  /** Where progress is kept only for this page: the version of a foreign record stored, or storage refusing. */
  kept: { foreign: string | null; refused: boolean };
  /** An import that could replace progress with less, waiting for the user's choice. */
  ask: { theirs: Progress; skipped: number; plan: ImportPlan } | null;
  info: Note | null;
  error: Note | null;
}

export type Action =
  | { type: 'loaded'; progress: Progress; now: number; kept: State['kept'] }
  /** A progress file read (parsed JSON; undefined for a file that was too large or not JSON). */
  | { type: 'file'; raw: unknown }
  | { type: 'merge' }
  | { type: 'replace' }
  | { type: 'cancel' };

export function init(): State {
  return {
    progress: emptyProgress(),
    now: 0,
    kept: { foreign: null, refused: false },
    ask: null,
    info: null,
    error: null,
  };
}

const typesIn = (p: Progress): number => Object.keys(p.skills).length;

function readFile(s: State, raw: unknown): State {
  const cleared: State = { ...s, ask: null, info: null, error: null };
  const d = decideImport(s.progress, raw, EXERCISE_IDS);
  if (d.action === 'take')
    return { ...cleared, progress: d.progress, info: { key: 'imported', vars: { n: typesIn(d.progress) } } };
  if (d.action === 'ask') return { ...cleared, ask: { theirs: d.theirs, skipped: d.skipped, plan: d.plan } };
  if (d.read.kind === 'empty')
    return { ...cleared, info: { key: 'importEmpty', vars: { n: d.read.skipped } } };
  if (d.read.kind === 'foreign')
    return { ...cleared, error: { key: 'importForeign', vars: { v: d.read.version } } };
  return { ...cleared, error: { key: 'importFailed' } };
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'loaded':
      return { ...s, progress: a.progress, now: a.now, kept: a.kept };
    case 'file':
      return readFile(s, a.raw);
    case 'merge':
      if (s.ask === null) return s;
      return {
        ...s,
        progress: mergeProgress(s.progress, s.ask.theirs),
        ask: null,
        info: { key: 'merged', vars: { n: s.ask.plan.takenByMerge.length } },
      };
    case 'replace':
      if (s.ask === null) return s;
      return {
        ...s,
        progress: s.ask.theirs,
        ask: null,
        info: { key: 'imported', vars: { n: typesIn(s.ask.theirs) } },
      };
    case 'cancel':
      return s.ask === null ? s : { ...s, ask: null, info: { key: 'importCancelled' } };
  }
}

export interface View {
  rows: SkillSummary[];
  next: Due | undefined;
  due: Array<[chapter: string, count: number]>;
  say: string;
}

export function derive(s: State): View {
  const rows = summarise(s.progress, EXERCISE_IDS);
  return {
    rows,
    next: suggestDue(s.progress, EXERCISE_IDS, s.now),
    due: Object.entries(dueToday(s.progress, EXERCISE_TYPES, s.now)),
    say: msg.t('overviewSay', {
      n: rows.filter((r) => r.attempts > 0).length,
      strong: rows.filter((r) => r.status === 'strong').length,
      weak: rows.filter((r) => r.status === 'weak').length,
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams: () => ({}),
  derive,
};
