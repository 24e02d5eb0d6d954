// The exercise widget's model: (type, level, seed) in the link, the answers typed, the answers last checked and
// the solution steps shown in the state; derive generates the exercise and marks the checked answers.
import { choice, int, type ParamValues } from '../../services/params';
import { EXERCISE_IDS, exerciseType, type Exercise } from '../../quiz';
import { plainText } from '../../quiz/subscripts';
import type { WidgetModel } from '../kit/runtime';
import { bi, levelOf, marking, nextSeed, type Marking } from './common';
import { msg } from './messages';

const firstId = EXERCISE_IDS[0] ?? 'bresenham-pixels';

export const params = {
  type: choice(EXERCISE_IDS, firstId, 'type'),
  level: int(1, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

export type Params = ParamValues<typeof params>;

export interface State extends Params {
  /** What is typed into the fields, by field id. */
  answers: Readonly<Record<string, string>>;
  /** The answers as they were when "Check" was pressed; null before a check (and after a new exercise). */
  checked: Readonly<Record<string, string>> | null;
  /** Solution steps shown (0: the solution is hidden). */
  shown: number;
}

export type Action =
  | { type: 'param'; key: keyof Params; value: unknown }
  | { type: 'next' }
  | { type: 'answer'; id: string; value: string }
  | { type: 'check' }
  | { type: 'reveal'; k: number }
  | { type: 'toggleSolution' };

// The generators are pure and a little costly: keep the last exercise (every keystroke derives again).
let last: { key: string; ex: Exercise } | null = null;

/** The exercise of a state (RangeError from a generator becomes the widget's message). */
export function exerciseOf(p: Pick<Params, 'type' | 'level' | 'seed'>): Exercise {
  const key = `${p.type}/${p.level}/${p.seed}`;
  if (last?.key === key) return last.ex;
  const t = exerciseType(p.type);
  if (t === undefined) throw new RangeError(`unknown exercise type ${p.type}`);
  const ex = t.generate(p.seed, levelOf(p.level));
  last = { key, ex };
  return ex;
}

function fresh(p: Params): State {
  return { ...p, answers: {}, checked: null, shown: 0 };
}

function stepsOf(s: State): number {
  try {
    return exerciseOf(s).solution.length;
  } catch {
    return 0;
  }
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'param': {
      const value = params[a.key].coerce(a.value as never);
      return params[a.key].equals(value as never, s[a.key] as never)
        ? s
        : fresh({ ...toParams(s), [a.key]: value });
    }
    case 'next':
      return fresh({ ...toParams(s), seed: nextSeed(s.seed) });
    case 'answer':
      return s.answers[a.id] === a.value ? s : { ...s, answers: { ...s.answers, [a.id]: a.value } };
    case 'check':
      return { ...s, checked: { ...s.answers } };
    case 'reveal': {
      const shown = Math.max(0, Math.min(stepsOf(s), Math.round(a.k)));
      return shown === s.shown ? s : { ...s, shown };
    }
    case 'toggleSolution': {
      const n = stepsOf(s);
      return { ...s, shown: s.shown === n ? 0 : n };
    }
  }
}

function toParams(s: State): Params {
  return { type: s.type, level: s.level, seed: s.seed };
}

export interface View {
  ex: Exercise;
  /** Which exercise this is: the view builds a new form only when it changes. */
  key: string;
  marking: Marking | null;
  shown: number;
  total: number;
  allShown: boolean;
  say: string;
}

export function derive(s: State): View {
  const ex = exerciseOf(s);
  const m = s.checked === null ? null : marking(ex, s.checked);
  const total = ex.solution.length;
  const shown = Math.min(s.shown, total);
  let say = plainText(bi(ex.question));
  if (m !== null) {
    const pct = Math.round(m.result.score * 100);
    say = m.result.correct
      ? msg.t('allRight')
      : `${msg.t('score', { pct })}${m.firstWrong === null ? '' : ` ${msg.t('firstWrong', { k: m.firstWrong.n })}`}`;
  } else if (shown > 0) say = msg.t('stepsShown', { k: shown, n: total });
  return {
    ex,
    key: `${s.type}/${s.level}/${s.seed}`,
    marking: m,
    shown,
    total,
    allShown: shown === total,
    say,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (v) => fresh(v),
  reduce,
  toParams,
  derive,
  // Presenter keys walk through the worked solution one step at a time.
  presenter: {
    step: (s, d) => ({ type: 'reveal', k: s.shown + d }),
    reset: () => ({ type: 'reveal', k: 0 }),
  },
};

/** For the overview: a link to practise one type at a level. */
export function exerciseHash(type: string, level = 1, seed = 1): string {
  const q = new URLSearchParams();
  if (type !== firstId) q.set('type', type);
  if (level !== 1) q.set('level', String(level));
  if (seed !== 1) q.set('seed', String(seed));
  const s = q.toString();
  return `#/practice/exercise${s === '' ? '' : `?${s}`}`;
}
