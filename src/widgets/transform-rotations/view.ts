// The "Rotations compared" widget: Euler angles with their gimbal rings and gimbal lock, beside axis and angle with
// Rodrigues' P, I − P and Q, and the same turn as a quaternion in the lecture's and gl-matrix's notation.
import '../kit/transform.css';
import './style.css';
import type { ReadonlyMat4 } from 'gl-matrix';
import {
  axisAngle,
  degToRad,
  mat3Rows,
  mat4Rows,
  quatFromAxisAngle,
  quatToMat4,
  rodriguesParts,
} from '../../core';
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { SceneCanvas } from '../kit/scene-canvas';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { axisNames, drawOrientation } from '../kit/orientation';
import { msg } from './messages';
import { eulerOf, gimbalAxes, gimbalState, params, reduce, type Action, type Key, type State } from './model';

type MsgKey = Parameters<typeof msg.t>[0];
const IDENTITY = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let state: State = { p: { ...ctx.values } };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('euler'));
  let eulerR: ReadonlyMat4 = IDENTITY;
  let axisR: ReadonlyMat4 = IDENTITY;
  let unitAxis: [number, number, number] = [1, 0, 0];

  const eulerScene = new SceneCanvas(
    msg.t('eulerCanvas'),
    (v, pal) => drawOrientation(v, pal, eulerR, { gimbal: gimbalAxes(state.p) }),
    {
      labels: (c, _v, pal, dpr) => axisNames(c, pal, dpr),
      aspect: 0.8,
      maxHeight: 460,
      png: () => 'euler.png',
    },
  );
  const axisScene = new SceneCanvas(
    msg.t('axisCanvas'),
    (v, pal) => drawOrientation(v, pal, axisR, { axis: unitAxis }),
    {
      labels: (c, _v, pal, dpr) => axisNames(c, pal, dpr),
      aspect: 0.8,
      maxHeight: 460,
      png: () => 'axis-angle.png',
    },
  );

  const onParam = (key: string, value: unknown): void =>
    dispatch({ type: 'set', key: key as Key, value: Number(value) });
  const eulerTable = { al: params.al, be: params.be, ga: params.ga } as const;
  const axisTable = { nx: params.nx, ny: params.ny, nz: params.nz, th: params.th } as const;
  const eulerVals = (): { al: number; be: number; ga: number } => ({
    al: state.p.al,
    be: state.p.be,
    ga: state.p.ga,
  });
  const axisVals = (): { nx: number; ny: number; nz: number; th: number } => ({
    nx: state.p.nx,
    ny: state.p.ny,
    nz: state.p.nz,
    th: state.p.th,
  });
  const eulerControls = new ParamControls(eulerTable, (k) => msg.t(k as MsgKey), eulerVals(), onParam);
  const axisControls = new ParamControls(axisTable, (k) => msg.t(k as MsgKey), axisVals(), onParam);

  const lockBtn = h('button', { type: 'button' }, msg.t('gimbalBtn'));
  lockBtn.addEventListener('click', () => dispatch({ type: 'gimbal', sign: 1 }));
  const lockNegBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('gimbalBtnNeg'));
  lockNegBtn.addEventListener('click', () => dispatch({ type: 'gimbal', sign: -1 }));
  const zeroBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetEuler'));
  zeroBtn.addEventListener('click', () => dispatch({ type: 'resetEuler' }));
  const lockText = h('p', { class: 'gimbal-state', 'aria-live': 'polite' });
  const fEuler = new Formula('', true, msg.t('euler'));

  const fRod = new Formula('', true, msg.t('axisAngle'));
  const fQuat = new Formula('', true, msg.t('quaternion'));
  const quatTable = h('dl', { class: 'facts' });
  const agree = h('p', { class: 'hint' });

  host.append(
    h(
      'div',
      { class: 'tf-widget' },
      h(
        'section',
        { class: 'panel', 'aria-label': msg.t('euler') },
        h('h3', {}, msg.t('euler')),
        h(
          'div',
          { class: 'widget-body' },
          h('div', { class: 'widget-figure' }, eulerScene.el),
          h(
            'div',
            { class: 'widget-side' },
            eulerControls.el,
            h('div', { class: 'button-row' }, lockBtn, lockNegBtn, zeroBtn),
            lockText,
            fEuler.el,
            h('p', { class: 'note' }, msg.t('eulerOrder')),
          ),
        ),
      ),
      h(
        'section',
        { class: 'panel', 'aria-label': msg.t('axisAngle') },
        h('h3', {}, msg.t('axisAngle')),
        h(
          'div',
          { class: 'widget-body' },
          h('div', { class: 'widget-figure' }, axisScene.el, fRod.el, watchOut(msg.t('rodriguesWatch'))),
          h(
            'div',
            { class: 'widget-side' },
            axisControls.el,
            h('h4', {}, msg.t('quaternion')),
            fQuat.el,
            quatTable,
            agree,
            h('p', { class: 'note' }, msg.t('quatNote')),
          ),
        ),
      ),
      h('p', { class: 'hint' }, msg.t('colours'), ' ', msg.t('storage')),
    ),
    message.el,
    live.el,
  );

  function refresh(): void {
    const p = state.p;
    eulerR = eulerOf(p);
    const g = gimbalState(p);
    const lockSentence = g.locked
      ? msg.t('locked', { beta: fmt(p.be), combo: p.be > 0 ? 'α + γ' : 'α − γ', value: fmt(g.combined ?? 0) })
      : msg.t('free');
    lockText.textContent = lockSentence;
    lockText.classList.toggle('locked', g.locked);
    fEuler.set(
      `R = R_x(${texNum(p.al)}^\\circ)\\,R_y(${texNum(p.be)}^\\circ)\\,R_z(${texNum(p.ga)}^\\circ) = ${texMatrix(mat4Rows(eulerR))}`,
    );
    const axisOk = message.guard(() => {
      const parts = rodriguesParts([p.nx, p.ny, p.nz], degToRad(p.th));
      const n = parts.n;
      unitAxis = [n[0] ?? 0, n[1] ?? 0, n[2] ?? 0];
      axisR = axisAngle([p.nx, p.ny, p.nz], degToRad(p.th));
      const q = quatFromAxisAngle([p.nx, p.ny, p.nz], degToRad(p.th));
      const qm = quatToMat4(q);
      let d = 0;
      for (let i = 0; i < 16; i++) d = Math.max(d, Math.abs((qm[i] ?? 0) - (axisR[i] ?? 0)));
      const [qx = 0, qy = 0, qz = 0, qw = 0] = Array.from(q);
      fRod.set(
        `\\begin{aligned} n &= ${texMatrix([[n[0] ?? 0], [n[1] ?? 0], [n[2] ?? 0]])},\\quad P = n\\,n^{\\mathsf T} = ${texMatrix(mat3Rows(parts.P))},\\quad I - P = ${texMatrix(mat3Rows(parts.IminusP))} \\\\ Q &= [n]_\\times = ${texMatrix(mat3Rows(parts.Q))},\\quad \\cos\\alpha = ${texNum(parts.cos)},\\ \\sin\\alpha = ${texNum(parts.sin)} \\\\ R &= P + (I - P)\\cos\\alpha + Q\\sin\\alpha = ${texMatrix(mat3Rows(parts.R))} \\end{aligned}`,
      );
      fQuat.set(
        `q = \\left(\\cos\\tfrac{\\alpha}{2},\\ n\\sin\\tfrac{\\alpha}{2}\\right) = (${texNum(qw, 4)};\\ ${texNum(qx, 4)}, ${texNum(qy, 4)}, ${texNum(qz, 4)})`,
      );
      quatTable.replaceChildren(
        h('dt', {}, msg.t('lecture')),
        h(
          'dd',
          { 'data-testid': 'quat-lecture' },
          `(${fmt(qw, 4)}; ${fmt(qx, 4)}, ${fmt(qy, 4)}, ${fmt(qz, 4)})`,
        ),
        h('dt', {}, msg.t('glm')),
        h(
          'dd',
          { 'data-testid': 'quat-glm' },
          `[${fmt(qx, 4)}, ${fmt(qy, 4)}, ${fmt(qz, 4)}, ${fmt(qw, 4)}]`,
        ),
      );
      agree.textContent = msg.t('agree', { d: d < 1e-12 ? '< 10⁻¹²' : d.toExponential(1) });
      live.say(
        `${msg.t('sayEuler', { a: fmt(p.al), b: fmt(p.be), c: fmt(p.ga), lock: lockSentence })} ${msg.t(
          'sayAxis',
          {
            x: fmt(n[0] ?? 0),
            y: fmt(n[1] ?? 0),
            z: fmt(n[2] ?? 0),
            t: fmt(p.th),
            qw: fmt(qw, 4),
            qx: fmt(qx, 4),
            qy: fmt(qy, 4),
            qz: fmt(qz, 4),
          },
        )}`,
      );
      return true;
    });
    if (axisOk !== true) {
      axisR = IDENTITY;
      live.say(msg.t('sayEuler', { a: fmt(p.al), b: fmt(p.be), c: fmt(p.ga), lock: lockSentence }));
    }
    eulerScene.request();
    axisScene.request();
  }

  function dispatch(a: Action): void {
    const before = state;
    state = reduce(state, a);
    if (state.p === before.p) return;
    ctx.setParams(state.p);
    eulerControls.set(eulerVals());
    axisControls.set(axisVals());
    refresh();
  }

  eulerScene.attach();
  axisScene.attach();
  refresh();
  return {
    destroy: () => {
      eulerScene.destroy();
      axisScene.destroy();
      live.destroy();
    },
  };
}

export const transformRotations = defineWidget({ params, mount });
