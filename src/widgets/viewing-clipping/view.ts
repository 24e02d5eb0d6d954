// The "clipping" widget: Cohen-Sutherland and Sutherland-Hodgman in 2D step by step, then Sutherland-Hodgman against the near plane in clip space.
import { fmt } from '../../services/i18n';
import {
  outcodeBits,
  OUT_BOTTOM,
  OUT_LEFT,
  OUT_RIGHT,
  OUT_TOP,
  type ClipEdge,
  type CohenSutherlandStep,
  type HodgmanCase,
  type NearCase,
} from '../../core';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import '../kit/viewing.css';
import { msg } from './messages';
import { fromClip, moveHandle, params, trace, WINDOW, type Mode, type Params, type Trace } from './model';
import { Plot2D } from './plot2d';

type Key = Parameters<typeof msg.t>[0];
const pt = (p: readonly number[]): string => `(${p.map((v) => fmt(v, 2)).join(', ')})`;
const EDGE_BIT: Record<number, ClipEdge> = {
  [OUT_LEFT]: 'left',
  [OUT_RIGHT]: 'right',
  [OUT_BOTTOM]: 'bottom',
  [OUT_TOP]: 'top',
};

function csAction(s: CohenSutherlandStep): string {
  if (s.action === 'accept') return msg.t('accept');
  if (s.action === 'reject') return msg.t('reject');
  return msg.t('clip', { which: s.which ?? 0, edge: msg.t(`e_${EDGE_BIT[s.edge ?? 1] ?? 'left'}` as Key) });
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let tr: Trace | undefined;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('plotLabel'));
  const plot = new Plot2D(msg.t('plotLabel'), msg.t('handleHelp'), -8, 8, -5, 5);
  const note = h('p', { class: 'note' });
  const result = h('p', { class: 'status', 'data-result': '' });
  const csTable = new DataTable<CohenSutherlandStep>(
    [
      { header: () => msg.t('step'), cell: (_r, i) => String(i + 1), numeric: true },
      { header: () => msg.t('p0'), cell: (r) => pt(r.p0) },
      { header: () => msg.t('p1'), cell: (r) => pt(r.p1) },
      { header: () => msg.t('code0'), cell: (r) => outcodeBits(r.code0) },
      { header: () => msg.t('code1'), cell: (r) => outcodeBits(r.code1) },
      { header: () => msg.t('action'), cell: (r) => csAction(r) },
    ],
    msg.t('line'),
  );
  const shTable = new DataTable<HodgmanCase & { edge: ClipEdge }>(
    [
      { header: () => msg.t('edge'), cell: (r) => msg.t(`e_${r.edge}` as Key) },
      { header: () => msg.t('s'), cell: (r) => pt(r.s) },
      { header: () => msg.t('p'), cell: (r) => pt(r.p) },
      { header: () => msg.t('kind'), cell: (r) => msg.t(`k_${r.kind}` as Key) },
      { header: () => msg.t('out'), cell: (r) => r.emitted.map(pt).join(' ') || '—' },
    ],
    msg.t('polygon'),
  );
  const nearTable = new DataTable<NearCase>(
    [
      { header: () => msg.t('step'), cell: (_r, i) => String(i + 1), numeric: true },
      { header: () => `${msg.t('s')} (x, y, z, w)`, cell: (r) => pt(r.s) },
      { header: () => `${msg.t('p')} (x, y, z, w)`, cell: (r) => pt(r.p) },
      { header: () => msg.t('dist'), cell: (r) => `${fmt(r.ds, 2)} → ${fmt(r.dp, 2)}` },
      { header: () => msg.t('kind'), cell: (r) => msg.t(`k_${r.kind}` as Key) },
      { header: () => msg.t('out'), cell: (r) => r.emitted.map(pt).join(' ') || '—' },
    ],
    msg.t('near'),
  );
  const stepper = new Stepper(1, () => draw());
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Key),
    p,
    (key, value) => {
      p = { ...p, [key]: key === 'mode' ? (value as Mode) : Number(value) };
      rebuild(key === 'mode');
    },
    (_k, c) => msg.t(c as Key),
  );

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        plot.el,
        stepper.el,
        result,
        h('p', { class: 'hint' }, msg.t('handleHelp')),
      ),
      h('div', { class: 'widget-side' }, controls.el, note, csTable.el, shTable.el, nearTable.el),
    ),
    message.el,
    live.el,
  );

  plot.onHandleMove = (id, x, y) => {
    p = moveHandle(p, id, x, y);
    rebuild(false);
  };

  function rebuild(toStart: boolean): void {
    ctx.setParams(p);
    controls.set(p);
    tr = message.guard(() => trace(p));
    const n = tr?.steps.length ?? 1;
    // A new input shows the finished result; a new algorithm starts at its first step.
    stepper.setCount(Math.max(1, n), toStart ? 0 : n - 1);
    draw();
  }

  function handlesFor(mode: Mode): void {
    if (mode === 'line') {
      plot.setHandles([
        { id: 'a', x: p.ax, y: p.ay, label: msg.t('endA', { x: fmt(p.ax), y: fmt(p.ay) }), ink: 'accent2' },
        { id: 'b', x: p.bx, y: p.by, label: msg.t('endB', { x: fmt(p.bx), y: fmt(p.by) }), ink: 'accent2' },
      ]);
    } else if (mode === 'polygon') {
      plot.setHandles(
        p.poly.map(([x, y], i) => ({
          id: `v${i}`,
          x,
          y,
          label: msg.t('vertex', { i: i + 1, x: fmt(x), y: fmt(y) }),
          ink: 'accent2',
        })),
      );
    } else {
      plot.setHandles(
        p.tri.map(([x, y], i) => ({
          id: `t${i}`,
          x,
          y,
          label: msg.t('vertex', { i: i + 1, x: fmt(x), y: fmt(y) }),
          ink: 'accent2',
        })),
      );
    }
  }

  function draw(): void {
    const k = stepper.cursor;
    csTable.el.hidden = p.mode !== 'line';
    shTable.el.hidden = p.mode !== 'polygon';
    nearTable.el.hidden = p.mode !== 'near';
    plot.canvas.setAttribute('aria-label', msg.t(p.mode === 'near' ? 'sideLabel' : 'plotLabel'));
    if (p.mode === 'near') plot.setRange(-10, 4, -4, 4);
    else plot.setRange(-8, 8, -5, 5);
    handlesFor(p.mode);
    let what = '';
    plot.draw = (pl) => {
      if (tr === undefined) return;
      if (tr.mode !== 'near') {
        pl.polygon(
          [
            [WINDOW.xmin, WINDOW.ymin],
            [WINDOW.xmax, WINDOW.ymin],
            [WINDOW.xmax, WINDOW.ymax],
            [WINDOW.xmin, WINDOW.ymax],
          ],
          'fg',
          false,
        );
      }
      if (tr.mode === 'line') {
        pl.line([p.ax, p.ay], [p.bx, p.by], 'muted', 1.5, true);
        const s = tr.steps[k];
        if (s === undefined) return;
        const a = s.next0 ?? s.p0;
        const b = s.next1 ?? s.p1;
        if (s.action !== 'reject') pl.line(a, b, s.action === 'accept' ? 'good' : 'accent', 3);
        pl.text(s.p0, outcodeBits(s.code0), 'fg');
        pl.text(s.p1, outcodeBits(s.code1), 'fg');
        if (s.action === 'clip') pl.dot(s.which === 0 ? a : b, 'accent', 5);
        what = csAction(s);
        result.textContent =
          s.action === 'reject'
            ? msg.t('rejected')
            : s.action === 'accept'
              ? `${pt(s.p0)} – ${pt(s.p1)}`
              : '';
      } else if (tr.mode === 'polygon') {
        const s = tr.steps[k];
        if (s === undefined) return;
        pl.polygon(s.input, 'muted', false, true);
        pl.polygon(s.output, 'good', true);
        const ew = {
          left: [
            [WINDOW.xmin, -5],
            [WINDOW.xmin, 5],
          ],
          right: [
            [WINDOW.xmax, -5],
            [WINDOW.xmax, 5],
          ],
          bottom: [
            [-8, WINDOW.ymin],
            [8, WINDOW.ymin],
          ],
          top: [
            [-8, WINDOW.ymax],
            [8, WINDOW.ymax],
          ],
        }[s.edge];
        pl.line(ew[0] ?? [0, 0], ew[1] ?? [0, 0], 'accent', 2.5);
        for (const c of s.cases) for (const e of c.emitted) pl.dot(e, 'good', 4);
        shTable.render(s.cases.map((c) => ({ ...c, edge: s.edge })));
        what = `${msg.t('edge')} ${msg.t(`e_${s.edge}` as Key)}: ${msg.t('result', { n: s.output.length })}`;
        result.textContent =
          s.output.length === 0 ? msg.t('rejected') : msg.t('result', { n: s.output.length });
      } else {
        const P = tr.P;
        // Near plane z = −n, and the far plane z = −10, in the side view; the camera at the origin.
        pl.line([-p.nearN, -4], [-p.nearN, 4], 'accent', 2.5);
        pl.text([-p.nearN, 3.4], 'z = −n', 'accent');
        pl.line([0, 0], [-10, Math.tan(Math.PI / 6) * 10], 'muted', 1, true);
        pl.line([0, 0], [-10, -Math.tan(Math.PI / 6) * 10], 'muted', 1, true);
        pl.dot([0, 0], 'fg', 5);
        pl.text([0, 0], 'e', 'fg');
        pl.polygon(p.tri, 'muted', false, true);
        const emitted = tr.steps
          .slice(0, k + 1)
          .flatMap((c) => c.emitted)
          .map((c) => fromClip(P, c));
        if (emitted.length >= 3) pl.polygon(emitted, 'good', true);
        for (const e of emitted) pl.dot(e, 'good', 4);
        const c = tr.steps[k];
        if (c !== undefined) {
          pl.line(fromClip(P, c.s), fromClip(P, c.p), 'accent2', 3);
          what = msg.t(`k_${c.kind}` as Key);
        }
        const all = tr.steps.flatMap((s) => s.emitted);
        result.textContent = all.length === 0 ? msg.t('rejected') : msg.t('result', { n: all.length });
      }
    };
    plot.redraw();
    if (tr !== undefined) {
      if (tr.mode === 'line') csTable.render(tr.steps, k);
      if (tr.mode === 'near') nearTable.render(tr.steps, k);
    }
    note.textContent =
      p.mode === 'line'
        ? msg.t('codesNote', { xmin: WINDOW.xmin, xmax: WINDOW.xmax, ymin: WINDOW.ymin, ymax: WINDOW.ymax })
        : p.mode === 'polygon'
          ? msg.t('shNote')
          : msg.t('nearNote', { n: fmt(p.nearN) });
    live.say(msg.t('say', { mode: msg.t(p.mode), k: k + 1, n: tr?.steps.length ?? 0, what }));
  }

  rebuild(false);
  stepper.setCount(tr?.steps.length ?? 1, 0);
  draw();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      plot.destroy();
      live.destroy();
    },
  };
}

export const viewingClipping = defineWidget({ params, mount });
