// An ARIA live region that says in words what the canvas shows; updates are coalesced so a drag is not read per pixel.
import { h } from './dom';
import { spoken } from './richtext';

export class LiveRegion {
  readonly el: HTMLElement;
  private pending: string | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(label: string) {
    // role=status (a polite live region) is what allows the label: a bare <p> may not carry aria-label.
    this.el = h('p', {
      class: 'live',
      role: 'status',
      'aria-live': 'polite',
      'aria-atomic': 'true',
      'aria-label': label,
    });
  }

  /** Says `text` (marks such as E_{AB} in their spoken form, after a short pause, so only the last of a quick series is read). */
  say(text: string): void {
    this.pending = spoken(text);
    if (this.timer !== null) return;
    this.timer = setTimeout(() => {
      this.timer = null;
      if (this.pending !== null && this.el.textContent !== this.pending) this.el.textContent = this.pending;
      this.pending = null;
    }, 150);
  }

  /** Says it now (tests and first render). */
  sayNow(text: string): void {
    this.pending = null;
    this.el.textContent = spoken(text);
  }

  destroy(): void {
    if (this.timer !== null) clearTimeout(this.timer);
  }
}
