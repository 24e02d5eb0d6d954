// Vector and matrix editors: a grid of number fields, each labelled by its place, with validation per cell.
import { h, uid } from './dom';
import type { Spec } from '../../services/params';
import { checkCell } from './fieldcheck';

export class MatrixEditor {
  readonly el: HTMLElement;
  private readonly cells: HTMLInputElement[] = [];
  private readonly labels: string[] = [];
  private readonly error: HTMLElement;
  private readonly errorId = uid('me');
  private values: number[];

  /**
   * `rows`×`cols` fields for a row-major list of values; `onChange` gets the whole row-major list whenever
   * every field holds a finite number. `cellLabel(i, j)` names a field for screen readers. With `specs`
   * (row-major, one per cell) a value out of range is clamped as the model would, and the cell says so.
   */
  constructor(
    label: string,
    private readonly rows: number,
    private readonly cols: number,
    values: readonly number[],
    private readonly onChange: (values: number[]) => void,
    cellLabel: (i: number, j: number) => string = (i, j) => `${label} [${i + 1}, ${j + 1}]`,
    private readonly specs: readonly (Spec<number> | undefined)[] = [],
  ) {
    this.values = values.slice(0, rows * cols);
    this.error = h('span', { class: 'field-error', id: this.errorId, 'aria-live': 'polite' });
    const grid = h('div', { class: 'matrix-editor', role: 'group', 'aria-label': label });
    grid.classList.add(`cols-${cols}`);
    for (let i = 0; i < rows; i++) {
      for (let j = 0; j < cols; j++) {
        const name = cellLabel(i, j);
        const input = h('input', {
          type: 'number',
          step: 'any',
          value: this.values[i * cols + j] ?? 0,
          'aria-label': name,
          inputmode: 'decimal',
        });
        input.addEventListener('input', () => this.read());
        // When the user leaves a clamped cell it shows the value that holds (not while typing: "-" or "0."
        // on the way to a valid number must not be rewritten under the cursor).
        input.addEventListener('change', () => this.showHeld(this.cells.indexOf(input)));
        this.cells.push(input);
        this.labels.push(name);
        grid.append(input);
      }
    }
    this.el = h('div', { class: 'editor' }, h('span', { class: 'editor-label' }, label), grid, this.error);
  }

  private read(): void {
    const out: number[] = [];
    const messages: string[] = [];
    let bad = false;
    this.cells.forEach((c, k) => {
      const r = checkCell(this.specs[k], c.value, this.labels[k] ?? '');
      this.mark(c, r.kind === 'bad', r.kind !== 'ok');
      if (r.kind !== 'ok') messages.push(r.message);
      if (r.kind === 'bad') {
        bad = true;
        out.push(NaN);
      } else out.push(r.value);
    });
    this.error.textContent = messages.join(' ');
    if (!bad) {
      this.values = out;
      this.onChange(out.slice());
    }
  }

  private showHeld(k: number): void {
    const c = this.cells[k];
    if (c === undefined) return;
    const r = checkCell(this.specs[k], c.value, this.labels[k] ?? '');
    if (r.kind === 'clamped') c.value = String(r.value);
  }

  /** `aria-invalid` must read "true" to count; the message is linked to the cells it speaks of. */
  private mark(c: HTMLInputElement, invalid: boolean, described: boolean): void {
    if (invalid) c.setAttribute('aria-invalid', 'true');
    else c.removeAttribute('aria-invalid');
    if (described) c.setAttribute('aria-describedby', this.errorId);
    else c.removeAttribute('aria-describedby');
  }

  set(values: readonly number[]): void {
    this.values = values.slice(0, this.rows * this.cols);
    const messages: string[] = [];
    this.cells.forEach((c, k) => {
      if (document.activeElement === c) {
        // The cell being typed in keeps its text and what was said about it (a clamped value, say).
        const r = checkCell(this.specs[k], c.value, this.labels[k] ?? '');
        this.mark(c, r.kind === 'bad', r.kind !== 'ok');
        if (r.kind !== 'ok') messages.push(r.message);
        return;
      }
      c.value = String(this.values[k] ?? 0);
      this.mark(c, false, false);
    });
    this.error.textContent = messages.join(' ');
  }
}
