// One exercise as a form: its question, answer fields in the exercise's layout, the marks of a check, and the
// worked solution that opens step by step. It only writes what it is given (the exercise and exam views' state
// holds the answers, the check and the steps shown). Used by the exercise widget and by exam mode.
import type { CheckResult, Exercise, Field, ShadingFigure } from '../../quiz';
import { renderShadingPicture } from '../../render/figure';
import { present } from '../../render/present';
import { h, replace, uid } from '../kit/dom';
import { rich } from '../kit/rich';
import { bi, type Marking } from './common';
import { msg } from './messages';

const FIGURE_SIZE = 240;

/** Draws an exercise's picture (same renderer as the shading widgets); the label does not give the answer away. */
export function figureCanvas(f: ShadingFigure): HTMLCanvasElement {
  const canvas = h('canvas', {
    class: 'exercise-figure',
    width: FIGURE_SIZE,
    height: FIGURE_SIZE,
    role: 'img',
    'aria-label': msg.t('figureLabel'),
  });
  const fb = renderShadingPicture(f, FIGURE_SIZE);
  const ctx = canvas.getContext('2d');
  if (ctx !== null) present(ctx, fb);
  return canvas;
}

/** The worked solution as a list numbered as the exercise numbers its steps (a set-up may be step 0). */
export function solutionList(ex: Exercise, hidden: boolean): HTMLOListElement {
  return h(
    'ol',
    { class: 'solution', start: ex.firstStep ?? 1 },
    ...ex.solution.map((s, i) => h('li', { 'data-step': i, hidden }, ...rich(bi(s.text)))),
  );
}

export class ExerciseForm {
  readonly el: HTMLElement;
  readonly result: HTMLElement;
  readonly solutionBox: HTMLElement;
  private readonly inputs = new Map<string, HTMLInputElement | HTMLSelectElement>();
  private readonly marks = new Map<string, HTMLElement>();
  private readonly solutionList: HTMLOListElement;

  constructor(
    readonly ex: Exercise,
    private readonly onInput: (id: string, value: string) => void,
    heading: 'h2' | 'h3' = 'h2',
  ) {
    this.result = h('div', { class: 'result', role: 'status' });
    this.solutionList = solutionList(ex, true);
    this.solutionBox = h(
      'section',
      { class: 'panel solution-box', hidden: true },
      h('h3', {}, msg.t('solution')),
      this.solutionList,
    );
    this.el = h(
      'article',
      { class: 'exercise' },
      h(heading, {}, `${bi(ex.title)} · ${msg.t('seed')} ${ex.seed}`),
      h('p', { class: 'question' }, ...rich(bi(ex.question))),
      ex.figure === undefined ? null : figureCanvas(ex.figure),
      this.body(),
    );
  }

  private body(): HTMLElement {
    const { ex } = this;
    const layout = ex.layout;
    if (layout.kind === 'matrix')
      return h(
        'div',
        { class: `answer-matrix cols-${layout.cols}`, role: 'group', 'aria-label': msg.t('answer') },
        ...ex.fields.map((f) => this.field(f)),
      );
    if (layout.kind === 'list')
      return h('div', { class: 'answer-list' }, ...ex.fields.map((f) => this.field(f)));
    const byId = new Map(ex.fields.map((f) => [f.id, f]));
    return h(
      'table',
      { class: 'data answer-table' },
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          h('th', { scope: 'col' }, layout.rowHead === undefined ? '#' : bi(layout.rowHead)),
          ...layout.columns.map((c) => h('th', { scope: 'col' }, ...rich(bi(c)))),
        ),
      ),
      h(
        'tbody',
        {},
        ...layout.rows.map((row, i) =>
          h(
            'tr',
            {},
            h('th', { scope: 'row' }, layout.rowLabels?.[i] ?? String(i + 1)),
            ...row.map((fid) => {
              const f = byId.get(fid);
              return h('td', {}, f === undefined ? '' : this.field(f));
            }),
          ),
        ),
      ),
    );
  }

  private field(f: Field): HTMLElement {
    const id = uid('ans');
    const mark = h('span', { class: 'mark' });
    this.marks.set(f.id, mark);
    let input: HTMLInputElement | HTMLSelectElement;
    if (f.kind === 'choice') {
      input = h(
        'select',
        { id },
        h('option', { value: '' }, msg.t('choose')),
        ...f.options.map((o, i) => h('option', { value: i }, bi(o))),
      );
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
    const el = input;
    el.addEventListener(f.kind === 'choice' ? 'change' : 'input', () => this.onInput(f.id, el.value));
    this.inputs.set(f.id, input);
    const help =
      f.kind === 'choice'
        ? null
        : h(
            'span',
            { id: `${id}-help`, class: 'visually-hidden' },
            f.kind === 'pixels' ? msg.t('pixelsHelp') : msg.t('numberHelp'),
          );
    return h(
      'div',
      { class: 'answer-field' },
      h('label', { for: id }, ...rich(bi(f.label))),
      input,
      mark,
      help,
    );
  }

  /** Writes the answers into the fields where they differ (a restored state, a language switch). */
  setAnswers(answers: Readonly<Record<string, string>>): void {
    for (const [id, el] of this.inputs) {
      const v = Object.hasOwn(answers, id) ? (answers[id] ?? '') : '';
      if (el.value !== v) el.value = v;
    }
  }

  /** Marks every field and writes the result with the first wrong step; null clears the marks. */
  mark(m: Marking | null): void {
    for (const [id, el] of this.inputs) {
      const fr = m?.result.fields.find((r) => r.id === id);
      if (fr === undefined) el.removeAttribute('aria-invalid');
      else el.setAttribute('aria-invalid', String(!fr.correct));
      const mark = this.marks.get(id);
      if (mark === undefined) continue;
      mark.textContent =
        fr === undefined
          ? ''
          : fr.correct
            ? `✓ ${msg.t('right')}`
            : `✗ ${fr.unreadable ? msg.t('unreadable') : msg.t('wrong')}`;
      mark.className = fr === undefined ? 'mark' : fr.correct ? 'mark good' : 'mark bad';
    }
    if (m === null) return this.result.replaceChildren();
    const res: CheckResult = m.result;
    const pct = Math.round(res.score * 100);
    replace(
      this.result,
      h(
        'p',
        { class: res.correct ? 'good' : 'bad' },
        res.correct ? `${msg.t('allRight')} ${msg.t('score', { pct })}` : msg.t('score', { pct }),
      ),
      m.firstWrong === null ? null : h('p', {}, msg.t('firstWrong', { k: m.firstWrong.n })),
      m.firstWrong === null
        ? null
        : h('blockquote', { class: 'first-wrong' }, ...rich(bi(m.firstWrong.text))),
    );
  }

  /** Shows the first k solution steps (0 hides the solution). */
  reveal(k: number): void {
    this.solutionList.querySelectorAll('li').forEach((li, i) => (li.hidden = i >= k));
    this.solutionBox.hidden = k === 0;
  }

  disable(): void {
    for (const el of this.inputs.values()) el.disabled = true;
  }
}
