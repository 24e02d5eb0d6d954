// The "depth cues" widget: the scene rendered with the cues that are switched on (drag the picture or swing the
// head for motion parallax), the balls' numbers (shift, haze, blur) and one panel per cue with its formula.
import { ANAGLYPH } from '../../core';
import { aerialInto, cueBallCentre, CUE_OBJECTS, depthOfFieldInto, drawCueScene } from '../../render/cues';
import { Framebuffer } from '../../render/framebuffer';
import { projectPoint } from '../../render/pipeline';
import { present } from '../../render/present';
import { anaglyphInto } from '../../render/stereo';
import { FigureSurface, SOFTWARE_FRAME } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { twoColumns } from '../kit/columns';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { controlsWithReset, heldPicture, panel } from '../kit/vr';
import { msg } from './messages';
import {
  ASPECT,
  FAR,
  FOV_Y,
  model,
  NEAR,
  params,
  type Action,
  type BallRow,
  type State,
  type View,
} from './model';
import '../kit/vr.css';
import './style.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

/** The picture: one image, or both eyes' images mixed into a red–cyan anaglyph. */
function picture(io: IO) {
  const fbs: Framebuffer[] = [];
  let drag: { px: number; head: number; width: number } | null = null;
  const surface = new FigureSurface({
    label: msg.t('pictureLabel'),
    className: 'vr-cues-picture',
    png: () => 'depth-cues.png',
    toCss: () => null,
    fromCss: () => null,
    redraw: () => held.redraw(),
    onCanvasDrag: (phase, px) => {
      if (phase === 'down') drag = { px, head: io.state().head, width: surface.width(560) };
      else if (drag !== null) {
        // The picture's width is 40 cm of head motion.
        io.dispatch({ type: 'head', cm: drag.head + ((px - drag.px) / drag.width) * 40 });
        if (phase === 'up') drag = null;
      }
    },
    onCanvasKey: (e) => {
      const d = e.key === 'ArrowLeft' ? -1 : e.key === 'ArrowRight' ? 1 : 0;
      if (d === 0) return false;
      io.dispatch({ type: 'head', cm: io.state().head + d * (e.shiftKey ? 5 : 1) });
      return true;
    },
  });
  function buffers(n: number, w: number, hh: number): Framebuffer[] {
    const first = fbs[0];
    if (first === undefined || first.width !== w || first.height !== hh) fbs.length = 0;
    while (fbs.length < n) fbs.push(new Framebuffer(w, hh));
    return fbs;
  }
  function draw(v: View, s: State): void {
    const cssW = Math.max(240, surface.width(560));
    const f = surface.frame(cssW, Math.round(cssW / ASPECT), SOFTWARE_FRAME);
    if (f === null) return;
    const W = surface.canvas.width;
    const H = surface.canvas.height;
    const [a, b, out] = buffers(3, W, H);
    if (a === undefined || b === undefined || out === undefined) return;
    const focal = H / 2 / Math.tan(FOV_Y / 2);
    v.cameras.forEach((cam, i) => {
      const fb = i === 0 ? a : b;
      drawCueScene(fb, cam, s);
      if (s.aerial) aerialInto(fb, NEAR, FAR, s.beta);
      if (s.focus) depthOfFieldInto(fb, NEAR, FAR, s.fd, s.aperture / 1000, focal);
    });
    if (v.cameras.length === 2) anaglyphInto(out, a, b, ANAGLYPH.dubois);
    present(f.ctx, v.cameras.length === 2 ? out : a);
    // Where the farthest ball's centre is (device pixels of the mono image), for tests and tools.
    const last = CUE_OBJECTS[CUE_OBJECTS.length - 1];
    const cam = v.cameras[0];
    const at =
      last === undefined || cam === undefined ? null : projectPoint(cam, cueBallCentre(last, s.size), W, H);
    surface.canvas.dataset.farthest = at === null ? '' : `${Math.round(at[0])},${Math.round(at[1])}`;
  }
  const held = heldPicture(surface, draw);
  return { el: surface.el, ...held };
}

function figure(io: IO) {
  const pic = picture(io);
  const play = h('button', { type: 'button', class: 'secondary', 'aria-pressed': 'false' }, msg.t('play'));
  play.addEventListener('click', () => io.dispatch({ type: 'play', on: !io.state().playing }));
  let frame: number | null = null;
  const tick = (): void => {
    io.dispatch({ type: 'tick', t: performance.now() / 1000 });
    frame = frame === null ? null : requestAnimationFrame(tick);
  };
  const stop = (): void => {
    if (frame !== null) cancelAnimationFrame(frame);
    frame = null;
  };
  const el = h(
    'div',
    { class: 'widget-figure vr-figure' },
    h('figure', {}, pic.el, h('figcaption', {}, msg.t('caption'))),
    h('div', { class: 'button-row' }, play),
    h('p', { class: 'hint' }, msg.t('pictureHelp')),
  );
  return {
    el,
    render(v: View, s: State) {
      pic.render(v, s);
      play.textContent = msg.t(s.playing ? 'pause' : 'play');
      play.setAttribute('aria-pressed', String(s.playing));
      if (s.playing && frame === null) frame = requestAnimationFrame(tick);
      if (!s.playing) stop();
    },
    fail() {
      pic.fail();
      stop();
    },
    destroy() {
      stop();
      pic.destroy();
    },
  };
}

function side(io: IO) {
  const px = (x: number | null): string => (x === null ? msg.t('off') : fmt(x, 1));
  const table = new DataTable<BallRow>(
    [
      { header: () => msg.t('ball'), cell: (r) => msg.t(r.id) },
      { header: () => msg.t('distance'), cell: (r) => fmt(r.distance, 0), numeric: true },
      { header: () => msg.t('shift'), cell: (r) => px(r.shift), numeric: true },
      { header: () => msg.t('haze'), cell: (r) => `${fmt(100 * r.haze, 0)} %`, numeric: true },
      { header: () => msg.t('coc'), cell: (r) => px(r.coc), numeric: true },
    ],
    msg.t('tableTitle'),
  );
  const motion = new Formula('', true, msg.t('motionTitle'));
  const aerial = new Formula('', true, msg.t('aerialTitle'));
  const coc = new Formula('', true, msg.t('focusTitle'));
  const motionState = h('p', { class: 'vr-cues-state' });
  const focusState = h('p', { class: 'vr-cues-state' });
  const retina = new Formula('', true, msg.t('retina'));
  const stereoState = h('p', { class: 'vr-cues-state' });
  const { controls, el: controlsEl } = controlsWithReset(params, io, (k) => msg.t(k as Key));
  const el = h(
    'div',
    { class: 'widget-side' },
    panel(msg.t('cuesTitle'), controlsEl),
    panel(msg.t('tableTitle'), table.el),
    panel(msg.t('motionTitle'), motion.el, motionState, h('p', { class: 'hint' }, msg.t('motionNote'))),
    panel(msg.t('aerialTitle'), aerial.el, h('p', { class: 'hint' }, msg.t('aerialNote'))),
    panel(msg.t('shadingTitle'), h('p', { class: 'hint' }, ...rich(msg.t('shadingNote')))),
    panel(
      msg.t('focusTitle'),
      coc.el,
      h('p', {}, msg.t('retina')),
      retina.el,
      focusState,
      h('p', { class: 'hint' }, msg.t('focusNote')),
    ),
    panel(msg.t('stereoTitle'), stereoState),
    watchOut(msg.t('watch')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      table.render(v.balls);
      motion.set(v.texMotion);
      aerial.set(v.texAerial);
      coc.set(v.texCoc);
      motionState.textContent = !s.motion ? msg.t('motionOff') : v.head === 0 ? msg.t('motionStill') : '';
      focusState.textContent = s.focus ? '' : msg.t('focusOffNote');
      retina.set(v.texRetina);
      stereoState.textContent = msg.t(s.stereo ? 'stereoNote' : 'stereoOff');
    },
    fail(s: State) {
      controls.set(s);
      table.render([]);
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const vrCues = defineModelWidget({ model, liveLabel: () => msg.t('pictureLabel'), view });
