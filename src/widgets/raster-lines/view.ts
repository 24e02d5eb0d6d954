// The "Brute force vs Bresenham" widget: one line rasterised both ways side by side, differing pixels crossed out.
import '../kit/raster.css';
import type { Pixel } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight } from '../../render/pixelgrid';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { endsMoved } from '../kit/ends';
import { setEndHandles } from '../kit/endhandles';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import { model, params, R, type Action, type ColumnRow, type Rounding, type State, type View } from './model';

const SET = packRGBA(37, 99, 235, 255);

/** Both grids (one end-point pair, dragged in either), the verdict and the column table: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const p = io.state();
  const help = `${msg.t('dragHelp')} ${shellMsg.t('handleHelp')}`;
  const gridOpts = { cols: 2 * R + 1, rows: 2 * R + 1, x0: -R, y0: -R, handleHelp: help, maxCell: 26 };
  const gBrute = new PixelGrid({ ...gridOpts, label: msg.t('gridBrute', { ...p }) });
  const gBres = new PixelGrid({ ...gridOpts, label: msg.t('gridBres', { ...p }) });
  const onMove = (id: string, x: number, y: number): void => io.dispatch(endsMoved(id, x, y));
  gBrute.onHandleMove = onMove;
  gBres.onHandleMove = onMove;
  let shown: View | null = null;
  const table = new DataTable<ColumnRow>(
    [
      {
        header: () => msg.t('colMajor', { major: shown?.major ?? 'x' }),
        cell: (r) => fmt(r.major),
        numeric: true,
      },
      {
        header: () => msg.t('colIdeal', { minor: shown?.minor ?? 'y' }),
        cell: (r) => r.ideal + (r.tie ? ` (${msg.t('tie')})` : ''),
        numeric: true,
      },
      { header: () => msg.t('colBrute'), cell: (r) => fmt(r.brute), numeric: true },
      { header: () => msg.t('colBres'), cell: (r) => fmt(r.bres), numeric: true },
      { header: () => msg.t('colSame'), cell: (r) => (r.same ? msg.t('yes') : msg.t('no')) },
    ],
    msg.t('table'),
  );
  const verdict = h('p', { class: 'current-pixel' });
  const el = h(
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
  );

  function paint(g: PixelGrid, s: State, pixels: Pixel[], only: Pixel[], name: string, label: string): void {
    g.fb.clear(0);
    for (const [x, y] of pixels) g.setCell(x, y, SET);
    g.highlights = only.map(([x, y]): Highlight => ({ x, y, kind: 'diff' }));
    g.overlays = [{ kind: 'segment', a: [s.x0, s.y0], b: [s.x1, s.y1], style: 'edge' }];
    g.canvas.setAttribute('aria-label', label);
    setEndHandles(g, s, (end, x, y) =>
      msg.t(end === 'start' ? 'handleStart' : 'handleEnd', { x, y, grid: name }),
    );
    g.render();
  }

  function render(v: View, s: State): void {
    shown = v;
    paint(gBrute, s, v.cmp.brute, v.cmp.onlyBrute, msg.t('brute'), v.gridBrute);
    paint(gBres, s, v.cmp.bresenham, v.cmp.onlyBresenham, msg.t('bresenham'), v.gridBres);
    verdict.textContent = v.verdict;
    verdict.classList.toggle('bad', v.differ);
    table.render(v.rows);
  }

  function fail(s: State): void {
    paint(gBrute, s, [], [], msg.t('brute'), msg.t('gridBrute', { ...s }));
    paint(gBres, s, [], [], msg.t('bresenham'), msg.t('gridBres', { ...s }));
  }

  return { el, render, fail, destroy: () => (gBrute.destroy(), gBres.destroy()) };
}

/** The controls, the brute-force rule with its formula and the ties: the side column. */
function side(io: ViewIO<State, Action>) {
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    io.state(),
    (key, value) => {
      if (key === 'rounding') io.dispatch({ type: 'rounding', rounding: value as Rounding });
      else io.dispatch({ type: 'ends', [key]: Number(value) });
    },
    (_k, c) => msg.t(c === 'halfUp' ? 'r_halfUp' : 'r_toStart'),
  );
  const tieText = h('p', {});
  const ruleText = h('p', {});
  const formula = new Formula('', true, msg.t('brute'));
  const el = h(
    'div',
    { class: 'widget-side' },
    controls.el,
    h('section', { class: 'panel', 'aria-label': msg.t('brute') }, ruleText, formula.el, tieText),
    h('p', { class: 'note' }, msg.t('why')),
  );

  function render(v: View, s: State): void {
    controls.set(s);
    ruleText.textContent = v.ruleText;
    formula.set(v.tex);
    tieText.textContent = v.tieText;
  }

  return { el, render, fail: (s: State) => controls.set(s) };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterLines = defineModelWidget({ model, liveLabel: () => msg.t('table'), view });
