// The "camera" widget: drag eye, target and up in a world view; see u, v, w, the viewing matrix and the camera's image.
import { degToRad, perspective } from '../../core';
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { View3D, type V3 } from '../kit/view3d';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { camera, eyeOf, params, reduce, targetOf, upOf, type Action, type Params } from './model';
import { drawScene } from '../../render/viewscene';

const vec = (v: readonly number[]): string => v.map((x) => fmt(x, 3)).join(', ');
const texVec = (v: readonly number[]): string =>
  `\\begin{pmatrix}${v.map((x) => texNum(x)).join('\\\\')}\\end{pmatrix}`;

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('worldLabel'));
  const world = new View3D({
    label: msg.t('worldLabel'),
    handleHelp: msg.t('handleHelp'),
    dist: 13,
    yaw: 1.2,
    pitch: 0.55,
    center: [1.5, 0.5, 2],
  });
  const image = new View3D({ label: msg.t('imageLabel'), handleHelp: '', fixed: true });
  const basisEl = h('dl', { class: 'facts' });
  const matrix = new Formula('', true, msg.t('matrix'));
  const vectors = new Formula('', true, msg.t('basis'));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => dispatch({ type: 'set', key, value: Number(value) }),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('reset'));
  resetBtn.addEventListener('click', () => dispatch({ type: 'reset' }));

  host.append(
    h(
      'div',
      { class: 'widget-body viewing-two' },
      h(
        'div',
        { class: 'widget-figure' },
        h('figure', { class: 'view3d-figure' }, world.el, h('figcaption', {}, msg.t('world'))),
        h('figure', { class: 'view3d-figure' }, image.el, h('figcaption', {}, msg.t('image'))),
        h(
          'div',
          { class: 'button-row' },
          resetBtn,
          savePngButton(image.canvas, () => 'camera-image.png'),
        ),
        h('p', { class: 'hint' }, msg.t('handleHelp')),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('basis') },
          h('h3', {}, msg.t('basis')),
          vectors.el,
          basisEl,
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('matrix') },
          h('h3', {}, msg.t('matrix')),
          matrix.el,
        ),
        h('p', { class: 'note' }, msg.t('convention')),
        watchOut(msg.t('watch')),
        controls.el,
      ),
    ),
    message.el,
    live.el,
  );

  world.onHandleMove = (id, pos) => {
    if (id === 'eye') dispatch({ type: 'eye', p: pos });
    else if (id === 'target') dispatch({ type: 'target', p: pos });
    else dispatch({ type: 'upTip', p: pos });
  };

  function dispatch(a: Action): void {
    p = reduce(p, a);
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function draw(): void {
    const e = eyeOf(p);
    const t = targetOf(p);
    const up = upOf(p);
    const cam = camera(p);
    world.setHandles([
      {
        id: 'eye',
        pos: e,
        label: msg.t('eye', { x: fmt(e[0]), y: fmt(e[1]), z: fmt(e[2]) }),
        ink: 'accent2',
      },
      {
        id: 'target',
        pos: t,
        label: msg.t('target', { x: fmt(t[0]), y: fmt(t[1]), z: fmt(t[2]) }),
        ink: 'accent',
      },
      { id: 'up', pos: [e[0] + up[0], e[1] + up[1], e[2] + up[2]], label: msg.t('up'), ink: 'good' },
    ]);
    world.draw = (fb, c, o) => {
      drawScene(fb, c);
      o.line(e, t, 'muted', true);
      o.arrow(e, [e[0] + up[0], e[1] + up[1], e[2] + up[2]], 'good', 't');
      if (cam.ok) {
        const at = (v: V3, s: number): V3 => [e[0] + s * v[0], e[1] + s * v[1], e[2] + s * v[2]];
        o.arrow(e, at(cam.u, 1.3), 'u', 'u');
        o.arrow(e, at(cam.v, 1.3), 'v', 'v');
        o.arrow(e, at(cam.w, 1.3), 'w', 'w');
        // The camera's viewing pyramid (aspect 4:3, fov 50°) up to distance 1.2.
        const d = 1.2;
        const th = Math.tan((50 * Math.PI) / 360) * d;
        const tw = th * (4 / 3);
        const corner = (sx: number, sy: number): V3 =>
          [0, 1, 2].map(
            (k) => (e[k] ?? 0) - d * (cam.w[k] ?? 0) + sx * tw * (cam.u[k] ?? 0) + sy * th * (cam.v[k] ?? 0),
          ) as V3;
        const cs = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
        cs.forEach((q, i) => {
          o.line(e, q, 'fg', false, 1);
          o.line(q, cs[(i + 1) % 4] ?? q, 'fg', false, 1);
        });
      }
      o.label(e, 'e', 'accent2');
      o.label(t, msg.t('target', { x: fmt(t[0]), y: fmt(t[1]), z: fmt(t[2]) }), 'accent');
    };
    world.redraw();

    if (!cam.ok) {
      const why = msg.t(cam.why === 'eye' ? 'degEye' : 'degUp');
      message.show(msg.t('degenerate', { why }));
      image.setCamera(null);
      image.draw = () => {};
      image.redraw();
      vectors.set('\\text{—}');
      matrix.set('\\text{—}');
      basisEl.replaceChildren();
      live.say(msg.t('sayBad', { why }));
      return;
    }
    message.show(null);
    image.setCamera({ view: cam.view, projection: perspective(degToRad(50), 4 / 3, 0.1, 100) });
    image.draw = (fb, c) => drawScene(fb, c);
    image.redraw();
    const gl = Math.hypot(...cam.g);
    vectors.set(
      `\\begin{gathered} g = ${texVec(cam.g)},\\quad w = -\\frac{g}{\\lVert g\\rVert} = ${texVec(cam.w)} \\\\ u = \\frac{t\\times w}{\\lVert t\\times w\\rVert} = ${texVec(cam.u)},\\quad v = w\\times u = ${texVec(cam.v)}\\end{gathered}`,
    );
    basisEl.replaceChildren(
      h('dt', {}, '‖g‖'),
      h('dd', {}, fmt(gl, 3)),
      h('dt', {}, 'u'),
      h('dd', { 'data-vec': 'u' }, `(${vec(cam.u)})`),
      h('dt', {}, 'v'),
      h('dd', { 'data-vec': 'v' }, `(${vec(cam.v)})`),
      h('dt', {}, 'w'),
      h('dd', { 'data-vec': 'w' }, `(${vec(cam.w)})`),
    );
    const r = cam.rows;
    const tr = (i: number): number => r[i]?.[3] ?? 0;
    matrix.set(
      `\\begin{gathered} V = \\begin{bmatrix} u_x & u_y & u_z & -u\\cdot e\\\\ v_x & v_y & v_z & -v\\cdot e\\\\ w_x & w_y & w_z & -w\\cdot e\\\\ 0&0&0&1\\end{bmatrix} \\\\ = ${texMatrix(r)} \\\\ ` +
        `-u\\cdot e = ${texNum(tr(0))},\\; -v\\cdot e = ${texNum(tr(1))},\\; -w\\cdot e = ${texNum(tr(2))}\\end{gathered}`,
    );
    live.say(msg.t('say', { e: vec(e), t: vec(t), u: vec(cam.u), v: vec(cam.v), w: vec(cam.w) }));
  }

  draw();
  const onResize = (): void => draw();
  window.addEventListener('resize', onResize);
  return {
    reset: () => dispatch({ type: 'reset' }),
    destroy: () => {
      window.removeEventListener('resize', onResize);
      world.destroy();
      image.destroy();
      live.destroy();
    },
  };
}

export const viewingCamera = defineWidget({ params, mount });
