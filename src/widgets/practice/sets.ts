// Exercise sets for lecturers: N variants of chosen types exported as Moodle XML or printed as a worksheet with
// a separate solution sheet (what the Moodle file holds is said beside its button, not on the sheet).
import './style.css';
import { getLang } from '../../services/i18n';
import { expectedText, type Exercise } from '../../quiz';
import { toMoodleXml } from '../../quiz/moodle';
import { h, replace, uid } from '../kit/dom';
import { rich } from '../kit/rich';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { bi } from './common';
import { figureCanvas, solutionList } from './form';
import { msg } from './messages';
import { model, params, type Action, type State, type View } from './sets-model';
import { setupControls } from './typechecks';

function sheetItem(ex: Exercise): HTMLElement {
  return h(
    'li',
    {},
    h('strong', {}, bi(ex.title)),
    h('p', {}, ...rich(bi(ex.question))),
    ex.figure === undefined ? null : figureCanvas(ex.figure),
    ...ex.fields.map((f) => h('p', { class: 'answer-line' }, ...rich(bi(f.label)), ': ____________________')),
  );
}

function solutionItem(ex: Exercise): HTMLElement {
  const answer = (f: Exercise['fields'][number]): string =>
    `${bi(f.label)} = ${f.kind === 'choice' ? bi(f.options[f.expected] ?? { de: '?', en: '?' }) : expectedText(f)}`;
  return h(
    'li',
    {},
    h('strong', {}, `${bi(ex.title)} (#${ex.seed})`),
    h('p', {}, ...rich(ex.fields.map(answer).join('; '))),
    solutionList(ex, false),
  );
}

function download(exercises: Exercise[]): void {
  const xml = toMoodleXml(exercises, getLang(), msg.t('category'));
  const url = URL.createObjectURL(new Blob([xml], { type: 'application/xml' }));
  const a = h('a', { href: url, download: `cg-exercises-${uid('set')}.xml` });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const sheet = h('section', { class: 'worksheet', 'aria-labelledby': 'ws-title' });
  const solutions = h('section', { class: 'solution-sheet', 'aria-labelledby': 'sol-title' });
  const moodleBtn = h('button', { type: 'button', class: 'primary' }, msg.t('downloadMoodle'));
  const printBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('printSheet'));
  const moodleNote = h('p', { class: 'note moodle-note' });
  let exercises: Exercise[] = [];
  const controls = setupControls(params, io.state(), (a) => io.dispatch(a));
  moodleBtn.addEventListener('click', () => download(exercises));
  printBtn.addEventListener('click', () => window.print());
  host.append(
    h(
      'div',
      { class: 'widget-body practice' },
      h(
        'div',
        { class: 'widget-side sets-controls' },
        ...controls.els,
        h('div', { class: 'button-row' }, moodleBtn, printBtn),
        moodleNote,
      ),
      // Focusable: in presenter mode this column scrolls, and it holds nothing else to focus.
      h(
        'div',
        { class: 'widget-figure', tabindex: 0, role: 'region', 'aria-label': msg.t('sheets') },
        sheet,
        solutions,
      ),
    ),
  );
  const write = (list: Exercise[], note: string): void => {
    exercises = list;
    moodleNote.textContent = note;
    moodleBtn.disabled = list.length === 0;
    replace(
      sheet,
      h('h2', { id: 'ws-title' }, `${msg.t('worksheet')} (${list.length})`),
      h('ol', { class: 'sheet-list' }, ...list.map(sheetItem)),
    );
    replace(
      solutions,
      h('h2', { id: 'sol-title' }, msg.t('solutionSheet')),
      h('ol', { class: 'sheet-list' }, ...list.map(solutionItem)),
    );
  };
  return {
    render(v, s) {
      controls.set(s);
      write(v.exercises, v.moodleNote);
    },
    announce: (v) => msg.t('setSummary', { n: v.exercises.length }),
    fail(s) {
      controls.set(s);
      write([], '');
    },
  };
}

export const setsWidget = defineModelWidget({ model, liveLabel: () => msg.t('worksheet'), view });
