// The set-up controls of exam mode and the lecturers' sets: the parameter table's controls and one checkbox per
// exercise type, written from the state.
import type { ParamTable, ParamValues } from '../../services/params';
import { EXERCISE_IDS, exerciseType } from '../../quiz';
import { ParamControls } from '../kit/controls';
import { h } from '../kit/dom';
import { bi } from './common';
import { msg } from './messages';

function typeChecks(onChange: (ids: string[]) => void): {
  el: HTMLElement;
  set(selected: readonly string[]): void;
} {
  const boxes = EXERCISE_IDS.map((id) => h('input', { type: 'checkbox', value: id }));
  for (const box of boxes)
    box.addEventListener('change', () => onChange(boxes.filter((b) => b.checked).map((b) => b.value)));
  const el = h(
    'fieldset',
    { class: 'type-checks' },
    h('legend', {}, msg.t('types')),
    ...boxes.map((b) => {
      const t = exerciseType(b.value);
      return h('label', { class: 'check' }, b, ` ${t === undefined ? b.value : bi(t.title)}`);
    }),
  );
  return {
    el,
    set(selected) {
      for (const b of boxes) b.checked = selected.includes(b.value);
    },
  };
}

/** What the set-up dispatches: a parameter of the table, or the chosen types. */
type SetupAction<T> =
  { type: 'param'; key: keyof T & string; value: unknown } | { type: 'types'; ids: string[] };

/** The table's controls and the type checkboxes; `set` writes a state into both. */
export function setupControls<T extends ParamTable>(
  table: T,
  values: ParamValues<T> & { types: readonly string[] },
  dispatch: (a: SetupAction<T>) => void,
): { els: HTMLElement[]; set(s: ParamValues<T> & { types: readonly string[] }): void } {
  const controls = new ParamControls(
    table,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    values,
    (key, value) => dispatch({ type: 'param', key, value }),
  );
  const checks = typeChecks((ids) => dispatch({ type: 'types', ids }));
  checks.set(values.types);
  return {
    els: [controls.el, checks.el],
    set(s) {
      controls.set(s);
      checks.set(s.types);
    },
  };
}
