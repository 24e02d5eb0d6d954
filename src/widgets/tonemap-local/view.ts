// The "local operators" widget: the base/detail result with a bilateral and a Gaussian base (the halos) and both
// layers, or dodging and burning with the chosen scale as an image; the probe worked through with numbers.
import { h, replace } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { hdrControls, PictureFigure, probeHint } from '../kit/hdr-view';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { model, params, type Action, type State, type View } from './model';

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const onProbe = (u: number, v: number): void => io.dispatch({ type: 'probe', u, v });
  const figures = [0, 1, 2, 3].map(
    (k) => new PictureFigure('', `tonemap-local-${k}.png`, k === 0 ? onProbe : null),
  );
  const { controls, file } = hdrControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (a) => io.dispatch(a),
  );
  const formula = new Formula('', true, msg.t('walk'));
  const haloNote = h('p', { class: 'note' }, msg.t('haloNote'));
  const dodgeNote = h('p', { class: 'note' }, ...rich(msg.t('dodgeNote')));
  const workingNote = h('p', { class: 'hint' });
  const say = h('p', { class: 'current-pixel' });
  host.append(
    h(
      'div',
      { class: 'widget-body tonemap-local' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'hdr-pair' }, ...figures.map((f) => f.el)),
        say,
        probeHint(),
        workingNote,
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('walk') },
          h('h3', {}, msg.t('walk')),
          formula.el,
          haloNote,
          dodgeNote,
        ),
      ),
      h('div', { class: 'widget-side' }, controls.el, file.el),
    ),
  );
  return {
    render(v, s) {
      controls.set(s);
      file.render(s);
      figures.forEach((f, k) => {
        const p = v.pictures[k];
        f.el.hidden = p === undefined;
        if (p === undefined) return;
        f.setTitle(p.title);
        f.render(p.pic, s.pu, s.pv, v.probeLabel, v.labels[k] ?? p.title);
      });
      formula.set(v.tex);
      haloNote.hidden = v.method !== 'bilateral';
      dodgeNote.hidden = v.method !== 'dodge';
      workingNote.textContent = v.working;
      replace(say, ...rich(v.say));
    },
    announce: (v) => v.say,
    destroy() {
      for (const f of figures) f.destroy();
    },
  };
}

export const tonemapLocal = defineModelWidget({ model, liveLabel: () => msg.t('walk'), view });
