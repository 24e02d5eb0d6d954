// The "Interpolating rotations" widget: the same two orientations joined by lerp of Euler angles and by slerp of
// quaternions, side by side, with the path of the box's x-axis tip and the angle turned so far.
import type { ReadonlyMat4 } from 'gl-matrix';
import { eulerXYZ, radToDeg, slerp } from '../../core';
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { SceneCanvas } from '../kit/scene-canvas';
import { Stepper } from '../kit/stepper';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { axisNames, drawOrientation } from '../kit/orientation';
import { msg } from './messages';
import {
  endAngles,
  endQuats,
  orientationAt,
  params,
  reduce,
  startAngles,
  T_STEPS,
  tipPath,
  turnedFromStart,
  type Action,
  type Key,
  type State,
} from './model';

type MsgKey = Parameters<typeof msg.t>[0];

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values } };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('slerp'));
  let lerpPath: Float64Array = new Float64Array(0);
  let slerpPath: Float64Array = new Float64Array(0);
  let ghosts: ReadonlyMat4[] = [];
  let lerpR: ReadonlyMat4 = eulerXYZ(0, 0, 0);
  let slerpR: ReadonlyMat4 = lerpR;

  const lerpScene = new SceneCanvas(
    msg.t('lerpCanvas'),
    (v, pal) =>
      drawOrientation(v, pal, lerpR, {
        ghosts,
        paths: [
          { xyz: slerpPath, n: slerpPath.length / 3, style: 'muted' },
          { xyz: lerpPath, n: lerpPath.length / 3, style: 'accent' },
        ],
      }),
    (c, _v, pal, dpr) => axisNames(c, pal, dpr),
    0.85,
    420,
  );
  const slerpScene = new SceneCanvas(
    msg.t('slerpCanvas'),
    (v, pal) =>
      drawOrientation(v, pal, slerpR, {
        ghosts,
        paths: [
          { xyz: lerpPath, n: lerpPath.length / 3, style: 'muted' },
          { xyz: slerpPath, n: slerpPath.length / 3, style: 'accent' },
        ],
      }),
    (c, _v, pal, dpr) => axisNames(c, pal, dpr),
    0.85,
    420,
  );

  const label = (k: string): string => msg.t(k as MsgKey);
  const onParam = (key: string, value: unknown): void =>
    dispatch({ type: 'set', key: key as Key, value: Number(value) });
  const startTable = { a1: params.a1, b1: params.b1, c1: params.c1 } as const;
  const endTable = { a2: params.a2, b2: params.b2, c2: params.c2 } as const;
  const tTable = { t: params.t } as const;
  const startControls = new ParamControls(
    startTable,
    label,
    { a1: state.p.a1, b1: state.p.b1, c1: state.p.c1 },
    onParam,
  );
  const endControls = new ParamControls(
    endTable,
    label,
    { a2: state.p.a2, b2: state.p.b2, c2: state.p.c2 },
    onParam,
  );
  const tControls = new ParamControls(tTable, label, { t: state.p.t }, onParam);
  const stepper = new Stepper(
    T_STEPS + 1,
    (k) => dispatch({ type: 'set', key: 't', value: k / T_STEPS }, false),
    Math.round(state.p.t * T_STEPS),
  );
  const swapBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('swap'));
  swapBtn.addEventListener('click', () => dispatch({ type: 'swap' }));

  const fLerp = new Formula('', true, msg.t('lerp'));
  const fSlerp = new Formula('', true, msg.t('slerp'));
  const turnedLerp = h('p', { 'data-testid': 'turned-lerp' });
  const turnedSlerp = h('p', { 'data-testid': 'turned-slerp' });
  const uniform = h('p', { class: 'hint' });

  host.append(
    h(
      'div',
      { class: 'tf-widget' },
      h(
        'div',
        { class: 'compare-row' },
        h(
          'figure',
          { class: 'panel' },
          h('figcaption', {}, h('strong', {}, msg.t('lerp'))),
          h('div', { class: 'scene-box' }, lerpScene.canvas),
          turnedLerp,
          fLerp.el,
        ),
        h(
          'figure',
          { class: 'panel' },
          h('figcaption', {}, h('strong', {}, msg.t('slerp'))),
          h('div', { class: 'scene-box' }, slerpScene.canvas),
          turnedSlerp,
          uniform,
          fSlerp.el,
        ),
      ),
      h('p', { class: 'hint' }, msg.t('legend')),
      stepper.el,
      tControls.el,
      h(
        'div',
        { class: 'compare-row' },
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('start') },
          h('h3', {}, msg.t('start')),
          startControls.el,
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('end') },
          h('h3', {}, msg.t('end')),
          endControls.el,
        ),
      ),
      h('div', { class: 'button-row' }, swapBtn),
      h('p', { class: 'note' }, msg.t('why')),
      h('p', { class: 'note' }, msg.t('convention')),
    ),
    message.el,
    live.el,
  );

  function rebuildPaths(): void {
    message.guard(() => {
      lerpPath = tipPath(state.p, 'lerp');
      slerpPath = tipPath(state.p, 'slerp');
      ghosts = [eulerXYZ(...startAngles(state.p)), eulerXYZ(...endAngles(state.p))];
    });
  }

  function refresh(): void {
    const p = state.p;
    message.guard(() => {
      lerpR = orientationAt(p, 'lerp', p.t);
      slerpR = orientationAt(p, 'slerp', p.t);
      const total = radToDeg(turnedFromStart(p, eulerXYZ(...endAngles(p))));
      const l = radToDeg(turnedFromStart(p, lerpR));
      const s = radToDeg(turnedFromStart(p, slerpR));
      turnedLerp.textContent = msg.t('turned', { deg: fmt(l, 1) });
      turnedSlerp.textContent = msg.t('turned', { deg: fmt(s, 1) });
      uniform.textContent = msg.t('uniform', { deg: fmt(p.t * total, 1) });
      const ang = (a: number, b: number): string => texNum(a + (b - a) * p.t, 1);
      fLerp.set(
        `(\\alpha,\\beta,\\gamma)(t) = (1-t)\\,(${texNum(p.a1)}, ${texNum(p.b1)}, ${texNum(p.c1)}) + t\\,(${texNum(p.a2)}, ${texNum(p.b2)}, ${texNum(p.c2)}) = (${ang(p.a1, p.a2)}, ${ang(p.b1, p.b2)}, ${ang(p.c1, p.c2)})^\\circ`,
      );
      const { qa, qb, theta } = endQuats(p);
      const q = slerp(qa, qb, p.t);
      const qs = (v: ArrayLike<number>): string =>
        `(${texNum(v[3] ?? 0)};\\ ${texNum(v[0] ?? 0)}, ${texNum(v[1] ?? 0)}, ${texNum(v[2] ?? 0)})`;
      fSlerp.set(
        `\\begin{aligned} q(t) &= \\tfrac{\\sin((1-t)\\theta)}{\\sin\\theta}\\,q_A + \\tfrac{\\sin(t\\theta)}{\\sin\\theta}\\,q_B,\\quad \\theta = ${texNum(radToDeg(theta), 1)}^\\circ \\\\ q_A &= ${qs(qa)},\\ q_B = ${qs(qb)} \\\\ q(${texNum(p.t, 2)}) &= ${qs(q)} \\end{aligned}`,
      );
      live.say(msg.t('say', { t: fmt(p.t, 2), l: fmt(l, 1), s: fmt(s, 1), total: fmt(total, 1) }));
    });
    lerpScene.request();
    slerpScene.request();
  }

  function dispatch(a: Action, syncStepper = true): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    startControls.set({ a1: state.p.a1, b1: state.p.b1, c1: state.p.c1 });
    endControls.set({ a2: state.p.a2, b2: state.p.b2, c2: state.p.c2 });
    tControls.set({ t: state.p.t });
    if (a.type !== 'set' || a.key !== 't') rebuildPaths();
    if (syncStepper) {
      const k = Math.round(state.p.t * T_STEPS);
      if (k !== stepper.cursor) stepper.setCount(T_STEPS + 1, k);
    }
    refresh();
  }

  rebuildPaths();
  lerpScene.attach();
  slerpScene.attach();
  refresh();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      lerpScene.destroy();
      slerpScene.destroy();
      live.destroy();
    },
  };
}

export const transformInterpolate = defineWidget({ params, mount });
