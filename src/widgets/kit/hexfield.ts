// A colour field: a hex text input beside the browser's colour picker, validated with the core's parseHex.
import { parseHex, toHex, type RGB } from '../../core';
import { h, uid } from './dom';
import './hexfield.css';

export class HexField {
  readonly el: HTMLElement;
  readonly input: HTMLInputElement;
  private readonly picker: HTMLInputElement;
  private readonly error: HTMLElement;

  constructor(
    label: string,
    value: RGB,
    private readonly badText: string,
    private readonly onChange: (rgb: RGB) => void,
    pickerLabel = `${label} ⋯`,
  ) {
    const id = uid('hex');
    this.input = h('input', {
      type: 'text',
      id,
      value: toHex(value),
      spellcheck: 'false',
      autocomplete: 'off',
      maxlength: 7,
      class: 'hex-input',
      'aria-describedby': `${id}-err`,
    });
    this.picker = h('input', { type: 'color', value: toHex(value), 'aria-label': pickerLabel, tabindex: -1 });
    this.error = h('span', { class: 'field-error', id: `${id}-err`, 'aria-live': 'polite' });
    this.el = h(
      'div',
      { class: 'hex-field' },
      h('label', { for: id }, label),
      this.input,
      this.picker,
      this.error,
    );
    // While typing, only a complete six-digit value is taken; Enter or leaving the field checks any form.
    this.input.addEventListener('input', () => {
      if (/^#?[0-9a-f]{6}$/i.test(this.input.value.trim())) this.read(false);
    });
    this.input.addEventListener('change', () => this.read(true));
    this.picker.addEventListener('input', () => {
      this.input.value = this.picker.value;
      this.read(true);
    });
  }

  private read(report: boolean): void {
    let rgb: RGB;
    try {
      rgb = parseHex(this.input.value);
    } catch {
      if (report) {
        this.error.textContent = this.badText;
        this.input.setAttribute('aria-invalid', 'true');
      }
      return;
    }
    this.error.textContent = '';
    this.input.removeAttribute('aria-invalid');
    this.onChange(rgb);
  }

  set(rgb: RGB): void {
    const hex = toHex(rgb);
    if (document.activeElement !== this.input) this.input.value = hex;
    this.picker.value = hex;
    if (document.activeElement !== this.input) {
      this.error.textContent = '';
      this.input.removeAttribute('aria-invalid');
    }
  }
}
