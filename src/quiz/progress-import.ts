// Reading a progress file and combining it with the stored record: never replaces progress with less unasked.
import { validateProgress, type Progress, type SkillRecord } from './progress';

/** What an imported file (or a stored value) is, before anything is written. */
type ProgressRead =
  /** Not JSON, not the envelope `{ version, skills }`. */
  | { kind: 'unreadable' }
  /** The envelope of another version: not ours to read or to overwrite. */
  | { kind: 'foreign'; version: string }
  /** The right envelope but no entry this build can use (unknown ids, garbage entries, correct > attempts). */
  | { kind: 'empty'; skipped: number }
  | { kind: 'ok'; progress: Progress; skipped: number };

function envelope(raw: unknown): { version: unknown; skills: object } | undefined {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return undefined;
  const r = raw as { version?: unknown; skills?: unknown };
  if (!Object.hasOwn(r, 'version') || typeof r.skills !== 'object' || r.skills === null) return undefined;
  if (Array.isArray(r.skills)) return undefined;
  return { version: r.version, skills: r.skills };
}

/** Classifies parsed JSON as a progress record; `knownIds` are the exercise types of this build. */
export function readProgress(raw: unknown, knownIds: readonly string[]): ProgressRead {
  const env = envelope(raw);
  if (env === undefined) return { kind: 'unreadable' };
  if (env.version !== 1) {
    const v = env.version;
    return { kind: 'foreign', version: typeof v === 'number' || typeof v === 'string' ? String(v) : '?' };
  }
  const p = validateProgress(raw, knownIds);
  if (p === undefined) return { kind: 'unreadable' };
  const used = Object.keys(p.skills).length;
  const skipped = Object.keys(env.skills).length - used;
  return used === 0 ? { kind: 'empty', skipped } : { kind: 'ok', progress: p, skipped };
}

function skill(p: Progress, id: string): SkillRecord | undefined {
  return Object.hasOwn(p.skills, id) ? p.skills[id] : undefined;
}

/**
 * Both records in one: per exercise type the entry with more attempts, whole (a file is most often an
 * export of the same progress, earlier or later, so adding the counts would count attempts twice); on a
 * tie the stored one stays.
 */
export function mergeProgress(mine: Progress, theirs: Progress): Progress {
  const skills: Record<string, SkillRecord> = { ...mine.skills };
  for (const id of Object.keys(theirs.skills)) {
    const a = skill(mine, id);
    const b = skill(theirs, id);
    if (b !== undefined && (a === undefined || b.attempts > a.attempts)) skills[id] = b;
  }
  return { ...mine, version: 1, skills };
}

/** What an import would do: the types in the file, and which of the stored types replacing would lose or cut. */
export interface ImportPlan {
  /** The file's types with their attempts, in the order of `ids`. */
  inFile: { id: string; attempts: number }[];
  /** Stored types that replacing would drop or give fewer attempts. */
  lostByReplace: string[];
  /** Types whose entry merging would take from the file. */
  takenByMerge: string[];
}

export function planImport(mine: Progress, theirs: Progress, ids: readonly string[]): ImportPlan {
  const inFile: ImportPlan['inFile'] = [];
  const lostByReplace: string[] = [];
  const takenByMerge: string[] = [];
  for (const id of ids) {
    const a = skill(mine, id);
    const b = skill(theirs, id);
    if (b !== undefined) inFile.push({ id, attempts: b.attempts });
    if (a !== undefined && a.attempts > 0 && (b === undefined || b.attempts < a.attempts))
      lostByReplace.push(id);
    if (b !== undefined && (a === undefined || b.attempts > a.attempts)) takenByMerge.push(id);
  }
  return { inFile, lostByReplace, takenByMerge };
}

/** True when the record holds no attempt at all (importing over it loses nothing). */
function isBlank(p: Progress): boolean {
  return Object.values(p.skills).every((s) => s.attempts === 0);
}

/** What importing `raw` (parsed JSON) over `mine` does: nothing (and why), take the file, or ask first. */
type ImportDecision =
  | { action: 'none'; read: Exclude<ProgressRead, { kind: 'ok' }> }
  | { action: 'take'; progress: Progress }
  | { action: 'ask'; theirs: Progress; skipped: number; plan: ImportPlan };

export function decideImport(mine: Progress, raw: unknown, ids: readonly string[]): ImportDecision {
  const read = readProgress(raw, ids);
  if (read.kind !== 'ok') return { action: 'none', read };
  // Nothing stored to lose: the file is the progress.
  if (isBlank(mine)) return { action: 'take', progress: read.progress };
  return {
    action: 'ask',
    theirs: read.progress,
    skipped: read.skipped,
    plan: planImport(mine, read.progress, ids),
  };
}
