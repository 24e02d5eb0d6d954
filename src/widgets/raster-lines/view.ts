// The "Brute force vs Bresenham" widget: one line rasterised both ways side by side, differing pixels crossed out.
import '../kit/raster.css';
import type { LineColumn, Pixel } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight } from '../../render/pixelgrid';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import { compareLines, params, R, type Comparison, type Params } from './model';

const SET = packRGBA(37, 99, 235, 255);

function gcd(a: number, b: number): number {
  a = Math.abs(a);
  b = Math.abs(b);
  while (b !== 0) [a, b] = [b, a % b];
  return a || 1;
}

/** The ideal minor coordinate as a reduced fraction and a decimal: "−5/2 = −2.5". */
function fracText(c: LineColumn): string {
  const g = gcd(c.num, c.den);
  return c.den / g === 1 ? fmt(c.ideal) : `${fmt(c.num / g)}/${c.den / g} = ${fmt(c.ideal)}`;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  let cmp: Comparison | null = null;
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('table'));
  const help = `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`;
  const gridOpts = { cols: 2 * R + 1, rows: 2 * R + 1, x0: -R, y0: -R, handleHelp: help, maxCell: 26 };
  const gBrute = new PixelGrid({ ...gridOpts, label: msg.t('gridBrute', { ...p }) });
  const gBres = new PixelGrid({ ...gridOpts, label: msg.t('gridBres', { ...p }) });
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => update({ ...p, [key]: key === 'rounding' ? value : Number(value) }),
    (_k, c) => msg.t(c === 'halfUp' ? 'r_halfUp' : 'r_toStart'),
  );
  const verdict = h('p', { class: 'current-pixel' });
  const tieText = h('p', {});
  const ruleText = h('p', {});
  const formula = new Formula('', true, msg.t('brute'));
  const table = new DataTable<LineColumn>(
    [
      { header: () => msg.t('colMajor', { major: axes().major }), cell: (c) => fmt(c.major), numeric: true },
      {
        header: () => msg.t('colIdeal', { minor: axes().minor }),
        cell: (c) => fracText(c) + (c.tie ? ` (${msg.t('tie')})` : ''),
        numeric: true,
      },
      {
        header: () => msg.t('colBrute'),
        cell: (c) => fmt(minorOf(p.rounding === 'toStart' ? c.toStart : c.halfUp, c.steep)),
        numeric: true,
      },
      { header: () => msg.t('colBres'), cell: (c) => fmt(minorOf(bresAt(c), c.steep)), numeric: true },
      { header: () => msg.t('colSame'), cell: (c) => (same(c) ? msg.t('yes') : msg.t('no')) },
    ],
    msg.t('table'),
  );

  function axes(): { major: string; minor: string } {
    const steep = Math.abs(p.y1 - p.y0) > Math.abs(p.x1 - p.x0);
    return steep ? { major: 'y', minor: 'x' } : { major: 'x', minor: 'y' };
  }
  function minorOf(q: Pixel, steep: boolean): number {
    return steep ? q[0] : q[1];
  }
  function bresAt(c: LineColumn): Pixel {
    const q = cmp?.bresenham.find((b) => (c.steep ? b[1] : b[0]) === c.major);
    return q ?? [NaN, NaN];
  }
  function same(c: LineColumn): boolean {
    const q = p.rounding === 'toStart' ? c.toStart : c.halfUp;
    const b = bresAt(c);
    return q[0] === b[0] && q[1] === b[1];
  }

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h(
          'div',
          { class: 'raster-pair' },
          h('figure', {}, h('figcaption', {}, msg.t('brute')), gBrute.el),
          h('figure', {}, h('figcaption', {}, msg.t('bresenham')), gBres.el),
        ),
        verdict,
        h('p', { class: 'hint' }, msg.t('legend')),
        h('section', { class: 'panel', 'aria-label': msg.t('table') }, table.el),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('section', { class: 'panel', 'aria-label': msg.t('brute') }, ruleText, formula.el, tieText),
        h('p', { class: 'note' }, msg.t('why')),
      ),
    ),
    message.el,
    live.el,
  );

  const onMove = (id: string, x: number, y: number): void => {
    if (id === 'start') update({ ...p, x0: x, y0: y });
    else update({ ...p, x1: x, y1: y });
  };
  gBrute.onHandleMove = onMove;
  gBres.onHandleMove = onMove;

  function update(next: Params): void {
    p = next;
    ctx.setParams(p);
    controls.set(p);
    draw();
  }

  function paint(g: PixelGrid, pixels: Pixel[], only: Pixel[], name: string, label: string): void {
    g.fb.clear(0);
    for (const [x, y] of pixels) g.setCell(x, y, SET);
    g.highlights = only.map(([x, y]): Highlight => ({ x, y, kind: 'diff' }));
    g.overlays = [{ kind: 'segment', a: [p.x0, p.y0], b: [p.x1, p.y1], style: 'edge' }];
    g.canvas.setAttribute('aria-label', label);
    g.setHandles([
      { id: 'start', x: p.x0, y: p.y0, label: msg.t('handleStart', { x: p.x0, y: p.y0, grid: name }) },
      { id: 'end', x: p.x1, y: p.y1, label: msg.t('handleEnd', { x: p.x1, y: p.y1, grid: name }) },
    ]);
    g.render();
  }

  function draw(): void {
    cmp = message.guard(() => compareLines(p)) ?? null;
    const c = cmp;
    paint(gBrute, c?.brute ?? [], c?.onlyBrute ?? [], msg.t('brute'), msg.t('gridBrute', { ...p }));
    paint(gBres, c?.bresenham ?? [], c?.onlyBresenham ?? [], msg.t('bresenham'), msg.t('gridBres', { ...p }));
    if (c === null) return;
    const { major, minor } = axes();
    ruleText.textContent = msg.t('ruleBrute', { major, minor });
    const steep = major === 'y';
    const [a0, b0, a1, b1] = steep ? [p.y0, p.x0, p.y1, p.x1] : [p.x0, p.y0, p.x1, p.y1];
    formula.set(
      a1 === a0
        ? `${minor} = ${texNum(b0)}`
        : `${minor} = ${minor}_0 + m\\,(${major} - ${major}_0),\\quad m = \\frac{${texNum(b1 - b0)}}{${texNum(a1 - a0)}} = ${texNum((b1 - b0) / (a1 - a0))},\\quad ` +
            (p.rounding === 'toStart'
              ? `\\text{round}(v),\\ \\text{tie} \\to ${minor}_0`
              : `\\lfloor v + \\tfrac{1}{2} \\rfloor`),
    );
    tieText.textContent = c.ties === 0 ? msg.t('noTies') : msg.t('tieNote', { n: c.ties });
    const nDiff = c.onlyBrute.length;
    verdict.textContent =
      nDiff === 0 ? msg.t('same', { n: c.bresenham.length }) : msg.t('differ', { n: nDiff });
    verdict.classList.toggle('bad', nDiff > 0);
    table.render(c.columns);
    live.say(
      msg.t('say', {
        x0: fmt(p.x0),
        y0: fmt(p.y0),
        x1: fmt(p.x1),
        y1: fmt(p.y1),
        verdict: verdict.textContent,
      }),
    );
  }

  draw();
  return {
    destroy: () => {
      gBrute.destroy();
      gBres.destroy();
      live.destroy();
    },
  };
}

export const rasterLines = defineWidget({ params, mount });
