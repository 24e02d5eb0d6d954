// The "Interpolating rotations" widget: the same two orientations joined by lerp of Euler angles and by slerp of
// quaternions, side by side, with the path of the box's x-axis tip and the angle turned so far.
import '../kit/transform.css';
import './style.css';
import { h, replace, subscripted } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { SceneCanvas } from '../kit/scene-canvas';
import { Stepper } from '../kit/stepper';
import { axisNames, drawOrientation } from '../kit/orientation';
import { msg } from './messages';
import { model, params, T_STEPS, type Action, type Key, type State, type View } from './model';

type MsgKey = Parameters<typeof msg.t>[0];
const label = (k: string): string => msg.t(k as MsgKey);

/** One picture: the orientation of its method, with the other method's path faint behind its own. */
function picture(method: 'lerp' | 'slerp') {
  let vm: View | null = null;
  const scene = new SceneCanvas(
    msg.t(method === 'lerp' ? 'lerpCanvas' : 'slerpCanvas'),
    (v, pal) => {
      if (vm === null) return;
      const own = method === 'lerp' ? vm.lerpPath : vm.slerpPath;
      const other = method === 'lerp' ? vm.slerpPath : vm.lerpPath;
      drawOrientation(v, pal, method === 'lerp' ? vm.lerpR : vm.slerpR, {
        ghosts: vm.ghosts,
        paths: [
          { xyz: other, n: other.length / 3, style: 'muted' },
          { xyz: own, n: own.length / 3, style: 'accent' },
        ],
      });
    },
    {
      labels: (c, _v, pal, dpr) => axisNames(c, pal, dpr),
      aspect: 0.85,
      // Both views, the stepper and t fit a 1366 × 900 window.
      maxHeight: 380,
      png: () => `${method}.png`,
    },
  );
  const turned = h('p', { 'data-testid': `turned-${method}` });
  const el = h(
    'figure',
    { class: 'panel' },
    h('figcaption', {}, h('strong', {}, msg.t(method))),
    scene.el,
    turned,
  );
  return {
    el,
    scene,
    render(v: View): void {
      vm = v;
      turned.textContent = method === 'lerp' ? v.turnedLerp : v.turnedSlerp;
      scene.request();
    },
  };
}

/** The formulas under the pictures: lerp of the angles; slerp step by step (the flip, θ and 2θ, q(t)). */
function formulas() {
  const fLerp = new Formula('', true, msg.t('lerp'));
  const fSlerp = new Formula('', true, msg.t('slerp'));
  const flip = h('p', { class: 'slerp-flip', 'data-testid': 'slerp-flip' });
  const angles = h('p', { 'data-testid': 'slerp-angles' });
  const uniform = h('p', { class: 'hint' });
  const panel = (key: 'lerp' | 'slerp', ...body: HTMLElement[]): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(key) }, h('h4', {}, msg.t(key)), ...body);
  return {
    el: h(
      'div',
      { class: 'compare-row' },
      panel('lerp', fLerp.el),
      panel('slerp', flip, angles, fSlerp.el, uniform),
    ),
    render(v: View): void {
      fLerp.set(v.texLerp);
      fSlerp.set(v.texSlerp);
      replace(flip, ...subscripted(v.flip));
      flip.classList.toggle('flipped', v.flipped);
      replace(angles, ...subscripted(v.angles));
      uniform.textContent = v.uniform;
    },
  };
}

/** The start and end angles, t and the swap button. */
function inputs(io: ViewIO<State, Action>) {
  const p = io.state().p;
  const onParam = (key: string, value: unknown): void =>
    io.dispatch({ type: 'set', key: key as Key, value: Number(value) });
  const start = new ParamControls(
    { a1: params.a1, b1: params.b1, c1: params.c1 },
    label,
    { a1: p.a1, b1: p.b1, c1: p.c1 },
    onParam,
  );
  const end = new ParamControls(
    { a2: params.a2, b2: params.b2, c2: params.c2 },
    label,
    { a2: p.a2, b2: p.b2, c2: p.c2 },
    onParam,
  );
  const t = new ParamControls({ t: params.t }, label, { t: p.t }, onParam);
  const swap = h('button', { type: 'button', class: 'secondary' }, msg.t('swap'));
  swap.addEventListener('click', () => io.dispatch({ type: 'swap' }));
  const panel = (key: 'start' | 'end', controls: HTMLElement): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(key) }, h('h3', {}, msg.t(key)), controls);
  return {
    t: t.el,
    rest: [
      h('div', { class: 'compare-row' }, panel('start', start.el), panel('end', end.el)),
      h('div', { class: 'button-row' }, swap),
    ],
    set(s: State): void {
      start.set({ a1: s.p.a1, b1: s.p.b1, c1: s.p.c1 });
      end.set({ a2: s.p.a2, b2: s.p.b2, c2: s.p.c2 });
      t.set({ t: s.p.t });
    },
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  const lerp = picture('lerp');
  const slerp = picture('slerp');
  const maths = formulas();
  const fields = inputs(io);
  const stepper = new Stepper(T_STEPS + 1, (k) => io.dispatch({ type: 'seek', to: k }));
  host.append(
    h(
      'div',
      { class: 'tf-widget' },
      // The two views side by side, the stepper and t right under both (issue 21.5), then the maths.
      h('div', { class: 'compare-row' }, lerp.el, slerp.el),
      h('div', { class: 'interp-t' }, stepper.el, fields.t),
      h('p', { class: 'hint' }, msg.t('legend')),
      maths.el,
      ...fields.rest,
      h('p', { class: 'note' }, msg.t('why')),
      h('p', { class: 'note' }, msg.t('convention')),
    ),
  );
  lerp.scene.attach();
  slerp.scene.attach();
  return {
    render(v, s) {
      fields.set(s);
      if (v.frame !== stepper.cursor) stepper.setCount(T_STEPS + 1, v.frame);
      lerp.render(v);
      slerp.render(v);
      maths.render(v);
    },
    announce: (v) => v.say,
    fail: (s) => fields.set(s),
    destroy() {
      stepper.destroy();
      lerp.scene.destroy();
      slerp.scene.destroy();
    },
  };
}

export const transformInterpolate = defineModelWidget({ model, liveLabel: () => msg.t('slerp'), view });
