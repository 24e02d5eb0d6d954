// The app shell: header (language, theme, presenter mode, copy link), notices, and the routed page.
import {
  CHAPTERS,
  catalogMsg,
  findRoute,
  type ChapterEntry,
  type TextKey,
  type WidgetEntry,
} from '../chapters/catalog';
import type { catalogText as CatalogText } from '../chapters/catalog-texts';
import { h, replace, type Attrs } from '../widgets/kit/dom';
import { rich } from '../widgets/kit/richtext';
import type { WidgetInstance } from '../widgets/types';
import { getLang, LANGS, onLangChange, setLang } from '../services/i18n';
import { shellMsg as m } from '../services/messages';
import type { ParamNotice } from '../services/params';
import { isPresenter, keyTarget, presenterCommand, setPresenter, toggleFullscreen } from './presenter';
import { formatHash, parseHash, type Location } from './router';
import { oneOf, storage } from '../services/storage';
import { onNote, type Note } from '../services/notify';
import { isChunkFailure } from './update';
import type { Stage } from './stage';
import { thumbnail } from './thumbnail';

const THEMES = ['auto', 'light', 'dark'] as const;
type Theme = (typeof THEMES)[number];

interface Mounted {
  key: string;
  instance: WidgetInstance;
}

export class Shell {
  private readonly header: HTMLElement;
  private readonly notices: HTMLElement;
  /** The offer of a new build: it stays across pages (route notices do not). */
  private readonly updateBar: HTMLElement;
  private readonly main: HTMLElement;
  private readonly announcer: HTMLElement;
  private readonly root: HTMLElement;
  /** The presenter's stage extras (black-out, help, pen): loaded the first time presenter mode is on. */
  private stage: Stage | null = null;
  private stageLoading: Promise<Stage> | null = null;
  /** The lecture sequence being presented: the index of the entry shown, or null. */
  private playing: number | null = null;
  /** The moves through the sequence, one after the other (a remote pressed twice must not skip a setup). */
  private advancing: Promise<void> = Promise.resolve();
  /** A setup being added to the sequence: the sequence page waits for it. */
  private adding: Promise<void> = Promise.resolve();
  private readonly pending: [string, 'info' | 'warn'][] = [];
  /** The intros and summaries: not in the first page's JS; loaded at once, filled in when they arrive. */
  private texts: typeof CatalogText | null = null;
  private textsLoading: Promise<typeof CatalogText> | null = null;
  private mounted: Mounted | null = null;
  private renderedKey = '';
  private navCount = 0;

  constructor(root: HTMLElement) {
    this.header = h('header', { class: 'app-header' });
    this.notices = h('section', { class: 'notices', 'aria-label': m.t('notices') });
    this.updateBar = h('div', { class: 'notices update-bar' });
    this.main = h('main', { id: 'content', tabindex: -1 });
    this.announcer = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
    replace(root, this.header, this.updateBar, this.notices, this.main, this.announcer);
    this.root = root;
    this.applyTheme(storage.get<Theme>('theme', oneOf(THEMES), 'auto'));
    // Under 'auto' the CSS follows the system's scheme by itself; the canvases read their colours once per
    // drawing, so tell them when the system switches (e.g. at dusk, or a lecturer's laptop going dark).
    window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
      if (document.documentElement.dataset.theme === undefined) window.dispatchEvent(new Event('cgc-theme'));
    });
    document.documentElement.lang = getLang();
    if (storage.get('presenter', (v) => (typeof v === 'boolean' ? v : undefined), false)) {
      setPresenter(true);
      void this.loadStage();
    }
    window.addEventListener('hashchange', () => this.route(false));
    window.addEventListener('keydown', (e) => this.onKey(e));
    onLangChange(() => this.relabel());
    this.buildHeader();
    this.route(true);
    // Said once: a store that refuses writes (full, a private window) keeps everything only for this tab.
    const exportLink = { href: '#/practice/overview', text: m.t('exportProgressLink') };
    storage.onRefused(() => this.notice(m.t('sessionOnly'), 'warn', exportLink));
    onNote((n: Note) => this.notice(n.text, 'warn', n.link));
  }

  private buildHeader(): void {
    const langSel = h(
      'select',
      { id: 'lang-select' },
      ...LANGS.map((l) =>
        h('option', { value: l, selected: l === getLang(), lang: l }, l === 'de' ? 'Deutsch' : 'English'),
      ),
    );
    langSel.addEventListener('change', () => setLang(langSel.value === 'en' ? 'en' : 'de'));
    const theme = storage.get<Theme>('theme', oneOf(THEMES), 'auto');
    const themeSel = h(
      'select',
      { id: 'theme-select' },
      ...THEMES.map((t) =>
        h(
          'option',
          { value: t, selected: t === theme },
          m.t(t === 'auto' ? 'themeAuto' : t === 'light' ? 'themeLight' : 'themeDark'),
        ),
      ),
    );
    themeSel.addEventListener('change', () => {
      const t = oneOf(THEMES)(themeSel.value) ?? 'auto';
      storage.set('theme', t);
      this.applyTheme(t);
    });
    const presenterBtn = h(
      'button',
      {
        type: 'button',
        id: 'presenter-toggle',
        'aria-pressed': String(isPresenter()),
        'aria-keyshortcuts': 'P',
      },
      m.t('presenter'),
    );
    presenterBtn.addEventListener('click', () => this.presenter(!isPresenter()));
    const copyBtn = h('button', { type: 'button', id: 'copy-link' }, m.t('copyLink'));
    copyBtn.addEventListener('click', () => void this.copyLink());
    const leave = h(
      'button',
      { type: 'button', class: 'leave-presenter', id: 'leave-presenter' },
      m.t('leavePresenter'),
    );
    leave.addEventListener('click', () => this.presenter(false));
    replace(
      this.header,
      h('a', { class: 'skip-link', href: '#content' }, m.t('skipToContent')),
      h(
        'a',
        { class: 'brand', href: '#/' },
        h('span', { class: 'brand-title' }, m.t('appTitle')),
        h('span', { class: 'brand-sub' }, m.t('appSubtitle')),
      ),
      h(
        'div',
        { class: 'header-tools' },
        h('label', { for: 'lang-select' }, m.t('language')),
        langSel,
        h('label', { for: 'theme-select' }, m.t('theme')),
        themeSel,
        copyBtn,
        h('a', { href: '#/sequence', class: 'sequence-link' }, m.t('sequenceLink')),
        presenterBtn,
      ),
      leave,
    );
    // The skip link must not change the route: move focus instead.
    this.header.querySelector('.skip-link')?.addEventListener('click', (e) => {
      e.preventDefault();
      this.main.focus();
    });
  }

  private applyTheme(t: Theme): void {
    if (t === 'auto') delete document.documentElement.dataset.theme;
    else document.documentElement.dataset.theme = t;
    window.dispatchEvent(new Event('cgc-theme'));
  }

  /** The page the pen's strokes belong to: the widget (or page) and its step. */
  private pageKey(): string {
    const w = this.mounted;
    return w === null ? parseHash(location.hash).path : `${w.key}#${w.instance.at?.() ?? 0}`;
  }

  /** Loads the stage extras once (they are not needed off the projector, so not in the first page's JS). */
  private loadStage(): Promise<Stage> {
    this.stageLoading ??= import('./stage').then(({ Stage }) => {
      this.stage = new Stage(
        this.root,
        () => this.pageKey(),
        (t) => (this.announcer.textContent = t),
      );
      return this.stage;
    });
    return this.stageLoading;
  }

  /** Runs `act` on the stage, loading it first if need be. */
  private onStage(act: (s: Stage) => void): void {
    if (this.stage !== null) act(this.stage);
    else void this.loadStage().then(act);
  }

  private presenter(on: boolean): void {
    if (!on) this.stage?.leave();
    if (!on) this.playing = null;
    setPresenter(on);
    // A widget with steps starts at step 0 on the projector, so the first → is the first step.
    if (on) this.mounted?.instance.start?.();
    this.markColumns();
    if (on) this.onStage((s) => s.pen.redraw());
    document.getElementById('presenter-toggle')?.setAttribute('aria-pressed', String(on));
    this.announcer.textContent = on ? m.t('presenterOn') : m.t('presenterOff');
  }

  /** On the stage the widget's columns scroll inside themselves: each is then a tab stop, so keys can scroll it. */
  private markColumns(): void {
    const on = isPresenter();
    for (const el of this.main.querySelectorAll('.widget-figure, .widget-side, .widget > .tf-widget')) {
      if (on) el.setAttribute('tabindex', '0');
      else if (el.getAttribute('tabindex') === '0') el.removeAttribute('tabindex');
    }
  }

  private onKey(e: KeyboardEvent): void {
    if (e.defaultPrevented) return;
    const cmd = presenterCommand(e.key, isPresenter(), keyTarget(e.target), {
      ctrl: e.ctrlKey,
      alt: e.altKey,
      meta: e.metaKey,
    });
    if (cmd === null) return;
    e.preventDefault();
    // On the stage the page never scrolls (a step may move focus or grow a table).
    if (isPresenter()) requestAnimationFrame(() => window.scrollTo(0, 0));
    const w = this.mounted?.instance;
    switch (cmd) {
      case 'toggle':
        return this.presenter(!isPresenter());
      case 'leave':
        return this.stage?.closeTop() === true ? undefined : this.presenter(false);
      case 'fullscreen':
        return toggleFullscreen();
      case 'forward':
      case 'back': {
        const d = cmd === 'forward' ? 1 : -1;
        const before = w?.at?.();
        w?.step?.(d);
        // In a lecture sequence, past the widget's last (or first) step comes the next (previous) setup.
        // While a setup is still loading, the keys wait for it (they do not skip the setups after it).
        if (this.playing !== null && this.main.querySelector('.widget:not([data-ready])') !== null) return;
        if (this.playing !== null && (w?.step === undefined || w.at?.() === before)) this.queueAdvance(d);
        return this.stage?.pen.redraw();
      }
      case 'reset':
        w?.reset?.();
        return this.stage?.pen.redraw();
      case 'blackout':
        return this.onStage((s) => s.toggleBlackout());
      case 'help':
        return this.onStage((s) => s.setHelp(true));
      case 'drawer':
        return this.onStage((s) => s.toggleDrawer());
      case 'draw':
        return this.onStage((s) => s.pen.setOn(!s.pen.active));
      case 'undo':
        return this.stage?.pen.undo();
    }
  }

  /** "Add to sequence" on a widget's page: the setup with its link and a small picture. */
  private addToSequenceButton(): HTMLElement {
    const b = h('button', { type: 'button', class: 'secondary add-to-sequence' }, m.t('addToSequence'));
    b.addEventListener('click', () => {
      // The link and the picture now: the page may change before the sequence's module has loaded.
      const link = location.hash;
      const picture = thumbnail();
      const host = { notice: (t: string, k: 'info' | 'warn') => this.notice(t, k), present: () => undefined };
      this.adding = import('./sequence-page').then((p) => p.addSetup(host, link, picture));
    });
    return b;
  }

  private async sequencePage(loc: Location): Promise<void> {
    const nav = this.navCount;
    await this.adding.catch(() => undefined);
    const page = await import('./sequence-page');
    if (nav !== this.navCount) return;
    this.title(page.pageTitle());
    page.sequencePage(this.main, loc.query, {
      notice: (t, k) => this.notice(t, k),
      present: (i) => void this.present(i),
    });
  }

  /** Starts presenting the stored sequence at entry `from` (or the first openable one after it). */
  private async present(from: number): Promise<void> {
    const { loadSequence } = await import('./sequence-page');
    const seq = loadSequence();
    this.playing = from - 1;
    if (!isPresenter()) this.presenter(true);
    if (seq.entries.length > 0) await this.advance(1);
  }

  private queueAdvance(d: 1 | -1): void {
    this.advancing = this.advancing.then(() => this.advance(d)).catch(() => undefined);
  }

  /** Moves the sequence on by `d`, skipping (and naming) entries that cannot be opened. */
  private async advance(d: 1 | -1): Promise<void> {
    if (this.playing === null) return;
    const page = await import('./sequence-page');
    const seq = page.loadSequence();
    const next = page.next(seq, this.playing, d);
    if (next === null) {
      // Said once, however often the remote is pressed at the end.
      const text = page.edgeText(d);
      if (![...this.notices.children].some((n) => n.textContent?.includes(text) === true))
        this.notice(text, 'info');
      return;
    }
    for (const i of next.skipped) {
      const e = seq.entries[i];
      const text = e === undefined ? null : page.entryNotice(e, i);
      if (text !== null) this.pending.push([text, 'warn']);
    }
    this.playing = next.index;
    this.pending.push([page.nowAtText(next.index, seq.entries.length), 'info']);
    const link = seq.entries[next.index]?.link ?? '#/';
    // At once, not on a later hashchange: a key pressed meanwhile would still reach the widget being left.
    if (location.hash !== link) history.pushState(history.state, '', link);
    this.renderedKey = '';
    this.route(false);
  }

  private async copyLink(): Promise<void> {
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      this.notice(m.t('linkCopied', { url }), 'info');
    } catch {
      this.notice(m.t('linkCopyFailed', { url }), 'info');
    }
  }

  /** A visible, dismissible notice, with an optional link to act on it. */
  notice(text: string, kind: 'info' | 'warn', link?: { href: string; text: string }): void {
    const close = h('button', { type: 'button', class: 'notice-close', 'aria-label': m.t('dismiss') }, '×');
    const n = h(
      'div',
      { class: `notice ${kind}`, role: kind === 'warn' ? 'alert' : 'status' },
      h(
        'span',
        {},
        text,
        link === undefined ? null : ' ',
        link === undefined ? null : h('a', { href: link.href }, link.text),
      ),
      close,
    );
    close.addEventListener('click', () => n.remove());
    this.notices.append(n);
  }

  /** "A new version is available — reload", once, until taken. */
  offerReload(reload: () => void = () => location.reload()): void {
    if (this.updateBar.childElementCount > 0) return;
    this.updateBar.append(this.reloadOffer(reload));
  }

  private reloadOffer(reload: () => void): HTMLElement {
    const btn = h('button', { type: 'button' }, m.t('reload'));
    btn.addEventListener('click', () => reload());
    return h('div', { class: 'notice info', role: 'status' }, h('span', {}, m.t('newVersion'), ' '), btn);
  }

  private paramNotice(n: ParamNotice): string {
    switch (n.kind) {
      case 'bad':
        return m.t('paramBad', { key: n.key, reason: n.reason });
      case 'clamped':
        return m.t('paramClamped', { key: n.key, value: n.value });
      case 'tooLong':
        return m.t('paramTooLong');
    }
  }

  private unmount(): unknown {
    const saved = this.mounted?.instance.save?.();
    try {
      this.mounted?.instance.destroy();
    } catch {
      // A widget that fails to clean up must not block the next page.
    }
    this.mounted = null;
    return saved;
  }

  /** Renders the page of the current hash (unless it is the one already shown). */
  private route(first: boolean): void {
    const loc = parseHash(location.hash);
    const key = `${getLang()}|${loc.path}?${loc.query}`;
    if (key === this.renderedKey) return;
    this.renderedKey = key;
    this.unmount();
    this.notices.replaceChildren();
    // Notices about the way here (a lecture sequence skipping a broken entry) outlive the clearing.
    for (const [text, kind] of this.pending.splice(0)) this.notice(text, kind);
    this.render(loc, first, undefined);
  }

  private render(loc: Location, first: boolean, restored: unknown): void {
    const nav = ++this.navCount;
    const found = loc.path === '/' ? null : findRoute(loc.path);
    if (loc.path === '/') {
      this.home();
    } else if (loc.path === '/sequence') {
      void this.sequencePage(loc);
    } else if (found === null) {
      this.notice(m.t('notFound', { path: loc.path === '/?' ? '…' : loc.path }), 'warn');
      this.home();
    } else if (found.widget === undefined) {
      this.chapterPage(found.chapter);
    } else {
      void this.widgetPage(found.chapter, found.widget, loc, nav, restored);
    }
    if (!first) this.main.querySelector('h1')?.focus();
  }

  /** After a language switch: the header and the page again, the widget with its transient state. */
  private relabel(): void {
    this.stage?.relabel();
    document.documentElement.lang = getLang();
    this.buildHeader();
    this.notices.setAttribute('aria-label', m.t('notices'));
    const loc = parseHash(location.hash);
    this.renderedKey = `${getLang()}|${loc.path}?${loc.query}`;
    const saved = this.unmount();
    this.notices.replaceChildren();
    this.render(loc, true, saved);
  }

  private title(...parts: string[]): void {
    document.title = [...parts, m.t('appTitle')].join(' – ');
  }

  private home(): void {
    this.title();
    replace(
      this.main,
      h('h1', { tabindex: -1 }, m.t('appTitle')),
      h('p', { class: 'lead' }, m.t('homeIntro')),
      h('h2', { class: 'visually-hidden' }, m.t('chapters')),
      h('ol', { class: 'chapter-list' }, ...CHAPTERS.map((c) => h('li', {}, this.chapterCard(c)))),
    );
  }

  /** An element holding a catalogue text: filled now if the texts are loaded, else as soon as they are. */
  private textEl<K extends keyof HTMLElementTagNameMap>(
    tag: K,
    attrs: Attrs,
    key: TextKey,
    prefix = '',
  ): HTMLElementTagNameMap[K] {
    const el = h(tag, attrs);
    const fill = (t: typeof CatalogText): void => {
      // Marked sub- and superscripts ("L_{white}") as real ones, never a raw "_" (#21.6).
      replace(el, prefix, ...rich(t.t(key)));
    };
    if (this.texts !== null) fill(this.texts);
    else {
      this.textsLoading ??= import('../chapters/catalog-texts').then(({ catalogText }) => {
        this.texts = catalogText;
        return catalogText;
      });
      void this.textsLoading.then(fill);
    }
    return el;
  }

  private chapterCard(c: ChapterEntry): HTMLElement {
    return h(
      'section',
      { class: 'chapter-card', 'aria-labelledby': `ch-${c.id}` },
      h('h3', { id: `ch-${c.id}` }, h('a', { href: `#/${c.id}` }, catalogMsg.t(c.title))),
      this.textEl('p', {}, c.intro),
      h('ul', { class: 'widget-list' }, ...c.widgets.map((w) => this.widgetLink(c, w))),
    );
  }

  private widgetLink(c: ChapterEntry, w: WidgetEntry): HTMLElement {
    return h(
      'li',
      {},
      h('a', { href: `#/${c.id}/${w.id}` }, catalogMsg.t(w.title)),
      this.textEl('span', { class: 'widget-summary' }, w.summary, ' – '),
    );
  }

  private breadcrumb(c: ChapterEntry): HTMLElement {
    return h(
      'nav',
      { class: 'breadcrumb', 'aria-label': 'Breadcrumb' },
      h('a', { href: '#/' }, m.t('home')),
      ' › ',
      h('a', { href: `#/${c.id}` }, catalogMsg.t(c.title)),
    );
  }

  private chapterPage(c: ChapterEntry): void {
    this.title(catalogMsg.t(c.title));
    replace(
      this.main,
      h('nav', { class: 'breadcrumb', 'aria-label': 'Breadcrumb' }, h('a', { href: '#/' }, m.t('home'))),
      h('h1', { tabindex: -1 }, catalogMsg.t(c.title)),
      this.textEl('p', { class: 'lead' }, c.intro),
      h('h2', {}, m.t('widgetsOf', { chapter: catalogMsg.t(c.title) })),
      h('ul', { class: 'widget-list' }, ...c.widgets.map((w) => this.widgetLink(c, w))),
    );
  }

  private async widgetPage(
    c: ChapterEntry,
    w: WidgetEntry,
    loc: Location,
    nav: number,
    restored: unknown,
  ): Promise<void> {
    this.title(catalogMsg.t(w.title), catalogMsg.t(c.title));
    const host = h(
      'section',
      { class: 'widget', 'aria-labelledby': 'widget-title', 'data-widget': `${c.id}/${w.id}` },
      h('p', {}, m.t('loading')),
    );
    replace(
      this.main,
      // The way here and "Add to sequence" share one row: the widget starts as high up as it can.
      h('div', { class: 'crumb-row' }, this.breadcrumb(c), this.addToSequenceButton()),
      h('h1', { id: 'widget-title', tabindex: -1 }, catalogMsg.t(w.title)),
      this.textEl('p', { class: 'lead' }, w.summary),
      host,
    );
    let mod: Awaited<ReturnType<ChapterEntry['load']>>;
    try {
      mod = await c.load();
    } catch (e) {
      if (nav !== this.navCount) return;
      // A chunk that is gone (a new build was deployed under this page) is no error to the user: reload.
      if (isChunkFailure(e) && navigator.onLine)
        replace(
          host,
          this.reloadOffer(() => location.reload()),
        );
      else
        replace(host, h('p', { class: 'message', role: 'alert' }, m.t('loadFailed', { reason: String(e) })));
      return;
    }
    if (nav !== this.navCount) return; // the user went elsewhere meanwhile
    const def = Object.hasOwn(mod.widgets, w.id) ? mod.widgets[w.id] : undefined;
    if (def === undefined) {
      replace(host, h('p', { class: 'message', role: 'alert' }, m.t('loadFailed', { reason: w.id })));
      return;
    }
    const { decodeParams, encodeParams } = await import('../services/params');
    if (nav !== this.navCount) return;
    const { values, notices } = decodeParams(def.params, loc.query);
    for (const n of notices) this.notice(this.paramNotice(n), 'warn');
    const mountWith = (saved: unknown): void => {
      host.replaceChildren();
      try {
        const instance = def.mount(host, {
          values,
          restored: saved,
          setParams: (v) => {
            const query = encodeParams(def.params, v);
            const hash = formatHash(`/${c.id}/${w.id}`, query);
            history.replaceState(history.state, '', hash);
            this.renderedKey = `${getLang()}|/${c.id}/${w.id}?${query}`;
          },
        });
        this.mounted = { key: `${c.id}/${w.id}`, instance };
        this.markColumns();
        // Opened on the projector (not a remount after a language switch): at step 0.
        if (isPresenter() && saved === undefined) instance.start?.();
        this.stage?.pen.redraw();
        host.dataset.ready = 'true';
      } catch (e) {
        replace(
          host,
          h(
            'p',
            { class: 'message', role: 'alert' },
            m.t('widgetFailed', { reason: e instanceof Error ? e.message : String(e) }),
          ),
        );
      }
    };
    mountWith(restored);
  }
}
