// One exercise as a form: its question, answer fields in the exercise's layout, marking after a check, and the
// worked solution that opens step by step. Used by the exercise widget and by exam mode.
import { getLang } from '../../services/i18n';
import { checkExercise, type CheckResult, type Exercise, type Field, type ShadingFigure } from '../../quiz';
import { renderShadingPicture } from '../../render/figure';
import { present } from '../../render/present';
import { h, replace, uid } from '../kit/dom';
import { msg } from './messages';

export function bi(t: { de: string; en: string }): string {
  return getLang() === 'de' ? t.de : t.en;
}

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

export class ExerciseForm {
  readonly el: HTMLElement;
  readonly result: HTMLElement;
  private readonly inputs = new Map<string, HTMLInputElement | HTMLSelectElement>();
  private readonly marks = new Map<string, HTMLElement>();
  private readonly solutionList: HTMLOListElement;
  readonly solutionBox: HTMLElement;
  private revealed = 0;

  constructor(
    readonly ex: Exercise,
    heading: 'h2' | 'h3' = 'h2',
  ) {
    const fieldsById = new Map(ex.fields.map((f) => [f.id, f]));
    let body: HTMLElement;
    const layout = ex.layout;
    if (layout.kind === 'table') {
      body = h(
        'table',
        { class: 'data answer-table' },
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            h('th', { scope: 'col' }, '#'),
            ...layout.columns.map((c) => h('th', { scope: 'col' }, bi(c))),
          ),
        ),
        h(
          'tbody',
          {},
          ...layout.rows.map((row, i) =>
            h(
              'tr',
              {},
              h('th', { scope: 'row' }, String(i + 1)),
              ...row.map((fid) => {
                const f = fieldsById.get(fid);
                return h('td', {}, f === undefined ? '' : this.field(f));
              }),
            ),
          ),
        ),
      );
    } else if (layout.kind === 'matrix') {
      body = h(
        'div',
        { class: `answer-matrix cols-${layout.cols}`, role: 'group', 'aria-label': msg.t('answer') },
        ...ex.fields.map((f) => this.field(f)),
      );
    } else {
      body = h('div', { class: 'answer-list' }, ...ex.fields.map((f) => this.field(f)));
    }
    this.result = h('div', { class: 'result', role: 'status' });
    this.solutionList = h(
      'ol',
      { class: 'solution' },
      ...ex.solution.map((s, i) => h('li', { 'data-step': i, hidden: true }, bi(s.text))),
    );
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
      h('p', { class: 'question' }, bi(ex.question)),
      ex.figure === undefined ? null : figureCanvas(ex.figure),
      body,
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
    this.inputs.set(f.id, input);
    const help =
      f.kind === 'choice'
        ? null
        : h(
            'span',
            { id: `${id}-help`, class: 'visually-hidden' },
            f.kind === 'pixels' ? msg.t('pixelsHelp') : msg.t('numberHelp'),
          );
    return h('div', { class: 'answer-field' }, h('label', { for: id }, bi(f.label)), input, mark, help);
  }

  responses(): Record<string, string> {
    const out: Record<string, string> = {};
    for (const [id, el] of this.inputs) out[id] = el.value;
    return out;
  }

  /** Checks, marks every field and writes the result with the first wrong step. */
  check(): CheckResult {
    const res = checkExercise(this.ex, this.responses());
    for (const fr of res.fields) {
      this.inputs.get(fr.id)?.setAttribute('aria-invalid', String(!fr.correct));
      const mark = this.marks.get(fr.id);
      if (mark !== undefined) {
        mark.textContent = fr.correct
          ? `✓ ${msg.t('right')}`
          : `✗ ${fr.unreadable ? msg.t('unreadable') : msg.t('wrong')}`;
        mark.className = fr.correct ? 'mark good' : 'mark bad';
      }
    }
    const pct = Math.round(res.score * 100);
    const parts: HTMLElement[] = [
      h(
        'p',
        { class: res.correct ? 'good' : 'bad' },
        res.correct ? `${msg.t('allRight')} ${msg.t('score', { pct })}` : msg.t('score', { pct }),
      ),
    ];
    if (res.firstWrongStep !== null) {
      const k = Math.min(res.firstWrongStep, this.ex.solution.length - 1);
      const step = this.ex.solution[k];
      parts.push(
        h('p', {}, msg.t('firstWrong', { k: k + 1 })),
        h('blockquote', { class: 'first-wrong' }, step === undefined ? '' : bi(step.text)),
      );
    }
    replace(this.result, ...parts);
    return res;
  }

  /** Shows the first k solution steps (0 hides the solution). */
  reveal(k: number): number {
    this.revealed = Math.max(0, Math.min(this.ex.solution.length, k));
    this.solutionList.querySelectorAll('li').forEach((li, i) => (li.hidden = i >= this.revealed));
    this.solutionBox.hidden = this.revealed === 0;
    return this.revealed;
  }

  get shown(): number {
    return this.revealed;
  }

  disable(): void {
    for (const el of this.inputs.values()) el.disabled = true;
  }
}
