// The "dynamic-range problem" widget: the HDR picture scaled by an exposure and clipped, its log10 luminance
// histogram with the display's range, the clipped and crushed shares, and the probe's radiance, luminance and byte.
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { sig } from '../kit/hdr';
import { hdrMsg } from '../kit/hdr-messages';
import { hdrControls, HistogramFigure, PictureFigure, probeHint } from '../kit/hdr-view';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { model, params, type Action, type State, type View } from './model';

function numbersList(): { el: HTMLElement; set: (rows: [string, string][]) => void } {
  const el = h('dl', { class: 'hdr-numbers' });
  return {
    el,
    set(rows) {
      el.replaceChildren(...rows.flatMap(([k, v]) => [h('dt', {}, k), h('dd', {}, v)]));
    },
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const picture = new PictureFigure(msg.t('pictureTitle'), 'tonemap-exposure.png', (u, v) =>
    io.dispatch({ type: 'probe', u, v }),
  );
  const hist = new HistogramFigure('tonemap-histogram.png');
  const { controls, file } = hdrControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (a) => io.dispatch(a),
  );
  const numbers = numbersList();
  const fL = new Formula('', true, msg.t('probeTitle'));
  const fD = new Formula('', true, msg.t('probeTitle'));
  const probeNumbers = numbersList();
  const say = h('p', { class: 'current-pixel' });
  host.append(
    h(
      'div',
      { class: 'widget-body tonemap-problem' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'hdr-pair' }, picture.el, hist.el),
        say,
        probeHint(),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('numbers') },
          h('h3', {}, msg.t('numbers')),
          numbers.el,
          h('h3', {}, msg.t('probeTitle')),
          probeNumbers.el,
          fL.el,
          fD.el,
          h('p', { class: 'note' }, hdrMsg.t('primaries')),
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        file.el,
        h('p', { class: 'note' }, msg.t('why')),
        h('p', { class: 'hint' }, msg.t('unit')),
      ),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      file.render(s);
      picture.render(v.picture, s.pu, s.pv, v.probeLabel, v.pictureLabel);
      hist.render(v.hist);
      const dec = (lo: number, hi: number): string => (lo > 0 ? fmt(Math.log10(hi / lo), 1) : '∞');
      numbers.set([
        [
          msg.t('sceneRange'),
          msg.t('sceneRangeValue', {
            lo: sig(v.sceneLo),
            hi: sig(v.sceneHi),
            dec: dec(v.sceneLo, v.sceneHi),
            ratio: v.sceneLo > 0 ? sig(v.sceneHi / v.sceneLo, 2) : '∞',
          }),
        ],
        [
          msg.t('displayRange'),
          msg.t('displayRangeValue', {
            lo: sig(v.displayLo),
            hi: sig(v.displayHi),
            dec: dec(v.displayLo, v.displayHi),
          }),
        ],
        [msg.t('clipped'), `${fmt(100 * v.clipped, 1)} %`],
        [msg.t('crushed'), `${fmt(100 * v.crushed, 1)} %`],
      ]);
      const p = v.probe;
      probeNumbers.set([
        [hdrMsg.t('probe', { x: p.x, y: p.y }), `R, G, B = ${p.rgb.map((c) => sig(c)).join(', ')}`],
        ['L', sig(p.L, 4)],
        ['k·L', sig(p.kL, 4)],
        ['V', `${fmt(p.d, 4)} (Byte ${p.byte})`],
      ]);
      fL.set(v.texL);
      fD.set(v.texDisplay);
      say.textContent = v.say;
    },
    announce: (v) => v.say,
    destroy() {
      picture.destroy();
      hist.destroy();
    },
  };
}

export const tonemapProblem = defineModelWidget({ model, liveLabel: () => msg.t('probeTitle'), view });
