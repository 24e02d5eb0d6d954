// Vector and matrix editors: a grid of number fields, each labelled by its place, with validation per cell.
import { h } from './dom';
import { shellMsg } from '../../services/messages';

export class MatrixEditor {
  readonly el: HTMLElement;
  private readonly cells: HTMLInputElement[] = [];
  private readonly error: HTMLElement;
  private values: number[];

  /**
   * `rows`×`cols` fields for a row-major list of values; `onChange` gets the whole row-major list whenever
   * every field holds a finite number. `cellLabel(i, j)` names a field for screen readers.
   */
  constructor(
    label: string,
    private readonly rows: number,
    private readonly cols: number,
    values: readonly number[],
    private readonly onChange: (values: number[]) => void,
    cellLabel: (i: number, j: number) => string = (i, j) => `${label} [${i + 1}, ${j + 1}]`,
  ) {
    this.values = values.slice(0, rows * cols);
    this.error = h('span', { class: 'field-error', 'aria-live': 'polite' });
    const grid = h('div', { class: 'matrix-editor', role: 'group', 'aria-label': label });
    grid.classList.add(`cols-${cols}`);
    for (let i = 0; i < rows; i++) {
      for (let j = 0; j < cols; j++) {
        const input = h('input', {
          type: 'number',
          step: 'any',
          value: this.values[i * cols + j] ?? 0,
          'aria-label': cellLabel(i, j),
          inputmode: 'decimal',
        });
        input.addEventListener('input', () => this.read());
        this.cells.push(input);
        grid.append(input);
      }
    }
    this.el = h('div', { class: 'editor' }, h('span', { class: 'editor-label' }, label), grid, this.error);
  }

  private read(): void {
    const out: number[] = [];
    let bad = false;
    for (const c of this.cells) {
      const v = c.value.trim() === '' ? NaN : Number(c.value);
      const ok = Number.isFinite(v);
      c.toggleAttribute('aria-invalid', !ok);
      if (!ok) bad = true;
      out.push(v);
    }
    this.error.textContent = bad ? shellMsg.t('invalidNumber') : '';
    if (!bad) {
      this.values = out;
      this.onChange(out.slice());
    }
  }

  set(values: readonly number[]): void {
    this.values = values.slice(0, this.rows * this.cols);
    this.cells.forEach((c, k) => {
      if (document.activeElement !== c) c.value = String(this.values[k] ?? 0);
      c.removeAttribute('aria-invalid');
    });
    this.error.textContent = '';
  }
}

/** A vector editor is a one-row matrix editor with named components. */
export function vectorEditor(
  label: string,
  names: readonly string[],
  values: readonly number[],
  onChange: (v: number[]) => void,
): MatrixEditor {
  return new MatrixEditor(label, 1, names.length, values, onChange, (_i, j) => `${label} ${names[j] ?? j}`);
}
