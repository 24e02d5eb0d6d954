// Controls made from a parameter table: a slider paired with a number field, checkboxes and selects.
import { braced, h, uid } from './dom';
import { plain, rich, spoken } from './richtext';
import type { ParamTable, ParamValues, Spec } from '../../services/params';
import { checkTyped, rangeSpec } from './fieldcheck';

/**
 * A slider and a number field for one value; a bad typed value is marked, said beside the field and not
 * passed on. With a parameter's `spec` the field reads its text exactly as the link parser does.
 */
export class SliderField {
  readonly el: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly field: HTMLInputElement;
  private readonly error: HTMLElement;
  private readonly labelEl: HTMLElement;
  private readonly spec: Spec<number>;
  private readonly log: boolean;

  constructor(
    label: string,
    min: number,
    max: number,
    step: number,
    value: number,
    private readonly onChange: (v: number) => void,
    spec?: Spec<number>,
  ) {
    this.spec = spec ?? rangeSpec(min, max, step);
    this.log = this.spec.scale === 'log';
    const id = uid('f');
    this.labelEl = h('label', { for: id }, ...rich(braced(label)));
    // A logarithmic slider runs over log10 of the value in thousandths of a decade.
    this.range = h('input', {
      type: 'range',
      min: this.log ? Math.log10(min) : min,
      max: this.log ? Math.log10(max) : max,
      step: this.log ? 0.001 : step,
      value: this.toRange(value),
      'aria-label': plain(braced(label)),
      'aria-valuetext': this.log ? String(value) : undefined,
      tabindex: -1,
    });
    this.field = h('input', {
      type: 'number',
      id,
      min,
      max,
      step: this.log ? 'any' : step,
      value,
      inputmode: this.spec.kind === 'int' ? 'numeric' : 'decimal',
    });
    this.error = h('span', { class: 'field-error', id: `${id}-err`, 'aria-live': 'polite' });
    this.field.setAttribute('aria-describedby', `${id}-err`);
    this.el = h('div', { class: 'slider-field' }, this.labelEl, this.range, this.field, this.error);
    this.range.addEventListener('input', () => {
      const v = this.fromRange(Number(this.range.value));
      this.field.value = String(v);
      this.clearError();
      this.onChange(v);
    });
    this.field.addEventListener('input', () => this.fromField());
  }

  private toRange(v: number): number {
    return this.log ? Math.log10(Math.max(v, this.spec.min ?? v)) : v;
  }

  /** A log slider's position as a value: three significant digits, inside the range. */
  private fromRange(p: number): number {
    if (!this.log) return p;
    return this.spec.coerce(Number((10 ** p).toPrecision(3)));
  }

  private showRange(v: number): void {
    this.range.value = String(this.toRange(v));
    if (this.log) this.range.setAttribute('aria-valuetext', String(v));
  }

  private fromField(): void {
    // A field of type number reports '' for text it cannot read (and for "1e", "-"): that is an error too.
    const r = checkTyped(this.spec, this.field.value);
    if (!r.ok) return this.setError(r.message);
    this.clearError();
    this.showRange(r.value);
    this.onChange(r.value);
  }

  private setError(text: string): void {
    this.error.textContent = text;
    this.field.setAttribute('aria-invalid', 'true');
  }

  private clearError(): void {
    this.error.textContent = '';
    this.field.removeAttribute('aria-invalid');
  }

  set(v: number): void {
    this.showRange(v);
    // The field being typed in keeps its text and what was said about it (a re-render must not clear either).
    if (document.activeElement === this.field) return;
    this.field.value = String(v);
    this.clearError();
  }
}

/** Controls for every non-custom parameter of a table; `labelOf` resolves a label key in the widget's catalogue. */
export class ParamControls<T extends ParamTable> {
  readonly el: HTMLElement;
  private readonly setters = new Map<string, (v: unknown) => void>();

  constructor(
    table: T,
    labelOf: (key: string) => string,
    values: ParamValues<T>,
    onChange: (key: keyof T & string, value: unknown) => void,
    choiceLabel: (key: string, choice: string) => string = (_k, c) => c,
  ) {
    this.el = h('div', { class: 'controls' });
    const vals = values as Record<string, unknown>;
    for (const key of Object.keys(table)) {
      const spec: Spec<unknown> | undefined = table[key];
      if (spec === undefined || spec.kind === 'custom') continue;
      const label = labelOf(spec.label);
      const emit = (v: unknown): void => onChange(key, v);
      if (spec.kind === 'int' || spec.kind === 'number') {
        const f = new SliderField(
          label,
          spec.min ?? 0,
          spec.max ?? 1,
          spec.step ?? 1,
          Number(vals[key]),
          emit,
          spec as Spec<number>,
        );
        this.setters.set(key, (v) => f.set(Number(v)));
        this.el.append(f.el);
      } else if (spec.kind === 'bool') {
        const box = h('input', { type: 'checkbox', checked: vals[key] === true });
        box.addEventListener('change', () => emit(box.checked));
        this.setters.set(key, (v) => (box.checked = v === true));
        this.el.append(h('label', { class: 'check' }, box, ' ', ...rich(braced(label))));
      } else {
        const id = uid('c');
        const sel = h(
          'select',
          { id },
          ...(spec.choices ?? []).map((c) => {
            // A catalogue without a name for the choice (a size "16") shows the choice itself.
            const name: string | undefined = choiceLabel(key, c);
            return h('option', { value: c, selected: c === vals[key] }, spoken(braced(name ?? c)));
          }),
        );
        sel.addEventListener('change', () => emit(sel.value));
        this.setters.set(key, (v) => (sel.value = String(v)));
        this.el.append(
          h('div', { class: 'select-field' }, h('label', { for: id }, ...rich(braced(label))), sel),
        );
      }
    }
  }

  /** Shows new values (after a model change that did not come from these controls). */
  set(values: ParamValues<T>): void {
    const vals = values as Record<string, unknown>;
    for (const [key, set] of this.setters) set(vals[key]);
  }
}

/** A widget's catalogue (`msg`): its keys include the table's label keys and its choices' names. */
export interface LabelCatalogue {
  t(key: never): string;
}

/** What `setControls` needs of a view's io: the state's parameters and a `set` action. */
export interface SetIO<T extends ParamTable> {
  state(): ParamValues<T>;
  dispatch(action: { type: 'set'; values: Partial<ParamValues<T>> }): void;
}

/**
 * The usual control set of a widget: every parameter of the table, labelled from the widget's catalogue (the
 * label key; each choice by its own name), a change dispatched as `{ type: 'set', values: { [key]: value } }`.
 */
export function setControls<T extends ParamTable>(
  table: T,
  msg: LabelCatalogue,
  io: SetIO<T>,
): ParamControls<T> {
  const label = (k: string): string => msg.t(k as never);
  return new ParamControls(
    table,
    label,
    io.state(),
    (key, value) => io.dispatch({ type: 'set', values: { [key]: value } as Partial<ParamValues<T>> }),
    (_key, c) => label(c),
  );
}
