// A KaTeX formula whose numbers update live. Rendered with katex.render into the element (CSP-safe: styles
// are set through the DOM, never from an HTML string).
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { braced, h } from './dom';
import { spoken } from './richtext';

/** One observer for every formula on the page: a box that changes width fits its formula again. */
let observer: ResizeObserver | null = null;
const byBox = new WeakMap<Element, Formula>();
function observe(f: Formula): void {
  if (typeof ResizeObserver !== 'function') return;
  observer ??= new ResizeObserver((entries) => {
    for (const e of entries) byBox.get(e.target)?.fit();
  });
  byBox.set(f.el, f);
  observer.observe(f.el);
}

/** The smallest sizes a formula may shrink to: one line first, then broken onto lines. */
const MIN_LINE_SCALE = 0.72;
const MIN_WRAP_SCALE = 0.5;

export class Formula {
  readonly el: HTMLElement;
  private last = '';
  private width = -1;

  /**
   * KaTeX also emits MathML for screen readers. The box scrolls sideways on narrow screens, so it is
   * focusable (keyboard users can scroll it) and named by `label` (its subscripts read after a space: "P_L" → "P L").
   */
  constructor(tex = '', display = true, label = 'Formel / formula') {
    this.el = h('div', {
      class: display ? 'formula display' : 'formula',
      tabindex: 0,
      role: 'group',
      'aria-label': spoken(braced(label)),
    });
    this.display = display;
    if (tex !== '') this.set(tex);
    observe(this);
  }

  private readonly display: boolean;

  set(tex: string): void {
    if (tex === this.last) return;
    this.last = tex;
    this.render(this.display);
    this.width = -1;
    this.fit();
  }

  private render(display: boolean): void {
    try {
      // Inline mode (with \displaystyle) lets KaTeX break the line after relations and operators.
      katex.render(display ? this.last : `\\displaystyle ${this.last}`, this.el, {
        displayMode: display,
        throwOnError: false,
        output: 'htmlAndMathml',
        strict: 'ignore',
      });
    } catch {
      this.el.textContent = this.last;
    }
  }

  private overflows(): boolean {
    return this.el.scrollWidth > this.el.clientWidth + 1;
  }

  /**
   * Fits the formula into its box instead of hiding a part behind a sideways scroll: as it is if it fits,
   * else shrunk (down to 72 %), else broken onto several lines (and shrunk down to 50 %). Only what still
   * does not fit scrolls, marked so the cut is seen.
   */
  fit(): void {
    const w = this.el.clientWidth;
    if (w === 0 || w === this.width || this.last === '') return;
    this.width = w;
    const st = this.el.style;
    st.fontSize = '';
    this.el.classList.remove('wrapped', 'overflowing');
    if (this.el.dataset.wrapped === 'true') {
      this.render(this.display);
      delete this.el.dataset.wrapped;
    }
    if (!this.overflows()) return;
    const line = Math.max(MIN_LINE_SCALE, (w / this.el.scrollWidth) * 0.98);
    st.fontSize = `${line}em`;
    if (!this.overflows()) return;
    if (this.display) {
      st.fontSize = '';
      this.render(false);
      this.el.dataset.wrapped = 'true';
      this.el.classList.add('wrapped');
      if (!this.overflows()) return;
      st.fontSize = `${Math.max(MIN_WRAP_SCALE, (w / this.el.scrollWidth) * 0.98)}em`;
      if (!this.overflows()) return;
    }
    this.el.classList.add('overflowing');
  }
}
