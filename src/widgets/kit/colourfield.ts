// A colour parameter (#rrggbb in the link as "rrggbb") and its labelled colour picker, for reflection coefficients.
import { custom, type Spec } from '../../services/params';
import { parseHex, toHex, type RGB } from '../../core';
import { h, uid } from './dom';

const HEX = /^[0-9a-f]{6}$/;

/** Parses "rrggbb" (lower or upper case) to an RGB in [0, 1]; undefined when it is not exactly that. */
export function hexToRgb(text: string): RGB | undefined {
  const t = text.toLowerCase();
  if (!HEX.test(t)) return undefined;
  const v = Number.parseInt(t, 16);
  return { r: ((v >> 16) & 255) / 255, g: ((v >> 8) & 255) / 255, b: (v & 255) / 255 };
}

export function rgbToHex(c: RGB): string {
  const b = (v: number): string =>
    Math.max(0, Math.min(255, Math.round(v * 255)))
      .toString(16)
      .padStart(2, '0');
  return `${b(c.r)}${b(c.g)}${b(c.b)}`;
}

/** A colour parameter whose value is the six hex digits (lower case). */
export function colour<K extends string>(def: string, label: K): Spec<string, K> {
  return custom<string, K>(def, label, {
    parse(text) {
      const t = text.toLowerCase();
      return HEX.test(t) ? { ok: true, value: t } : { ok: false, reason: 'not six hex digits rrggbb' };
    },
    format: (v) => v,
    equals: (a, b) => a === b,
    coerce: (v) => (HEX.test(v.toLowerCase()) ? v.toLowerCase() : def),
  });
}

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

/** A labelled <input type="color"> that reports six lower-case hex digits. */
export class ColourField {
  readonly el: HTMLElement;
  private readonly input: HTMLInputElement;

  constructor(label: string, value: string, onChange: (hex: string) => void) {
    const id = uid('col');
    this.input = h('input', { type: 'color', id, value: `#${value}` });
    this.input.addEventListener('input', () => {
      const v = this.input.value.replace('#', '').toLowerCase();
      if (HEX.test(v)) onChange(v);
    });
    this.el = h('div', { class: 'colour-field' }, h('label', { for: id }, label), this.input);
  }

  set(hex: string): void {
    if (this.input.value !== `#${hex}`) this.input.value = `#${hex}`;
  }
}
