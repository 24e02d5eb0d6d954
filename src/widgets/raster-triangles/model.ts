// The "Triangles with edge functions" model: parameters, both triangles' pixels, the shared-edge check, the probe's
// values, the pure state machine (init, reduce) and derive.
import { bool, choice, int, type ParamValues } from '../../services/params';
import {
  barycentric,
  edgeFunctions,
  rasterizeTriangle,
  type EdgeFunction,
  type Pixel,
  type TriangleEdges,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const W = 16;
export const H = 12;
const EDGE_VIEWS = ['none', 'AB', 'BC', 'CA'] as const;

export const params = {
  ax: int(2, 0, W - 1, 'ax'),
  ay: int(2, 0, H - 1, 'ay'),
  bx: int(12, 0, W - 1, 'bx'),
  by: int(6, 0, H - 1, 'by'),
  cx: int(5, 0, W - 1, 'cx'),
  cy: int(10, 0, H - 1, 'cy'),
  // The neighbour (B, A, D) shares the edge AB.
  pair: bool(true, 'pair'),
  dx: int(9, 0, W - 1, 'dx'),
  dy: int(0, 0, H - 1, 'dy'),
  edge: choice(EDGE_VIEWS, 'AB', 'edge'),
  px: int(7, 0, W - 1, 'px'),
  py: int(4, 0, H - 1, 'py'),
} as const;
export type Params = ParamValues<typeof params>;

interface TriangleModel {
  first: TriangleEdges;
  second: TriangleEdges | null;
  pixels1: Pixel[];
  pixels2: Pixel[];
  /** Pixels both triangles set (the fill rule makes this empty). */
  twice: Pixel[];
  /** Samples exactly on the shared edge AB, strictly between A and B, and which triangle sets each (0: neither). */
  onShared: { p: Pixel; owner: 1 | 2 | 0 }[];
}

const key = (p: Pixel): string => `${p[0]},${p[1]}`;

export function triangleModel(p: Params): TriangleModel {
  const A = [p.ax, p.ay];
  const B = [p.bx, p.by];
  const C = [p.cx, p.cy];
  const D = [p.dx, p.dy];
  const first = edgeFunctions(A, B, C);
  const pixels1 = rasterizeTriangle(A, B, C);
  const second = p.pair ? edgeFunctions(B, A, D) : null;
  const pixels2 = p.pair ? rasterizeTriangle(B, A, D) : [];
  const in1 = new Set(pixels1.map(key));
  const in2 = new Set(pixels2.map(key));
  const twice = pixels2.filter((q) => in1.has(q.join(',')));
  const onShared: TriangleModel['onShared'] = [];
  const [e] = first.edges;
  for (let x = Math.min(p.ax, p.bx); x <= Math.max(p.ax, p.bx); x++) {
    for (let y = Math.min(p.ay, p.by); y <= Math.max(p.ay, p.by); y++) {
      if (e.A * x + e.B * y + e.C !== 0 || (x === p.ax && y === p.ay) || (x === p.bx && y === p.by)) continue;
      const k = `${x},${y}`;
      onShared.push({ p: [x, y], owner: in1.has(k) ? 1 : in2.has(k) ? 2 : 0 });
    }
  }
  return { first, second, pixels1, pixels2, twice, onShared };
}

/** Edge values, barycentric weights (null for a degenerate triangle) and inside verdict of the probe sample. */
export function probe(
  t: TriangleEdges,
  p: Params,
): { e: [number, number, number]; bary: [number, number, number] | null } {
  const e = t.edges.map((f) => f.A * p.px + f.B * p.py + f.C + 0) as [number, number, number];
  const bary =
    t.winding === 'degenerate' ? null : barycentric([p.ax, p.ay], [p.bx, p.by], [p.cx, p.cy], [p.px, p.py]);
  return { e, bary };
}

/** The state is the link's parameters: both triangles, the edge shown, the probe pixel. */
export type State = Params;

/** The handles: the corners A, B, C, the neighbour's D and the probe P. */
export type HandleId = 'a' | 'b' | 'c' | 'd' | 'p';

/** A handle dragged (or moved by keys, or the probe by hovering), or a control changed. */
export type Action =
  { type: 'handle'; id: HandleId; x: number; y: number } | { type: 'set'; key: keyof Params; value: unknown };

export function reduce(state: State, a: Action): State {
  let next: State;
  if (a.type === 'handle') {
    const kx = `${a.id}x` as const;
    const ky = `${a.id}y` as const;
    next = { ...state, [kx]: params[kx].coerce(a.x), [ky]: params[ky].coerce(a.y) };
  } else {
    const spec = params[a.key] as { coerce(v: unknown): unknown };
    next = { ...state, [a.key]: spec.coerce(a.value) };
  }
  const keys = Object.keys(params) as (keyof Params)[];
  return keys.every((k) => next[k] === state[k]) ? state : next;
}

function texNumTerm(v: number): string {
  return v < 0 ? `(${texNum(v)})` : texNum(v);
}

function edgeTex(f: EdgeFunction): string {
  return `E_{${f.name}}(x, y) = ${texNum(f.A)}\\,x + ${texNumTerm(f.B)}\\,y + ${texNumTerm(f.C)}`;
}

/** What the view writes. */
export interface View extends TriangleModel {
  degenerate: boolean;
  /** The edge whose positive half-plane is tinted, if one is chosen. */
  chosen: EdgeFunction | undefined;
  winding: string;
  texEdges: string;
  /** One line per edge: owned by the fill rule or not. */
  owned: string[];
  shared: string;
  counts: string;
  probeTitle: string;
  probeText: string;
  texBary: string;
  gridLabel: string;
  say: string;
}

function probeTexts(m: TriangleModel, p: State): Pick<View, 'probeTitle' | 'probeText' | 'texBary' | 'say'> {
  const t = m.first;
  const pr = probe(t, p);
  const in1 = m.pixels1.some((q) => q[0] === p.px && q[1] === p.py);
  const in2 = m.pixels2.some((q) => q[0] === p.px && q[1] === p.py);
  const yesNo = (b: boolean): string => (b ? msg.t('inside') : msg.t('outside'));
  const verdict = p.pair ? msg.t('insideBoth', { a: yesNo(in1), b: yesNo(in2) }) : yesNo(in1);
  const b = pr.bary;
  const a2 = texNum(Math.abs(t.area2));
  return {
    probeTitle: msg.t('probe', { x: p.px, y: p.py }),
    probeText: `E_{AB} = ${fmt(pr.e[0])}, E_{BC} = ${fmt(pr.e[1])}, E_{CA} = ${fmt(pr.e[2])}: ${verdict}`,
    texBary:
      b === null
        ? `\\text{${msg.t('baryNone')}}`
        : `\\alpha = \\tfrac{E_{BC}}{2F} = \\tfrac{${texNum(pr.e[1])}}{${a2}} = ${texNum(b[0])},\\quad ` +
          `\\beta = \\tfrac{E_{CA}}{2F} = \\tfrac{${texNum(pr.e[2])}}{${a2}} = ${texNum(b[1])},\\quad ` +
          `\\gamma = \\tfrac{E_{AB}}{2F} = \\tfrac{${texNum(pr.e[0])}}{${a2}} = ${texNum(b[2])}`,
    say: msg.t('say', {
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
  };
}

/** The grid's accessible name for a state (also when derive failed). */
export function gridLabel(p: State): string {
  return msg.t('gridLabel', { ...p, pair: p.pair ? msg.t('pairLabel', { dx: p.dx, dy: p.dy }) : '' });
}

/** Both triangles, the shared edge and the probe (RangeError from the core for corners it refuses). */
export function derive(p: State): View {
  const m = triangleModel(p);
  const t = m.first;
  const one = m.onShared.filter((s) => s.owner === 1).length;
  const two = m.onShared.filter((s) => s.owner === 2).length;
  const side = (x: number, y: number): number =>
    Math.sign((p.bx - p.ax) * (y - p.ay) - (p.by - p.ay) * (x - p.ax));
  const opposite = side(p.cx, p.cy) * side(p.dx, p.dy) < 0;
  const shared = msg.t('shared', {
    n: m.onShared.length,
    one,
    two,
    none: m.onShared.length - one - two,
    twice: m.twice.length,
  });
  const union = new Set([...m.pixels1, ...m.pixels2].map((q) => key(q)));
  return {
    ...m,
    degenerate: t.winding === 'degenerate',
    chosen: t.edges.find((f) => f.name === p.edge),
    winding: msg.t('winding', { w: msg.t(`w_${t.winding}`), a: fmt(t.area2) }),
    texEdges: `\\begin{aligned}${t.edges.map((f) => edgeTex(f).replace('=', '&=')).join(' \\\\ ')}\\end{aligned}`,
    owned: t.edges.map(
      (f) =>
        `${f.name}: ${f.owned ? msg.t('owned', { kind: msg.t(`k_${f.kind}`) }) : msg.t('notOwned', { kind: msg.t(`k_${f.kind}`) })}`,
    ),
    shared: p.pair ? `${shared}${opposite ? '' : ` ${msg.t('sameSide')}`}` : '',
    counts: msg.t('counts', { n1: m.pixels1.length, n2: m.pixels2.length, n: union.size }),
    ...probeTexts(m, p),
    gridLabel: gridLabel(p),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
});
