// The "Rotations compared" widget: Euler angles with their gimbal rings and gimbal lock, beside axis and angle with
// Rodrigues' P, I − P and Q, and the same turn as a quaternion in the lecture's and gl-matrix's notation.
import '../kit/transform.css';
import './style.css';
import type { ReadonlyMat4 } from 'gl-matrix';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { SceneCanvas } from '../kit/scene-canvas';
import { axisNames, drawOrientation } from '../kit/orientation';
import { msg } from './messages';
import { model, params, type Action, type Key, type State, type View } from './model';

type MsgKey = Parameters<typeof msg.t>[0];
type IO = ViewIO<State, Action>;
const IDENTITY = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const label = (k: string): string => msg.t(k as MsgKey);

/** One of the two scenes: a box turned by a matrix, with the gimbal rings or the axis. */
function orientationScene(
  name: 'eulerCanvas' | 'axisCanvas',
  png: string,
  draw: (v: Parameters<typeof drawOrientation>[0], pal: Parameters<typeof drawOrientation>[1]) => void,
): SceneCanvas {
  return new SceneCanvas(msg.t(name), draw, {
    labels: (c, _v, pal, dpr) => axisNames(c, pal, dpr),
    aspect: 0.8,
    maxHeight: 460,
    png: () => png,
  });
}

/** A titled panel holding a figure column and a side column. */
function section(title: string, figure: HTMLElement[], side: HTMLElement[]): HTMLElement {
  return h(
    'section',
    { class: 'panel', 'aria-label': title },
    h('h3', {}, title),
    h(
      'div',
      { class: 'widget-body' },
      h('div', { class: 'widget-figure' }, ...figure),
      h('div', { class: 'widget-side' }, ...side),
    ),
  );
}

/** The Euler half: the angles, the gimbal-lock buttons, the rings and R. */
function eulerPart(io: IO) {
  let shown: View | null = null;
  const scene = orientationScene('eulerCanvas', 'euler.png', (v, pal) => {
    if (shown !== null) drawOrientation(v, pal, shown.eulerR, { gimbal: shown.gimbal });
  });
  const p = io.state().p;
  const controls = new ParamControls(
    { al: params.al, be: params.be, ga: params.ga },
    label,
    { al: p.al, be: p.be, ga: p.ga },
    (key, value) => io.dispatch({ type: 'set', key: key as Key, value: Number(value) }),
  );
  const button = (text: MsgKey, cls: string, a: Action): HTMLButtonElement => {
    const b = h('button', { type: 'button', class: cls }, msg.t(text));
    b.addEventListener('click', () => io.dispatch(a));
    return b;
  };
  const lockText = h('p', { class: 'gimbal-state', 'aria-live': 'polite' });
  const formula = new Formula('', true, msg.t('euler'));
  const el = section(
    msg.t('euler'),
    [scene.el],
    [
      controls.el,
      h(
        'div',
        { class: 'button-row' },
        button('gimbalBtn', '', { type: 'gimbal', sign: 1 }),
        button('gimbalBtnNeg', 'secondary', { type: 'gimbal', sign: -1 }),
        button('resetEuler', 'secondary', { type: 'resetEuler' }),
      ),
      lockText,
      formula.el,
      h('p', { class: 'note' }, msg.t('eulerOrder')),
    ],
  );
  return {
    el,
    render(v: View, s: State): void {
      shown = v;
      controls.set({ al: s.p.al, be: s.p.be, ga: s.p.ga });
      lockText.textContent = v.lockText;
      lockText.classList.toggle('locked', v.locked);
      formula.set(v.texEuler);
      scene.request();
    },
    set: (s: State) => controls.set({ al: s.p.al, be: s.p.be, ga: s.p.ga }),
    scene,
  };
}

/** The axis-and-angle half: the axis and the angle, Rodrigues' matrices and the quaternion. */
function axisPart(io: IO) {
  let R: ReadonlyMat4 = IDENTITY;
  let unit: [number, number, number] = [1, 0, 0];
  const scene = orientationScene('axisCanvas', 'axis-angle.png', (v, pal) =>
    drawOrientation(v, pal, R, { axis: unit }),
  );
  const p = io.state().p;
  const vals = (s: State) => ({ nx: s.p.nx, ny: s.p.ny, nz: s.p.nz, th: s.p.th });
  const controls = new ParamControls(
    { nx: params.nx, ny: params.ny, nz: params.nz, th: params.th },
    label,
    { nx: p.nx, ny: p.ny, nz: p.nz, th: p.th },
    (key, value) => io.dispatch({ type: 'set', key: key as Key, value: Number(value) }),
  );
  const fRod = new Formula('', true, msg.t('axisAngle'));
  const fQuat = new Formula('', true, msg.t('quaternion'));
  const lecture = h('dd', { 'data-testid': 'quat-lecture' });
  const glm = h('dd', { 'data-testid': 'quat-glm' });
  const agree = h('p', { class: 'hint' });
  const el = section(
    msg.t('axisAngle'),
    [scene.el, fRod.el, watchOut(msg.t('rodriguesWatch'))],
    [
      controls.el,
      h('h4', {}, msg.t('quaternion')),
      fQuat.el,
      h('dl', { class: 'facts' }, h('dt', {}, msg.t('lecture')), lecture, h('dt', {}, msg.t('glm')), glm),
      agree,
      h('p', { class: 'note' }, msg.t('quatNote')),
    ],
  );
  return {
    el,
    render(v: View, s: State): void {
      controls.set(vals(s));
      const a = v.axis;
      R = a?.R ?? IDENTITY;
      unit = a?.unit ?? [1, 0, 0];
      if (a !== null) {
        fRod.set(a.texRod);
        fQuat.set(a.texQuat);
        lecture.textContent = a.lecture;
        glm.textContent = a.glm;
        agree.textContent = a.agree;
      } else io.message.show(v.axisProblem);
      scene.request();
    },
    set: (s: State) => controls.set(vals(s)),
    scene,
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  const euler = eulerPart(io);
  const axis = axisPart(io);
  host.append(
    h(
      'div',
      { class: 'tf-widget' },
      euler.el,
      axis.el,
      h('p', { class: 'hint' }, msg.t('colours'), ' ', msg.t('storage')),
    ),
  );
  euler.scene.attach();
  axis.scene.attach();
  return {
    render(v, s) {
      euler.render(v, s);
      axis.render(v, s);
    },
    announce: (v) => v.say,
    fail(s) {
      euler.set(s);
      axis.set(s);
    },
    destroy() {
      euler.scene.destroy();
      axis.scene.destroy();
    },
  };
}

export const transformRotations = defineModelWidget({ model, liveLabel: () => msg.t('euler'), view });
