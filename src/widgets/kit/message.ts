// The message area: shows a core RangeError (or any problem) as a clear sentence inside the widget.
import { h } from './dom';
import { rich } from './richtext';
import { shellMsg } from '../../services/messages';

export class MessageArea {
  readonly el: HTMLElement;
  private readonly text: HTMLElement;

  constructor() {
    this.text = h('span', { class: 'message-text' });
    this.el = h('div', { class: 'message', role: 'alert', hidden: true }, this.text);
  }

  /** Shows `problem` (an Error's message, or a sentence); `null` hides the area. */
  show(problem: unknown): void {
    if (problem === null || problem === undefined) {
      this.el.hidden = true;
      this.text.textContent = '';
      return;
    }
    const msg =
      problem instanceof Error
        ? problem.message
        : typeof problem === 'string'
          ? problem
          : JSON.stringify(problem);
    this.text.textContent = `${shellMsg.t('error')}: ${msg}`;
    this.el.hidden = false;
  }

  /** Runs `f`, showing what it throws instead of letting it escape; returns its result or undefined. */
  guard<T>(f: () => T): T | undefined {
    try {
      const r = f();
      this.show(null);
      return r;
    } catch (e) {
      this.show(e);
      return undefined;
    }
  }
}

/** An "Achtung / Watch out" note where the lecture summary's form differs from the correct one (`_{…}` marks subscripts). */
export function watchOut(text: string): HTMLElement {
  return h('aside', { class: 'watch-out' }, h('strong', {}, `${shellMsg.t('watchOut')}: `), ...rich(text));
}
