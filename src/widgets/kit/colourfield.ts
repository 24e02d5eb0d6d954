// The one colour parameter (RGB in the state, "rrggbb" in the link) and its labelled colour picker.
import { custom } from '../../services/params';
import { parseHex, toHex, type RGB } from '../../core';
import { rich } from './richtext';
import { h, uid } from './dom';

/** A colour parameter as six hex digits in the link ("c=336699"); any form parseHex reads is accepted. */
export function rgbParam<K extends string>(def: string, label: K) {
  return custom<RGB, K>(parseHex(def), label, {
    parse(text) {
      try {
        return { ok: true, value: parseHex(text) };
      } catch {
        return { ok: false, reason: 'not a hex colour rrggbb' };
      }
    },
    format: (v) => toHex(v).slice(1),
    equals: (a, b) => toHex(a) === toHex(b),
  });
}

/** A labelled <input type="color"> for an RGB value (the picker's own six digits, rounded to bytes). */
export class ColourField {
  readonly el: HTMLElement;
  private readonly input: HTMLInputElement;

  constructor(label: string, value: RGB, onChange: (c: RGB) => void) {
    const id = uid('col');
    this.input = h('input', { type: 'color', id, value: toHex(value) });
    this.input.addEventListener('input', () => {
      // The browser's colour input always reports a valid '#rrggbb'.
      onChange(parseHex(this.input.value));
    });
    this.el = h('div', { class: 'colour-field' }, h('label', { for: id }, ...rich(label)), this.input);
  }

  set(c: RGB): void {
    const v = toHex(c);
    if (this.input.value !== v) this.input.value = v;
  }
}
