// The "Interpolating rotations" widget: the same two orientations joined by lerp of Euler angles and by slerp of
// quaternions, side by side, with the path of the box's x-axis tip and the angle turned so far.
import '../kit/transform.css';
import { h } from '../kit/dom';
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
function picture(method: 'lerp' | 'slerp', extra: HTMLElement[]) {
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
      maxHeight: 420,
      png: () => `${method}.png`,
    },
  );
  const turned = h('p', { 'data-testid': `turned-${method}` });
  const formula = new Formula('', true, msg.t(method));
  const el = h(
    'figure',
    { class: 'panel' },
    h('figcaption', {}, h('strong', {}, msg.t(method))),
    scene.el,
    turned,
    ...extra,
    formula.el,
  );
  return {
    el,
    scene,
    render(v: View): void {
      vm = v;
      turned.textContent = method === 'lerp' ? v.turnedLerp : v.turnedSlerp;
      formula.set(method === 'lerp' ? v.texLerp : v.texSlerp);
      scene.request();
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
  const uniform = h('p', { class: 'hint' });
  const lerp = picture('lerp', []);
  const slerp = picture('slerp', [uniform]);
  const fields = inputs(io);
  const stepper = new Stepper(T_STEPS + 1, (k) => io.dispatch({ type: 'seek', to: k }));
  host.append(
    h(
      'div',
      { class: 'tf-widget' },
      h('div', { class: 'compare-row' }, lerp.el, slerp.el),
      h('p', { class: 'hint' }, msg.t('legend')),
      stepper.el,
      fields.t,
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
      uniform.textContent = v.uniform;
      lerp.render(v);
      slerp.render(v);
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
