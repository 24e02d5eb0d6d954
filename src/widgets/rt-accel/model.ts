// The "Acceleration" model: parameters, the trace options of a mesh-only render, the camera projection for
// drawing boxes, the O(n) vs O(log n) measurement, the comparison's state machine (warm-up, three timed renders
// per method) and derive: the status, the facts, the table, the boxes, BVH against k-d tree, the AABB slab test.
import { bool, choice, int, type ParamValues } from '../../services/params';
import {
  buildBVH,
  buildKdTree,
  slabDetail,
  type Accelerator,
  type BVHNodeInfo,
  type Hit,
  type SlabDetail,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { torusWithTriangles } from '../../render/soupmeshes';
import { DEFAULT_OPTIONS, type SceneDesc, type TraceOptions } from '../../render/raytracer';
import { buildScene, type SceneSpec } from '../../render/rtjob';
import type { RenderResult } from '../kit/rtpool';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const ACCELS = ['brute', 'bvh', 'kd'] as const;
const STRATEGIES = ['sah', 'median'] as const;
const TRIS = ['250', '1000', '4000', '16000'] as const;

export const params = {
  accel: choice(ACCELS, 'bvh', 'accel'),
  strategy: choice(STRATEGIES, 'sah', 'strategy'),
  tris: choice(TRIS, '4000', 'tris'),
  res: int(96, 32, 160, 'res'),
  boxes: bool(true, 'boxes'),
  level: int(2, 0, 24, 'level'),
} as const;
export type Params = ParamValues<typeof params>;

function specOf(p: Pick<Params, 'tris'>): SceneSpec {
  return { preset: 'mesh', triangles: Number(p.tris), areaLight: false, lightSize: 0 };
}

/** Camera rays only and no shadows, so that every counted ray is one pixel. */
function optionsOf(p: Params): TraceOptions {
  return {
    ...DEFAULT_OPTIONS,
    accel: p.accel,
    strategy: p.strategy,
    shadows: false,
    reflection: false,
    refraction: false,
    spp: 1,
    maxDepth: 0,
    // One ray at a time, so that the counters are per ray (packets share node visits between rays).
    packets: false,
  };
}

/** Projects world points into a w × h image of the scene's camera (y down); null behind the eye. */
export function projector(
  scene: SceneDesc,
  w: number,
  h: number,
): (x: number, y: number, z: number) => [number, number] | null {
  const { eye, target, up, fovY } = scene.camera;
  const nrm = (a: number[]): number[] => {
    const l = Math.hypot(a[0]!, a[1]!, a[2]!);
    return a.map((v) => v / l);
  };
  const cross = (a: number[], b: number[]): number[] => [
    a[1]! * b[2]! - a[2]! * b[1]!,
    a[2]! * b[0]! - a[0]! * b[2]!,
    a[0]! * b[1]! - a[1]! * b[0]!,
  ];
  const W = nrm([eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]]);
  const U = nrm(cross(up, W));
  const V = cross(W, U);
  const t = Math.tan((fovY * Math.PI) / 360);
  const aspect = w / h;
  return (x, y, z) => {
    const dx = x - eye[0];
    const dy = y - eye[1];
    const dz = z - eye[2];
    const zc = -(dx * W[0]! + dy * W[1]! + dz * W[2]!);
    if (!(zc > 1e-6)) return null;
    const xc = (dx * U[0]! + dy * U[1]! + dz * U[2]!) / zc;
    const yc = (dx * V[0]! + dy * V[1]! + dz * V[2]!) / zc;
    return [((xc / (t * aspect) + 1) / 2) * w, ((1 - yc / t) / 2) * h];
  };
}

export interface ScalingPoint {
  n: number;
  brute: number;
  bvh: number;
  nodes: number;
}

/**
 * Triangle tests and node visits per ray, measured with the core BVH on tori of growing size (an 16×16 fan of
 * rays at the torus); brute force needs n tests per ray by construction.
 */
export function measureScaling(
  counts: readonly number[] = [100, 400, 1600, 6400, 25600],
  rays = 16,
): ScalingPoint[] {
  const hit: Hit = { t: 0, triangle: -1 };
  return counts.map((n) => {
    const mesh = torusWithTriangles(n, 1, 0.4);
    const bvh = buildBVH(mesh);
    for (let j = 0; j < rays; j++) {
      for (let i = 0; i < rays; i++) {
        const dx = -0.7 + (1.4 * (i + 0.5)) / rays;
        const dy = -0.7 + (1.4 * (j + 0.5)) / rays;
        bvh.intersect(0, 2.4, 3.2, dx, dy - 0.6, -1, Infinity, hit);
      }
    }
    const r = bvh.stats.rays || 1;
    // The BVH's work per ray is its node visits plus its triangle tests (the log n is in the visits).
    return {
      n: mesh.length / 9,
      brute: mesh.length / 9,
      bvh: (bvh.stats.triangleTests + bvh.stats.nodeVisits) / r,
      nodes: bvh.stats.nodeVisits / r,
    };
  });
}

/** The median of a list of times (the middle one of three); NaN for none. */
export function median(xs: readonly number[]): number {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/** One render of "Compare all": first an untimed warm-up per method, then three timed renders. */
export interface CompareRun<C> {
  config: C;
  /** 0: the warm-up; 1…3: the timed renders. */
  round: number;
}

/** The runs of a comparison, method by method: warm-up, then three timed renders. */
export function comparePlan<C>(configs: readonly C[], timed = 3): CompareRun<C>[] {
  return configs.flatMap((config) => Array.from({ length: timed + 1 }, (_, round) => ({ config, round })));
}

/** Side of the warm-up image: small, so that it costs little, but every worker gets rows. */
const WARM_SIDE = 16;

/** How many pixels of two RGBA images differ (0 means the same picture). */
export function differingPixels(a: Uint8ClampedArray, b: Uint8ClampedArray): number {
  if (a.length !== b.length) return Math.max(a.length, b.length) / 4;
  let n = 0;
  for (let k = 0; k < a.length; k += 4)
    if (a[k] !== b[k] || a[k + 1] !== b[k + 1] || a[k + 2] !== b[k + 2]) n++;
  return n;
}

// ------------------------------------------------------------------------------------------ the state machine

/** A method of the comparison: brute force, the BVH with its split, the k-d tree. */
export interface Config {
  accel: Params['accel'];
  strategy: Params['strategy'];
}

/** The table's rows: brute force, BVH SAH, BVH median, k-d tree. */
export const CONFIGS: readonly Config[] = [
  { accel: 'brute', strategy: 'sah' },
  { accel: 'bvh', strategy: 'sah' },
  { accel: 'bvh', strategy: 'median' },
  { accel: 'kd', strategy: 'sah' },
];

/** Results are kept per scene size, resolution and method (the strategy matters for the BVH only). */
export function keyOf(c: Config, p: Pick<Params, 'tris' | 'res'>): string {
  return `${p.tris}|${p.res}|${c.accel}|${c.accel === 'bvh' ? c.strategy : ''}`;
}

/** What a finished render measured, and how many of its pixels differ from brute force's (null: none yet). */
export interface Measured {
  config: Config;
  r: RenderResult;
  same: number | null;
}

export interface State extends Params {
  /** A new value asks the view for a new render. */
  job: number;
  /** A render is on its way. */
  busy: boolean;
  /** The comparison's run being rendered, and the runs still to come. */
  running: CompareRun<Config> | null;
  queue: readonly CompareRun<Config>[];
  /** Per method of the comparison: its timed renders (ms, the tree already built) and its build time. */
  timings: Readonly<Record<string, { times: readonly number[]; buildMs: number }>>;
  /** The last finished render per method. */
  results: Readonly<Record<string, Measured>>;
  /** The method whose facts are shown (the last render outside a comparison); null before the first. */
  lastDone: string | null;
}

export type Action =
  | { type: 'set'; key: keyof Params; value: unknown }
  | { type: 'compare' }
  | { type: 'done'; job: number; r: RenderResult; same: number | null };

/** Keys that only change what is drawn over the picture, not the picture. */
const VIEW_ONLY: ReadonlySet<keyof Params> = new Set(['level', 'boxes']);

function init(values: Params): State {
  return {
    ...values,
    job: 1,
    busy: true,
    running: null,
    queue: [],
    timings: {},
    results: {},
    lastDone: null,
  };
}

/** The method the picture shows: the comparison's current one, or the chosen one. */
export function shownConfig(s: State): Config {
  return s.running?.config ?? { accel: s.accel, strategy: s.strategy };
}

/** The next render: the queue's head (or the chosen method once the comparison is over). */
function next(s: State, queue: readonly CompareRun<Config>[]): State {
  const [head = null, ...rest] = queue;
  return { ...s, running: head, queue: rest, job: s.job + 1, busy: true };
}

function finished(s: State, a: Extract<Action, { type: 'done' }>): State {
  const run = s.running;
  if (run === null) {
    const key = keyOf(shownConfig(s), s);
    return {
      ...s,
      busy: false,
      results: { ...s.results, [key]: { config: shownConfig(s), r: a.r, same: a.same } },
      lastDone: key,
    };
  }
  const key = keyOf(run.config, s);
  // The warm-up builds the tree (its time is the build's); the timed renders reuse it.
  if (run.round === 0)
    return next({ ...s, timings: { ...s.timings, [key]: { times: [], buildMs: a.r.buildMs } } }, s.queue);
  const t = s.timings[key] ?? { times: [], buildMs: a.r.buildMs };
  return next(
    {
      ...s,
      timings: { ...s.timings, [key]: { times: [...t.times, a.r.ms], buildMs: t.buildMs } },
      results: { ...s.results, [key]: { config: run.config, r: a.r, same: a.same } },
    },
    s.queue,
  );
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const spec = params[a.key];
      const value = (spec.coerce as (v: unknown) => unknown)(a.value);
      if (Object.is(value, s[a.key])) return s;
      const changed = { ...s, [a.key]: value };
      // A changed scene or method ends a comparison: its times would mix two scenes.
      return VIEW_ONLY.has(a.key) ? changed : next(changed, []);
    }
    case 'compare': {
      if (s.running !== null) return s;
      const todo = CONFIGS.filter((c) => (s.timings[keyOf(c, s)]?.times.length ?? 0) < 3);
      if (todo.length === 0) return s;
      const timings = { ...s.timings };
      for (const c of todo) delete timings[keyOf(c, s)];
      return next({ ...s, timings }, comparePlan(todo));
    }
    case 'done':
      return a.job === s.job ? finished(s, a) : s;
  }
}

// ---------------------------------------------------------------------------------------------- derive

/** The trees on screen, built with the same core builders the workers use (kept while the scene stays). */
const trees = new Map<string, Accelerator & { referenceCount?: number }>();

function treeOf(
  p: Pick<Params, 'tris'>,
  accel: 'bvh' | 'kd',
  strategy: Params['strategy'],
): Accelerator & { referenceCount?: number } {
  const key = `${p.tris}|${accel}|${accel === 'bvh' ? strategy : ''}`;
  let t = trees.get(key);
  if (t === undefined) {
    if (trees.size > 6) trees.clear();
    const mesh = buildScene(specOf(p)).mesh ?? new Float32Array(0);
    t = accel === 'kd' ? buildKdTree(mesh) : buildBVH(mesh, { strategy });
    trees.set(key, t);
  }
  return t;
}

const levels = new WeakMap<Accelerator, Map<number, BVHNodeInfo[]>>();
/** A tree's nodes of one level (kept: derive runs on every state change, the tree changes rarely). */
function levelOf(t: Accelerator, level: number): BVHNodeInfo[] {
  let m = levels.get(t);
  if (m === undefined) levels.set(t, (m = new Map<number, BVHNodeInfo[]>()));
  let list = m.get(level);
  if (list === undefined) m.set(level, (list = t.nodeBounds(level)));
  return list;
}

let scaling: ScalingPoint[] | null = null;
/** The O(n) against O(log n) plot's points (measured once: they do not depend on the parameters). */
export function scalingPoints(): ScalingPoint[] {
  scaling ??= measureScaling();
  return scaling;
}

let camera: SceneDesc | null = null;
/** The mesh scene's camera (the same for every triangle count; a tiny mesh keeps this cheap). */
export function sceneCamera(): SceneDesc {
  camera ??= buildScene({ preset: 'mesh', triangles: 8, areaLight: false, lightSize: 0 });
  return camera;
}

/** How a tree covers space, measured at one level: sibling pairs whose boxes overlap, and triangle references. */
interface Structure {
  level: number;
  /** Sibling pairs at this level (inner nodes one level up). */
  pairs: number;
  /** Of those, the pairs whose boxes share a volume (not just a face). */
  overlapping: number;
  /** Triangle references in the leaves (each triangle once in a BVH; more in a k-d tree). */
  references: number;
  triangles: number;
}

/** True when two boxes share a volume: on every axis more than a hair (1e-4 of the root's extent). */
function boxesOverlap(a: BVHNodeInfo, b: BVHNodeInfo, root: BVHNodeInfo): boolean {
  for (let i = 0; i < 3; i++) {
    const tol = 1e-4 * (root.max[i]! - root.min[i]!);
    if (Math.min(a.max[i]!, b.max[i]!) - Math.max(a.min[i]!, b.min[i]!) <= tol) return false;
  }
  return true;
}

/**
 * The structure of a tree at `level` (≥ 1): a node's two children stand next to each other in a level's
 * depth-first list, so the list pairs up into siblings.
 */
export function structureOf(t: Accelerator & { referenceCount?: number }, level: number): Structure {
  const root = levelOf(t, 0)[0];
  const l = Math.max(1, Math.min(level, t.depth));
  const list = t.depth >= 1 ? levelOf(t, l) : [];
  let overlapping = 0;
  for (let k = 0; k + 1 < list.length; k += 2) {
    if (root !== undefined && boxesOverlap(list[k]!, list[k + 1]!, root)) overlapping++;
  }
  return {
    level: l,
    pairs: list.length >> 1,
    overlapping,
    // The BVH puts every triangle in one leaf: its root's count is the sum over its leaves.
    references: t.referenceCount ?? root?.triangleCount ?? 0,
    triangles: t.triangleCount,
  };
}

/** The AABB slab test of the camera's central ray against the tree's root box, with its numbers. */
export function rootSlab(
  t: Accelerator,
): { slab: SlabDetail; e: number[]; d: number[]; min: number[]; max: number[] } | null {
  const root = levelOf(t, 0)[0];
  if (root === undefined) return null;
  const { eye, target } = sceneCamera().camera;
  const d = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
  return {
    slab: slabDetail(eye, d, root.min, root.max),
    e: [...eye],
    d,
    min: [...root.min],
    max: [...root.max],
  };
}

export interface View {
  job: number;
  side: number;
  spec: SceneSpec;
  opts: TraceOptions;
  busy: boolean;
  status: string;
  /** The facts of the last finished render of the chosen method (label, value); empty before the first. */
  facts: [string, string][];
  /** The comparison table, one row of cells per method, and the row of the shown method (or −1). */
  table: string[][];
  current: number;
  /** The boxes (or cells) drawn over the picture, and the sentence about them. */
  boxes: BVHNodeInfo[];
  boxInfo: string;
  label: string;
  /** BVH against k-d tree on the same mesh (null while brute force is chosen: there is no tree to show). */
  structure: { bvh: string; kd: string } | null;
  slabTex: string;
  slabText: string;
  say: string;
}

function configName(c: Config): string {
  return c.accel === 'bvh' ? `${msg.t('a_bvh')}, ${msg.t(`s_${c.strategy}`)}` : msg.t(`a_${c.accel}`);
}

function statusOf(s: State): string {
  const c = shownConfig(s);
  const run = s.running;
  if (run !== null)
    return msg.t('comparing', {
      method: configName(c),
      what: run.round === 0 ? msg.t('warmUp') : msg.t('timedRun', { k: run.round }),
    });
  const done = s.results[keyOf(c, s)];
  return s.busy || done === undefined
    ? `${msg.t('rendering')} (${configName(c)})`
    : `${configName(c)}: ${fmt(done.r.ms, 0)} ms`;
}

const perRay = (r: RenderResult, v: number): string => fmt(v / Math.max(1, r.stats.meshRays), 1);

function factsOf(m: Measured): [string, string][] {
  const r = m.r;
  const same =
    m.same === null ? msg.t('sameUnknown') : m.same === 0 ? msg.t('sameYes') : msg.t('sameNo', { n: m.same });
  return [
    [msg.t('renderTime'), `${fmt(r.ms, 0)} ms`],
    [msg.t('raysPerSec'), fmt(Math.round((r.stats.rays / Math.max(1, r.ms)) * 1000), 0)],
    [msg.t('testsPerRay'), perRay(r, r.stats.triangleTests)],
    [msg.t('nodesPerRay'), perRay(r, r.stats.nodeVisits)],
    [msg.t('buildTime'), `${fmt(r.buildMs, 1)} ms`],
    [msg.t('depth'), String(r.depth)],
    [msg.t('nodeCount'), String(r.nodes)],
    [msg.t('workers'), `${r.workers}${r.shared ? ' (SharedArrayBuffer)' : ''}`],
    [msg.t('same'), same],
  ];
}

function tableOf(s: State): string[][] {
  return CONFIGS.map((c) => {
    const key = keyOf(c, s);
    const t = s.timings[key];
    const m = s.results[key];
    const of = (f: (r: RenderResult) => string): string => (m === undefined ? '–' : f(m.r));
    return [
      configName(c),
      t === undefined || t.times.length < 3 ? '–' : `${fmt(median(t.times), 0)} ms`,
      of((r) => perRay(r, r.stats.triangleTests)),
      of((r) => perRay(r, r.stats.nodeVisits)),
      t === undefined ? of((r) => `${fmt(r.buildMs, 1)} ms`) : `${fmt(t.buildMs, 1)} ms`,
      of((r) => String(r.depth)),
    ];
  });
}

function structureText(st: Structure, kd: boolean): string {
  return msg.t(kd ? 'kdStructure' : 'bvhStructure', {
    level: st.level,
    pairs: st.pairs,
    overlapping: st.overlapping,
    refs: st.references,
    n: st.triangles,
    per: fmt(st.references / Math.max(1, st.triangles), 2),
  });
}

function slabOf(t: Accelerator): { tex: string; text: string } {
  const r = rootSlab(t);
  if (r === null) return { tex: '', text: '' };
  const n = (v: number): string => (Number.isFinite(v) ? texNum(v, 2) : v > 0 ? '\\infty' : '-\\infty');
  const axes = r.slab.axes
    .map(
      (a, i) =>
        `${'xyz'[i]}: & t_0 = \\tfrac{${n(r.min[i]!)} - ${n(r.e[i]!)}}{${n(r.d[i]!)}},\\ t_1 = \\tfrac{${n(r.max[i]!)} - ${n(r.e[i]!)}}{${n(r.d[i]!)}} &\\Rightarrow [${n(a.t0)},\\ ${n(a.t1)}]`,
    )
    .join('\\\\ ');
  const tIn = `t_{\\text{${msg.t('tEnter')}}}`;
  const tOut = `t_{\\text{${msg.t('tExit')}}}`;
  const verdict = r.slab.hit ? `${tIn} \\le ${tOut}` : `${tIn} > ${tOut}`;
  const tex = `\\begin{aligned}${axes}\\\\ & ${tIn} = \\max_i t_{0,i} = ${n(r.slab.tEnter)},\\ ${tOut} = \\min_i t_{1,i} = ${n(r.slab.tExit)} & \\Rightarrow ${verdict}\\end{aligned}`;
  return { tex, text: msg.t(r.slab.hit ? 'slabHit' : 'slabMiss') };
}

export function derive(s: State): View {
  const c = shownConfig(s);
  const side = s.running?.round === 0 ? WARM_SIDE : s.res;
  const done = s.lastDone === null ? undefined : s.results[s.lastDone];
  const shownKey = keyOf(c, s);
  const tree = s.accel === 'brute' ? null : treeOf(s, s.accel, s.strategy);
  let boxes: BVHNodeInfo[] = [];
  let boxInfo = s.boxes && s.accel === 'brute' ? msg.t('noBoxes') : '';
  let label = msg.t('image', { accel: configName({ accel: s.accel, strategy: s.strategy }), level: s.level });
  if (tree !== null && s.boxes) {
    const level = Math.min(s.level, tree.depth);
    boxes = levelOf(tree, level);
    boxInfo = msg.t(s.accel === 'kd' ? 'cellsOf' : 'boxesOf', { count: boxes.length, level });
    label += `. ${boxInfo}`;
  }
  const slab = slabOf(tree ?? treeOf(s, 'bvh', s.strategy));
  const structure =
    tree === null
      ? null
      : {
          bvh: structureText(structureOf(treeOf(s, 'bvh', s.strategy), s.level), false),
          kd: structureText(structureOf(treeOf(s, 'kd', s.strategy), s.level), true),
        };
  return {
    job: s.job,
    side,
    spec: specOf(s),
    opts: optionsOf({ ...s, ...c }),
    busy: s.busy,
    status: statusOf(s),
    facts: done === undefined ? [] : factsOf(done),
    table: tableOf(s),
    current: !s.busy && s.running === null ? CONFIGS.findIndex((k) => keyOf(k, s) === shownKey) : -1,
    boxes,
    boxInfo,
    label,
    structure,
    slabTex: slab.tex,
    slabText: slab.text,
    say:
      done === undefined
        ? msg.t('rendering')
        : msg.t('say', {
            accel: configName(done.config),
            ms: fmt(done.r.ms, 0),
            tests: perRay(done.r, done.r.stats.triangleTests),
            nodes: perRay(done.r, done.r.stats.nodeVisits),
          }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams: (s) => ({
    accel: s.accel,
    strategy: s.strategy,
    tris: s.tris,
    res: s.res,
    boxes: s.boxes,
    level: s.level,
  }),
  derive,
};
