// A KaTeX formula whose numbers update live. Rendered with katex.render into the element (CSP-safe: styles
// are set through the DOM, never from an HTML string).
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { h } from './dom';

export class Formula {
  readonly el: HTMLElement;
  private last = '';

  /**
   * KaTeX also emits MathML for screen readers. The box scrolls sideways on narrow screens, so it is
   * focusable (keyboard users can scroll it) and named by `label`.
   */
  constructor(tex = '', display = true, label = 'Formel / formula') {
    this.el = h('div', {
      class: display ? 'formula display' : 'formula',
      tabindex: 0,
      role: 'group',
      'aria-label': label,
    });
    this.display = display;
    if (tex !== '') this.set(tex);
  }

  private readonly display: boolean;

  set(tex: string): void {
    if (tex === this.last) return;
    this.last = tex;
    try {
      katex.render(tex, this.el, {
        displayMode: this.display,
        throwOnError: false,
        output: 'htmlAndMathml',
        strict: 'ignore',
      });
    } catch {
      this.el.textContent = tex;
    }
  }
}

/** A number for TeX: trimmed decimals, a real minus sign, braces so "-" is never read as an operator. */
export function texNum(v: number, digits = 3): string {
  if (Number.isNaN(v)) return '\\text{NaN}';
  if (!Number.isFinite(v)) return v > 0 ? '\\infty' : '-\\infty';
  let s = v.toFixed(digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return `{${s}}`;
}

/** A matrix as TeX (rows of numbers) in a bmatrix. */
export function texMatrix(rows: ReadonlyArray<ReadonlyArray<number>>, digits = 3): string {
  return `\\begin{bmatrix}${rows.map((r) => r.map((v) => texNum(v, digits)).join(' & ')).join(' \\\\ ')}\\end{bmatrix}`;
}
