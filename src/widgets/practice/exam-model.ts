// Exam mode's model: the link's set-up (types, count, minutes, level, seed), then the phase (set-up, running,
// handed in), the deadline, the clock's last reading and the answers per exercise; derive draws the exam and,
// once handed in, marks it. The view's timer only dispatches ticks.
import { int, type ParamValues } from '../../services/params';
import { exerciseType, EXERCISE_TYPES, type Exercise } from '../../quiz';
import { rand } from '../../quiz/random';
import type { WidgetModel } from '../kit/runtime';
import { levelOf, marking, type Marking } from './common';
import { msg } from './messages';
import { typeList } from './sets-model';

export const params = {
  types: typeList,
  count: int(5, 2, 12, 'count'),
  minutes: int(20, 5, 120, 'minutes'),
  level: int(2, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

export type Params = ParamValues<typeof params>;

/**
 * The types of an exam of `count` exercises, drawn at random from the seed and spread over the chapters: each
 * round visits the chosen chapters in a shuffled order and takes one type of each not yet taken in it (a mixed
 * exam of two exercises is two chapters, not the first two types of the list).
 */
export function examTypes(types: readonly string[], count: number, seed: number): string[] {
  const r = rand(seed * 31 + 7);
  const byChapter = new Map<string, string[]>();
  for (const t of EXERCISE_TYPES)
    if (types.includes(t.id)) byChapter.set(t.chapter, [...(byChapter.get(t.chapter) ?? []), t.id]);
  const left = new Map([...byChapter].map(([c, ids]) => [c, [...ids]]));
  const out: string[] = [];
  while (out.length < count && byChapter.size > 0) {
    const chapters = shuffle([...byChapter.keys()], r);
    for (const c of chapters) {
      if (out.length === count) break;
      let pool = left.get(c) ?? [];
      if (pool.length === 0) pool = [...(byChapter.get(c) ?? [])];
      const i = r.int(0, pool.length - 1);
      out.push(pool[i] ?? '');
      left.set(
        c,
        pool.filter((_, k) => k !== i),
      );
    }
  }
  return out;
}

function shuffle<T>(items: T[], r: ReturnType<typeof rand>): T[] {
  for (let i = items.length - 1; i > 0; i--) {
    const j = r.int(0, i);
    [items[i], items[j]] = [items[j] as T, items[i] as T];
  }
  return items;
}

/** The exercises of an exam: the drawn types, seeds counting up from the link's seed. */
function makeExam(p: Pick<Params, 'types' | 'count' | 'level' | 'seed'>): Exercise[] {
  return examTypes(p.types, p.count, p.seed).flatMap((id, i) => {
    const t = exerciseType(id);
    return t === undefined ? [] : [t.generate(p.seed + i, levelOf(p.level))];
  });
}

export interface State extends Params {
  phase: 'setup' | 'running' | 'done';
  /** When the time is up (ms since the epoch), set at the start. */
  deadline: number;
  /** The clock's last reading (a tick, the start, the hand-in). */
  now: number;
  timeUp: boolean;
  /** Per exercise, what is typed into its fields. */
  answers: ReadonlyArray<Readonly<Record<string, string>>>;
}

export type Action =
  | { type: 'param'; key: keyof Params; value: unknown }
  | { type: 'types'; ids: string[] }
  | { type: 'start'; now: number }
  | { type: 'tick'; now: number }
  | { type: 'answer'; index: number; id: string; value: string }
  | { type: 'finish'; now: number };

function init(v: Params): State {
  return { ...v, phase: 'setup', deadline: 0, now: 0, timeUp: false, answers: [] };
}

function setParam(s: State, key: keyof Params, raw: unknown): State {
  if (s.phase === 'running') return s;
  const value = params[key].coerce(raw as never);
  return params[key].equals(value as never, s[key] as never) ? s : { ...s, [key]: value };
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'param':
      return setParam(s, a.key, a.value);
    case 'types':
      return setParam(s, 'types', a.ids);
    case 'start':
      if (s.phase === 'running' || s.types.length === 0) return s;
      return {
        ...s,
        phase: 'running',
        deadline: a.now + s.minutes * 60_000,
        now: a.now,
        timeUp: false,
        answers: [],
      };
    case 'tick':
      if (s.phase !== 'running') return s;
      if (a.now >= s.deadline) return { ...s, phase: 'done', now: s.deadline, timeUp: true };
      return { ...s, now: a.now };
    case 'answer': {
      if (s.phase !== 'running') return s;
      const answers = [...s.answers];
      answers[a.index] = { ...(answers[a.index] ?? {}), [a.id]: a.value };
      return { ...s, answers };
    }
    case 'finish':
      return s.phase !== 'running' ? s : { ...s, phase: 'done', now: Math.min(a.now, s.deadline) };
  }
}

function toParams(s: State): Params {
  return { types: s.types, count: s.count, minutes: s.minutes, level: s.level, seed: s.seed };
}

export interface View {
  intro: string;
  /** The exam's exercises (none in the set-up). */
  exercises: Exercise[];
  /** Which exam this is: the view builds its forms only when it changes. */
  key: string;
  /** Per exercise, its marking once handed in. */
  markings: Marking[] | null;
  /** Seconds left, stopped at the hand-in. */
  left: number;
  clock: string;
  summary: string;
  problem: string | null;
}

let last: { key: string; exercises: Exercise[] } | null = null;

function exercisesOf(s: State): { key: string; exercises: Exercise[] } {
  const key = `${s.types.join(',')}/${s.count}/${s.level}/${s.seed}/${s.deadline}`;
  if (last?.key !== key) last = { key, exercises: makeExam(s) };
  return last;
}

const clockText = (left: number): string => `${Math.floor(left / 60)}:${String(left % 60).padStart(2, '0')}`;

export function derive(s: State): View {
  const intro = msg.t('examIntro', { count: s.count, minutes: s.minutes });
  const problem = s.phase === 'setup' && s.types.length === 0 ? msg.t('noTypes') : null;
  const left = Math.max(0, Math.round((s.deadline - s.now) / 1000));
  if (s.phase === 'setup')
    return { intro, exercises: [], key: '', markings: null, left: 0, clock: '', summary: '', problem };
  const { key, exercises } = exercisesOf(s);
  if (s.phase === 'running')
    return {
      intro,
      exercises,
      key,
      markings: null,
      left,
      clock: msg.t('timeLeft', { time: clockText(left) }),
      summary: '',
      problem,
    };
  const markings = exercises.map((ex, i) => marking(ex, s.answers[i] ?? {}));
  const pts = markings.reduce((a, m) => a + m.result.score, 0);
  const max = exercises.length;
  const done = msg.t('examDone', {
    pts: Math.round(pts * 10) / 10,
    max,
    pct: Math.round((100 * pts) / Math.max(1, max)),
  });
  return {
    intro,
    exercises,
    key,
    markings,
    left,
    clock: msg.t('handedIn', { time: clockText(left) }),
    summary: s.timeUp ? `${msg.t('timeUp')} ${done}` : done,
    problem,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams,
  derive,
};
