// Progress per exercise type: a small versioned record, pure functions to update and summarise it, and a
// validator that turns anything read from storage or an imported file into a valid record (or nothing).

export interface SkillRecord {
  attempts: number;
  correct: number;
  /** Score (0…1) of the latest check. */
  last: number;
  /** Highest level answered fully right. */
  bestLevel: number;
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
    };
  }
  return { version: 1, skills };
}

/** The record after one checked answer. */
export function recordAttempt(p: Progress, id: string, score: number, level: number): Progress {
  const old = Object.hasOwn(p.skills, id) ? p.skills[id] : undefined;
  const right = score >= 1;
  const next: SkillRecord = {
    attempts: (old?.attempts ?? 0) + 1,
    correct: (old?.correct ?? 0) + (right ? 1 : 0),
    last: Math.max(0, Math.min(1, score)),
    bestLevel: right ? Math.max(old?.bestLevel ?? 0, level) : (old?.bestLevel ?? 0),
  };
  return { version: 1, skills: { ...p.skills, [id]: next } };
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
