// The exercise widget: a generated exercise from (type, level, seed) in the link, answer fields, checking with
// the wrong fields marked and the first wrong step of the worked solution pointed out, and progress.
import './style.css';
import { exerciseType } from '../../quiz';
import { recordAttempt } from '../../quiz/progress';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { bi, marking } from './common';
import { exerciseOf, model, params, type Action, type State, type View } from './exercise-model';
import { ExerciseForm } from './form';
import { msg } from './messages';
import { loadProgress, saveProgress } from './store';

function controlsOf(io: ViewIO<State, Action>): ParamControls<typeof params> {
  return new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => io.dispatch({ type: 'param', key, value }),
    (_k, c) => {
      const t = exerciseType(c);
      return t === undefined ? c : bi(t.title);
    },
  );
}

/** Checks the typed answers and records the attempt in the stored progress. */
function check(io: ViewIO<State, Action>): void {
  io.dispatch({ type: 'check' });
  const s = io.state();
  let ex;
  try {
    ex = exerciseOf(s);
  } catch {
    return;
  }
  const m = marking(ex, s.answers);
  saveProgress(recordAttempt(loadProgress(), ex.type, m.result.score, ex.level, Date.now()));
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const controls = controlsOf(io);
  const slot = h('div', { class: 'exercise-slot' });
  const checkBtn = h('button', { type: 'submit', class: 'primary' }, msg.t('check'));
  const solBtn = h('button', { type: 'button', class: 'secondary', 'aria-expanded': 'false' });
  const nextBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('next'));
  const form = h(
    'form',
    { class: 'answer-form', novalidate: true },
    slot,
    h('div', { class: 'button-row' }, checkBtn, solBtn, nextBtn),
  );
  const resultSlot = h('div');
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    check(io);
  });
  solBtn.addEventListener('click', () => io.dispatch({ type: 'toggleSolution' }));
  nextBtn.addEventListener('click', () => io.dispatch({ type: 'next' }));
  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      h('div', { class: 'widget-side' }, controls.el),
      h('div', { class: 'widget-figure' }, form, resultSlot),
    ),
  );
  let current: { key: string; form: ExerciseForm } | null = null;

  return {
    render(v, s) {
      controls.set(s);
      if (current?.key !== v.key) {
        const f = new ExerciseForm(v.ex, (id, value) => io.dispatch({ type: 'answer', id, value }));
        current = { key: v.key, form: f };
        replace(slot, f.el);
        replace(resultSlot, f.result, f.solutionBox);
      }
      const f = current.form;
      f.setAnswers(s.answers);
      f.mark(v.marking);
      f.reveal(v.shown);
      solBtn.textContent = v.allShown ? msg.t('hideSolution') : msg.t('showSolution');
      solBtn.setAttribute('aria-expanded', String(v.allShown));
    },
    announce: (v) => v.say,
    fail() {
      current = null;
      slot.replaceChildren();
      resultSlot.replaceChildren();
    },
  };
}

export const exerciseWidget = defineModelWidget({ model, liveLabel: () => msg.t('answer'), view });
