// Exam mode: a timed set of exercises drawn from the seed across chapters, solutions hidden until handing in;
// the clock stops at the hand-in and says so.
import './style.css';
import { recordAttempt } from '../../quiz/progress';
import { h, replace } from '../kit/dom';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { model, params, type Action, type State, type View } from './exam-model';
import { ExerciseForm } from './form';
import { msg } from './messages';
import { loadProgress, saveProgress } from './store';
import { setupControls } from './typechecks';

/** Records every exercise of a handed-in exam in the stored progress. */
function record(v: View): void {
  let progress = loadProgress();
  v.exercises.forEach((ex, i) => {
    const score = v.markings?.[i]?.result.score ?? 0;
    progress = recordAttempt(progress, ex.type, score, ex.level, Date.now());
  });
  saveProgress(progress);
}

function setupPanel(io: ViewIO<State, Action>) {
  const controls = setupControls(params, io.state(), (a) => io.dispatch(a));
  const el = h('div', { class: 'widget-side' }, ...controls.els);
  return {
    el,
    render(s: State): void {
      controls.set(s);
      el.hidden = s.phase === 'running';
    },
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const setup = setupPanel(io);
  const intro = h('p', { class: 'lead exam-intro' });
  const startBtn = h('button', { type: 'button', class: 'primary' }, msg.t('start'));
  const finishBtn = h('button', { type: 'button', class: 'primary', hidden: true }, msg.t('finish'));
  const clock = h('p', { class: 'exam-clock', 'aria-live': 'off' });
  const list = h('div', { class: 'exam-list' });
  const summary = h('p', { class: 'exam-summary', role: 'status' });
  let forms: ExerciseForm[] = [];
  let built = '';
  let timer: ReturnType<typeof setInterval> | null = null;
  let recorded = '';

  /** Dispatches `a`; an exam that it hands in is recorded once. */
  const send = (a: Action): void => {
    io.dispatch(a);
    const s = io.state();
    const d = s.phase === 'done' ? model.derive(s) : null;
    if (d !== null && d.key !== recorded) {
      recorded = d.key;
      record(d);
    }
  };
  const stopTimer = (): void => {
    if (timer !== null) clearInterval(timer);
    timer = null;
  };
  startBtn.addEventListener('click', () => {
    send({ type: 'start', now: Date.now() });
    forms[0]?.el.querySelector<HTMLElement>('input, select')?.focus();
  });
  finishBtn.addEventListener('click', () => send({ type: 'finish', now: Date.now() }));
  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      setup.el,
      h(
        'div',
        { class: 'widget-figure' },
        intro,
        h('div', { class: 'button-row' }, startBtn, finishBtn),
        clock,
        summary,
        list,
      ),
    ),
  );

  function buildForms(v: View): void {
    if (v.key === built) return;
    built = v.key;
    forms = v.exercises.map(
      (ex, i) => new ExerciseForm(ex, (id, value) => send({ type: 'answer', index: i, id, value }), 'h3'),
    );
    replace(list, ...forms.map((f, i) => h('section', { class: 'panel', 'aria-label': `${i + 1}` }, f.el)));
  }

  return {
    render(v, s) {
      setup.render(s);
      intro.textContent = v.intro;
      io.message.show(v.problem);
      const running = s.phase === 'running';
      startBtn.hidden = running;
      finishBtn.hidden = !running;
      if (running && timer === null) timer = setInterval(() => send({ type: 'tick', now: Date.now() }), 1000);
      if (!running) stopTimer();
      clock.textContent = v.clock;
      summary.textContent = v.summary;
      if (s.phase === 'setup') {
        built = '';
        return list.replaceChildren();
      }
      buildForms(v);
      forms.forEach((f, i) => {
        f.setAnswers(s.answers[i] ?? {});
        const m = v.markings?.[i] ?? null;
        f.mark(m);
        if (m === null) return;
        f.disable();
        f.reveal(f.ex.solution.length);
        if (f.result.parentNode !== f.el) f.el.append(f.result, f.solutionBox);
      });
    },
    announce(v, s) {
      if (s.phase === 'done') return v.summary;
      if (s.phase !== 'running') return '';
      return v.left === 300 ? msg.t('timeWarn', { min: 5 }) : v.left === 60 ? msg.t('timeWarnOne') : '';
    },
    destroy: stopTimer,
  };
}

export const examWidget = defineModelWidget({
  model,
  liveLabel: () => msg.t('timeLeft', { time: '' }),
  view,
});
