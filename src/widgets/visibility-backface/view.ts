// The "back-face culling" widget: a prism from above with normals, the eye and its viewing direction, the
// camera's image with each face's winding, and per wall the signs of n · v, n · d, n · g and of the winding.
import './style.css';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { twoColumns } from '../kit/columns';
import { setControls } from '../kit/controls';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { watchOut } from '../kit/message';
import { Plane2D } from '../kit/plane2d';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DataTable } from '../kit/table';
import { msg } from './messages';
import { LIMIT, model, params, type Action, type FaceRow, type State, type View } from './model';

const sign = (v: number): string => (v > 1e-12 ? '> 0' : v < -1e-12 ? '< 0' : '= 0');

function arrow(g: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number): void {
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.stroke();
  const a = Math.atan2(y1 - y0, x1 - x0);
  g.beginPath();
  g.moveTo(x1, y1);
  g.lineTo(x1 - 9 * Math.cos(a - 0.4), y1 - 9 * Math.sin(a - 0.4));
  g.lineTo(x1 - 9 * Math.cos(a + 0.4), y1 - 9 * Math.sin(a + 0.4));
  g.closePath();
  g.fill();
}

function topFigure(io: ViewIO<State, Action>) {
  let shown: View | null = null;
  const fig = new Plane2D(
    { x0: -LIMIT, x1: LIMIT, y0: -5, y1: LIMIT + 1 },
    msg.t('topLabel', { n: 6 }),
    0.1,
    {
      png: () => 'backface-top.png',
    },
  );
  fig.onHandleMove = (id, x, y) =>
    io.dispatch({ type: 'move', id: id === 'eye' ? 'eye' : 'target', x, z: y });
  fig.onDraw = (g, f) => {
    const v = shown;
    const pal = f.palette;
    if (v === null || pal === null) return;
    const X = (x: number): number => f.toX(x);
    const Y = (z: number): number => f.toY(z);
    g.lineCap = 'round';
    g.font = '600 13px system-ui, sans-serif';
    for (const face of v.faces) {
      g.setLineDash(face.visible ? [] : [6, 5]);
      g.strokeStyle = face.visible ? pal.good : pal.muted;
      g.lineWidth = face.index === v.sel.index ? 6 : 4;
      g.beginPath();
      g.moveTo(X(face.p[0]), Y(face.p[1]));
      g.lineTo(X(face.q[0]), Y(face.q[1]));
      g.stroke();
      g.setLineDash([]);
      // The outward normal from the wall's middle.
      const nl = Math.hypot(face.normal[0], face.normal[2]) || 1;
      g.strokeStyle = pal.fg;
      g.fillStyle = pal.fg;
      g.lineWidth = 1.5;
      arrow(
        g,
        X(face.mid[0]),
        Y(face.mid[1]),
        X(face.mid[0] + (1.2 * face.normal[0]) / nl),
        Y(face.mid[1] + (1.2 * face.normal[2]) / nl),
      );
      g.fillText(
        String(face.index + 1),
        X(face.mid[0] - (0.7 * face.normal[0]) / nl) - 4,
        Y(face.mid[1] - (0.7 * face.normal[2]) / nl) + 4,
      );
      // Where one fixed direction misjudges the wall: a ring.
      if (face.visible !== face.constVisible) {
        g.strokeStyle = pal.bad;
        g.lineWidth = 2.5;
        g.beginPath();
        g.arc(X(face.mid[0]), Y(face.mid[1]), 12, 0, 2 * Math.PI);
        g.stroke();
      }
    }
    // The chosen wall's vector to the eye (from its vertex a), and the camera's viewing direction g.
    const s = v.sel;
    g.strokeStyle = pal.accent;
    g.fillStyle = pal.accent;
    g.lineWidth = 2;
    g.setLineDash([5, 4]);
    arrow(g, X(s.p[0]), Y(s.p[1]), X(v.eye[0]), Y(v.eye[2]));
    g.setLineDash([]);
    g.fillText('v', X((s.p[0] + v.eye[0]) / 2) + 6, Y((s.p[1] + v.eye[2]) / 2));
    g.strokeStyle = pal.accent2;
    g.fillStyle = pal.accent2;
    g.lineWidth = 2.5;
    arrow(g, X(v.eye[0]), Y(v.eye[2]), X(v.eye[0] + 2 * v.gaze[0]), Y(v.eye[2] + 2 * v.gaze[2]));
    g.fillText('g', X(v.eye[0] + 2.2 * v.gaze[0]) + 6, Y(v.eye[2] + 2.2 * v.gaze[2]));
  };
  return {
    el: fig.el,
    render(v: View, s: State) {
      shown = v;
      fig.canvas.setAttribute('aria-label', msg.t('topLabel', { n: v.faces.length }));
      fig.setHandles([
        { id: 'eye', x: s.ex, y: s.ez, label: msg.t('hEye', { x: fmt(s.ex, 1), z: fmt(s.ez, 1) }) },
        { id: 'target', x: s.tx, y: s.tz, label: msg.t('hTarget', { x: fmt(s.tx, 1), z: fmt(s.tz, 1) }) },
      ]);
      fig.render();
    },
    fail() {
      shown = null;
      fig.render();
    },
    destroy: () => fig.destroy(),
  };
}

function screenFigure() {
  let shown: View | null = null;
  const fig = new Plane2D({ x0: -2.4, x1: 2.4, y0: -1.2, y1: 1.2 }, msg.t('screenLabel'), 0.1, {
    png: () => 'backface-screen.png',
  });
  fig.onDraw = (g, f) => {
    const v = shown;
    const pal = f.palette;
    if (v === null || pal === null) return;
    // Far walls first, so that the near ones are drawn over them.
    const order = [...v.faces].sort((a, b) => Math.hypot(...b.dir) - Math.hypot(...a.dir));
    g.font = '600 14px system-ui, sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    for (const face of order) {
      const q = face.screen;
      if (q === null) continue;
      g.beginPath();
      q.forEach(([u, w], i) => (i === 0 ? g.moveTo(f.toX(u), f.toY(w)) : g.lineTo(f.toX(u), f.toY(w))));
      g.closePath();
      if (face.visible) {
        g.fillStyle = pal.bg2;
        g.fill();
        g.setLineDash([]);
        g.strokeStyle = pal.good;
        g.lineWidth = 3;
      } else {
        g.setLineDash([5, 4]);
        g.strokeStyle = pal.muted;
        g.lineWidth = 1.5;
      }
      g.stroke();
      g.setLineDash([]);
      if (face.visible) {
        const cu = q.reduce((a, p) => a + p[0], 0) / q.length;
        const cv = q.reduce((a, p) => a + p[1], 0) / q.length;
        g.fillStyle = pal.fg;
        g.fillText(`${face.index + 1} ${(face.winding ?? 0) > 0 ? '↺' : '↻'}`, f.toX(cu), f.toY(cv));
      }
    }
    g.textAlign = 'start';
    g.textBaseline = 'alphabetic';
  };
  return {
    el: fig.el,
    render(v: View) {
      shown = v;
      fig.render();
    },
    fail() {
      shown = null;
      fig.render();
    },
    destroy: () => fig.destroy(),
  };
}

function figure(io: ViewIO<State, Action>) {
  const top = topFigure(io);
  const screen = screenFigure();
  const share = h('p', { class: 'current-pixel' });
  const constLine = h('p', {});
  const far = h('button', { type: 'button', class: 'secondary' }, msg.t('presetFar'));
  const near = h('button', { type: 'button', class: 'secondary' }, msg.t('presetNear'));
  far.addEventListener('click', () => io.dispatch({ type: 'preset', name: 'far' }));
  near.addEventListener('click', () => io.dispatch({ type: 'preset', name: 'near' }));
  const verdict = (f: FaceRow): string => (f.visible ? msg.t('visible') : msg.t('back'));
  const table = new DataTable<FaceRow>(
    [
      { header: () => msg.t('colWall'), cell: (f) => String(f.index + 1), numeric: true },
      {
        header: () => msg.t('colV'),
        cell: (f) => `${fmt(f.towardsEye, 2)} (${sign(f.towardsEye)})`,
        numeric: true,
      },
      {
        header: () => msg.t('colD'),
        cell: (f) => `${fmt(f.viewDir, 2)} (${sign(f.viewDir)})`,
        numeric: true,
      },
      {
        header: () => msg.t('colG'),
        cell: (f) => `${fmt(f.constDir, 2)} (${sign(f.constDir)})`,
        numeric: true,
      },
      {
        header: () => msg.t('colW'),
        cell: (f) => (f.winding === null ? msg.t('behind') : f.winding > 0 ? msg.t('ccw') : msg.t('cw')),
      },
      { header: () => msg.t('colVerdict'), cell: verdict },
      {
        header: () => msg.t('colConst'),
        cell: (f) => {
          const c = f.constVisible ? msg.t('visible') : msg.t('back');
          return f.constVisible === f.visible ? c : msg.t('wrong', { v: c });
        },
      },
    ],
    msg.t('tableCaption'),
  );
  const el = h(
    'div',
    { class: 'widget-figure backface-figure' },
    h('h3', {}, msg.t('topTitle')),
    top.el,
    h('p', { class: 'hint' }, msg.t('dragHelp'), ' ', shellMsg.t('handleHelp')),
    h('div', { class: 'bf-buttons' }, far, near),
    share,
    constLine,
    h('h3', {}, msg.t('screenTitle')),
    screen.el,
    h('section', { class: 'panel', 'aria-label': msg.t('tableCaption') }, table.el),
  );
  return {
    el,
    render(v: View, s: State) {
      top.render(v, s);
      screen.render(v);
      table.render(v.faces, v.sel.index);
      share.textContent = msg.t('share', {
        c: v.culled,
        t: v.triangles,
        p: fmt((100 * v.culled) / v.triangles, 0),
      });
      constLine.textContent = v.constWrong > 0 ? msg.t('constWrong', { w: v.constWrong }) : msg.t('constOk');
    },
    fail() {
      top.fail();
      screen.fail();
      share.textContent = '';
      constLine.textContent = '';
    },
    destroy() {
      top.destroy();
      screen.destroy();
    },
  };
}

function side(io: ViewIO<State, Action>) {
  const controls = setControls(params, msg, io);
  const fSel = new Formula('', true, msg.t('selTitle'));
  const el = h(
    'div',
    { class: 'widget-side' },
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('selTitle') },
      h('h3', {}, msg.t('selTitle')),
      fSel.el,
    ),
    watchOut(msg.t('watchSign')),
    watchOut(msg.t('watchPersp')),
    controls.el,
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      fSel.set(v.texSel);
    },
    fail: (s: State) => controls.set(s),
  };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const visibilityBackface = defineModelWidget({ model, liveLabel: () => msg.t('selTitle'), view });
