// The lecturers' sets: N variants of the chosen exercise types (the link's types, variants, level and seed),
// for the Moodle export and the printed worksheet; also the type list and the set maker exam mode shares.
import { custom, int, type ParamValues } from '../../services/params';
import { EXERCISE_IDS, exerciseType, type Exercise } from '../../quiz';
import type { WidgetModel } from '../kit/runtime';
import { bi, levelOf } from './common';
import { msg } from './messages';

/** A list of exercise ids in a link ("colour-rgb-hsv,scanline-aet"); only known ids pass. */
export const typeList = custom<string[], 'types'>([...EXERCISE_IDS], 'types', {
  parse(text) {
    const ids = text.split(',').filter((t) => t !== '');
    if (ids.length === 0 || ids.length > EXERCISE_IDS.length || !ids.every((t) => EXERCISE_IDS.includes(t))) {
      return { ok: false, reason: 'unknown exercise type' };
    }
    return { ok: true, value: EXERCISE_IDS.filter((t) => ids.includes(t)) };
  },
  format: (v) => v.join(','),
  equals: (a, b) => a.join(',') === b.join(','),
  // Known ids only, in the lecture's order (the checkboxes may give none: the widget says so).
  coerce: (v) => EXERCISE_IDS.filter((t) => v.includes(t)),
});

/** The exercises of a set: `count` of them, cycling through the types, seeds counting up from `seed`. */
function makeSet(types: readonly string[], count: number, level: number, seed: number): Exercise[] {
  const out: Exercise[] = [];
  for (let i = 0; i < count && types.length > 0; i++) {
    const t = exerciseType(types[i % types.length] ?? '');
    if (t !== undefined) out.push(t.generate(seed + i, levelOf(level)));
  }
  return out;
}

export const params = {
  types: typeList,
  // One of each type by default: the whole catalogue three times over (87 exercises) is no worksheet.
  variants: int(1, 1, 20, 'variants'),
  level: int(2, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action = { type: 'param'; key: keyof Params; value: unknown } | { type: 'types'; ids: string[] };

export function reduce(s: State, a: Action): State {
  const key = a.type === 'types' ? 'types' : a.key;
  const value = params[key].coerce((a.type === 'types' ? a.ids : a.value) as never);
  return params[key].equals(value as never, s[key] as never) ? s : { ...s, [key]: value };
}

export interface View {
  exercises: Exercise[];
  /** What the Moodle file holds (said beside the download button, not printed). */
  moodleNote: string;
}

export function derive(s: State): View {
  // An empty choice is the widget's message (no set to show).
  if (s.types.length === 0) throw new RangeError(msg.t('noTypes'));
  const exercises = makeSet(s.types, s.types.length * s.variants, s.level, s.seed);
  const types = [...new Set(exercises.map((ex) => bi(ex.title)))].join('; ');
  return { exercises, moodleNote: msg.t('moodleHolds', { n: exercises.length, types }) };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (v) => v,
  reduce,
  toParams: (s) => s,
  derive,
};
