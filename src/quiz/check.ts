// Checking answers: numbers with a tolerance (fractions like −1/2 accepted), choices, pixel sets; partial
// credit, the wrong fields marked, and the first wrong step of the worked solution named.
import type { Exercise, Field, Mistake } from './types';

/** Reads a number as a student types it: "0.5", "0,5", "−1/2", "-3", "1e-3", "2 1/2" is not accepted. */
export function parseNumber(text: string): number | null {
  const t = text.trim().replace(/[−–]/g, '-').replace(/\s+/g, '');
  if (t === '') return null;
  const frac = /^([-+]?\d+(?:[.,]\d+)?)\/([-+]?\d+(?:[.,]\d+)?)$/.exec(t);
  if (frac !== null) {
    const num = Number((frac[1] ?? '').replace(',', '.'));
    const den = Number((frac[2] ?? '').replace(',', '.'));
    return den === 0 || !Number.isFinite(num / den) ? null : num / den;
  }
  if (!/^[-+]?(\d+([.,]\d*)?|[.,]\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t.replace(',', '.'));
  return Number.isFinite(v) ? v : null;
}

/** Reads a pixel list: "(1,2) (2,3)" or "1 2; 2 3" or "1,2 2,3". Null where it is not a list of integer pairs. */
export function parsePixels(text: string): Array<[number, number]> | null {
  const nums = text.replace(/[−–]/g, '-').match(/-?\d+(\.\d+)?/g);
  if (nums === null) return text.trim() === '' ? [] : null;
  if (nums.length % 2 !== 0) return null;
  if (/[^\d\s,;()[\]{}.-]/.test(text.replace(/[−–]/g, '-'))) return null;
  const out: Array<[number, number]> = [];
  for (let i = 0; i < nums.length; i += 2) {
    const x = Number(nums[i]);
    const y = Number(nums[i + 1]);
    if (!Number.isInteger(x) || !Number.isInteger(y)) return null;
    out.push([x, y]);
  }
  return out;
}

export interface FieldResult {
  id: string;
  /** 0 … 1 */
  score: number;
  correct: boolean;
  /** The response could not be read at all. */
  unreadable: boolean;
  /** The solution step where this field first goes wrong (for a pixel list: the first missing pixel's step). */
  wrongStep: number | null;
}

export interface CheckResult {
  score: number;
  correct: boolean;
  fields: FieldResult[];
  /** The earliest solution step among the wrong fields, or null when all are right. */
  firstWrongStep: number | null;
}

function checkField(f: Field, response: string): FieldResult {
  const base = { id: f.id, unreadable: false };
  switch (f.kind) {
    case 'number': {
      const v = parseNumber(response);
      if (v === null)
        return { ...base, score: 0, correct: false, unreadable: response.trim() !== '', wrongStep: f.step };
      const ok = Math.abs(v - f.expected) <= f.tol;
      return { ...base, score: ok ? 1 : 0, correct: ok, wrongStep: ok ? null : f.step };
    }
    case 'choice': {
      const ok = response.trim() === String(f.expected);
      return { ...base, score: ok ? 1 : 0, correct: ok, wrongStep: ok ? null : f.step };
    }
    case 'pixels': {
      const given = parsePixels(response);
      if (given === null)
        return { ...base, score: 0, correct: false, unreadable: true, wrongStep: f.steps[0] ?? 0 };
      const key = (p: readonly [number, number]): string => `${p[0]},${p[1]}`;
      const want = new Set(f.expected.map(key));
      const got = new Set(given.map(key));
      let hits = 0;
      for (const k of got) if (want.has(k)) hits++;
      const score = hits / Math.max(want.size, got.size, 1);
      const ok = hits === want.size && got.size === want.size;
      // The first expected pixel (in trace order) that is missing points at its step.
      let wrongStep: number | null = null;
      if (!ok) {
        const missing = f.expected.findIndex((p) => !got.has(key(p)));
        wrongStep = missing >= 0 ? (f.steps[missing] ?? 0) : (f.steps[f.steps.length - 1] ?? 0);
      }
      return { ...base, score, correct: ok, wrongStep };
    }
  }
}

/** Checks every field of the exercise against `responses` (by field id). Never throws. */
export function checkExercise(ex: Exercise, responses: Readonly<Record<string, string>>): CheckResult {
  const fields = ex.fields.map((f) =>
    checkField(f, Object.hasOwn(responses, f.id) ? (responses[f.id] ?? '') : ''),
  );
  const score = fields.length === 0 ? 0 : fields.reduce((a, r) => a + r.score, 0) / fields.length;
  const wrong = fields.map((r) => r.wrongStep).filter((s): s is number => s !== null);
  const correct = fields.every((r) => r.correct);
  const slip = correct ? undefined : ex.mistakes?.find((m) => matches(ex, m, responses));
  return {
    score,
    correct,
    fields,
    firstWrongStep: slip !== undefined ? slip.step : wrong.length === 0 ? null : Math.min(...wrong),
  };
}

/** True when every field the mistake names was answered with the mistake's value (within the field's tolerance). */
function matches(ex: Exercise, m: Mistake, responses: Readonly<Record<string, string>>): boolean {
  return Object.entries(m.values).every(([id, want]) => {
    const f = ex.fields.find((x) => x.id === id);
    const v = parseNumber(Object.hasOwn(responses, id) ? (responses[id] ?? '') : '');
    return f !== undefined && f.kind === 'number' && v !== null && Math.abs(v - want) <= f.tol;
  });
}

/** The number a solution step is shown with (its list starts at the exercise's first step number). */
export function stepNumber(ex: Exercise, index: number): number {
  return index + (ex.firstStep ?? 1);
}

/** The expected answer written as a student would type it (for "show solution" and for tests). */
export function expectedText(f: Field): string {
  switch (f.kind) {
    case 'number':
      return String(Number(f.expected.toFixed(6)));
    case 'choice':
      return String(f.expected);
    case 'pixels':
      return f.expected.map(([x, y]) => `(${x},${y})`).join(' ');
  }
}
