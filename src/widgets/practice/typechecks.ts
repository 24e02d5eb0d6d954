// The exercise-type checkboxes of exam mode and the lecturers' sets: one box per type, written from the state.
import { EXERCISE_IDS, exerciseType } from '../../quiz';
import { h } from '../kit/dom';
import { bi } from './common';
import { msg } from './messages';

export function typeChecks(onChange: (ids: string[]) => void): {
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
