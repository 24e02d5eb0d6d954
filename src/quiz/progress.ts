// Progress per exercise type: a small versioned record, pure functions to update and summarise it, and a
// validator that turns anything read from storage or an imported file into a valid record (or nothing).

export interface SkillRecord {
  attempts: number;
  correct: number;
  /** Score (0…1) of the latest check. */
  last: number;
  /** Highest level answered fully right. */
  bestLevel: number;
  // The spaced-repetition schedule (optional: records written before it have none and still read).
  /** When (ms since the epoch) it was last answered fully right. */
  lastRight?: number;
  /** When it was last answered wrong or only partly right. */
  lastWrong?: number;
  /** How often in a row it was answered right (0 after a wrong answer). */
  streak?: number;
  /** The level of the latest fully right answer. */
  passedLevel?: number;
}

export interface Progress {
  version: 1;
  skills: Record<string, SkillRecord>;
}

export function emptyProgress(): Progress {
  return { version: 1, skills: {} };
}

const nonNeg = (v: unknown, max: number): number | undefined =>
  typeof v === 'number' && Number.isFinite(v) && v >= 0 && v <= max ? v : undefined;

/**
 * Validates stored or imported data against the known exercise ids. Unknown ids and malformed entries are
 * dropped; a wrong version or shape gives undefined (the caller falls back to an empty record).
 */
export function validateProgress(raw: unknown, knownIds: readonly string[]): Progress | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const r = raw as { version?: unknown; skills?: unknown };
  if (r.version !== 1 || typeof r.skills !== 'object' || r.skills === null) return undefined;
  const skills: Record<string, SkillRecord> = {};
  const src = r.skills as Record<string, unknown>;
  for (const id of knownIds) {
    if (!Object.hasOwn(src, id)) continue;
    const e = src[id] as Partial<Record<keyof SkillRecord, unknown>> | null;
    if (typeof e !== 'object' || e === null) continue;
    const attempts = nonNeg(e.attempts, 1e9);
    const correct = nonNeg(e.correct, 1e9);
    const last = nonNeg(e.last, 1);
    const bestLevel = nonNeg(e.bestLevel, 3);
    if (
      attempts === undefined ||
      correct === undefined ||
      last === undefined ||
      bestLevel === undefined ||
      correct > attempts
    )
      continue;
    skills[id] = {
      attempts: Math.floor(attempts),
      correct: Math.floor(correct),
      last,
      bestLevel: Math.floor(bestLevel),
      ...readSchedule(e),
    };
  }
  return { version: 1, skills };
}

/** The schedule fields of a stored entry that are valid; invalid ones are left out (the entry stays). */
function readSchedule(e: Partial<Record<keyof SkillRecord, unknown>>): Partial<SkillRecord> {
  const out: Partial<SkillRecord> = {};
  const lastRight = nonNeg(e.lastRight, 1e15);
  const lastWrong = nonNeg(e.lastWrong, 1e15);
  const streak = nonNeg(e.streak, 1e9);
  const passedLevel = nonNeg(e.passedLevel, 3);
  if (lastRight !== undefined) out.lastRight = lastRight;
  if (lastWrong !== undefined) out.lastWrong = lastWrong;
  if (streak !== undefined) out.streak = Math.floor(streak);
  if (passedLevel !== undefined && passedLevel >= 1) out.passedLevel = Math.floor(passedLevel);
  return out;
}

/**
 * The record after one checked answer. With `now` (ms since the epoch) the record also keeps the schedule:
 * when it was last right or wrong, the run of right answers, the level last passed.
 */
export function recordAttempt(p: Progress, id: string, score: number, level: number, now?: number): Progress {
  const old = Object.hasOwn(p.skills, id) ? p.skills[id] : undefined;
  const right = score >= 1;
  const next: SkillRecord = {
    ...old,
    attempts: (old?.attempts ?? 0) + 1,
    correct: (old?.correct ?? 0) + (right ? 1 : 0),
    last: Math.max(0, Math.min(1, score)),
    bestLevel: right ? Math.max(old?.bestLevel ?? 0, level) : (old?.bestLevel ?? 0),
  };
  if (now !== undefined && Number.isFinite(now) && now >= 0) {
    if (right) {
      next.lastRight = now;
      next.streak = (old?.streak ?? 0) + 1;
      next.passedLevel = Math.max(1, Math.min(3, Math.floor(level)));
    } else {
      next.lastWrong = now;
      next.streak = 0;
    }
  }
  return { version: 1, skills: { ...p.skills, [id]: next } };
}

// ------------------------------------------------------------------------------------ spaced repetition

export const DAY_MS = 86_400_000;

/** Days until a type answered right `streak` times in a row is due again (a Leitner-style doubling). */
const INTERVAL_DAYS: readonly number[] = [0, 1, 3, 7, 16, 35];

/**
 * When the type is due (ms since the epoch): at once after a wrong or partly right answer (the latest
 * attempt was not right), else the last right answer plus the interval of its run of right answers. A record
 * from before the schedule counts as answered long ago (due). Undefined for a type never tried.
 */
export function dueAt(s: SkillRecord | undefined): number | undefined {
  if (s === undefined || s.attempts === 0) return undefined;
  const wrongLast = s.last < 1 || (s.lastWrong !== undefined && (s.lastRight ?? -1) < s.lastWrong);
  if (wrongLast) return s.lastWrong ?? 0;
  const streak = Math.max(1, s.streak ?? 1);
  const days = INTERVAL_DAYS[Math.min(streak, INTERVAL_DAYS.length - 1)] ?? 1;
  return (s.lastRight ?? 0) + days * DAY_MS;
}

export interface Due {
  id: string;
  /** Level to practise: the level last passed (1 when never passed). */
  level: number;
  /** 'wrong': the latest answer was not right; 'review': right long enough ago; 'new'; 'later': not yet due. */
  reason: 'wrong' | 'review' | 'new' | 'later';
  dueAt: number | undefined;
}

function dueEntry(p: Progress, id: string, now: number): Due {
  const s = Object.hasOwn(p.skills, id) ? p.skills[id] : undefined;
  const at = dueAt(s);
  const level = s?.passedLevel ?? (s !== undefined && s.bestLevel >= 1 ? s.bestLevel : 1);
  if (s === undefined || at === undefined) return { id, level: 1, reason: 'new', dueAt: undefined };
  const wrong = s.last < 1 || (s.lastWrong !== undefined && (s.lastRight ?? -1) < s.lastWrong);
  return { id, level, reason: wrong ? 'wrong' : at <= now ? 'review' : 'later', dueAt: at };
}

/**
 * Every type in the order to practise it: first those answered wrong (the most recent first: the mistake is
 * fresh), then reviews that are due (the most overdue first), then new types (in the given order), then the
 * rest by when they fall due.
 */
export function schedule(p: Progress, ids: readonly string[], now: number): Due[] {
  const rank = { wrong: 0, review: 1, new: 2, later: 3 } as const;
  return ids
    .map((id, i) => ({ d: dueEntry(p, id, now), i }))
    .sort((a, b) => {
      const r = rank[a.d.reason] - rank[b.d.reason];
      if (r !== 0) return r;
      const ta = a.d.dueAt ?? 0;
      const tb = b.d.dueAt ?? 0;
      if (a.d.reason === 'wrong' && ta !== tb) return tb - ta;
      if (a.d.reason !== 'new' && ta !== tb) return ta - tb;
      return a.i - b.i;
    })
    .map((e) => e.d);
}

/** The type to practise next and at which level (undefined only for an empty list). */
export function suggestDue(p: Progress, ids: readonly string[], now: number): Due | undefined {
  return schedule(p, ids, now)[0];
}

/** Per chapter, how many of its types are due today (answered wrong, or a review due by the end of `now`'s day). */
export function dueToday(
  p: Progress,
  chapterOf: ReadonlyArray<{ id: string; chapter: string }>,
  now: number,
): Record<string, number> {
  const out: Record<string, number> = {};
  // The end of today in UTC: a pure function knows no time zone.
  const endOfDay = Math.floor(now / DAY_MS) * DAY_MS + DAY_MS;
  for (const { id, chapter } of chapterOf) {
    out[chapter] ??= 0;
    const d = dueEntry(p, id, now);
    if (d.reason === 'wrong' || (d.dueAt !== undefined && d.dueAt < endOfDay)) out[chapter] += 1;
  }
  return out;
}

export interface SkillSummary {
  id: string;
  attempts: number;
  rate: number | null;
  status: 'new' | 'weak' | 'practising' | 'strong';
}

/** What is practised, what is weak. Strong: at least 3 attempts with 80 % right and the last one right. */
export function summarise(p: Progress, ids: readonly string[]): SkillSummary[] {
  return ids.map((id) => {
    const s = Object.hasOwn(p.skills, id) ? p.skills[id] : undefined;
    if (s === undefined || s.attempts === 0) return { id, attempts: 0, rate: null, status: 'new' as const };
    const rate = s.correct / s.attempts;
    const status =
      s.attempts >= 3 && rate >= 0.8 && s.last >= 1 ? 'strong' : rate < 0.5 ? 'weak' : 'practising';
    return { id, attempts: s.attempts, rate, status };
  });
}

/** The next exercise to suggest: the weakest practised skill, else the first new one, else the least practised. */
export function suggest(p: Progress, ids: readonly string[]): string | undefined {
  const sum = summarise(p, ids);
  const weak = sum.filter((s) => s.status === 'weak').sort((a, b) => (a.rate ?? 0) - (b.rate ?? 0))[0];
  if (weak !== undefined) return weak.id;
  const fresh = sum.find((s) => s.status === 'new');
  if (fresh !== undefined) return fresh.id;
  return [...sum].sort((a, b) => a.attempts - b.attempts)[0]?.id;
}
