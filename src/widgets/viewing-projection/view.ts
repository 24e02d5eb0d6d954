// The "projections" widget: the orthographic and the perspective view volume from outside, their matrices and a point through clip, NDC and screen.
import { fmt } from '../../services/i18n';
import { degToRad, lookAt } from '../../core';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texMatrix } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { DataTable } from '../kit/table';
import { View3D, type V3 } from '../kit/view3d';
import { drawScene } from '../../render/viewscene';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  params,
  pointSpaces,
  projectionMatrix,
  rowsOf,
  SCENE_DIST,
  SCREEN_H,
  SCREEN_W,
  volumeCorners,
  type Params,
  type Projection,
} from './model';

const EYE: V3 = [0, 0, SCENE_DIST];
const VIEW = lookAt(EYE, [0, 0, 0], [0, 1, 0]).view;
const toWorld = (c: readonly number[]): V3 => [c[0] ?? 0, c[1] ?? 0, (c[2] ?? 0) + SCENE_DIST];
const list = (v: readonly number[] | null): string => (v === null ? '—' : v.map((x) => fmt(x, 3)).join(', '));

const TEX_PERS =
  'P_{\\text{persp}} = \\begin{bmatrix} \\frac{2n}{r-l} & 0 & \\frac{r+l}{r-l} & 0 \\\\ 0 & \\frac{2n}{t-b} & \\frac{t+b}{t-b} & 0 \\\\ 0 & 0 & -\\frac{f+n}{f-n} & -\\frac{2fn}{f-n} \\\\ 0 & 0 & -1 & 0 \\end{bmatrix}';
const TEX_ORTHO =
  'P_{\\text{ortho}} = \\begin{bmatrix} \\frac{2}{r-l} & 0 & 0 & -\\frac{r+l}{r-l} \\\\ 0 & \\frac{2}{t-b} & 0 & -\\frac{t+b}{t-b} \\\\ 0 & 0 & -\\frac{2}{f-n} & -\\frac{f+n}{f-n} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}';

interface Row {
  space: string;
  value: string;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('worldLabel'));
  const world = new View3D({
    label: msg.t('worldLabel'),
    handleHelp: msg.t('handleHelp'),
    dist: 20,
    yaw: 1.05,
    pitch: 0.45,
    center: [0, 0, 1],
  });
  const persV = new View3D({ label: msg.t('persLabel'), handleHelp: '', fixed: true });
  const orthoV = new View3D({ label: msg.t('orthoLabel'), handleHelp: '', fixed: true });
  const matrix = new Formula('', true, msg.t('matrix'));
  const status = h('p', { class: 'status', 'data-status': '' });
  const table = new DataTable<Row>(
    [
      { header: () => msg.t('space'), cell: (r) => r.space },
      { header: () => msg.t('value'), cell: (r) => r.value, numeric: true },
    ],
    msg.t('coords'),
  );
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => {
      p = { ...p, [key]: key === 'proj' ? (value as Projection) : Number(value) };
      changed();
    },
    (_k, c) => msg.t(c as Projection),
  );

  host.append(
    h(
      'div',
      { class: 'widget-body viewing-two' },
      h(
        'div',
        { class: 'widget-figure' },
        h('figure', { class: 'view3d-figure' }, world.el, h('figcaption', {}, msg.t('world'))),
        h(
          'div',
          { class: 'viewing-pair' },
          h('figure', {}, persV.el, h('figcaption', {}, msg.t('persImg'))),
          h('figure', {}, orthoV.el, h('figcaption', {}, msg.t('orthoImg'))),
        ),
        h('p', { class: 'hint' }, msg.t('handleHelp')),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('matrix') },
          h('h3', {}, msg.t('matrix')),
          matrix.el,
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('coords') },
          h('h3', {}, msg.t('coords')),
          table.el,
          status,
        ),
        h('p', { class: 'note' }, msg.t('convention'), ' ', msg.t('orthoBox')),
        watchOut(msg.t('watch')),
      ),
    ),
    message.el,
    live.el,
  );

  world.onHandleMove = (_id, pos) => {
    p = {
      ...p,
      px: Math.max(-10, Math.min(10, pos[0])),
      py: Math.max(-10, Math.min(10, pos[1])),
      pz: Math.max(-30, Math.min(10, Math.round((pos[2] - SCENE_DIST) * 100) / 100)),
    };
    changed();
  };

  function changed(): void {
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function draw(): void {
    const ok = message.guard(() => {
      const P = projectionMatrix(p, p.proj);
      const Pp = projectionMatrix(p, 'perspective');
      const Po = projectionMatrix(p, 'orthographic');
      const corners = volumeCorners(p, p.proj).map(toWorld);
      const pt = pointSpaces(p, p.proj);
      return { P, Pp, Po, corners, pt };
    });
    const pw = toWorld([p.px, p.py, p.pz]);
    world.setHandles([
      {
        id: 'point',
        pos: pw,
        label: msg.t('point', { x: fmt(p.px), y: fmt(p.py), z: fmt(p.pz) }),
        ink: 'accent2',
      },
    ]);
    if (ok === undefined) {
      world.draw = (fb, c) => drawScene(fb, c);
      world.redraw();
      for (const v of [persV, orthoV]) {
        v.draw = () => {};
        v.redraw();
      }
      return;
    }
    const { P, Pp, Po, corners, pt } = ok;
    // Inside test per pixel: world → camera (z − 5) → clip, then −w ≤ x, y, z ≤ w.
    const inside = (x: number, y: number, z: number): boolean => {
      const zc = z - SCENE_DIST;
      const cx = (P[0] ?? 0) * x + (P[8] ?? 0) * zc + (P[12] ?? 0);
      const cy = (P[5] ?? 0) * y + (P[9] ?? 0) * zc + (P[13] ?? 0);
      const cz = (P[10] ?? 0) * zc + (P[14] ?? 0);
      const cw = (P[11] ?? 0) * zc + (P[15] ?? 0);
      return cw > 0 && Math.abs(cx) <= cw && Math.abs(cy) <= cw && Math.abs(cz) <= cw;
    };
    world.draw = (fb, c, o) => {
      drawScene(fb, c, inside);
      const edges = [
        [0, 1],
        [1, 2],
        [2, 3],
        [3, 0],
        [4, 5],
        [5, 6],
        [6, 7],
        [7, 4],
        [0, 4],
        [1, 5],
        [2, 6],
        [3, 7],
      ] as const;
      for (const [a, b] of edges) o.line(corners[a] ?? EYE, corners[b] ?? EYE, 'accent', false, 2);
      if (p.proj === 'perspective')
        for (let k = 0; k < 4; k++) o.line(EYE, corners[k] ?? EYE, 'accent', true, 1);
      o.dot(EYE, 'fg', 4);
      o.label(EYE, 'e', 'fg');
      o.arrow(EYE, [0, 0, SCENE_DIST - 1.2], 'w', '−z');
      o.label(corners[2] ?? EYE, 'n', 'accent');
      o.label(corners[6] ?? EYE, 'f', 'accent');
      o.line(EYE, pw, pt.inside ? 'good' : 'accent2', true, 1);
    };
    world.redraw();
    persV.setCamera({ view: VIEW, projection: Pp });
    persV.draw = (fb, c) => drawScene(fb, c);
    persV.redraw();
    orthoV.setCamera({ view: VIEW, projection: Po });
    orthoV.draw = (fb, c) => drawScene(fb, c);
    orthoV.redraw();
    persV.el.classList.toggle('selected', p.proj === 'perspective');
    orthoV.el.classList.toggle('selected', p.proj === 'orthographic');

    const fovY = degToRad(p.fov);
    const t = p.proj === 'perspective' ? p.near * Math.tan(fovY / 2) : SCENE_DIST * Math.tan(fovY / 2);
    const r = t * p.aspect;
    matrix.set(
      `\\begin{gathered} ${p.proj === 'perspective' ? TEX_PERS : TEX_ORTHO} \\\\ l = ${fmt(-r)},\\; r = ${fmt(r)},\\; b = ${fmt(-t)},\\; t = ${fmt(t)},\\; n = ${fmt(p.near)},\\; f = ${fmt(p.far)} \\\\ P = ${texMatrix(rowsOf(P))}\\end{gathered}`,
    );
    table.render([
      { space: msg.t('camera'), value: list(pt.camera) },
      { space: msg.t('clip'), value: list(pt.clip) },
      { space: msg.t('ndc'), value: list(pt.ndc) },
      { space: msg.t('screen', { w: SCREEN_W, h: SCREEN_H }), value: list(pt.screen) },
    ]);
    const st = pt.ndc === null ? msg.t('behind') : pt.inside ? msg.t('inside') : msg.t('outside');
    status.textContent = st;
    status.dataset.status = pt.ndc === null ? 'behind' : pt.inside ? 'inside' : 'outside';
    live.say(
      msg.t('say', {
        proj: msg.t(p.proj),
        p: list(pt.camera.slice(0, 3)),
        c: list(pt.clip),
        n: list(pt.ndc),
        s: list(pt.screen),
        status: st,
      }),
    );
  }

  draw();
  const onResize = (): void => draw();
  window.addEventListener('resize', onResize);
  return {
    step: () => {
      p = { ...p, proj: p.proj === 'perspective' ? 'orthographic' : 'perspective' };
      changed();
    },
    destroy: () => {
      window.removeEventListener('resize', onResize);
      world.destroy();
      persV.destroy();
      orthoV.destroy();
      live.destroy();
    },
  };
}

export const viewingProjection = defineWidget({ params, mount });
