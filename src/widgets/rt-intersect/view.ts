// The "Rays and intersections" widget: drag eye, ray and object in a cross-section; ray-sphere, ray-triangle (Cramer), plane-then-inside and the 2D ray–segment calculators with live numbers.
import './style.css';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { cssColour, Plane2D } from '../kit/plane2d';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import {
  discOf,
  handlesOf,
  model,
  params,
  triangleOf,
  type Action,
  type Ring,
  type Shape,
  type State,
  type View,
} from './model';

type IO = ViewIO<State, Action>;
type G = CanvasRenderingContext2D;

/** A line between two world points. */
function segment(g: G, f: Plane2D, x0: number, y0: number, x1: number, y1: number): void {
  g.beginPath();
  g.moveTo(f.toX(x0), f.toY(y0));
  g.lineTo(f.toX(x1), f.toY(y1));
  g.stroke();
}

/** The standing triangle: its footprint (A, B projected) thin, its section with z = 0 thick. */
function drawTriangle(g: G, f: Plane2D, p: State, fg: string): void {
  const { A, B, C } = triangleOf(p);
  g.lineWidth = 1;
  g.setLineDash([4, 4]);
  segment(g, f, A[0], A[1], B[0], B[1]);
  g.setLineDash([]);
  g.lineWidth = 3;
  segment(g, f, (A[0] + C[0]) / 2, (A[1] + C[1]) / 2, (B[0] + C[0]) / 2, (B[1] + C[1]) / 2);
  g.fillStyle = fg;
  g.font = '13px sans-serif';
  g.fillText('A', f.toX(A[0]) + 8, f.toY(A[1]) - 8);
  g.fillText('B', f.toX(B[0]) + 8, f.toY(B[1]) - 8);
  g.fillText('C', f.toX(C[0]) + 6, f.toY(C[1]) + 16);
}

/** Disc and square stand across the plane: their plane dashed, their section thick, the normal n. */
function drawDisc(g: G, f: Plane2D, p: State, fg: string): void {
  const { centre: c, radius: r, u } = discOf(p);
  g.lineWidth = 1;
  g.setLineDash([4, 4]);
  segment(g, f, c[0] - 20 * u[0], c[1] - 20 * u[1], c[0] + 20 * u[0], c[1] + 20 * u[1]);
  g.setLineDash([]);
  g.lineWidth = 3;
  segment(g, f, c[0] - r * u[0], c[1] - r * u[1], c[0] + r * u[0], c[1] + r * u[1]);
  g.lineWidth = 1.5;
  segment(g, f, c[0], c[1], c[0] - u[1] * 0.8, c[1] + u[0] * 0.8);
  g.fillStyle = fg;
  g.font = '13px sans-serif';
  g.fillText('n', f.toX(c[0] - u[1] * 0.9) + 4, f.toY(c[1] + u[0] * 0.9));
}

/** The 2D segment PQ, its line dashed beyond its ends. */
function drawLine(g: G, f: Plane2D, p: State, fg: string): void {
  const dx = p.qx - p.px;
  const dy = p.qy - p.py;
  g.lineWidth = 1;
  g.setLineDash([4, 4]);
  segment(g, f, p.px - 20 * dx, p.py - 20 * dy, p.qx + 20 * dx, p.qy + 20 * dy);
  g.setLineDash([]);
  g.lineWidth = 3;
  segment(g, f, p.px, p.py, p.qx, p.qy);
  g.fillStyle = fg;
  g.font = '13px sans-serif';
  g.fillText('P', f.toX(p.px) + 8, f.toY(p.py) - 8);
  g.fillText('Q', f.toX(p.qx) + 8, f.toY(p.qy) - 8);
}

function drawObject(g: G, f: Plane2D, p: State, fg: string): void {
  g.strokeStyle = fg;
  g.lineWidth = 3;
  if (p.shape === 'sphere') {
    g.beginPath();
    g.arc(f.toX(p.px), f.toY(p.py), Math.hypot(p.qx - p.px, p.qy - p.py) * f.pxPerUnit, 0, 2 * Math.PI);
    g.stroke();
  } else if (p.shape === 'triangle') drawTriangle(g, f, p, fg);
  else if (p.shape === 'line') drawLine(g, f, p, fg);
  else drawDisc(g, f, p, fg);
}

/** The ray p(t) = e + t d to the window's edge, with dots at t = 1, 2, 3, …, and the label of e. */
function drawRay(g: G, f: Plane2D, p: State, fg: string, accent: string): void {
  const dx = p.ax - p.ex;
  const dy = p.ay - p.ey;
  const dl = Math.hypot(dx, dy);
  g.font = '13px sans-serif';
  if (dl > 0) {
    g.strokeStyle = accent;
    g.lineWidth = 2;
    segment(g, f, p.ex, p.ey, p.ex + (30 / dl) * dx, p.ey + (30 / dl) * dy);
    g.fillStyle = accent;
    for (let t = 1; t * dl < 16; t++) {
      g.beginPath();
      g.arc(f.toX(p.ex + t * dx), f.toY(p.ey + t * dy), 3, 0, 2 * Math.PI);
      g.fill();
    }
    g.fillText('t = 1', f.toX(p.ax) + 10, f.toY(p.ay) + 18);
  }
  g.fillStyle = fg;
  g.fillText('e', f.toX(p.ex) - 18, f.toY(p.ey) - 8);
}

/** Every root / plane hit as a small ring on the ray, the one that counts filled. */
function drawRings(g: G, f: Plane2D, p: State, rings: readonly Ring[]): void {
  const good = cssColour('--good', '#146c2e');
  const muted = cssColour('--fg-muted', '#444');
  const dx = p.ax - p.ex;
  const dy = p.ay - p.ey;
  for (const { t, counts } of rings) {
    g.strokeStyle = counts ? good : muted;
    g.fillStyle = good;
    g.lineWidth = 2;
    g.beginPath();
    g.arc(f.toX(p.ex + t * dx), f.toY(p.ey + t * dy), counts ? 7 : 5, 0, 2 * Math.PI);
    if (counts) g.fill();
    g.stroke();
  }
}

/** The cross-section with its handles, the hint and the set-up sentence: the figure column. */
function figure(io: IO) {
  const fig = new Plane2D({ x0: -6, x1: 6, y0: -4, y1: 4 }, msg.t('figure'), 0.1, {
    png: () => 'ray-intersection.png',
  });
  const setup = h('p', { class: 'note' });
  const el = h('div', { class: 'widget-figure' }, fig.el, h('p', { class: 'hint' }, msg.t('help')), setup);
  let rings: readonly Ring[] = [];
  fig.onHandleMove = (id, x, y) => io.dispatch({ type: 'move', id, x, y });
  fig.onDraw = (g, f) => {
    const p = io.state();
    const fg = cssColour('--fg', '#111');
    g.lineCap = 'round';
    drawObject(g, f, p, fg);
    drawRay(g, f, p, fg, cssColour('--accent', '#0b57d0'));
    drawRings(g, f, p, rings);
  };
  return {
    el,
    render(v: View): void {
      rings = v.rings;
      fig.setHandles(v.handles);
      fig.render();
      setup.textContent = v.setup;
      setup.hidden = v.setup === '';
    },
    // When derive fails the handles still follow the state, so that a bad position can be dragged away.
    fail(s: State): void {
      rings = [];
      fig.setHandles(handlesOf(s));
      fig.render();
    },
    destroy: () => fig.destroy(),
  };
}

/** The object choice and the computation with the current numbers: the side column. */
function side(io: IO) {
  const controls = new ParamControls(
    { shape: params.shape },
    (k) => msg.t(k as 'shape'),
    { shape: io.state().shape },
    (_k, v) => io.dispatch({ type: 'shape', shape: v as Shape }),
    (_k, c) => msg.t(`s_${c as Shape}`),
  );
  const rayF = new Formula('', true, msg.t('ray'));
  const verdict = h('p', { class: 'rt-verdict' });
  const steps = h('div', { class: 'rt-steps' });
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h(
      'section',
      { class: 'panel', 'aria-label': msg.t('calc') },
      h('h3', {}, msg.t('calc')),
      rayF.el,
      steps,
      verdict,
    ),
    h('p', { class: 'note' }, msg.t('note')),
  );
  // One formula per position in the panel, kept between renders (KaTeX renders into it).
  const formulas: Formula[] = [];
  const formulaAt = (k: number): Formula => (formulas[k] ??= new Formula('', true, msg.t('calc')));
  return {
    el,
    render(v: View, s: State): void {
      controls.set({ shape: s.shape });
      rayF.set(v.rayTex);
      let k = 0;
      const nodes = v.blocks.map((b) => {
        if (b.kind === 'h4') return h('h4', {}, b.text);
        if (b.kind === 'p') return h('p', {}, b.text);
        const f = formulaAt(k++);
        f.set(b.tex);
        return f.el;
      });
      replace(steps, ...nodes);
      verdict.textContent = v.verdict;
      verdict.className = v.hit ? 'rt-verdict hit' : 'rt-verdict miss';
    },
    fail(s: State): void {
      controls.set({ shape: s.shape });
      replace(steps);
      verdict.textContent = '';
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (vm) => vm.say);
}

export const rtIntersect = defineModelWidget({ model, liveLabel: () => msg.t('calc'), view });
