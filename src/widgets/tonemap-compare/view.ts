// The "global against local" widget: both mappings of one image side by side, the local contrast each keeps and
// the time each took, in a table.
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { hdrControls, PictureFigure, probeHint } from '../kit/hdr-view';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { model, params, type Action, type Row, type State, type View } from './model';

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const onProbe = (u: number, v: number): void => io.dispatch({ type: 'probe', u, v });
  const global = new PictureFigure(msg.t('globalTitle'), 'tonemap-global.png', onProbe);
  const local = new PictureFigure('', 'tonemap-local.png', onProbe);
  const { controls, file } = hdrControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (a) => io.dispatch(a),
  );
  const rowName = (r: Row): string =>
    r.row === 'input' ? msg.t('rowInput') : r.row === 'global' ? msg.t('rowGlobal') : msg.t('rowLocal');
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('colImage'), cell: rowName },
      { header: () => msg.t('colContrast'), cell: (r) => fmt(r.contrast, 3), numeric: true },
      {
        header: () => msg.t('colKept'),
        cell: (r) => (r.kept === null ? '' : `${fmt(100 * r.kept, 0)} %`),
        numeric: true,
      },
      { header: () => msg.t('colMs'), cell: (r) => (r.ms === null ? '' : fmt(r.ms, 0)), numeric: true },
    ],
    msg.t('table'),
  );
  const timeNote = h('p', { class: 'hint' });
  const say = h('p', { class: 'current-pixel' });
  host.append(
    h(
      'div',
      { class: 'widget-body tonemap-compare' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'hdr-pair' }, global.el, local.el),
        say,
        probeHint(),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('table') },
          h('h3', {}, msg.t('table')),
          table.el,
          h('p', { class: 'note' }, msg.t('measure')),
          timeNote,
        ),
      ),
      h('div', { class: 'widget-side' }, controls.el, file.el),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      file.render(s);
      global.render(v.global, s.pu, s.pv, v.probeLabel, v.labels[0]);
      local.setTitle(msg.t('localTitle', { name: v.localName }));
      local.render(v.local, s.pu, s.pv, `${v.probeLabel} (${v.localName})`, v.labels[1]);
      table.render(v.rows);
      timeNote.textContent = msg.t('timeNote', { w: v.width, h: v.height });
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      global.destroy();
      local.destroy();
    },
  };
}

export const tonemapCompare = defineModelWidget({ model, liveLabel: () => msg.t('table'), view });
