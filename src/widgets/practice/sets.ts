// Exam mode and exercise sets for lecturers: a timed exam with hidden solutions, and N variants of chosen types
// exported as Moodle XML or printed as a worksheet with a separate solution sheet.
import { getLang } from '../../services/i18n';
import { custom, int, type ParamValues } from '../../services/params';
import { EXERCISE_IDS, expectedText, exerciseType, type Exercise } from '../../quiz';
import { toMoodleXml } from '../../quiz/moodle';
import { recordAttempt } from '../../quiz/progress';
import { h, replace, uid } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { levelOf } from './exercise';
import { bi, ExerciseForm, figureCanvas } from './form';
import { msg } from './messages';
import { loadProgress, saveProgress } from './store';

/** A list of exercise ids in a link ("colour-rgb-hsv,scanline-aet"); only known ids pass. */
const typeList = custom<string[], 'types'>([...EXERCISE_IDS], 'types', {
  parse(text) {
    const ids = text.split(',').filter((t) => t !== '');
    if (ids.length === 0 || ids.length > EXERCISE_IDS.length || !ids.every((t) => EXERCISE_IDS.includes(t))) {
      return { ok: false, reason: 'unknown exercise type' };
    }
    return { ok: true, value: EXERCISE_IDS.filter((t) => ids.includes(t)) };
  },
  format: (v) => v.join(','),
  equals: (a, b) => a.join(',') === b.join(','),
});

/** The exercises of a set: `count` of them, cycling through the types, seeds counting up from `seed`. */
export function makeSet(types: readonly string[], count: number, level: number, seed: number): Exercise[] {
  const out: Exercise[] = [];
  for (let i = 0; i < count && types.length > 0; i++) {
    const t = exerciseType(types[i % types.length] ?? '');
    if (t !== undefined) out.push(t.generate(seed + i, levelOf(level)));
  }
  return out;
}

function typeChecks(selected: readonly string[], onChange: (ids: string[]) => void): HTMLElement {
  const boxes = EXERCISE_IDS.map((id) => {
    const box = h('input', { type: 'checkbox', value: id, checked: selected.includes(id) });
    box.addEventListener('change', () => onChange(boxes.filter((b) => b.checked).map((b) => b.value)));
    const t = exerciseType(id);
    return Object.assign(box, { labelText: t === undefined ? id : bi(t.title) });
  });
  return h(
    'fieldset',
    { class: 'type-checks' },
    h('legend', {}, msg.t('types')),
    ...boxes.map((b) => h('label', { class: 'check' }, b, ` ${b.labelText}`)),
  );
}

// ---------------------------------------------------------------------------------------------- exam mode

const examParams = {
  types: typeList,
  count: int(5, 2, 12, 'count'),
  minutes: int(20, 5, 120, 'minutes'),
  level: int(2, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

function mountExam(host: HTMLElement, ctx: WidgetContext<typeof examParams>): WidgetInstance {
  let p: ParamValues<typeof examParams> = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('timeLeft', { time: '' }));
  const intro = h('p', { class: 'lead exam-intro' });
  const startBtn = h('button', { type: 'button', class: 'primary' }, msg.t('start'));
  const finishBtn = h('button', { type: 'button', class: 'primary', hidden: true }, msg.t('finish'));
  const clock = h('p', { class: 'exam-clock', 'aria-live': 'off' });
  const list = h('div', { class: 'exam-list' });
  const summary = h('p', { class: 'exam-summary', role: 'status' });
  let forms: ExerciseForm[] = [];
  let timer: ReturnType<typeof setInterval> | null = null;
  let deadline = 0;
  let running = false;

  const set = (next: ParamValues<typeof examParams>): void => {
    p = next;
    ctx.setParams(p);
    intro.textContent = msg.t('examIntro', { count: p.count, minutes: p.minutes });
  };
  const controls = new ParamControls(
    examParams,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => set({ ...p, [key]: examParams[key].coerce(value as never) }),
  );
  const setup = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    typeChecks(p.types, (ids) => set({ ...p, types: ids })),
  );
  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      setup,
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
    message.el,
    live.el,
  );
  set(p);

  function tick(): void {
    const left = Math.max(0, Math.round((deadline - Date.now()) / 1000));
    const mm = Math.floor(left / 60);
    const ss = String(left % 60).padStart(2, '0');
    clock.textContent = msg.t('timeLeft', { time: `${mm}:${ss}` });
    if (left === 300 || left === 60) live.say(msg.t('timeWarn', { min: left / 60 }));
    if (left === 0) finish(true);
  }

  function start(): void {
    if (p.types.length === 0) return message.show(msg.t('noTypes'));
    message.show(null);
    forms = makeSet(p.types, p.count, p.level, p.seed).map((ex) => new ExerciseForm(ex, 'h3'));
    replace(list, ...forms.map((f, i) => h('section', { class: 'panel', 'aria-label': `${i + 1}` }, f.el)));
    summary.textContent = '';
    running = true;
    setup.hidden = true;
    startBtn.hidden = true;
    finishBtn.hidden = false;
    deadline = Date.now() + p.minutes * 60_000;
    tick();
    timer = setInterval(tick, 1000);
    forms[0]?.el.querySelector<HTMLElement>('input, select')?.focus();
  }

  function finish(timeUp: boolean): void {
    if (!running) return;
    running = false;
    if (timer !== null) clearInterval(timer);
    timer = null;
    let pts = 0;
    let progress = loadProgress();
    for (const f of forms) {
      const res = f.check();
      pts += res.score;
      progress = recordAttempt(progress, f.ex.type, res.score, f.ex.level, Date.now());
      f.disable();
      f.reveal(f.ex.solution.length);
      f.el.append(f.result, f.solutionBox);
    }
    saveProgress(progress);
    const max = forms.length;
    const text = `${timeUp ? `${msg.t('timeUp')} ` : ''}${msg.t('examDone', { pts: Math.round(pts * 10) / 10, max, pct: Math.round((100 * pts) / Math.max(1, max)) })}`;
    summary.textContent = text;
    live.say(text);
    finishBtn.hidden = true;
    startBtn.hidden = false;
    setup.hidden = false;
  }

  startBtn.addEventListener('click', start);
  finishBtn.addEventListener('click', () => finish(false));
  return {
    destroy: () => {
      if (timer !== null) clearInterval(timer);
      live.destroy();
    },
  };
}

export const examWidget = defineWidget({ params: examParams, mount: mountExam });

// ------------------------------------------------------------------------------- sets for lecturers

const setParams = {
  types: typeList,
  variants: int(3, 1, 20, 'variants'),
  level: int(2, 1, 3, 'level'),
  seed: int(1, 1, 999999, 'seed'),
} as const;

function mountSets(host: HTMLElement, ctx: WidgetContext<typeof setParams>): WidgetInstance {
  let p: ParamValues<typeof setParams> = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('worksheet'));
  const sheet = h('section', { class: 'worksheet', 'aria-labelledby': 'ws-title' });
  const solutions = h('section', { class: 'solution-sheet', 'aria-labelledby': 'sol-title' });
  const moodleBtn = h('button', { type: 'button', class: 'primary' }, msg.t('downloadMoodle'));
  const printBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('printSheet'));
  const moodleNote = h('p', { class: 'note moodle-note' });
  let exercises: Exercise[] = [];

  const set = (next: ParamValues<typeof setParams>): void => {
    p = next;
    ctx.setParams(p);
    render();
  };
  const controls = new ParamControls(
    setParams,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => set({ ...p, [key]: setParams[key].coerce(value as never) }),
  );
  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      h(
        'div',
        { class: 'widget-side sets-controls' },
        controls.el,
        typeChecks(p.types, (ids) => set({ ...p, types: ids })),
        h('div', { class: 'button-row' }, moodleBtn, printBtn),
        moodleNote,
      ),
      h('div', { class: 'widget-figure' }, sheet, solutions),
    ),
    message.el,
    live.el,
  );

  function render(): void {
    if (p.types.length === 0) {
      message.show(msg.t('noTypes'));
      exercises = [];
    } else {
      message.show(null);
      exercises = makeSet(p.types, p.types.length * p.variants, p.level, p.seed);
    }
    const tr = bi;
    replace(
      sheet,
      h('h2', { id: 'ws-title' }, `${msg.t('worksheet')} (${exercises.length})`),
      h(
        'ol',
        { class: 'sheet-list' },
        ...exercises.map((ex) =>
          h(
            'li',
            {},
            h('strong', {}, tr(ex.title)),
            h('p', {}, tr(ex.question)),
            ex.figure === undefined ? null : figureCanvas(ex.figure),
            ...ex.fields.map((f) => h('p', { class: 'answer-line' }, `${tr(f.label)}: ____________________`)),
          ),
        ),
      ),
    );
    if (exercises.length > 0) {
      const types = [...new Set(exercises.map((ex) => tr(ex.title)))].join('; ');
      moodleNote.textContent = msg.t('moodleHolds', { n: exercises.length, types });
    } else moodleNote.textContent = '';
    replace(
      solutions,
      h('h2', { id: 'sol-title' }, msg.t('solutionSheet')),
      h(
        'ol',
        { class: 'sheet-list' },
        ...exercises.map((ex) =>
          h(
            'li',
            {},
            h('strong', {}, `${tr(ex.title)} (#${ex.seed})`),
            h(
              'p',
              {},
              ex.fields
                .map(
                  (f) =>
                    `${tr(f.label)} = ${f.kind === 'choice' ? tr(f.options[f.expected] ?? { de: '?', en: '?' }) : expectedText(f)}`,
                )
                .join('; '),
            ),
            h('ol', { class: 'solution' }, ...ex.solution.map((s) => h('li', {}, tr(s.text)))),
          ),
        ),
      ),
    );
    live.say(msg.t('setSummary', { n: exercises.length }));
  }

  moodleBtn.addEventListener('click', () => {
    const xml = toMoodleXml(exercises, getLang(), msg.t('category'));
    const url = URL.createObjectURL(new Blob([xml], { type: 'application/xml' }));
    const a = h('a', { href: url, download: `cg-exercises-${uid('set')}.xml` });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  });
  printBtn.addEventListener('click', () => window.print());

  render();
  return { destroy: () => live.destroy() };
}

export const setsWidget = defineWidget({ params: setParams, mount: mountSets });
