// The "Scanline fill" widget: edit a polygon, step scanline by scanline through the lecture's ET and AET, see the spans.
import '../kit/raster.css';
import { fmt } from '../../services/i18n';
import { shellMsg } from '../../services/messages';
import { packRGBA } from '../../render/framebuffer';
import { PixelGrid, type Highlight, type Overlay } from '../../render/pixelgrid';
import { h, replace, uid } from '../kit/dom';
import { Formula } from '../kit/formula';
import { rich, spoken } from '../kit/richtext';
import { watchOut } from '../kit/message';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { msg } from './messages';
import {
  editorView,
  H,
  model,
  numText,
  PRESET_NAMES,
  W,
  type Action,
  type AetRowView,
  type EditorView,
  type EtRowView,
  type State,
  type View,
} from './model';

const SET = packRGBA(37, 99, 235, 255);
const PENDING = packRGBA(37, 99, 235, 56);

/** The id of the vertex a handle element stands for, or -1. */
function handleIndex(target: EventTarget | null): number {
  const id = target instanceof HTMLElement ? target.dataset.handle : undefined;
  return id !== undefined && id.startsWith('v') ? Number(id.slice(1)) : -1;
}

/** The grid with the polygon's vertex handles: drag, keys, Delete, and a click on an edge adds a vertex. */
function polygonGrid(io: ViewIO<State, Action>) {
  const grid = new PixelGrid({
    png: () => 'scanline.png',
    cols: W,
    rows: H,
    label: editorView(io.state()).gridLabel(0),
    handleHelp: `${msg.t('editHelp')} ${shellMsg.t('handleHelp')}`,
    maxCell: 44,
  });
  const focusVertex = (i: number): void =>
    grid.el.querySelector<HTMLElement>(`[data-handle="v${i}"]`)?.focus();
  grid.onHandleMove = (id, x, y) => io.dispatch({ type: 'move', i: Number(id.slice(1)), x, y });
  grid.el.addEventListener('focusin', (e) => {
    const i = handleIndex(e.target);
    if (i >= 0) io.dispatch({ type: 'select', i });
  });
  grid.el.addEventListener('keydown', (e) => {
    const i = handleIndex(e.target);
    if (i < 0 || (e.key !== 'Delete' && e.key !== 'Backspace')) return;
    e.preventDefault();
    io.dispatch({ type: 'delete', i });
    focusVertex(io.state().selected);
  });
  // A click (not a drag: the surface captures drags of handles only) on an edge inserts a vertex there.
  grid.canvas.addEventListener('click', (e) => {
    const r = grid.canvas.getBoundingClientRect();
    const [x, y] = grid.fromCss(e.clientX - r.left, e.clientY - r.top);
    const before = io.state();
    io.dispatch({ type: 'insertAt', x, y });
    const after = io.state();
    if (after.poly.length > before.poly.length) focusVertex(after.selected);
  });

  /** Cells, the scanline, the polygon, its intersections, vertex names and handles. */
  function draw(ed: EditorView, v: View | null): void {
    grid.fb.clear(0);
    const overlays: Overlay[] = [];
    const highlights: Highlight[] = [];
    const st = v?.step;
    grid.canvas.setAttribute('aria-label', v?.gridLabel ?? ed.gridLabel(0));
    if (v !== null && st !== undefined) {
      for (const s of v.trace.steps)
        for (const sp of s.spans)
          for (let x = sp.x0; x <= sp.x1; x++) grid.setCell(x, sp.y, s.index <= st.index ? SET : PENDING);
      overlays.push({ kind: 'hline', y: st.y, style: 'scan' });
      for (const sp of st.spans)
        for (let x = sp.x0; x <= sp.x1; x++) highlights.push({ x, y: sp.y, kind: 'mark' });
    }
    overlays.push({ kind: 'polygon', points: ed.handles.map((q) => [q.x, q.y]), style: 'edge' });
    if (st !== undefined)
      for (const r of st.aet) overlays.push({ kind: 'point', p: [r.x, st.y], style: 'accent' });
    for (const l of ed.labels) overlays.push({ kind: 'label', at: l.at, text: l.text });
    grid.overlays = overlays;
    grid.highlights = highlights;
    grid.setHandles(ed.handles);
    grid.render();
  }

  return { grid, draw };
}

/** The edge table with each edge's state at the current scanline. */
function edgeTable(): { el: HTMLElement; show(v: View | null): void } {
  let status = msg.t('colStatus', { y: 0 });
  const table = new DataTable<EtRowView>(
    [
      { header: () => msg.t('colEdge'), cell: (r) => r.e.name },
      { header: () => msg.t('colYLower'), cell: (r) => fmt(r.e.y_lower), numeric: true, rich: true },
      { header: () => msg.t('colXLower'), cell: (r) => fmt(r.e.x_lower), numeric: true, rich: true },
      { header: () => msg.t('colYUpper'), cell: (r) => fmt(r.e.y_upper), numeric: true, rich: true },
      { header: () => msg.t('colInvM'), cell: (r) => numText(r.e.invM, r.e.invMExact), numeric: true },
      { header: () => msg.t('colNext'), cell: (r) => r.next },
      { header: () => status, cell: (r) => r.status },
    ],
    msg.t('et'),
  );
  return {
    el: table.el,
    show(v: View | null): void {
      status = v?.statusHeader ?? status;
      table.render(v?.et ?? []);
    },
  };
}

/** The grid, the stepper, the vertex buttons and the edge table: the figure column. */
function figure(io: ViewIO<State, Action>) {
  const { grid, draw } = polygonGrid(io);
  const stepper = new Stepper(1, (k) => io.dispatch({ type: 'seek', to: k }));
  const addBtn = h('button', { type: 'button', class: 'secondary' });
  const delBtn = h('button', { type: 'button', class: 'secondary' });
  addBtn.addEventListener('click', () => io.dispatch({ type: 'add' }));
  delBtn.addEventListener('click', () => io.dispatch({ type: 'delete' }));
  const notice = h('p', { class: 'note', hidden: true });
  const et = edgeTable();
  const horizontalText = h('p', { class: 'et-horizontal' });
  const current = h('p', { class: 'current-pixel' });
  const hints = [msg.t('legend'), msg.t('editHelp')].map((t) => h('p', { class: 'hint' }, t));
  const etPanel = h('section', { class: 'panel', 'aria-label': spoken(msg.t('et')) }, et.el, horizontalText);
  etPanel.append(h('p', { class: 'hint' }, ...rich(msg.t('vertical'))));
  const edit = h('div', { class: 'button-row' }, addBtn, delBtn);
  // The grid and its stepper first, then how to edit, then the edge table.
  const el = h('div', { class: 'widget-figure' }, grid.el, stepper.el, current);
  el.append(...hints, edit, notice, etPanel);

  function editor(ed: EditorView): void {
    addBtn.textContent = ed.addText;
    delBtn.textContent = ed.deleteText;
    addBtn.disabled = !ed.canAdd;
    delBtn.disabled = !ed.canDelete;
    notice.textContent = ed.notice;
    notice.hidden = ed.notice === '';
  }

  function render(v: View): void {
    editor(v.editor);
    stepper.setCount(v.count, v.step.index);
    draw(v.editor, v);
    et.show(v);
    horizontalText.textContent = v.horizontal;
    current.textContent = v.say;
  }

  function fail(s: State): void {
    const ed = editorView(s);
    editor(ed);
    stepper.setCount(1, 0);
    draw(ed, null);
    et.show(null);
    horizontalText.textContent = '';
    current.textContent = '';
  }

  return { el, render, fail, destroy: () => (stepper.destroy(), grid.destroy()) };
}

/** The preset, the vertex list as text and its Apply button. */
function polygonTools(io: ViewIO<State, Action>) {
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
  presetSel.addEventListener('change', () => io.dispatch({ type: 'preset', name: presetSel.value }));
  const apply = (): void => io.dispatch({ type: 'apply', text: polyField.value });
  applyBtn.addEventListener('click', apply);
  polyField.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') apply();
  });
  const el = h(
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
  );
  // The field shows the polygon when it changes, not on every redraw: a refused text stays for correcting.
  let shown: string | null = null;
  function render(ed: EditorView): void {
    presetSel.value = ed.preset;
    if (ed.polyText !== shown) polyField.value = ed.polyText;
    shown = ed.polyText;
    polyErr.textContent = ed.fieldError;
    if (ed.fieldError === '') polyField.removeAttribute('aria-invalid');
    else polyField.setAttribute('aria-invalid', 'true');
  }
  return { el, render };
}

/** The active edge table of the current scanline. */
function activeTable(): DataTable<AetRowView> {
  return new DataTable<AetRowView>(
    [
      { header: () => msg.t('colEdge'), cell: (r) => r.r.name },
      { header: () => msg.t('colXInters'), cell: (r) => fmt(r.r.x_inters), numeric: true, rich: true },
      { header: () => msg.t('colYUpper'), cell: (r) => fmt(r.r.y_upper), numeric: true, rich: true },
      { header: () => msg.t('colInvM'), cell: (r) => fmt(r.r.invM), numeric: true },
      { header: () => msg.t('colNext'), cell: (r) => r.next },
    ],
    msg.t('aet', { y: 0 }),
  );
}

/** The polygon tools, the AET, the spans with the fill rule and the watch-outs: the side column. */
function side(io: ViewIO<State, Action>) {
  const tools = polygonTools(io);
  const aet = activeTable();
  const changeText = h('p', {});
  const spansTitle = h('h3', {});
  const spansList = h('ul', { class: 'scan-spans' });
  const driftText = h('p', { class: 'note', hidden: true });
  const fInters = new Formula('', true, msg.t('colXInters'));
  const fRule = new Formula('', true, msg.t('rule'));
  const aetWatch = watchOut(msg.t('watchAet'));
  const el = h(
    'div',
    { class: 'widget-side' },
    tools.el,
    h('section', { class: 'panel', 'aria-label': msg.t('scanline') }, aet.el, changeText),
    aetWatch,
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
  );

  function render(v: View): void {
    tools.render(v.editor);
    aet.setCaption(v.aetCaption);
    aet.render(v.aet);
    replace(changeText, ...rich(v.change));
    // The summary's AET stands at y = 3 of its polygon: the watch-out is marked while that frame shows.
    aetWatch.classList.toggle('current', v.aetOrderHere);
    spansTitle.textContent = v.spansTitle;
    replace(spansList, ...v.spans.map((t) => h('li', {}, t)));
    fInters.set(v.texInters);
    fRule.set(v.texRule);
    driftText.hidden = v.drift === '';
    replace(driftText, ...rich(v.drift));
  }

  function fail(s: State): void {
    tools.render(editorView(s));
    aet.render([]);
    aetWatch.classList.remove('current');
    replace(spansList);
    changeText.textContent = '';
    spansTitle.textContent = '';
    fInters.set('');
    fRule.set('');
    driftText.hidden = true;
  }

  return { el, render, fail };
}

function view(host: HTMLElement, io: ViewIO<State, Action>): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const rasterScanline = defineModelWidget({ model, liveLabel: () => msg.t('scanline'), view });
