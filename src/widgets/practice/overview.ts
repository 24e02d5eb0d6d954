// The self-study overview: what is practised, what is weak, the suggested next exercise, export and import.
import './style.css';
import { exerciseType } from '../../quiz';
import type { Progress } from '../../quiz/progress';
import { shellMsg } from '../../services/messages';
import { safeParse, storage } from '../../services/storage';
import { h, replace } from '../kit/dom';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { bi } from './common';
import { exerciseHash } from './exercise-model';
import { msg } from './messages';
import { model, type Action, type Note, type State, type View } from './overview-model';
import { foreignProgressVersion, loadProgress, resetProgress, saveProgress } from './store';

const STATUS = { new: 's_new', weak: 's_weak', practising: 's_practising', strong: 's_strong' } as const;
const REASON = { wrong: 'r_wrong', review: 'r_review', new: 'r_new', later: 'r_later' } as const;
const CHAPTER = {
  colour: 'ch_colour',
  transform: 'ch_transform',
  raster: 'ch_raster',
  viewing: 'ch_viewing',
  textures: 'ch_textures',
  visibility: 'ch_visibility',
  tonemap: 'ch_tonemap',
  vr: 'ch_vr',
  shading: 'ch_shading',
  raytrace: 'ch_raytrace',
} as const;

function title(id: string): string {
  const t = exerciseType(id);
  return t === undefined ? id : bi(t.title);
}

const say = (n: Note | null): string => (n === null ? '' : msg.t(n.key, n.vars));

/** Reads the stored progress into the state (on mount and after a reset). */
function load(io: ViewIO<State, Action>, progress: Progress = loadProgress()): void {
  io.dispatch({
    type: 'loaded',
    progress,
    now: Date.now(),
    kept: { foreign: foreignProgressVersion(), refused: storage.refused },
  });
}

/** Dispatches `a`; where it changed the progress (an import), the new progress is stored. */
function act(io: ViewIO<State, Action>, a: Action): void {
  const before = io.state().progress;
  io.dispatch(a);
  const after = io.state().progress;
  if (after !== before) {
    saveProgress(after);
    load(io, after);
  }
}

function progressTable(table: HTMLTableElement, v: View): void {
  const heads: Array<[string, boolean]> = [
    [msg.t('skill'), false],
    [msg.t('attempts'), true],
    [msg.t('rate'), true],
    [msg.t('status'), false],
  ];
  replace(
    table,
    h('caption', {}, msg.t('progressCaption')),
    h(
      'thead',
      {},
      h('tr', {}, ...heads.map(([t, num]) => h('th', { scope: 'col', class: num ? 'num' : undefined }, t))),
    ),
    h(
      'tbody',
      {},
      ...v.rows.map((r) =>
        h(
          'tr',
          { 'data-skill': r.id },
          h('th', { scope: 'row' }, h('a', { href: exerciseHash(r.id) }, title(r.id))),
          h('td', { class: 'num' }, String(r.attempts)),
          h('td', { class: 'num' }, r.rate === null ? '–' : `${Math.round(r.rate * 100)} %`),
          h('td', { class: `status-${r.status}` }, msg.t(STATUS[r.status])),
        ),
      ),
    ),
  );
}

/** The import's question (merge, replace or cancel) and its buttons, written from the state. */
function importAsk(io: ViewIO<State, Action>) {
  const el = h('div', { class: 'import-ask panel', role: 'group', hidden: true });
  const merge = h('button', { type: 'button' }, msg.t('importMerge'));
  const replaceBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('importReplace'));
  const cancel = h('button', { type: 'button', class: 'secondary' }, msg.t('importCancel'));
  merge.addEventListener('click', () => act(io, { type: 'merge' }));
  replaceBtn.addEventListener('click', () => act(io, { type: 'replace' }));
  cancel.addEventListener('click', () => act(io, { type: 'cancel' }));
  const text = h('div');
  el.append(text, h('div', { class: 'button-row' }, merge, replaceBtn, cancel));
  let open = false;
  function render(s: State): void {
    const a = s.ask;
    el.hidden = a === null;
    if (a === null) {
      open = false;
      return text.replaceChildren();
    }
    const holds = a.plan.inFile.map((e) => `${title(e.id)} (${msg.t('attemptsN', { n: e.attempts })})`);
    replace(
      text,
      h('p', {}, msg.t('importHolds', { n: a.plan.inFile.length, list: holds.join(', ') })),
      a.skipped > 0 ? h('p', {}, msg.t('importSkipped', { n: a.skipped })) : null,
      a.plan.lostByReplace.length > 0
        ? h(
            'p',
            { class: 'warn' },
            msg.t('importLoses', { list: a.plan.lostByReplace.map(title).join(', ') }),
          )
        : null,
      h('p', {}, msg.t('importAsk')),
    );
    if (!open) merge.focus();
    open = true;
  }
  return { el, render };
}

function importControls(io: ViewIO<State, Action>): HTMLElement {
  const file = h('input', { type: 'file', accept: 'application/json,.json', id: 'progress-import' });
  file.addEventListener('change', () => {
    const f = file.files?.[0];
    if (f === undefined) return;
    void f.text().then((text) => {
      file.value = '';
      act(io, { type: 'file', raw: text.length > 1_000_000 ? undefined : safeParse(text) });
    });
  });
  return h('p', {}, h('label', { for: 'progress-import' }, msg.t('importProgress')), ' ', file);
}

function download(): void {
  const blob = new Blob([JSON.stringify(loadProgress(), null, 2)], { type: 'application/json' });
  const url = URL.createObjectURL(blob);
  const a = h('a', { href: url, download: 'cg-progress.json' });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const info = h('p', { role: 'status' });
  const table = h('table', { class: 'data progress-table' });
  const suggestion = h('p', { class: 'suggestion' });
  const dueList = h('ul', { class: 'due-today', 'aria-labelledby': 'due-today-label' });
  const exportBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('exportProgress'));
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetProgress'));
  // Where the progress lives only as long as this page (a foreign record stored, or storage refusing).
  const keptNote = h('p', { class: 'hint kept-note', role: 'note', hidden: true });
  const ask = importAsk(io);
  exportBtn.addEventListener('click', download);
  resetBtn.addEventListener('click', () => {
    resetProgress();
    load(io);
  });
  host.append(
    suggestion,
    h('p', { id: 'due-today-label' }, msg.t('dueToday')),
    dueList,
    // The whole table, without a scroll box of its own: every exercise type is in view.
    h('div', { class: 'table-wrap progress-wrap' }, table),
    keptNote,
    h('div', { class: 'button-row' }, exportBtn, resetBtn),
    importControls(io),
    ask.el,
    info,
  );
  load(io);
  return {
    render(v, s) {
      progressTable(table, v);
      replace(
        suggestion,
        msg.t('suggestion'),
        ' ',
        v.next === undefined
          ? '–'
          : h('a', { href: exerciseHash(v.next.id, v.next.level) }, title(v.next.id)),
        v.next === undefined
          ? ''
          : ` (${msg.t('atLevel', { level: v.next.level })}, ${msg.t(REASON[v.next.reason])})`,
      );
      replace(
        dueList,
        ...v.due.map(([chapter, n]) =>
          h(
            'li',
            { 'data-chapter': chapter },
            msg.t('dueCount', { chapter: msg.t(CHAPTER[chapter as keyof typeof CHAPTER]), n }),
          ),
        ),
      );
      const kept =
        s.kept.foreign !== null
          ? msg.t('foreignStored', { v: s.kept.foreign })
          : s.kept.refused
            ? shellMsg.t('sessionOnly')
            : '';
      keptNote.textContent = kept;
      keptNote.hidden = kept === '';
      ask.render(s);
      info.textContent = say(s.info);
      io.message.show(s.error === null ? null : say(s.error));
    },
    announce: (v) => v.say,
  };
}

export const overviewWidget = defineModelWidget({
  model,
  liveLabel: () => msg.t('progressCaption'),
  view,
});
