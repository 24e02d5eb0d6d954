// The "painter's algorithm" model: a few polygons sorted back to front by the chosen depth key and painted
// one by one, the failure presets measured against the z-buffer's picture, and the remedy: splitting along
// the polygons' planes (a BSP tree), after which a back-to-front order exists.
import {
  bspOrder,
  paintOwners,
  paintSteps,
  painterOrder,
  polygonTriangles,
  zBuffer,
  type DepthKey,
  type DepthPolygon,
  type DepthVertex,
  type PaintStep,
} from '../../core';
import { fmt } from '../../services/i18n';
import { bool, choice, type ParamValues } from '../../services/params';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { seekPresenter, stepParam } from '../kit/seek';
import { msg } from './messages';

export const W = 24;
export const H = 18;
const RANGE = { near: 0, far: 10 };
const MAX_FRAME = 64;

export const SCENES = ['layers', 'sticks', 'pierce', 'long'] as const;
export type Scene = (typeof SCENES)[number];
const KEYS = ['farthest', 'nearest', 'centroid'] as const satisfies readonly DepthKey[];

/** Vertices off the pixel centres (+0.13, +0.27), so that no pixel centre lies exactly on an edge. */
const off = (ps: ReadonlyArray<readonly [number, number, number]>): DepthPolygon =>
  ps.map(([x, y, d]): DepthVertex => [x + 0.13, y + 0.27, d]);

export const PRESETS: Record<Scene, readonly DepthPolygon[]> = {
  // Separate depth ranges: any key gives the right order.
  layers: [
    off([
      [1, 1, 8],
      [15, 1, 8.5],
      [15, 12, 8.5],
      [1, 12, 8],
    ]),
    off([
      [6, 4, 5],
      [20, 4, 5],
      [20, 15, 6],
      [6, 15, 6],
    ]),
    off([
      [11, 8, 2],
      [23, 8, 2],
      [17, 17, 3],
    ]),
  ],
  // Three sticks, each over the next and under the one after: no order of whole polygons is right.
  sticks: [
    off([
      [2, 3, 3],
      [22, 3, 7],
      [22, 7, 7],
      [2, 7, 3],
    ]),
    off([
      [16, 1, 3],
      [20, 1, 3],
      [12, 17, 7],
      [8, 17, 7],
    ]),
    off([
      [4, 17, 3],
      [8, 17, 3],
      [12, 1, 7],
      [8, 1, 7],
    ]),
  ],
  // Two triangles that pierce each other: each is in front on one side of the line where they meet.
  pierce: [
    off([
      [2, 2, 2],
      [20, 4, 8],
      [6, 16, 2],
    ]),
    off([
      [4, 4, 8],
      [22, 8, 2],
      [8, 15, 8],
    ]),
  ],
  // A long floor from distance 1 to 9 and a small card at 4 over its near part: the floor's centroid (5)
  // and its farthest point (9) say "behind the card", although the floor is nearer where they overlap.
  long: [
    off([
      [1, 1, 1],
      [22, 1, 1],
      [22, 16, 9],
      [1, 16, 9],
    ]),
    off([
      [8, 3, 4],
      [15, 3, 4],
      [15, 8, 4],
      [8, 8, 4],
    ]),
  ],
};

export const params = {
  scene: choice(SCENES, 'sticks', 'scene'),
  key: choice(KEYS, 'centroid', 'key'),
  split: bool(false, 'split'),
  // Polygons (or pieces) painted so far.
  s: stepParam('step', MAX_FRAME, 3),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;
export type Action = { type: 'set'; values: Partial<Params> } | { type: 'seek'; to: number };

interface Plan {
  /** What is painted: the polygons themselves, or the BSP pieces. */
  polygons: DepthPolygon[];
  /** The source polygon of each painted polygon. */
  source: number[];
  order: number[];
  splits: number;
  steps: PaintStep[];
  reference: Int32Array;
  final: Int32Array;
}

let cache: { key: string; plan: Plan } | null = null;

/** The painting plan of a state (kept while scene, key and split stay). */
function planOf(s: Pick<State, 'scene' | 'key' | 'split'>): Plan {
  const k = `${s.scene}/${s.key}/${String(s.split)}`;
  if (cache?.key === k) return cache.plan;
  const polys = [...PRESETS[s.scene]];
  let polygons: DepthPolygon[];
  let source: number[];
  let order: number[];
  let splits = 0;
  if (s.split) {
    const b = bspOrder(polys);
    polygons = b.pieces;
    source = b.source;
    order = b.order;
    splits = b.splits;
  } else {
    polygons = polys;
    source = polys.map((_, i) => i);
    order = painterOrder(polys, s.key);
  }
  const steps = [...paintSteps(polygons, order, s.key, W, H)];
  // The reference: the z-buffer over every polygon's fan, owners mapped back to the polygon.
  const tris = polys.flatMap((p) => polygonTriangles(p));
  const triSource = polys.flatMap((p, i) => polygonTriangles(p).map(() => i));
  const z = zBuffer(tris, W, H, 'opengl', RANGE);
  const reference = z.owner.map((o) => (o < 0 ? -1 : (triSource[o] ?? -1)));
  const final = paintOwners(steps, W, H, source);
  const plan = { polygons, source, order, splits, steps, reference, final };
  cache = { key: k, plan };
  return plan;
}

function coerce(s: State): State {
  // Each spec coerces its own value: the table's keys only.
  const out = coerceParams(params, s);
  out.s = Math.min(out.s, planOf(out).steps.length);
  return out;
}

const same = (a: State, b: State): boolean => sameParams(params, a, b);

export function reduce(s: State, a: Action): State {
  const next =
    a.type === 'set' ? coerce({ ...s, ...a.values }) : coerce({ ...s, s: Math.max(0, Math.round(a.to)) });
  return same(next, s) ? s : next;
}

export interface OrderRow {
  rank: number;
  polygon: number;
  key: number;
  pixels: number;
  painted: boolean;
}

export interface View {
  frame: number;
  count: number;
  /** Per pixel the polygon shown after `frame` steps (−1 none). */
  owners: Int32Array;
  reference: Int32Array;
  /** Pixels where the finished painting differs from the z-buffer. */
  wrong: Array<[number, number]>;
  current: PaintStep | undefined;
  currentOutline: Array<[number, number]> | null;
  rows: OrderRow[];
  outlines: Array<Array<[number, number]>>;
  polygonCount: number;
  splits: number;
  say: string;
  cost: string;
}

export function derive(s: State): View {
  const plan = planOf(s);
  const frame = Math.min(s.s, plan.steps.length);
  const owners = paintOwners(plan.steps.slice(0, frame), W, H, plan.source);
  const wrong: Array<[number, number]> = [];
  plan.final.forEach((o, p) => {
    if (o !== plan.reference[p]) wrong.push([p % W, Math.floor(p / W)]);
  });
  const current = frame >= 1 ? plan.steps[frame - 1] : undefined;
  const outline = (p: DepthPolygon | undefined): Array<[number, number]> =>
    (p ?? []).map((v): [number, number] => [v[0], v[1]]);
  const n = PRESETS[s.scene].length;
  const rows = plan.steps.map((st, i) => ({
    rank: i + 1,
    polygon: plan.source[st.polygon] ?? st.polygon,
    key: st.key,
    pixels: st.pixels.length,
    painted: i < frame,
  }));
  const done = frame === plan.steps.length;
  return {
    frame,
    count: plan.steps.length + 1,
    owners,
    reference: plan.reference,
    wrong,
    current,
    currentOutline: current === undefined ? null : outline(plan.polygons[current.polygon]),
    rows,
    outlines: PRESETS[s.scene].map(outline),
    polygonCount: n,
    splits: plan.splits,
    say:
      current === undefined
        ? msg.t('sayStart', { n: plan.steps.length })
        : done
          ? wrong.length === 0
            ? msg.t('sayDoneRight', { n: plan.steps.length })
            : msg.t('sayDoneWrong', { n: plan.steps.length, w: wrong.length })
          : msg.t('sayStep', {
              k: frame,
              n: plan.steps.length,
              p: (plan.source[current.polygon] ?? 0) + 1,
              d: fmt(current.key, 2),
              px: current.pixels.length,
            }),
    cost: s.split
      ? msg.t('costSplit', { n, m: plan.steps.length, c: plan.splits })
      : msg.t('costSort', { n, l: fmt(n * Math.log2(Math.max(2, n)), 1) }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: seekPresenter,
};
