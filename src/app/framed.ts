// Refusing to run inside a frame (clickjacking): where a host sends no frame-ancestors header, the app itself
// shows only a link that opens it on its own.
import { h, replace } from '../widgets/kit/dom';
import { getLang } from '../services/i18n';
import { shellMsg as m } from '../services/messages';

/** True inside any frame; reading `window.top` across origins is allowed (comparing it is all we do). */
export function isFramed(): boolean {
  try {
    return window.top !== window.self;
  } catch {
    return true;
  }
}

/** The whole page when framed: a sentence and a link that opens this very URL in a tab of its own. */
export function framedPage(root: HTMLElement): void {
  document.documentElement.lang = getLang();
  replace(
    root,
    h(
      'main',
      { class: 'framed' },
      h('h1', {}, m.t('appTitle')),
      h('p', {}, m.t('framed')),
      h(
        'p',
        {},
        h('a', { href: location.href, target: '_blank', rel: 'noopener noreferrer' }, m.t('openAlone')),
      ),
    ),
  );
}
