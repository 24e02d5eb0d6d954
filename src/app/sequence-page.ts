// The lecture sequence's page (#/sequence): the list to edit, import and export, the link, the handout.
import { catalogMsg, findRoute } from '../chapters/catalog';
import { safeParse, storage } from '../services/storage';
import { h, replace } from '../widgets/kit/dom';
import {
  addEntry,
  nextEntry,
  EMPTY_SEQUENCE,
  entryProblem,
  moveEntry,
  parseSequence,
  removeEntry,
  sequenceFromQuery,
  sequenceToJson,
  sequenceToQuery,
  setNote,
  type Sequence,
  type SequenceEntry,
} from './sequence';
import { seqMsg as m } from './sequence-messages';
import { parseHash } from './router';

const KEY = 'sequence';

/** What the page needs from the shell. */
interface SequenceHost {
  notice(text: string, kind: 'info' | 'warn'): void;
  /** Starts presenting the sequence at entry `index`. */
  present(index: number): void;
}

const routeExists = (path: string): boolean => findRoute(path)?.widget !== undefined;

export function loadSequence(): Sequence {
  return storage.get<Sequence>(KEY, (raw) => parseSequence(raw) ?? undefined, EMPTY_SEQUENCE);
}

function saveSequence(s: Sequence): void {
  storage.set(KEY, s);
}

/** The widget's name for an entry (its catalogue title), or the link itself. */
function entryName(e: SequenceEntry): string {
  const found = findRoute(parseHash(e.link).path);
  return found?.widget === undefined ? e.link : catalogMsg.t(found.widget.title);
}

export const pageTitle = (): string => m.t('title');

/** The next openable entry from `from` going `d` (see `nextEntry`). */
export function next(s: Sequence, from: number, d: -1 | 1): ReturnType<typeof nextEntry> {
  return nextEntry(s, from, d, routeExists);
}

export const edgeText = (d: -1 | 1): string => m.t(d === 1 ? 'atEnd' : 'atStart');
export const nowAtText = (i: number, n: number): string => m.t('nowAt', { i: i + 1, n });

/** The problem of entry i as a notice text, or null. */
export function entryNotice(e: SequenceEntry, i: number): string | null {
  const p = entryProblem(e, routeExists);
  return p === null ? null : m.t(p, { i: i + 1, link: e.link.slice(0, 80) });
}

/** Adds a setup (its link and picture, taken when the button was pressed) to the stored sequence. */
export function addSetup(host: SequenceHost, link: string, picture: string): void {
  const s = loadSequence();
  const next = addEntry(s, { link, note: '', picture });
  if (next === s) return host.notice(m.t('full', { n: s.entries.length }), 'warn');
  saveSequence(next);
  host.notice(m.t('added', { n: next.entries.length }), 'info');
}

function download(name: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = h('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Renders the page into `main`; `query` may carry a sequence shared by link. */
export function sequencePage(main: HTMLElement, query: string, host: SequenceHost): void {
  let seq = loadSequence();
  const list = h('ol', { class: 'sequence-list' });
  const handout = h('section', { class: 'handout', 'aria-label': m.t('handout') });
  const titleIn = h('input', { type: 'text', id: 'seq-title', value: seq.title, maxlength: 200 });
  const update = (next: Sequence): void => {
    seq = next;
    saveSequence(seq);
    draw();
  };
  titleIn.addEventListener('change', () => update({ ...seq, title: titleIn.value }));

  function button(label: string, act: () => void, text = label): HTMLButtonElement {
    const b = h('button', { type: 'button', 'aria-label': label, title: label }, text);
    b.addEventListener('click', act);
    return b;
  }

  function item(e: SequenceEntry, i: number): HTMLElement {
    const n = i + 1;
    const note = h('textarea', { id: `seq-note-${i}`, rows: 2, maxlength: 1000 }, e.note);
    note.addEventListener('change', () => update(setNote(seq, i, note.value)));
    const problem = entryNotice(e, i);
    return h(
      'li',
      { class: 'sequence-entry' },
      h(
        'p',
        { class: 'sequence-name' },
        h('a', { href: problem === null ? e.link : '#/sequence' }, entryName(e)),
      ),
      problem === null ? null : h('p', { class: 'message', role: 'note' }, problem),
      h('label', { for: `seq-note-${i}` }, m.t('note', { i: n })),
      note,
      h(
        'div',
        { class: 'sequence-tools' },
        button(m.t('up', { i: n }), () => update(moveEntry(seq, i, -1)), '↑'),
        button(m.t('down', { i: n }), () => update(moveEntry(seq, i, 1)), '↓'),
        button(m.t('remove', { i: n }), () => update(removeEntry(seq, i)), '✕'),
        button(m.t('present', { i: n }), () => host.present(i), '▶'),
      ),
    );
  }

  function draw(): void {
    replace(list, ...seq.entries.map(item));
    if (seq.entries.length === 0) list.append(h('li', { class: 'hint' }, m.t('empty')));
    replace(
      handout,
      h('h2', {}, seq.title === '' ? m.t('handout') : seq.title),
      ...seq.entries.map((e, i) =>
        h(
          'figure',
          { class: 'handout-entry' },
          e.picture === ''
            ? h('p', {}, m.t('noPicture'))
            : h('img', { src: e.picture, alt: entryName(e), width: 360 }),
          h(
            'figcaption',
            {},
            h('strong', {}, m.t('entry', { i: i + 1, name: entryName(e) })),
            h('br'),
            e.note,
          ),
        ),
      ),
    );
  }

  const fileIn = h('input', { type: 'file', accept: 'application/json,.json', id: 'seq-import' });
  fileIn.addEventListener('change', () => {
    const f = fileIn.files?.[0];
    if (f === undefined) return;
    void f.text().then((t) => {
      const parsed = f.size > 5_000_000 ? null : parseSequence(safeParse(t));
      if (parsed === null) return host.notice(m.t('importBad'), 'warn');
      update(parsed);
      titleIn.value = parsed.title;
      host.notice(m.t('imported', { n: parsed.entries.length }), 'info');
      parsed.entries.forEach((e, i) => {
        const p = entryNotice(e, i);
        if (p !== null) host.notice(p, 'warn');
      });
    });
    fileIn.value = '';
  });

  const copy = async (): Promise<void> => {
    const url = `${location.origin}${location.pathname}#/sequence?${sequenceToQuery(seq)}`;
    try {
      await navigator.clipboard.writeText(url);
      host.notice(m.t('linkCopied', { url }), 'info');
    } catch {
      host.notice(m.t('linkCopyFailed', { url }), 'info');
    }
  };

  replace(
    main,
    h('h1', { tabindex: -1 }, m.t('title')),
    h('p', { class: 'lead' }, m.t('intro')),
    fromLink(query, host, (s, how) => {
      update(how === 'replace' ? s : { ...seq, entries: [...seq.entries, ...s.entries].slice(0, 60) });
      titleIn.value = seq.title;
      history.replaceState(history.state, '', '#/sequence');
    }),
    h('div', { class: 'sequence-head' }, h('label', { for: 'seq-title' }, m.t('seqTitle')), titleIn),
    h(
      'div',
      { class: 'sequence-actions' },
      button(m.t('presentAll'), () => host.present(0)),
      button(m.t('exportFile'), () => download('sequence.json', sequenceToJson(seq))),
      h('label', { for: 'seq-import', class: 'file-button' }, m.t('importFile')),
      fileIn,
      button(m.t('copyLink'), () => void copy()),
      button(m.t('print'), () => window.print()),
      button(m.t('clear'), () => update(EMPTY_SEQUENCE)),
    ),
    list,
    handout,
  );
  draw();
}

/** The offer of a sequence that came in the link, or nothing. */
function fromLink(
  query: string,
  host: SequenceHost,
  take: (s: Sequence, how: 'replace' | 'append') => void,
): HTMLElement | null {
  if (!/(?:^|&)s=/.test(query)) return null;
  const s = sequenceFromQuery(query, safeParse);
  if (s === null) {
    host.notice(m.t('linkBad'), 'warn');
    return null;
  }
  const use = h('button', { type: 'button' }, m.t('useIt'));
  const append = h('button', { type: 'button', class: 'secondary' }, m.t('appendIt'));
  const box = h(
    'div',
    { class: 'notice info', role: 'status' },
    h('span', {}, m.t('fromLink', { n: s.entries.length })),
    use,
    append,
  );
  use.addEventListener('click', () => (box.remove(), take(s, 'replace')));
  append.addEventListener('click', () => (box.remove(), take(s, 'append')));
  return box;
}
