// The "Rays and intersections" widget: drag eye, ray and object in a cross-section; ray-sphere, ray-triangle (Cramer) and plane-then-inside calculators with live numbers.
import { fmt } from '../../services/i18n';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texMatrix, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { cssColour, Plane2D, type Handle2D } from '../kit/plane2d';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  analyse,
  discOf,
  hitT,
  moveHandle,
  params,
  triangleOf,
  type Analysis,
  type Params,
  type Shape,
} from './model';

type Key = Parameters<typeof msg.t>[0];
const n = (v: number): string => texNum(v, 3);
const vec = (v: readonly number[]): string => `\\begin{pmatrix}${v.map(n).join('\\\\')}\\end{pmatrix}`;
const mark = (ok: boolean): string => (ok ? '\\;\\checkmark' : '\\;\\times');

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let last: Analysis | undefined;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('calc'));
  const fig = new Plane2D({ x0: -6, x1: 6, y0: -4, y1: 4 }, msg.t('figure'));
  const controls = new ParamControls(
    { shape: params.shape },
    (k) => msg.t(k as Key),
    { shape: p.shape },
    (_k, v) => update({ ...p, shape: v as Shape }),
    (_k, c) => msg.t(`s_${c as Shape}`),
  );
  const rayF = new Formula('', true, msg.t('ray'));
  const f1 = new Formula('', true, msg.t('calc'));
  const f2 = new Formula('', true, msg.t('calc'));
  const f3 = new Formula('', true, msg.t('insideTests'));
  const setup = h('p', { class: 'note' });
  const verdict = h('p', { class: 'rt-verdict' });
  const steps = h('div', { class: 'rt-steps' });

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h('div', { class: 'widget-figure' }, fig.el, h('p', { class: 'hint' }, msg.t('help')), setup),
      h(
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
      ),
    ),
    message.el,
    live.el,
  );

  fig.onHandleMove = (id, x, y) => update(moveHandle(p, id, x, y));
  fig.onDraw = (g, f) => draw(g, f);

  function update(next: Params): void {
    p = next;
    ctx.setParams(p);
    render();
  }

  function handles(): Handle2D[] {
    const at = (x: number, y: number): { x: string; y: string } => ({ x: fmt(x, 2), y: fmt(y, 2) });
    const tri = p.shape === 'triangle';
    return [
      { id: 'e', x: p.ex, y: p.ey, label: msg.t('hEye', at(p.ex, p.ey)) },
      { id: 'a', x: p.ax, y: p.ay, label: msg.t('hAim', at(p.ax, p.ay)) },
      { id: 'p', x: p.px, y: p.py, label: msg.t(tri ? 'hP' : 'hCentre', at(p.px, p.py)) },
      { id: 'q', x: p.qx, y: p.qy, label: msg.t(tri ? 'hQ' : 'hRim', at(p.qx, p.qy)) },
    ];
  }

  function draw(g: CanvasRenderingContext2D, f: Plane2D): void {
    const fg = cssColour('--fg', '#111');
    const accent = cssColour('--accent', '#0b57d0');
    const good = cssColour('--good', '#146c2e');
    const muted = cssColour('--fg-muted', '#444');
    const X = (x: number): number => f.toX(x);
    const Y = (y: number): number => f.toY(y);
    g.lineCap = 'round';
    // The object.
    g.strokeStyle = fg;
    g.lineWidth = 3;
    if (p.shape === 'sphere') {
      const r = Math.hypot(p.qx - p.px, p.qy - p.py);
      g.beginPath();
      g.arc(X(p.px), Y(p.py), r * f.pxPerUnit, 0, 2 * Math.PI);
      g.stroke();
    } else if (p.shape === 'triangle') {
      const { A, B, C } = triangleOf(p);
      // The footprint (A, B, C projected) thin, the section z = 0 (halfway between base and apex) thick.
      g.lineWidth = 1;
      g.setLineDash([4, 4]);
      g.beginPath();
      g.moveTo(X(A[0]), Y(A[1]));
      g.lineTo(X(B[0]), Y(B[1]));
      g.stroke();
      g.setLineDash([]);
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(X((A[0] + C[0]) / 2), Y((A[1] + C[1]) / 2));
      g.lineTo(X((B[0] + C[0]) / 2), Y((B[1] + C[1]) / 2));
      g.stroke();
      g.fillStyle = fg;
      g.font = '13px sans-serif';
      g.fillText('A', X(A[0]) + 8, Y(A[1]) - 8);
      g.fillText('B', X(B[0]) + 8, Y(B[1]) - 8);
      g.fillText('C', X(C[0]) + 6, Y(C[1]) + 16);
    } else {
      const { centre: c, radius: r, u } = discOf(p);
      g.lineWidth = 1;
      g.setLineDash([4, 4]);
      g.beginPath();
      g.moveTo(X(c[0] - 20 * u[0]), Y(c[1] - 20 * u[1]));
      g.lineTo(X(c[0] + 20 * u[0]), Y(c[1] + 20 * u[1]));
      g.stroke();
      g.setLineDash([]);
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(X(c[0] - r * u[0]), Y(c[1] - r * u[1]));
      g.lineTo(X(c[0] + r * u[0]), Y(c[1] + r * u[1]));
      g.stroke();
      // The normal n.
      g.lineWidth = 1.5;
      g.beginPath();
      g.moveTo(X(c[0]), Y(c[1]));
      g.lineTo(X(c[0] - u[1] * 0.8), Y(c[1] + u[0] * 0.8));
      g.stroke();
      g.fillStyle = fg;
      g.font = '13px sans-serif';
      g.fillText('n', X(c[0] - u[1] * 0.9) + 4, Y(c[1] + u[0] * 0.9));
    }
    // The ray p(t) = e + t d, drawn to the window's edge, with ticks at t = 1, 2, 3, …
    const dx = p.ax - p.ex;
    const dy = p.ay - p.ey;
    const dl = Math.hypot(dx, dy);
    if (dl > 0) {
      const tEnd = 30 / dl;
      g.strokeStyle = accent;
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(X(p.ex), Y(p.ey));
      g.lineTo(X(p.ex + tEnd * dx), Y(p.ey + tEnd * dy));
      g.stroke();
      g.fillStyle = accent;
      for (let t = 1; t * dl < 16; t++) {
        g.beginPath();
        g.arc(X(p.ex + t * dx), Y(p.ey + t * dy), 3, 0, 2 * Math.PI);
        g.fill();
      }
      g.font = '13px sans-serif';
      g.fillText('t = 1', X(p.ax) + 10, Y(p.ay) + 18);
    }
    g.fillStyle = fg;
    g.font = '13px sans-serif';
    g.fillText('e', X(p.ex) - 18, Y(p.ey) - 8);
    // Every root / plane hit as a small ring, the one that counts filled.
    const a = last;
    if (a !== undefined) {
      const ring = (t: number, counts: boolean): void => {
        g.strokeStyle = counts ? good : muted;
        g.fillStyle = good;
        g.lineWidth = 2;
        g.beginPath();
        g.arc(X(p.ex + t * dx), Y(p.ey + t * dy), counts ? 7 : 5, 0, 2 * Math.PI);
        if (counts) g.fill();
        g.stroke();
      };
      if (a.shape === 'sphere') for (const t of a.r.roots) ring(t, t === a.r.t);
      else if (a.shape === 'triangle') {
        if (a.r.t !== null) ring(a.r.t, a.r.hit);
      } else if (a.r.plane.t !== null) ring(a.r.plane.t, a.r.hit);
    }
  }

  function render(): void {
    fig.setHandles(handles());
    last = message.guard(() => analyse(p));
    fig.render();
    setup.textContent =
      p.shape === 'triangle' ? msg.t('triSetup') : p.shape === 'sphere' ? '' : msg.t('discSetup');
    setup.hidden = p.shape === 'sphere';
    if (last === undefined) {
      replace(steps);
      verdict.textContent = '';
      return;
    }
    const a = last;
    rayF.set(`p(t) = e + t\\,d = ${vec(a.e)} + t\\,${vec(a.d)}`);
    const blocks: HTMLElement[] = [];
    let extra = '';
    if (a.shape === 'sphere') {
      const r = a.r;
      f1.set(
        `\\begin{aligned}a &= d\\cdot d = ${n(r.a)}\\\\ b &= 2\\,d\\cdot(e-c) = ${n(r.b)}\\\\ c &= (e-c)\\cdot(e-c)-r^2 = ${n(r.c)}\\\\ b^2-4ac &= ${n(r.discriminant)}\\end{aligned}`,
      );
      const roots =
        r.roots.length === 2
          ? `t_{1,2} = \\frac{-b \\mp \\sqrt{b^2-4ac}}{2a} = ${n(r.roots[0] ?? 0)},\\ ${n(r.roots[1] ?? 0)}`
          : r.roots.length === 1
            ? `t = \\frac{-b}{2a} = ${n(r.roots[0] ?? 0)}`
            : `b^2-4ac < 0`;
      f2.set(roots);
      blocks.push(f1.el, f2.el);
      extra =
        r.discriminant < 0
          ? msg.t('discNeg')
          : r.which === 'near'
            ? msg.t('whichNear')
            : r.which === 'far'
              ? msg.t('whichFar')
              : r.which === 'tangent'
                ? msg.t('whichTangent')
                : msg.t('whichNone');
    } else if (a.shape === 'triangle') {
      const r = a.r;
      const { A, B, C } = a.tri;
      f1.set(
        `\\underbrace{${texMatrix(r.matrix, 2)}}_{[\\,d,\\;A-B,\\;A-C\\,]}\\begin{pmatrix}t\\\\ \\beta\\\\ \\gamma\\end{pmatrix} = \\underbrace{${vec(r.rhs)}}_{A-e},\\quad A = ${vec(A)}, B = ${vec(B)}, C = ${vec(C)}`,
      );
      f2.set(
        `\\begin{aligned}|M| &= ${n(r.det)}\\\\ t &= \\tfrac{|M_t|}{|M|} = \\tfrac{${n(r.detT)}}{${n(r.det)}} = ${r.t === null ? '-' : n(r.t)}\\\\ \\beta &= \\tfrac{|M_\\beta|}{|M|} = \\tfrac{${n(r.detBeta)}}{${n(r.det)}} = ${r.beta === null ? '-' : n(r.beta)}\\\\ \\gamma &= \\tfrac{|M_\\gamma|}{|M|} = \\tfrac{${n(r.detGamma)}}{${n(r.det)}} = ${r.gamma === null ? '-' : n(r.gamma)}\\end{aligned}`,
      );
      blocks.push(f1.el, f2.el);
      if (r.parallel) extra = msg.t('parallel');
      else {
        f3.set(
          `\\beta \\ge 0${mark(r.tests.betaNonNegative)},\\quad \\gamma \\ge 0${mark(r.tests.gammaNonNegative)},\\quad \\beta+\\gamma = ${n((r.beta ?? 0) + (r.gamma ?? 0))} \\le 1${mark(r.tests.sumAtMostOne)},\\quad t > 0${mark(r.tests.tAfterTMin)}`,
        );
        blocks.push(h('h4', {}, msg.t('insideTests')), f3.el);
      }
    } else {
      const r = a.r;
      const pl = r.plane;
      f1.set(
        `t = \\frac{(p_1-e)\\cdot n}{d\\cdot n} = \\frac{${n(pl.numerator)}}{${n(pl.denominator)}} = ${pl.t === null ? '-' : n(pl.t)}${pl.point === null ? '' : `,\\quad p = e + t\\,d = ${vec(pl.point)}`}`,
      );
      blocks.push(h('h4', {}, msg.t('planeStep')), f1.el);
      if (pl.parallel) extra = msg.t('parallel');
      else if (a.shape === 'disc' && a.r.distance !== null) {
        f2.set(`|p - c| = ${n(a.r.distance)} \\le r = ${n(a.disc.radius)}${mark(a.r.inside)}`);
        blocks.push(h('h4', {}, msg.t('insideStep')), f2.el);
      } else if (a.shape === 'square' && a.r.crossings !== null) {
        const c = a.r.crossings;
        blocks.push(
          h('h4', {}, msg.t('insideStep')),
          h('p', {}, msg.t('crossings', { n: c, parity: msg.t(c % 2 === 1 ? 'odd' : 'even') })),
        );
      }
    }
    replace(steps, ...blocks, extra === '' ? null : h('p', {}, extra));
    const t = hitT(a);
    const pt = t === null ? null : [a.e[0] + t * a.d[0], a.e[1] + t * a.d[1], a.e[2] + t * a.d[2]];
    const result =
      pt === null || t === null
        ? msg.t('miss')
        : msg.t('hitAt', { t: fmt(t), x: fmt(pt[0] ?? 0), y: fmt(pt[1] ?? 0), z: fmt(pt[2] ?? 0) });
    verdict.textContent = result;
    verdict.className = pt === null ? 'rt-verdict miss' : 'rt-verdict hit';
    live.say(msg.t('say', { shape: msg.t(`s_${p.shape}`), result }));
  }

  live.sayNow(msg.t('note'));
  render();
  return {
    destroy: () => {
      fig.destroy();
      live.destroy();
    },
  };
}

export const rtIntersect = defineWidget({ params, mount });
