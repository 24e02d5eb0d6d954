// The "Triangles with edge functions" widget: the 3D pipeline's rasteriser, its edge functions, the fill rule on a shared edge, barycentrics.
import type { EdgeFunction, Pixel } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { h, replace } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { H, params, probe, triangleModel, W, type Params, type TriangleModel } from './model';

const FIRST = packRGBA(37, 99, 235, 255);
const SECOND = packRGBA(234, 88, 12, 255);
const TINT = packRGBA(22, 163, 74, 70);

function texTerm(v: number): string {
  return v < 0 ? `(${texNum(v)})` : texNum(v);
}

function edgeTex(f: EdgeFunction): string {
  return `E_{${f.name}}(x, y) = ${texNum(f.A)}\\,x + ${texTerm(f.B)}\\,y + ${texTerm(f.C)}`;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let model: TriangleModel | null = null;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('probe', { x: p.px, y: p.py }));
  const grid = new PixelGrid({
    png: () => 'triangles.png',
    cols: W,
    rows: H,
    label: '',
    handleHelp: `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => update({ ...p, [key]: value }),
    (_k, c) => msg.t(`e_${c as 'none' | 'AB' | 'BC' | 'CA'}`),
  );
  const windingText = h('p', {});
  const edgeList = h('ul', { class: 'scan-spans' });
  const sharedText = h('p', {});
  const countText = h('p', {});
  const probeTitle = h('h3', {});
  const probeText = h('p', { class: 'current-pixel' });
  const fEdges = new Formula('', true, msg.t('edges'));
  const fBary = new Formula('', true, msg.t('probe', { x: '', y: '' }));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        grid.el,
        h('p', { class: 'hint' }, msg.t('legend')),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('probe', { x: '', y: '' }) },
          probeTitle,
          probeText,
          fBary.el,
        ),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('edges') },
          h('h3', {}, msg.t('edges')),
          windingText,
          fEdges.el,
          edgeList,
        ),
        h('p', { class: 'note' }, msg.t('rule')),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('sharedTitle') },
          h('h3', {}, msg.t('sharedTitle')),
          sharedText,
          countText,
        ),
      ),
      h('div', { class: 'widget-side' }, controls.el),
    ),
    message.el,
    live.el,
  );

  grid.onHandleMove = (id, x, y) => {
    const k = id as 'a' | 'b' | 'c' | 'd' | 'p';
    update({ ...p, [`${k}x`]: x, [`${k}y`]: y });
  };
  grid.canvas.addEventListener('pointermove', (e) => {
    if (e.buttons !== 0 && e.pointerType === 'mouse') return;
    const c = grid.cellAt(e.clientX, e.clientY);
    if (c !== null && (c[0] !== p.px || c[1] !== p.py)) update({ ...p, px: c[0], py: c[1] });
  });
  grid.canvas.addEventListener('pointerdown', (e) => {
    const c = grid.cellAt(e.clientX, e.clientY);
    if (c !== null) update({ ...p, px: c[0], py: c[1] });
  });

  function update(next: Params): void {
    p = next;
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function draw(): void {
    model = message.guard(() => triangleModel(p)) ?? null;
    const m = model;
    // A collinear triangle is valid input that covers nothing: say so in the message area.
    if (m !== null && m.first.winding === 'degenerate') message.show(msg.t('degenerate'));
    grid.fb.clear(0);
    const highlights: Highlight[] = [];
    const overlays: Overlay[] = [];
    if (m !== null) {
      const chosen = m.first.edges.find((f) => f.name === p.edge);
      if (chosen !== undefined) {
        for (let y = 0; y < H; y++)
          for (let x = 0; x < W; x++)
            if (chosen.A * x + chosen.B * y + chosen.C > 0) grid.setCell(x, y, TINT);
        overlays.push({
          kind: 'arrow',
          from: chosen.from,
          to: chosen.to,
          style: 'good',
          label: `E_${chosen.name}`,
        });
      }
      for (const [x, y] of m.pixels2) grid.setCell(x, y, SECOND);
      for (const [x, y] of m.pixels1) grid.setCell(x, y, FIRST);
      for (const [x, y] of m.twice) highlights.push({ x, y, kind: 'diff' });
      for (const s of m.onShared) highlights.push({ x: s.p[0], y: s.p[1], kind: 'mark' });
    }
    highlights.push({ x: p.px, y: p.py, kind: 'cursor' });
    overlays.push({
      kind: 'polygon',
      points: [
        [p.ax, p.ay],
        [p.bx, p.by],
        [p.cx, p.cy],
      ],
      style: 'edge',
    });
    if (p.pair)
      overlays.push({
        kind: 'polygon',
        points: [
          [p.bx, p.by],
          [p.ax, p.ay],
          [p.dx, p.dy],
        ],
        style: 'muted',
      });
    const verts: [string, number, number][] = [
      ['A', p.ax, p.ay],
      ['B', p.bx, p.by],
      ['C', p.cx, p.cy],
    ];
    if (p.pair) verts.push(['D', p.dx, p.dy]);
    for (const [v, x, y] of verts) overlays.push({ kind: 'label', at: [x + 0.25, y + 0.25], text: v });
    grid.highlights = highlights;
    grid.overlays = overlays;
    grid.setHandles([
      ...verts.map(([v, x, y]) => ({ id: v.toLowerCase(), x, y, label: msg.t('handle', { v, x, y }) })),
      { id: 'p', x: p.px, y: p.py, label: msg.t('probeHandle', { x: p.px, y: p.py }) },
    ]);
    grid.canvas.setAttribute(
      'aria-label',
      msg.t('gridLabel', { ...p, pair: p.pair ? msg.t('pairLabel', { dx: p.dx, dy: p.dy }) : '' }),
    );
    grid.render();
    if (m === null) return;

    const t = m.first;
    windingText.textContent = msg.t('winding', { w: msg.t(`w_${t.winding}`), a: fmt(t.area2) });
    fEdges.set(
      `\\begin{aligned}${t.edges.map((f) => edgeTex(f).replace('=', '&=')).join(' \\\\ ')}\\end{aligned}`,
    );
    replace(
      edgeList,
      ...t.edges.map((f) =>
        h(
          'li',
          {},
          `${f.name}: `,
          f.owned
            ? msg.t('owned', { kind: msg.t(`k_${f.kind}`) })
            : msg.t('notOwned', { kind: msg.t(`k_${f.kind}`) }),
        ),
      ),
    );
    const one = m.onShared.filter((s) => s.owner === 1).length;
    const two = m.onShared.filter((s) => s.owner === 2).length;
    const side = (x: number, y: number): number =>
      Math.sign((p.bx - p.ax) * (y - p.ay) - (p.by - p.ay) * (x - p.ax));
    const opposite = side(p.cx, p.cy) * side(p.dx, p.dy) < 0;
    sharedText.textContent = p.pair
      ? `${msg.t('shared', { n: m.onShared.length, one, two, none: m.onShared.length - one - two, twice: m.twice.length })}${opposite ? '' : ` ${msg.t('sameSide')}`}`
      : '';
    const key = (q: Pixel): string => q.join(',');
    const union = new Set([...m.pixels1.map(key), ...m.pixels2.map(key)]);
    countText.textContent = msg.t('counts', { n1: m.pixels1.length, n2: m.pixels2.length, n: union.size });

    const pr = probe(t, p);
    const in1 = m.pixels1.some((q) => q[0] === p.px && q[1] === p.py);
    const in2 = m.pixels2.some((q) => q[0] === p.px && q[1] === p.py);
    probeTitle.textContent = msg.t('probe', { x: p.px, y: p.py });
    const yesNo = (b: boolean): string => (b ? msg.t('inside') : msg.t('outside'));
    const verdict = p.pair ? msg.t('insideBoth', { a: yesNo(in1), b: yesNo(in2) }) : yesNo(in1);
    probeText.textContent = `E_AB = ${fmt(pr.e[0])}, E_BC = ${fmt(pr.e[1])}, E_CA = ${fmt(pr.e[2])}: ${verdict}`;
    const b = pr.bary;
    if (b === null) {
      fBary.set(`\\text{${msg.t('baryNone')}}`);
    } else {
      const a2 = texNum(Math.abs(t.area2));
      fBary.set(
        `\\alpha = \\tfrac{E_{BC}}{2F} = \\tfrac{${texNum(pr.e[1])}}{${a2}} = ${texNum(b[0])},\\quad ` +
          `\\beta = \\tfrac{E_{CA}}{2F} = \\tfrac{${texNum(pr.e[2])}}{${a2}} = ${texNum(b[1])},\\quad ` +
          `\\gamma = \\tfrac{E_{AB}}{2F} = \\tfrac{${texNum(pr.e[0])}}{${a2}} = ${texNum(b[2])}`,
      );
    }
    live.say(
      msg.t('say', {
        x: p.px,
        y: p.py,
        e0: fmt(pr.e[0]),
        e1: fmt(pr.e[1]),
        e2: fmt(pr.e[2]),
        verdict,
        a: b === null ? '–' : fmt(b[0]),
        b: b === null ? '–' : fmt(b[1]),
        c: b === null ? '–' : fmt(b[2]),
      }),
    );
  }

  draw();
  return {
    destroy: () => {
      grid.destroy();
      live.destroy();
    },
  };
}

export const rasterTriangles = defineWidget({ params, mount });
