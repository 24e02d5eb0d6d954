// The "Scanline fill" model: the polygon as a strict URL list, presets, vertex edits as pure functions, the trace,
// the widget's state machine (init, reduce) and derive, which computes every table, formula and sentence a scanline shows.
import { custom, type ParamValues } from '../../services/params';
import {
  orientSign,
  scanlineEdgeTable,
  scanlineSteps,
  type AetRow,
  type EdgeTable,
  type EdgeTableEntry,
  type Fraction,
  type Polygon,
  type ScanlineStep,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { seekPresenter } from '../kit/seek';
import { msg } from './messages';

/** The grid: x 0 … W − 1, y 0 … H − 1. */
export const W = 16;
export const H = 12;
const MIN_VERTICES = 3;
const MAX_VERTICES = 12;

export type Vertex = [number, number];

/** Presets: the lecture's kind of example first (its AET at y = 3 holds BC and DA, its ET then still AB). */
const PRESETS = {
  lecture: [
    [0, 5],
    [4, 6],
    [6, 2],
    [2, 1],
  ],
  concave: [
    [1, 1],
    [13, 1],
    [13, 10],
    [9, 10],
    [7, 4],
    [4, 10],
    [1, 10],
  ],
  star: [
    [2, 1],
    [7, 10],
    [12, 1],
    [1, 7],
    [13, 7],
  ],
  house: [
    [2, 1],
    [11, 1],
    [11, 6],
    [6.5, 10],
    [2, 6],
  ],
  triangle: [
    [1, 1],
    [14, 4],
    [5, 10],
  ],
} as const satisfies Record<string, ReadonlyArray<readonly [number, number]>>;
export type PresetName = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

const COORD = '(\\d{1,2}(?:\\.5)?)';
const VERTEX = new RegExp(`^${COORD},${COORD}$`);

/** "x,y;x,y;…": 3 to 12 vertices, coordinates integers or halves inside the grid; anything else is refused. */
export function parsePolygon(text: string): { ok: true; value: Vertex[] } | { ok: false; reason: string } {
  if (text.length > 200) return { ok: false, reason: 'too long' };
  const parts = text.split(';');
  if (parts.length < MIN_VERTICES || parts.length > MAX_VERTICES) {
    return { ok: false, reason: `needs ${MIN_VERTICES} to ${MAX_VERTICES} vertices "x,y" separated by ";"` };
  }
  const out: Vertex[] = [];
  for (const part of parts) {
    const m = VERTEX.exec(part.trim());
    if (m === null) return { ok: false, reason: `"${part}" is not a vertex x,y (integers or .5)` };
    const x = Number(m[1]);
    const y = Number(m[2]);
    if (x > W - 1 || y > H - 1)
      return { ok: false, reason: `(${x}, ${y}) lies outside 0…${W - 1} × 0…${H - 1}` };
    out.push([x, y]);
  }
  return { ok: true, value: out };
}

export function formatPolygon(poly: readonly Vertex[]): string {
  return poly.map(([x, y]) => `${x},${y}`).join(';');
}

function clonePreset(name: PresetName): Vertex[] {
  return PRESETS[name].map(([x, y]) => [x, y] as Vertex);
}

export const params = {
  poly: custom<Vertex[], 'poly'>(clonePreset('lecture'), 'poly', {
    parse: parsePolygon,
    format: formatPolygon,
    equals: (a, b) => formatPolygon(a) === formatPolygon(b),
  }),
  // The scanline index; a custom parameter so that the stepper is its only control.
  s: custom<number, 'scanline'>(0, 'scanline', {
    parse(text) {
      if (!/^\d{1,2}$/.test(text)) return { ok: false, reason: 'not a scanline number' };
      return { ok: true, value: Number(text) };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
  }),
} as const;

type Params = ParamValues<typeof params>;

export function presetPolygon(name: PresetName): Vertex[] {
  return clonePreset(name);
}

/** The letter name of vertex i, as the core names edges (A, B, …). */
function vertexName(i: number): string {
  return String.fromCharCode(65 + (i % 26));
}

export function moveVertex(poly: readonly Vertex[], i: number, x: number, y: number): Vertex[] {
  const cx = Math.max(0, Math.min(W - 1, x));
  const cy = Math.max(0, Math.min(H - 1, y));
  return poly.map((v, k) => (k === i ? [cx, cy] : [v[0], v[1]]));
}

/** Inserts a vertex after vertex i (on edge i → i + 1); refused (same list) at MAX_VERTICES. */
export function insertVertex(poly: readonly Vertex[], i: number, at: Vertex): Vertex[] {
  if (poly.length >= MAX_VERTICES || i < 0 || i >= poly.length) return poly.map((v) => [v[0], v[1]]);
  const out = poly.map((v) => [v[0], v[1]] as Vertex);
  out.splice(i + 1, 0, [Math.max(0, Math.min(W - 1, at[0])), Math.max(0, Math.min(H - 1, at[1]))]);
  return out;
}

/** The midpoint of edge i snapped to the half grid: where "add vertex" puts the new one. */
function edgeMidpoint(poly: readonly Vertex[], i: number): Vertex {
  const a = poly[i] ?? [0, 0];
  const b = poly[(i + 1) % poly.length] ?? [0, 0];
  return [Math.round(a[0] + b[0]) / 2, Math.round(a[1] + b[1]) / 2];
}

/** Removes vertex i; refused (same list) when only MIN_VERTICES are left. */
export function deleteVertex(poly: readonly Vertex[], i: number): Vertex[] {
  if (poly.length <= MIN_VERTICES) return poly.map((v) => [v[0], v[1]]);
  return poly.filter((_v, k) => k !== i).map((v) => [v[0], v[1]]);
}

/** The edge (its start vertex index) within `maxDist` of the point, nearest first, or -1. */
export function nearestEdge(poly: readonly Vertex[], x: number, y: number, maxDist = 0.45): number {
  let best = -1;
  let bestD = maxDist;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i] ?? [0, 0];
    const b = poly[(i + 1) % poly.length] ?? [0, 0];
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / len2));
    const d = Math.hypot(x - (a[0] + t * dx), y - (a[1] + t * dy));
    if (d <= bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

/** All vertices on one line (or one point): the polygon has no area and fills nothing. */
export function isCollapsed(poly: Polygon): boolean {
  const a = poly[0];
  if (a === undefined) return true;
  const b = poly.find((v) => v[0] !== a[0] || v[1] !== a[1]);
  if (b === undefined) return true;
  return poly.every((c) => orientSign(a[0], a[1], b[0], b[1], c[0], c[1]) === 0);
}

export interface ScanTrace {
  et: EdgeTable;
  steps: ScanlineStep[];
}

/** The edge table and every scanline of the algorithm (RangeError from the core for a bad polygon). */
export function scanTrace(poly: Polygon): ScanTrace {
  return { et: scanlineEdgeTable(poly), steps: [...scanlineSteps(poly)] };
}

/** Where an ET edge is while scanline y is processed. */
type EdgeStatus = 'waiting' | 'active' | 'done' | 'never';
export function edgeStatus(e: EdgeTableEntry, y: number): EdgeStatus {
  if (!e.crossesScanline) return 'never';
  if (y < e.firstScanline) return 'waiting';
  if (y > e.lastScanline) return 'done';
  return 'active';
}

/** The polygon's preset name, or 'custom' when it matches none. */
function presetOf(poly: readonly Vertex[]): PresetName | 'custom' {
  const text = formatPolygon(poly);
  return PRESET_NAMES.find((n) => formatPolygon(presetPolygon(n)) === text) ?? 'custom';
}

/** Why an edit was refused (shown beside the buttons until the next action). */
export type Notice = 'tooMany' | 'tooFew' | null;

/**
 * The link's polygon and scanline, plus what the editor needs across a language switch: the selected
 * vertex (the one "add" and "delete" act on), a refused edit, and the reason a typed list was refused.
 */
export interface State {
  poly: Vertex[];
  s: number;
  selected: number;
  notice: Notice;
  fieldError: string | null;
}

export type Action =
  | { type: 'seek'; to: number }
  | { type: 'preset'; name: string }
  | { type: 'apply'; text: string }
  | { type: 'move'; i: number; x: number; y: number }
  | { type: 'select'; i: number }
  | { type: 'add' }
  | { type: 'delete'; i?: number }
  /** A click on the canvas at grid coordinates (x, y): a vertex on the nearest edge, if one is near. */
  | { type: 'insertAt'; x: number; y: number };

/** The number of scanlines of a polygon (1 when it has none or the core refuses it: one empty frame). */
function scanCount(poly: Polygon): number {
  try {
    return isCollapsed(poly) ? 1 : Math.max(1, scanTrace(poly).steps.length);
  } catch {
    return 1;
  }
}

const clampIndex = (i: number, n: number): number => Math.max(0, Math.min(n - 1, Math.round(i)));

/** A new polygon: the selection and the scanline kept where they still exist. */
function withPoly(state: State, poly: Vertex[], selected = state.selected): State {
  return {
    poly,
    s: clampIndex(state.s, scanCount(poly)),
    selected: clampIndex(selected, poly.length),
    notice: null,
    fieldError: null,
  };
}

export function init(values: Params): State {
  const poly = values.poly.map((v) => [v[0], v[1]] as Vertex);
  return { poly, s: clampIndex(values.s, scanCount(poly)), selected: 0, notice: null, fieldError: null };
}

export function reduce(state: State, a: Action): State {
  switch (a.type) {
    case 'seek': {
      const s = clampIndex(a.to, scanCount(state.poly));
      return s === state.s && state.notice === null ? state : { ...state, s, notice: null };
    }
    case 'preset': {
      const name = PRESET_NAMES.find((n) => n === a.name);
      return name === undefined ? state : withPoly(state, presetPolygon(name));
    }
    case 'apply': {
      const r = parsePolygon(a.text.trim());
      return r.ok ? withPoly(state, r.value) : { ...state, notice: null, fieldError: r.reason };
    }
    case 'move': {
      if (!(a.i >= 0 && a.i < state.poly.length)) return state;
      return withPoly(state, moveVertex(state.poly, a.i, a.x, a.y), a.i);
    }
    case 'select': {
      const i = clampIndex(a.i, state.poly.length);
      return i === state.selected ? state : { ...state, selected: i, notice: null };
    }
    case 'add': {
      if (state.poly.length >= MAX_VERTICES) return { ...state, notice: 'tooMany' };
      const at = edgeMidpoint(state.poly, state.selected);
      return withPoly(state, insertVertex(state.poly, state.selected, at), state.selected + 1);
    }
    case 'delete': {
      if (state.poly.length <= MIN_VERTICES) return { ...state, notice: 'tooFew' };
      const i = clampIndex(a.i ?? state.selected, state.poly.length);
      return withPoly(state, deleteVertex(state.poly, i), i);
    }
    case 'insertAt': {
      const i = nearestEdge(state.poly, a.x, a.y);
      if (i < 0) return state;
      if (state.poly.length >= MAX_VERTICES) return { ...state, notice: 'tooMany' };
      return withPoly(state, insertVertex(state.poly, i, [Math.round(a.x), Math.round(a.y)]), i + 1);
    }
  }
}

export function toParams(state: State): Params {
  return { poly: state.poly, s: state.s };
}

/** 1/m or x as the lecture writes it (a decimal), with the exact fraction where three decimals are not exact. */
export function numText(v: number, f: Fraction | null): string {
  if (f === null || f.den === 1 || 1000 % f.den === 0) return fmt(v);
  return `${fmt(v)} (${fmt(f.num)}/${f.den})`;
}

/** A number as a term after an operator: negative ones in parentheses. */
function texTerm(v: number): string {
  return v < 0 ? `(${texNum(v)})` : texNum(v);
}

/** The editor's side of the view: it depends on the state only, so it shows also when derive fails. */
export interface EditorView {
  preset: PresetName | 'custom';
  polyText: string;
  fieldError: string;
  addText: string;
  deleteText: string;
  canAdd: boolean;
  canDelete: boolean;
  notice: string;
  handles: { id: string; x: number; y: number; label: string }[];
  labels: { at: [number, number]; text: string }[];
  gridLabel: (y: number) => string;
}

export function editorView(state: State): EditorView {
  const v = vertexName(state.selected);
  return {
    preset: presetOf(state.poly),
    polyText: formatPolygon(state.poly),
    fieldError: state.fieldError === null ? '' : msg.t('polyBad', { reason: state.fieldError }),
    addText: msg.t('addVertex', { v }),
    deleteText: msg.t('deleteVertex', { v }),
    canAdd: state.poly.length < MAX_VERTICES,
    canDelete: state.poly.length > MIN_VERTICES,
    notice: state.notice === null ? '' : msg.t(state.notice),
    handles: state.poly.map((p, i) => ({
      id: `v${i}`,
      x: p[0],
      y: p[1],
      label: msg.t('handle', { v: vertexName(i), x: fmt(p[0]), y: fmt(p[1]) }),
    })),
    labels: state.poly.map((p, i) => ({ at: [p[0] + 0.25, p[1] + 0.25], text: vertexName(i) })),
    gridLabel: (y) => msg.t('gridLabel', { poly: formatPolygon(state.poly), y }),
  };
}

/** One ET row as the table shows it: the row, its "Next" name and its state at the current scanline. */
export interface EtRowView {
  e: EdgeTableEntry;
  next: string;
  status: string;
}

/** One AET row as the table shows it. */
export interface AetRowView {
  r: AetRow;
  next: string;
}

/** Everything one scanline shows. */
export interface View {
  editor: EditorView;
  trace: ScanTrace;
  step: ScanlineStep;
  count: number;
  y: number;
  gridLabel: string;
  et: EtRowView[];
  statusHeader: string;
  aet: AetRowView[];
  aetCaption: string;
  horizontal: string;
  change: string;
  spansTitle: string;
  spans: string[];
  texInters: string;
  texRule: string;
  drift: string;
  /** The watch-out on the summary's AET at y = 3 applies to this frame (the lecture's polygon there). */
  aetOrderHere: boolean;
  say: string;
}

function spanTexts(st: ScanlineStep): string[] {
  if (st.pairs.length === 0) return [msg.t('noSpans')];
  return st.pairs.map((q) =>
    q.empty
      ? msg.t('spanEmpty', { l: fmt(q.x_left), r: fmt(q.x_right) })
      : msg.t('span', { l: fmt(q.x_left), r: fmt(q.x_right), x0: fmt(q.x0), x1: fmt(q.x1) }),
  );
}

/** How each x_inters came about: computed on entry, or the previous value plus 1/m (one line each). */
function intersTex(t: ScanTrace, st: ScanlineStep): string {
  const prev = t.steps[st.index - 1];
  const lines = st.aet.map((r) => {
    const e = t.et.edges.find((q) => q.id === r.edge);
    const before = prev?.aet.find((q) => q.edge === r.edge);
    const name = `\\text{${r.name}}`;
    if (before === undefined || e === undefined) {
      const xl = e?.x_lower ?? r.x;
      const yl = e?.y_lower ?? st.y;
      // Two lines: the rule, then the numbers (one line runs past a narrow box).
      return (
        `x_{${name}} &= x_{lower} + (y - y_{lower})\\cdot\\tfrac{1}{m} \\\\ ` +
        `&= ${texNum(xl)} + (${texNum(st.y)} - ${texNum(yl)})\\cdot ${texTerm(r.invM)} = ${texNum(r.x_inters)}`
      );
    }
    return `x_{${name}} &= x_{${name}} + \\tfrac{1}{m} = ${texNum(before.x_inters)} + ${texTerm(r.invM)} = ${texNum(r.x_inters)}`;
  });
  return lines.length > 0 ? `\\begin{aligned}${lines.join(' \\\\ ')}\\end{aligned}` : '';
}

/** The fill rule for the first span with pixels: the interval on one line, the pixels it gives on the next. */
export function ruleTex(st: ScanlineStep): string {
  const q = st.pairs.find((x) => !x.empty) ?? st.pairs[0];
  if (q === undefined) {
    return `\\begin{aligned} & x_{left} \\le x < x_{right} \\\\ \\iff\\ & \\lceil x_{left}\\rceil \\le x \\le \\lceil x_{right}\\rceil - 1 \\end{aligned}`;
  }
  return (
    `\\begin{aligned} & ${texNum(q.x_left)} \\le x < ${texNum(q.x_right)} \\\\ ` +
    `\\iff\\ & \\lceil ${texNum(q.x_left)}\\rceil = ${texNum(q.x0)} \\le x \\le \\lceil ${texNum(q.x_right)}\\rceil - 1 = ${texNum(q.x1)} \\end{aligned}`
  );
}

/** The lecture's polygon at y = 3: where the summary prints its AET with BC before DA. */
function isSummaryAetFrame(poly: readonly Vertex[], st: ScanlineStep): boolean {
  return presetOf(poly) === 'lecture' && st.y === 3;
}

/** Everything the current scanline shows (an Error for a polygon that fills nothing, RangeError from the core). */
export function derive(state: State): View {
  if (isCollapsed(state.poly)) throw new Error(msg.t('collapsed'));
  const t = scanTrace(state.poly);
  const st = t.steps[clampIndex(state.s, t.steps.length)];
  if (st === undefined) throw new Error(msg.t('noScanline'));
  const names = new Map<number, string>(t.et.edges.map((e) => [e.id, e.name]));
  const nameOf = (id: number | null): string => (id === null ? msg.t('null') : (names.get(id) ?? '?'));
  const nameList = (ids: number[]): string => ids.map((i) => nameOf(i)).join(', ');
  const changes: string[] = [];
  if (st.entered.length > 0) changes.push(msg.t('entered', { list: nameList(st.entered) }));
  if (st.removed.length > 0) changes.push(msg.t('removed', { list: nameList(st.removed) }));
  const drifted = st.aet.filter((r) => r.x_inters !== r.x);
  const spanText =
    st.spans.length === 0 ? msg.t('sayNone') : st.spans.map((s) => `${fmt(s.x0)} … ${fmt(s.x1)}`).join(', ');
  const aetText =
    st.aet.length === 0 ? msg.t('sayNone') : st.aet.map((r) => `${r.name} ${fmt(r.x_inters)}`).join(', ');
  const editor = editorView(state);
  return {
    editor,
    trace: t,
    step: st,
    count: t.steps.length,
    y: st.y,
    gridLabel: editor.gridLabel(st.y),
    et: t.et.edges.map((e) => ({ e, next: nameOf(e.next), status: msg.t(`s_${edgeStatus(e, st.y)}`) })),
    statusHeader: msg.t('colStatus', { y: st.y }),
    aet: st.aet.map((r) => ({ r, next: nameOf(r.next) })),
    aetCaption: msg.t('aet', { y: st.y }),
    horizontal:
      t.et.horizontal.length === 0
        ? msg.t('noHorizontal')
        : msg.t('horizontal', { list: t.et.horizontal.map((e) => `${e.name} (y = ${fmt(e.y)})`).join(', ') }),
    change: changes.length > 0 ? changes.join(' ') : msg.t('noChange'),
    spansTitle: msg.t('spans', { y: st.y }),
    spans: spanTexts(st),
    texInters: intersTex(t, st),
    texRule: ruleTex(st),
    drift:
      drifted.length === 0
        ? ''
        : msg.t('drift', {
            list: drifted
              .map((r) =>
                msg.t('exactX', { e: `${r.name}: ${String(r.x_inters)}`, x: numText(r.x, r.xExact) }),
              )
              .join('; '),
          }),
    aetOrderHere: isSummaryAetFrame(state.poly, st),
    say: msg.t('say', { y: st.y, aet: aetText, spans: spanText }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams,
  derive,
  presenter: seekPresenter,
};
