// The exercise widget: a generated exercise from (type, level, seed) in the link, answer fields, checking with
// the wrong fields marked and the first wrong step of the worked solution pointed out, and progress.
import { getLang } from '../../app/i18n';
import { choice, int, type ParamValues } from '../../app/params';
import { checkExercise, EXERCISE_IDS, exerciseType, type Exercise, type Field } from '../../quiz';
import { recordAttempt } from '../../quiz/progress';
import { h, replace, uid } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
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

function bi(t: { de: string; en: string }): string {
  return getLang() === 'de' ? t.de : t.en;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('answer'));
  const questionEl = h('p', { class: 'question' });
  const form = h('form', { class: 'answer-form', novalidate: true });
  const result = h('div', { class: 'result', role: 'status' });
  const solutionList = h('ol', { class: 'solution' });
  const solutionBox = h('section', { class: 'panel solution-box', hidden: true }, h('h3', {}, msg.t('solution')), solutionList);
  const checkBtn = h('button', { type: 'submit', class: 'primary' }, msg.t('check'));
  const solBtn = h('button', { type: 'button', class: 'secondary', 'aria-expanded': 'false' }, msg.t('showSolution'));
  const nextBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('next'));
  const titleEl = h('h2', {});
  let ex: Exercise | null = null;
  let inputs = new Map<string, HTMLInputElement | HTMLSelectElement>();
  let marks = new Map<string, HTMLElement>();
  let revealed = 0;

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
      h(
        'div',
        { class: 'widget-figure' },
        titleEl,
        questionEl,
        form,
        h('div', { class: 'button-row' }, solBtn, nextBtn),
        result,
        solutionBox,
      ),
    ),
    message.el,
    live.el,
  );

  function fieldInput(f: Field): HTMLElement {
    const id = uid('ans');
    const mark = h('span', { class: 'mark', 'aria-live': 'off' });
    marks.set(f.id, mark);
    let input: HTMLInputElement | HTMLSelectElement;
    if (f.kind === 'choice') {
      input = h('select', { id }, h('option', { value: '' }, msg.t('choose')), ...f.options.map((o, i) => h('option', { value: i }, bi(o))));
    } else {
      input = h('input', {
        id,
        type: 'text',
        inputmode: f.kind === 'number' ? 'decimal' : 'text',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-describedby': `${id}-help`,
        class: f.kind === 'pixels' ? 'wide' : undefined,
      });
    }
    inputs.set(f.id, input);
    const help = f.kind === 'choice' ? null : h('span', { id: `${id}-help`, class: 'visually-hidden' }, f.kind === 'pixels' ? msg.t('pixelsHelp') : msg.t('numberHelp'));
    return h('div', { class: 'answer-field' }, h('label', { for: id }, bi(f.label)), input, mark, help);
  }

  function build(): void {
    inputs = new Map();
    marks = new Map();
    revealed = 0;
    result.replaceChildren();
    const type = exerciseType(p.type);
    const made = message.guard(() => type?.generate(p.seed, p.level === 1 || p.level === 2 || p.level === 3 ? p.level : 1));
    ex = made ?? null;
    if (ex === null) {
      replace(form);
      return;
    }
    titleEl.textContent = `${bi(ex.title)} · ${msg.t('seed')} ${ex.seed}`;
    questionEl.textContent = bi(ex.question);
    const fieldsById = new Map(ex.fields.map((f) => [f.id, f]));
    let body: HTMLElement;
    const layout = ex.layout;
    if (layout.kind === 'table') {
      body = h(
        'table',
        { class: 'data answer-table' },
        h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, '#'), ...layout.columns.map((c) => h('th', { scope: 'col' }, bi(c))))),
        h(
          'tbody',
          {},
          ...layout.rows.map((row, i) =>
            h('tr', {}, h('th', { scope: 'row' }, String(i + 1)), ...row.map((fid) => {
              const f = fieldsById.get(fid);
              return h('td', {}, f === undefined ? '' : fieldInput(f));
            })),
          ),
        ),
      );
    } else if (layout.kind === 'matrix') {
      body = h('div', { class: `answer-matrix cols-${layout.cols}`, role: 'group', 'aria-label': msg.t('answer') }, ...ex.fields.map(fieldInput));
    } else {
      body = h('div', { class: 'answer-list' }, ...ex.fields.map(fieldInput));
    }
    replace(form, body, h('div', { class: 'button-row' }, checkBtn));
    replace(
      solutionList,
      ...ex.solution.map((s, i) => h('li', { 'data-step': i, hidden: true }, bi(s.text))),
    );
    solutionBox.hidden = true;
    solBtn.textContent = msg.t('showSolution');
    solBtn.setAttribute('aria-expanded', 'false');
    live.say(bi(ex.question));
  }

  function reveal(k: number): void {
    if (ex === null) return;
    revealed = Math.max(0, Math.min(ex.solution.length, k));
    solutionList.querySelectorAll('li').forEach((li, i) => (li.hidden = i >= revealed));
    solutionBox.hidden = revealed === 0;
    const all = revealed === ex.solution.length;
    solBtn.textContent = all ? msg.t('hideSolution') : msg.t('showSolution');
    solBtn.setAttribute('aria-expanded', String(all));
    live.say(msg.t('stepsShown', { k: revealed, n: ex.solution.length }));
  }

  function check(): void {
    if (ex === null) return;
    const responses: Record<string, string> = {};
    for (const [id, el] of inputs) responses[id] = el.value;
    const res = checkExercise(ex, responses);
    for (const fr of res.fields) {
      const el = inputs.get(fr.id);
      const mark = marks.get(fr.id);
      el?.setAttribute('aria-invalid', String(!fr.correct));
      if (mark !== undefined) {
        mark.textContent = fr.correct ? `✓ ${msg.t('right')}` : `✗ ${fr.unreadable ? msg.t('unreadable') : msg.t('wrong')}`;
        mark.className = fr.correct ? 'mark good' : 'mark bad';
      }
    }
    const pct = Math.round(res.score * 100);
    const parts: Array<HTMLElement | string> = [h('p', { class: res.correct ? 'good' : 'bad' }, res.correct ? `${msg.t('allRight')} ${msg.t('score', { pct })}` : msg.t('score', { pct }))];
    if (res.firstWrongStep !== null) {
      const k = Math.min(res.firstWrongStep, ex.solution.length - 1);
      const step = ex.solution[k];
      parts.push(h('p', {}, msg.t('firstWrong', { k: k + 1 })), h('blockquote', { class: 'first-wrong' }, step === undefined ? '' : bi(step.text)));
    }
    replace(result, ...parts);
    saveProgress(recordAttempt(loadProgress(), ex.type, res.score, ex.level));
    live.say(res.correct ? msg.t('allRight') : `${msg.t('score', { pct })}${res.firstWrongStep !== null ? ` ${msg.t('firstWrong', { k: res.firstWrongStep + 1 })}` : ''}`);
  }

  form.addEventListener('submit', (e) => {
    e.preventDefault();
    check();
  });
  solBtn.addEventListener('click', () => reveal(ex !== null && revealed === ex.solution.length ? 0 : (ex?.solution.length ?? 0)));
  nextBtn.addEventListener('click', () => {
    p = { ...p, seed: nextSeed(p.seed) };
    controls.set(p);
    ctx.setParams(p);
    build();
  });

  build();
  return {
    // Presenter keys walk through the worked solution one step at a time.
    step: (d) => reveal(revealed + d),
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
