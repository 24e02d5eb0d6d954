// The "global operators" widget: the chosen operator's curve beside the image mapped on luminance and per channel,
// the probe pixel walked through the formula and the encoding, and the hue and saturation each way gives.
import { fmt } from '../../services/i18n';
import { h, replace } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { sig } from '../kit/hdr';
import { hdrMsg } from '../kit/hdr-messages';
import { CurveFigure, hdrControls, PictureFigure, probeHint } from '../kit/hdr-view';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { model, params, type Action, type ModeRow, type State, type View } from './model';

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const onProbe = (u: number, v: number): void => io.dispatch({ type: 'probe', u, v });
  const curve = new CurveFigure(msg.t('curveTitle'), 'tonemap-curve.png');
  const lum = new PictureFigure(msg.t('lumTitle'), 'tonemap-luminance.png', onProbe);
  const chan = new PictureFigure(msg.t('chanTitle'), 'tonemap-channels.png', onProbe);
  const { controls, file } = hdrControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (a) => io.dispatch(a),
  );
  const fOp = new Formula('', true, msg.t('walk'));
  const fEnc = new Formula('', true, msg.t('encodeStep'));
  const fLum = new Formula('', true, msg.t('rowLum'));
  const reinhardNote = h('p', { class: 'note' }, msg.t('reinhardNote'));
  const modeName = (r: ModeRow): string =>
    r.mode === 'input' ? msg.t('rowInput') : r.mode === 'lum' ? msg.t('rowLum') : msg.t('rowChan');
  const table = new DataTable<ModeRow>(
    [
      { header: () => msg.t('colMode'), cell: modeName, rich: true },
      { header: () => msg.t('colRgb'), cell: (r) => r.rgb.map((c) => sig(c)).join(', ') },
      { header: () => msg.t('colBytes'), cell: (r) => (r.bytes === null ? '' : r.bytes.join(', ')) },
      { header: () => msg.t('colHue'), cell: (r) => `${fmt(r.hue, 1)}°`, numeric: true },
      { header: () => msg.t('colSat'), cell: (r) => fmt(r.sat, 3), numeric: true },
    ],
    msg.t('modes'),
  );
  const say = h('p', { class: 'current-pixel' });
  host.append(
    h(
      'div',
      { class: 'widget-body tonemap-global' },
      h(
        'div',
        { class: 'widget-figure' },
        curve.el,
        h('div', { class: 'hdr-pair' }, lum.el, chan.el),
        say,
        probeHint(),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('walk') },
          h('h3', {}, msg.t('walk')),
          fOp.el,
          reinhardNote,
          h('h3', {}, msg.t('encodeStep')),
          fEnc.el,
          h('h3', {}, msg.t('modes')),
          fLum.el,
          table.el,
          h('p', { class: 'note' }, msg.t('shiftNote')),
          h('p', { class: 'hint' }, hdrMsg.t('primaries')),
        ),
      ),
      h('div', { class: 'widget-side' }, controls.el, file.el),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      file.render(s);
      curve.render(v.curve);
      lum.render(v.lum, s.pu, s.pv, v.probeLabel, v.lumLabel);
      chan.render(v.chan, s.pu, s.pv, `${v.probeLabel} (${msg.t('chanTitle')})`, v.chanLabel);
      fOp.set(v.texOp);
      fEnc.set(v.texEncode);
      fLum.set(v.texLum);
      reinhardNote.hidden = !v.isReinhard;
      table.render(v.rows);
      replace(say, ...rich(v.say));
    },
    announce: (v) => v.say,
    destroy() {
      curve.destroy();
      lum.destroy();
      chan.destroy();
    },
  };
}

export const tonemapGlobal = defineModelWidget({ model, liveLabel: () => msg.t('walk'), view });
