// The self-study overview: what is practised, what is weak, the suggested next exercise, export and import.
import { getLang } from '../../services/i18n';
import { EXERCISE_IDS, EXERCISE_TYPES, exerciseType } from '../../quiz';
import { dueToday, suggestDue, summarise, type Progress } from '../../quiz/progress';
import { decideImport, mergeProgress, type ImportPlan } from '../../quiz/progress-import';
import { shellMsg } from '../../services/messages';
import { safeParse, storage } from '../../services/storage';
import { h, replace } from '../kit/dom';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { defineWidget, type WidgetInstance } from '../types';
import { exerciseHash } from './exercise';
import { msg } from './messages';
import { foreignProgressVersion, loadProgress, resetProgress, saveProgress } from './store';

const STATUS = { new: 's_new', weak: 's_weak', practising: 's_practising', strong: 's_strong' } as const;
const REASON = { wrong: 'r_wrong', review: 'r_review', new: 'r_new', later: 'r_later' } as const;
const CHAPTER = {
  colour: 'ch_colour',
  transform: 'ch_transform',
  raster: 'ch_raster',
  viewing: 'ch_viewing',
  textures: 'ch_textures',
  vr: 'ch_vr',
  shading: 'ch_shading',
  raytrace: 'ch_raytrace',
} as const;

function title(id: string): string {
  const t = exerciseType(id);
  return t === undefined ? id : getLang() === 'de' ? t.title.de : t.title.en;
}

function mount(host: HTMLElement): WidgetInstance {
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('progressCaption'));
  const info = h('p', { role: 'status' });
  const table = h('table', { class: 'data progress-table' });
  const suggestion = h('p', { class: 'suggestion' });
  const dueList = h('ul', { class: 'due-today', 'aria-labelledby': 'due-today-label' });
  const exportBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('exportProgress'));
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetProgress'));
  const file = h('input', { type: 'file', accept: 'application/json,.json', id: 'progress-import' });
  // Where the progress lives only as long as this page (a foreign record stored, or storage refusing).
  const keptNote = h('p', { class: 'hint kept-note', role: 'note', hidden: true });
  // The question an import asks when it could replace progress with less.
  const ask = h('div', { class: 'import-ask panel', role: 'group', hidden: true });
  host.append(
    suggestion,
    h('p', { id: 'due-today-label' }, msg.t('dueToday')),
    dueList,
    h('div', { class: 'table-wrap' }, table),
    keptNote,
    h('div', { class: 'button-row' }, exportBtn, resetBtn),
    h('p', {}, h('label', { for: 'progress-import' }, msg.t('importProgress')), ' ', file),
    ask,
    info,
    message.el,
    live.el,
  );

  function showKept(): void {
    const v = foreignProgressVersion();
    const text =
      v !== null ? msg.t('foreignStored', { v }) : storage.refused ? shellMsg.t('sessionOnly') : '';
    keptNote.textContent = text;
    keptNote.hidden = text === '';
  }

  function render(): void {
    const p = loadProgress();
    const rows = summarise(p, EXERCISE_IDS);
    replace(
      table,
      h('caption', {}, msg.t('progressCaption')),
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          ...[msg.t('skill'), msg.t('attempts'), msg.t('rate'), msg.t('status')].map((t) =>
            h('th', { scope: 'col' }, t),
          ),
        ),
      ),
      h(
        'tbody',
        {},
        ...rows.map((r) =>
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
    const now = Date.now();
    const next = suggestDue(p, EXERCISE_IDS, now);
    replace(
      suggestion,
      msg.t('suggestion'),
      ' ',
      next === undefined ? '–' : h('a', { href: exerciseHash(next.id, next.level) }, title(next.id)),
      next === undefined
        ? ''
        : ` (${msg.t('atLevel', { level: next.level })}, ${msg.t(REASON[next.reason])})`,
    );
    const due = dueToday(p, EXERCISE_TYPES, now);
    replace(
      dueList,
      ...Object.entries(due).map(([chapter, count]) =>
        h(
          'li',
          { 'data-chapter': chapter },
          msg.t('dueCount', { chapter: msg.t(CHAPTER[chapter as keyof typeof CHAPTER]), n: count }),
        ),
      ),
    );
    showKept();
    const practised = rows.filter((r) => r.attempts > 0).length;
    live.say(
      msg.t('overviewSay', {
        n: practised,
        strong: rows.filter((r) => r.status === 'strong').length,
        weak: rows.filter((r) => r.status === 'weak').length,
      }),
    );
  }

  exportBtn.addEventListener('click', () => {
    const blob = new Blob([JSON.stringify(loadProgress(), null, 2)], { type: 'application/json' });
    const url = URL.createObjectURL(blob);
    const a = h('a', { href: url, download: 'cg-progress.json' });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  });
  resetBtn.addEventListener('click', () => {
    resetProgress();
    render();
  });

  function closeAsk(): void {
    ask.hidden = true;
    ask.replaceChildren();
  }

  function take(p: Progress, text: string): void {
    closeAsk();
    saveProgress(p);
    info.textContent = text;
    render();
  }

  /** Shows what the file holds and lets the user merge (the default) or replace, or cancel. */
  function askHow(mine: Progress, theirs: Progress, skipped: number, plan: ImportPlan): void {
    const list = (ids: readonly string[]): string => ids.map(title).join(', ');
    const holds = plan.inFile.map((e) => `${title(e.id)} (${msg.t('attemptsN', { n: e.attempts })})`);
    const merge = h('button', { type: 'button' }, msg.t('importMerge'));
    const replaceBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('importReplace'));
    const cancel = h('button', { type: 'button', class: 'secondary' }, msg.t('importCancel'));
    merge.addEventListener('click', () =>
      take(mergeProgress(mine, theirs), msg.t('merged', { n: plan.takenByMerge.length })),
    );
    replaceBtn.addEventListener('click', () =>
      take(theirs, msg.t('imported', { n: Object.keys(theirs.skills).length })),
    );
    cancel.addEventListener('click', () => {
      closeAsk();
      info.textContent = msg.t('importCancelled');
    });
    replace(
      ask,
      h('p', {}, msg.t('importHolds', { n: plan.inFile.length, list: holds.join(', ') })),
      skipped > 0 ? h('p', {}, msg.t('importSkipped', { n: skipped })) : null,
      plan.lostByReplace.length > 0
        ? h('p', { class: 'warn' }, msg.t('importLoses', { list: list(plan.lostByReplace) }))
        : null,
      h('p', {}, msg.t('importAsk')),
      h('div', { class: 'button-row' }, merge, replaceBtn, cancel),
    );
    ask.hidden = false;
    merge.focus();
  }

  file.addEventListener('change', () => {
    const f = file.files?.[0];
    if (f === undefined) return;
    void f.text().then((text) => {
      file.value = '';
      closeAsk();
      info.textContent = '';
      message.show(null);
      const mine = loadProgress();
      const d = decideImport(mine, text.length > 1_000_000 ? undefined : safeParse(text), EXERCISE_IDS);
      if (d.action === 'take')
        take(d.progress, msg.t('imported', { n: Object.keys(d.progress.skills).length }));
      else if (d.action === 'ask') askHow(mine, d.theirs, d.skipped, d.plan);
      else if (d.read.kind === 'empty') info.textContent = msg.t('importEmpty', { n: d.read.skipped });
      else if (d.read.kind === 'foreign') message.show(msg.t('importForeign', { v: d.read.version }));
      else message.show(msg.t('importFailed'));
    });
  });

  render();
  return { destroy: () => live.destroy() };
}

export const overviewWidget = defineWidget({ params: {}, mount });
