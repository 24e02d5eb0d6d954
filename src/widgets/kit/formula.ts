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

export { texMatrix, texNum } from '../../services/tex';
