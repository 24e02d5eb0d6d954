// The exercise widget: a generated exercise from (type, level, seed) in the link, answer fields, checking with
// the wrong fields marked and the first wrong step of the worked solution pointed out, and progress.
import { choice, int, type ParamValues } from '../../services/params';
import { EXERCISE_IDS, exerciseType } from '../../quiz';
import { recordAttempt } from '../../quiz/progress';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { bi, ExerciseForm } from './form';
import { msg } from './messages';
import { loadProgress, saveProgress } from './store';

const firstId = EXERCISE_IDS[0] ?? 'bresenham-pixels';

export const params = {
  type: choice(EXERCISE_IDS, firstId, 'type'),
  level: int(1, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

type Params = ParamValues<typeof params>;

/** The next exercise number for "next exercise": a different seed, the same type and level. */
export function nextSeed(seed: number): number {
  return ((seed * 7919 + 104729) % 999999) + 1;
}

export function levelOf(v: number): 1 | 2 | 3 {
  return v <= 1 ? 1 : v >= 3 ? 3 : 2;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('answer'));
  const slot = h('div', { class: 'exercise-slot' });
  const checkBtn = h('button', { type: 'submit', class: 'primary' }, msg.t('check'));
  const solBtn = h(
    'button',
    { type: 'button', class: 'secondary', 'aria-expanded': 'false' },
    msg.t('showSolution'),
  );
  const nextBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('next'));
  const form = h(
    'form',
    { class: 'answer-form', novalidate: true },
    slot,
    h('div', { class: 'button-row' }, checkBtn, solBtn, nextBtn),
  );
  const resultSlot = h('div');
  let current: ExerciseForm | null = null;

  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => {
      p = { ...p, [key]: params[key].coerce(value as never) };
      ctx.setParams(p);
      build();
    },
    (_k, c) => {
      const t = exerciseType(c);
      return t === undefined ? c : bi(t.title);
    },
  );

  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      h('div', { class: 'widget-side' }, controls.el),
      h('div', { class: 'widget-figure' }, form, resultSlot),
    ),
    message.el,
    live.el,
  );

  function build(): void {
    const type = exerciseType(p.type);
    const ex = message.guard(() => type?.generate(p.seed, levelOf(p.level)));
    current = ex === undefined ? null : new ExerciseForm(ex);
    if (current === null) {
      slot.replaceChildren();
      resultSlot.replaceChildren();
      return;
    }
    replace(slot, current.el);
    replace(resultSlot, current.result, current.solutionBox);
    syncSolutionButton();
    live.say(bi(current.ex.question));
  }

  function syncSolutionButton(): void {
    const all = current !== null && current.shown === current.ex.solution.length;
    solBtn.textContent = all ? msg.t('hideSolution') : msg.t('showSolution');
    solBtn.setAttribute('aria-expanded', String(all));
  }

  function reveal(k: number): void {
    if (current === null) return;
    const shown = current.reveal(k);
    syncSolutionButton();
    live.say(msg.t('stepsShown', { k: shown, n: current.ex.solution.length }));
  }

  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (current === null) return;
    const res = current.check();
    saveProgress(recordAttempt(loadProgress(), current.ex.type, res.score, current.ex.level, Date.now()));
    const pct = Math.round(res.score * 100);
    live.say(
      res.correct
        ? msg.t('allRight')
        : `${msg.t('score', { pct })}${res.firstWrongStep !== null ? ` ${msg.t('firstWrong', { k: res.firstWrongStep + 1 })}` : ''}`,
    );
  });
  solBtn.addEventListener('click', () =>
    reveal(
      current !== null && current.shown === current.ex.solution.length
        ? 0
        : (current?.ex.solution.length ?? 0),
    ),
  );
  nextBtn.addEventListener('click', () => {
    p = { ...p, seed: nextSeed(p.seed) };
    controls.set(p);
    ctx.setParams(p);
    build();
  });

  build();
  return {
    // Presenter keys walk through the worked solution one step at a time.
    step: (d) => reveal((current?.shown ?? 0) + d),
    reset: () => reveal(0),
    destroy: () => live.destroy(),
  };
}

export const exerciseWidget = defineWidget({ params, mount });

/** For the overview: a link to practise one type at a level. */
export function exerciseHash(type: string, level = 1, seed = 1): string {
  const q = new URLSearchParams();
  if (type !== firstId) q.set('type', type);
  if (level !== 1) q.set('level', String(level));
  if (seed !== 1) q.set('seed', String(seed));
  const s = q.toString();
  return `#/practice/exercise${s === '' ? '' : `?${s}`}`;
}
