// The "Gouraud along the scanline" widget: vertex colours blended down the edges and across each span, pixel by pixel.
import { orientSign, type GouraudEnd, type GouraudPixel } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid } from '../../render/pixelgrid';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { gouraudPixels, H, params, toBytes, W, type ColourName, type Params } from './model';

const EDGE_NAMES = ['AB', 'BC', 'CA'];

function texRGB(c: readonly number[]): string {
  const [r, g, b] = toBytes(c);
  return `(${r}, ${g}, ${b})`;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let pixels: GouraudPixel[] = [];
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('pixel'));
  const grid = new PixelGrid({
    png: () => 'gouraud.png',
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
    (_k, c) => msg.t(`c_${c as ColourName}`),
  );
  const stepper = new Stepper(1, (k) => {
    p = { ...p, s: k };
    ctx.setParams(p);
    draw();
  });
  const current = h('p', { class: 'current-pixel' });
  const swatch = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  const leftText = h('li', {});
  const rightText = h('li', {});
  const fEdges = new Formula('', true, msg.t('edges'));
  const fSpan = new Formula('', true, msg.t('span'));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        grid.el,
        stepper.el,
        h('p', { class: 'current-row' }, swatch, ' ', current),
        h('p', { class: 'hint' }, msg.t('legend')),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('edges') },
          h('h3', {}, msg.t('edges')),
          h('ul', { class: 'scan-spans' }, leftText, rightText),
          fEdges.el,
        ),
        h('section', { class: 'panel', 'aria-label': msg.t('span') }, h('h3', {}, msg.t('span')), fSpan.el),
      ),
      h('div', { class: 'widget-side' }, controls.el, h('p', { class: 'note' }, msg.t('explain'))),
    ),
    message.el,
    live.el,
  );

  grid.onHandleMove = (id, x, y) => update({ ...p, [`${id}x`]: x, [`${id}y`]: y });
  grid.canvas.addEventListener('click', (e) => {
    const c = grid.cellAt(e.clientX, e.clientY);
    const i = c === null ? -1 : pixels.findIndex((q) => q.x === c[0] && q.y === c[1]);
    if (i >= 0) stepper.dispatch({ type: 'seek', to: i });
  });

  function rebuild(): void {
    pixels =
      message.guard(() => {
        if (orientSign(p.ax, p.ay, p.bx, p.by, p.cx, p.cy) === 0) throw new Error(msg.t('degenerate'));
        const px = gouraudPixels(p);
        if (px.length === 0) throw new Error(msg.t('none'));
        return px;
      }) ?? [];
    const n = Math.max(1, pixels.length);
    p = { ...p, s: Math.min(p.s, n - 1) };
    stepper.setCount(n, p.s);
  }

  function update(next: Params): void {
    p = next;
    rebuild();
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function endLine(e: GouraudEnd, y: number): string {
    const [r, g, b] = toBytes(e.rgb);
    return msg.t('endText', { e: EDGE_NAMES[e.edge] ?? '?', y, x: fmt(e.x), s: fmt(e.s), r, g, b });
  }

  function endTex(e: GouraudEnd, side: string): string {
    const from = String.fromCharCode(65 + e.edge);
    const to = String.fromCharCode(65 + ((e.edge + 1) % 3));
    return `c_{${side}} &= (1 - s)\\,c_${from} + s\\,c_${to},\\ s = ${texNum(e.s)}:\\ ${texRGB(e.rgb)}`;
  }

  function draw(): void {
    grid.fb.clear(0);
    for (const q of pixels) {
      const [r, g, b] = toBytes(q.rgb);
      grid.setCell(q.x, q.y, packRGBA(r, g, b, 255));
    }
    const cur = pixels[p.s];
    grid.highlights = cur === undefined ? [] : [{ x: cur.x, y: cur.y, kind: 'current' }];
    grid.overlays = [
      {
        kind: 'polygon',
        points: [
          [p.ax, p.ay],
          [p.bx, p.by],
          [p.cx, p.cy],
        ],
        style: 'edge',
      },
    ];
    if (cur !== undefined) {
      grid.overlays.push(
        { kind: 'hline', y: cur.y, style: 'scan' },
        { kind: 'point', p: [cur.left.x, cur.y], style: 'accent' },
        { kind: 'point', p: [cur.right.x, cur.y], style: 'accent' },
      );
    }
    const verts: [string, number, number][] = [
      ['A', p.ax, p.ay],
      ['B', p.bx, p.by],
      ['C', p.cx, p.cy],
    ];
    for (const [v, x, y] of verts) grid.overlays.push({ kind: 'label', at: [x + 0.25, y + 0.25], text: v });
    grid.setHandles(
      verts.map(([v, x, y]) => ({ id: v.toLowerCase(), x, y, label: msg.t('handle', { v, x, y }) })),
    );
    grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { ...p, x: cur?.x ?? '–', y: cur?.y ?? '–' }));
    grid.render();
    if (cur === undefined) {
      current.textContent = '';
      leftText.textContent = '';
      rightText.textContent = '';
      fEdges.set('');
      fSpan.set('');
      return;
    }
    const [r, g, b] = toBytes(cur.rgb);
    current.textContent = msg.t('current', { x: cur.x, y: cur.y, r, g, b });
    swatch.style.background = `rgb(${r}, ${g}, ${b})`;
    leftText.textContent = endLine(cur.left, cur.y);
    rightText.textContent = endLine(cur.right, cur.y);
    fEdges.set(`\\begin{aligned}${endTex(cur.left, 'L')} \\\\ ${endTex(cur.right, 'R')}\\end{aligned}`);
    fSpan.set(
      `u = \\frac{x - x_L}{x_R - x_L} = \\frac{${texNum(cur.x)} - ${texNum(cur.left.x)}}{${texNum(cur.right.x)} - ${texNum(cur.left.x)}} = ${texNum(cur.u)},\\quad ` +
        `c = (1 - u)\\,c_L + u\\,c_R = ${texRGB(cur.rgb)}`,
    );
    live.say(`${current.textContent}. ${leftText.textContent}. ${rightText.textContent}.`);
  }

  rebuild();
  draw();
  return {
    step: (d) => stepper.dispatch({ type: d > 0 ? 'forward' : 'back' }),
    reset: () => stepper.dispatch({ type: 'reset' }),
    destroy: () => {
      stepper.destroy();
      grid.destroy();
      live.destroy();
    },
  };
}

export const rasterGouraud = defineWidget({ params, mount });
