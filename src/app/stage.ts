// The presenter stage's extras: the black-out, the key help, the side-panel drawer and the pen over the page.
import { stageMsg as m } from './stage-messages';
import { h } from '../widgets/kit/dom';
import { Pen } from './pen';

/** The keys, as the help lists them (the key map itself is `presenterCommand`). */
const KEYS = [
  ['→ · ␣ · PgDn', 'keyForward'],
  ['← · PgUp', 'keyBack'],
  ['Home', 'keyReset'],
  ['B · .', 'keyBlackout'],
  ['O', 'keyDrawer'],
  ['D', 'keyDraw'],
  ['Z', 'keyUndo'],
  ['F', 'keyFullscreen'],
  ['?', 'keyHelp'],
  ['Esc', 'keyLeave'],
  ['P', 'keyToggle'],
] as const;

export class Stage {
  readonly pen: Pen;
  private readonly blackout: HTMLElement;
  private readonly help: HTMLElement;
  private readonly hint: HTMLElement;

  constructor(
    root: HTMLElement,
    pageKey: () => string,
    private readonly announce: (text: string) => void,
  ) {
    this.pen = new Pen(pageKey, announce);
    this.blackout = h('div', { class: 'stage-blackout', hidden: true, 'aria-hidden': 'true' });
    this.blackout.addEventListener('click', () => this.setBlackout(false));
    this.help = h('div', {
      class: 'stage-help',
      hidden: true,
      role: 'dialog',
      'aria-labelledby': 'stage-help-title',
    });
    this.hint = h('p', { class: 'stage-hint' });
    this.relabel();
    root.append(this.pen.el, this.blackout, this.help, this.hint);
  }

  /** Rebuilds the texts in the current language. */
  relabel(): void {
    const close = h('button', { type: 'button' }, m.t('close'));
    close.addEventListener('click', () => this.setHelp(false));
    this.help.replaceChildren(
      h('h2', { id: 'stage-help-title' }, m.t('keysTitle')),
      h('dl', {}, ...KEYS.flatMap(([k, what]) => [h('dt', {}, h('kbd', {}, k)), h('dd', {}, m.t(what))])),
      close,
    );
    this.hint.textContent = m.t('keysHint');
  }

  get open(): boolean {
    return this.help.hidden !== true || this.blackout.hidden !== true || this.pen.active;
  }

  setBlackout(on: boolean): void {
    this.blackout.hidden = !on;
    this.announce(m.t(on ? 'blackoutOn' : 'blackoutOff'));
  }

  toggleBlackout(): void {
    this.setBlackout(this.blackout.hidden === true);
  }

  setHelp(on: boolean): void {
    this.help.hidden = !on;
    if (on) this.help.querySelector('button')?.focus();
  }

  /** The side panels beside the picture: open (the default) or closed, so the picture takes the width. */
  toggleDrawer(): void {
    const closed = document.documentElement.classList.toggle('drawer-closed');
    this.announce(m.t(closed ? 'drawerClosed' : 'drawerOpen'));
    window.dispatchEvent(new Event('resize'));
  }

  /** Esc: closes the help, then the black-out, then the pen; false when nothing was open. */
  closeTop(): boolean {
    if (this.help.hidden !== true) {
      this.setHelp(false);
      return true;
    }
    if (this.blackout.hidden !== true) {
      this.setBlackout(false);
      return true;
    }
    if (this.pen.active) {
      this.pen.setOn(false);
      return true;
    }
    return false;
  }

  /** Leaving presenter mode: everything closes, the strokes stay for the next time. */
  leave(): void {
    this.help.hidden = true;
    this.blackout.hidden = true;
    if (this.pen.active) this.pen.setOn(false);
    document.documentElement.classList.remove('drawer-closed');
  }
}
