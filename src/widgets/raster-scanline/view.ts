// The "Scanline fill" widget: edit a polygon, step scanline by scanline through the lecture's ET and AET, see the spans.
import type { AetRow, EdgeTableEntry, Fraction, ScanlineStep } from '../../core';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { h, replace, uid } from '../kit/dom';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  deleteVertex,
  edgeMidpoint,
  edgeStatus,
  formatPolygon,
  H,
  insertVertex,
  isCollapsed,
  MAX_VERTICES,
  MIN_VERTICES,
  moveVertex,
  nearestEdge,
  params,
  parsePolygon,
  PRESET_NAMES,
  presetPolygon,
  scanTrace,
  vertexName,
  W,
  type Params,
  type ScanTrace,
  type Vertex,
} from './model';

/** A number as a term after an operator: negative ones in parentheses. */
function texTerm(v: number): string {
  return v < 0 ? `(${texNum(v)})` : texNum(v);
}

const SET = packRGBA(37, 99, 235, 255);
const PENDING = packRGBA(37, 99, 235, 56);

/** 1/m or x as the lecture writes it (a decimal), with the exact fraction where three decimals are not exact. */
export function numText(v: number, f: Fraction | null): string {
  if (f === null || f.den === 1 || 1000 % f.den === 0) return fmt(v);
  return `${fmt(v)} (${fmt(f.num)}/${f.den})`;
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { poly: ctx.values.poly.map((v) => [v[0], v[1]] as Vertex), s: ctx.values.s };
  let trace: ScanTrace | null = null;
  let selected = 0;
  const names = new Map<number, string>();

  const message = new MessageArea();
  const live = new LiveRegion(msg.t('scanline'));
  const grid = new PixelGrid({
    png: () => 'scanline.png',
    cols: W,
    rows: H,
    label: msg.t('gridLabel', { poly: formatPolygon(p.poly), y: 0 }),
    handleHelp: `${msg.t('editHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  const stepper = new Stepper(1, (k) => {
    p = { ...p, s: k };
    ctx.setParams(p);
    draw();
  });

  // Polygon editing: preset, the vertex list as text, add and delete.
  const presetId = uid('preset');
  const presetSel = h(
    'select',
    { id: presetId },
    ...[...PRESET_NAMES, 'custom' as const].map((n) => h('option', { value: n }, msg.t(`p_${n}`))),
  );
  const polyId = uid('poly');
  const polyErr = h('span', { class: 'field-error', id: `${polyId}-err`, 'aria-live': 'polite' });
  const polyField = h('input', {
    id: polyId,
    class: 'poly-field',
    type: 'text',
    spellcheck: 'false',
    autocomplete: 'off',
    'aria-describedby': `${polyId}-err ${polyId}-help`,
  });
  const applyBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('apply'));
  const addBtn = h('button', { type: 'button', class: 'secondary' });
  const delBtn = h('button', { type: 'button', class: 'secondary' });

  const etTable = new DataTable<EdgeTableEntry>(
    [
      { header: () => msg.t('colEdge'), cell: (e) => e.name },
      { header: () => msg.t('colYLower'), cell: (e) => fmt(e.y_lower), numeric: true },
      { header: () => msg.t('colXLower'), cell: (e) => fmt(e.x_lower), numeric: true },
      { header: () => msg.t('colYUpper'), cell: (e) => fmt(e.y_upper), numeric: true },
      { header: () => msg.t('colInvM'), cell: (e) => numText(e.invM, e.invMExact), numeric: true },
      {
        header: () => msg.t('colNext'),
        cell: (e) => (e.next === null ? msg.t('null') : (names.get(e.next) ?? '?')),
      },
      {
        header: () => msg.t('colStatus', { y: currentY() }),
        cell: (e) => msg.t(`s_${edgeStatus(e, currentY())}`),
      },
    ],
    msg.t('et'),
  );
  const aetTable = new DataTable<AetRow>(
    [
      { header: () => msg.t('colEdge'), cell: (r) => r.name },
      { header: () => msg.t('colXInters'), cell: (r) => fmt(r.x_inters), numeric: true },
      { header: () => msg.t('colYUpper'), cell: (r) => fmt(r.y_upper), numeric: true },
      { header: () => msg.t('colInvM'), cell: (r) => fmt(r.invM), numeric: true },
      {
        header: () => msg.t('colNext'),
        cell: (r) => (r.next === null ? msg.t('null') : (names.get(r.next) ?? '?')),
      },
    ],
    msg.t('aet', { y: 0 }),
  );
  const horizontalText = h('p', { class: 'et-horizontal' });
  const changeText = h('p', {});
  const spansTitle = h('h3', {});
  const spansList = h('ul', { class: 'scan-spans' });
  const driftText = h('p', { class: 'note', hidden: true });
  const fInters = new Formula('', true, msg.t('colXInters'));
  const fRule = new Formula('', true, msg.t('rule'));
  const current = h('p', { class: 'current-pixel' });

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        grid.el,
        stepper.el,
        current,
        h('p', { class: 'hint' }, msg.t('legend')),
        h('p', { class: 'hint' }, msg.t('editHelp')),
        h('div', { class: 'button-row' }, addBtn, delBtn),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('et') },
          etTable.el,
          horizontalText,
          h('p', { class: 'hint' }, msg.t('vertical')),
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        h(
          'div',
          { class: 'poly-tools' },
          h('div', { class: 'select-field' }, h('label', { for: presetId }, msg.t('preset')), presetSel),
          h(
            'div',
            { class: 'poly-edit' },
            h('label', { for: polyId }, msg.t('poly')),
            polyField,
            h('span', { class: 'hint', id: `${polyId}-help` }, msg.t('polyHelp')),
            polyErr,
          ),
          applyBtn,
        ),
        h('section', { class: 'panel', 'aria-label': msg.t('scanline') }, aetTable.el, changeText),
        h(
          'section',
          { class: 'panel', 'aria-label': msg.t('rule') },
          spansTitle,
          spansList,
          fInters.el,
          fRule.el,
          driftText,
        ),
        watchOut(msg.t('watchRule')),
        watchOut(msg.t('watchDrift')),
      ),
    ),
    message.el,
    live.el,
  );

  function currentY(): number {
    const st = trace?.steps[p.s];
    return st?.y ?? trace?.et.yStart ?? 0;
  }

  function syncPreset(): void {
    const text = formatPolygon(p.poly);
    const match = PRESET_NAMES.find((n) => formatPolygon(presetPolygon(n)) === text);
    presetSel.value = match ?? 'custom';
    if (document.activeElement !== polyField) polyField.value = text;
  }

  function rebuild(): void {
    names.clear();
    trace =
      message.guard(() => {
        if (isCollapsed(p.poly)) throw new Error(msg.t('collapsed'));
        const t = scanTrace(p.poly);
        if (t.steps.length === 0) throw new Error(msg.t('noScanline'));
        return t;
      }) ?? null;
    if (trace !== null) for (const e of trace.et.edges) names.set(e.id, e.name);
    const n = Math.max(1, trace?.steps.length ?? 1);
    p = { ...p, s: Math.max(0, Math.min(n - 1, p.s)) };
    stepper.setCount(n, p.s);
  }

  function setPoly(poly: Vertex[]): void {
    p = { ...p, poly };
    selected = Math.min(selected, poly.length - 1);
    rebuild();
    ctx.setParams(p);
    syncPreset();
    draw();
  }

  presetSel.addEventListener('change', () => {
    const v = presetSel.value;
    const name = PRESET_NAMES.find((n) => n === v);
    if (name !== undefined) setPoly(presetPolygon(name));
  });
  const applyText = (): void => {
    const r = parsePolygon(polyField.value.trim());
    if (!r.ok) {
      polyErr.textContent = msg.t('polyBad', { reason: r.reason });
      polyField.setAttribute('aria-invalid', 'true');
      return;
    }
    polyErr.textContent = '';
    polyField.removeAttribute('aria-invalid');
    setPoly(r.value);
  };
  applyBtn.addEventListener('click', applyText);
  polyField.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') applyText();
  });
  addBtn.addEventListener('click', () => {
    if (p.poly.length >= MAX_VERTICES) return message.show(msg.t('tooMany'));
    const at = edgeMidpoint(p.poly, selected);
    setPoly(insertVertex(p.poly, selected, at));
    selected += 1;
    draw();
  });
  delBtn.addEventListener('click', () => removeVertex(selected));

  function removeVertex(i: number): void {
    if (p.poly.length <= MIN_VERTICES) return message.show(msg.t('tooFew'));
    setPoly(deleteVertex(p.poly, i));
  }

  grid.onHandleMove = (id, x, y) => {
    const i = Number(id.slice(1));
    selected = i;
    setPoly(moveVertex(p.poly, i, x, y));
  };
  grid.el.addEventListener('focusin', (e) => {
    const id = e.target instanceof HTMLElement ? e.target.dataset.handle : undefined;
    if (id !== undefined && id.startsWith('v')) {
      selected = Number(id.slice(1));
      syncButtons();
    }
  });
  grid.el.addEventListener('keydown', (e) => {
    const id = e.target instanceof HTMLElement ? e.target.dataset.handle : undefined;
    if (id === undefined || (e.key !== 'Delete' && e.key !== 'Backspace')) return;
    e.preventDefault();
    const i = Number(id.slice(1));
    removeVertex(i);
    const next = grid.el.querySelector<HTMLElement>(`[data-handle="v${Math.min(i, p.poly.length - 1)}"]`);
    next?.focus();
  });
  // A click on an edge (not on a vertex handle) inserts a vertex there, snapped to the grid.
  grid.canvas.addEventListener('click', (e) => {
    const r = grid.canvas.getBoundingClientRect();
    const [fx, fy] = grid.fromCss(e.clientX - r.left, e.clientY - r.top);
    const i = nearestEdge(p.poly, fx, fy);
    if (i < 0) return;
    if (p.poly.length >= MAX_VERTICES) return message.show(msg.t('tooMany'));
    selected = i + 1;
    setPoly(insertVertex(p.poly, i, [Math.round(fx), Math.round(fy)]));
    grid.el.querySelector<HTMLElement>(`[data-handle="v${selected}"]`)?.focus();
  });

  function syncButtons(): void {
    const v = vertexName(selected);
    addBtn.textContent = msg.t('addVertex', { v });
    delBtn.textContent = msg.t('deleteVertex', { v });
    addBtn.disabled = p.poly.length >= MAX_VERTICES;
    delBtn.disabled = p.poly.length <= MIN_VERTICES;
  }

  function spanItems(st: ScanlineStep): HTMLElement[] {
    if (st.pairs.length === 0) return [h('li', {}, msg.t('noSpans'))];
    return st.pairs.map((q) =>
      h(
        'li',
        {},
        q.empty
          ? msg.t('spanEmpty', { l: fmt(q.x_left), r: fmt(q.x_right) })
          : msg.t('span', { l: fmt(q.x_left), r: fmt(q.x_right), x0: fmt(q.x0), x1: fmt(q.x1) }),
      ),
    );
  }

  function draw(): void {
    syncButtons();
    grid.fb.clear(0);
    const overlays: Overlay[] = [];
    const highlights: Highlight[] = [];
    const t = trace;
    const st = t?.steps[p.s];
    const y = currentY();
    grid.canvas.setAttribute('aria-label', msg.t('gridLabel', { poly: formatPolygon(p.poly), y }));
    if (t !== null) {
      for (const s of t.steps) {
        for (const sp of s.spans)
          for (let x = sp.x0; x <= sp.x1; x++) grid.setCell(x, sp.y, s.index <= p.s ? SET : PENDING);
      }
    }
    if (st !== undefined) {
      overlays.push({ kind: 'hline', y: st.y, style: 'scan' });
      for (const sp of st.spans)
        for (let x = sp.x0; x <= sp.x1; x++) highlights.push({ x, y: sp.y, kind: 'mark' });
    }
    overlays.push({ kind: 'polygon', points: p.poly, style: 'edge' });
    if (st !== undefined)
      for (const r of st.aet) overlays.push({ kind: 'point', p: [r.x, st.y], style: 'accent' });
    p.poly.forEach((v, i) =>
      overlays.push({ kind: 'label', at: [v[0] + 0.25, v[1] + 0.25], text: vertexName(i) }),
    );
    grid.overlays = overlays;
    grid.highlights = highlights;
    grid.setHandles(
      p.poly.map((v, i) => ({
        id: `v${i}`,
        x: v[0],
        y: v[1],
        label: msg.t('handle', { v: vertexName(i), x: fmt(v[0]), y: fmt(v[1]) }),
      })),
    );
    grid.render();

    if (t === null || st === undefined) {
      etTable.render([]);
      aetTable.render([]);
      replace(spansList);
      horizontalText.textContent = '';
      changeText.textContent = '';
      spansTitle.textContent = '';
      current.textContent = '';
      fInters.set('');
      fRule.set('');
      driftText.hidden = true;
      return;
    }
    etTable.render(t.et.edges);
    aetTable.setCaption(msg.t('aet', { y: st.y }));
    aetTable.render(st.aet);
    horizontalText.textContent =
      t.et.horizontal.length === 0
        ? msg.t('noHorizontal')
        : msg.t('horizontal', { list: t.et.horizontal.map((e) => `${e.name} (y = ${fmt(e.y)})`).join(', ') });
    const nameList = (ids: number[]): string => ids.map((i) => names.get(i) ?? '?').join(', ');
    const changes: string[] = [];
    if (st.entered.length > 0) changes.push(msg.t('entered', { list: nameList(st.entered) }));
    if (st.removed.length > 0) changes.push(msg.t('removed', { list: nameList(st.removed) }));
    changeText.textContent = changes.length > 0 ? changes.join(' ') : msg.t('noChange');
    spansTitle.textContent = msg.t('spans', { y: st.y });
    replace(spansList, ...spanItems(st));

    // How each x_inters came about: computed on entry, or the previous value plus 1/m.
    const prev = t.steps[p.s - 1];
    const lines = st.aet.map((r) => {
      const e = t.et.edges.find((q) => q.id === r.edge);
      const before = prev?.aet.find((q) => q.edge === r.edge);
      const name = `\\text{${r.name}}`;
      if (before === undefined || e === undefined) {
        const xl = e?.x_lower ?? r.x;
        const yl = e?.y_lower ?? st.y;
        return `x_{${name}} &= x_{lower} + (y - y_{lower})\\cdot\\tfrac{1}{m} = ${texNum(xl)} + (${texNum(st.y)} - ${texNum(yl)})\\cdot ${texTerm(r.invM)} = ${texNum(r.x_inters)}`;
      }
      return `x_{${name}} &= x_{${name}} + \\tfrac{1}{m} = ${texNum(before.x_inters)} + ${texTerm(r.invM)} = ${texNum(r.x_inters)}`;
    });
    fInters.set(lines.length > 0 ? `\\begin{aligned}${lines.join(' \\\\ ')}\\end{aligned}` : '');
    const q = st.pairs.find((x) => !x.empty) ?? st.pairs[0];
    fRule.set(
      q === undefined
        ? `x_{left} \\le x < x_{right} \\iff \\lceil x_{left}\\rceil \\le x \\le \\lceil x_{right}\\rceil - 1`
        : `${texNum(q.x_left)} \\le x < ${texNum(q.x_right)} \\iff \\lceil ${texNum(q.x_left)}\\rceil = ${texNum(q.x0)} \\le x \\le \\lceil ${texNum(q.x_right)}\\rceil - 1 = ${texNum(q.x1)}`,
    );
    const drifted = st.aet.filter((r) => r.x_inters !== r.x);
    driftText.hidden = drifted.length === 0;
    driftText.textContent = msg.t('drift', {
      list: drifted
        .map((r) => msg.t('exactX', { e: `${r.name}: ${String(r.x_inters)}`, x: numText(r.x, r.xExact) }))
        .join('; '),
    });
    const spanText =
      st.spans.length === 0
        ? msg.t('sayNone')
        : st.spans.map((s) => `${fmt(s.x0)} … ${fmt(s.x1)}`).join(', ');
    const aetText =
      st.aet.length === 0 ? msg.t('sayNone') : st.aet.map((r) => `${r.name} ${fmt(r.x_inters)}`).join(', ');
    current.textContent = msg.t('say', { y: st.y, aet: aetText, spans: spanText });
    live.say(current.textContent);
  }

  rebuild();
  syncPreset();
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

export const rasterScanline = defineWidget({ params, mount });
