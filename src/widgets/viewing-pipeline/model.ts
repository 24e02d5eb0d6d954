// The "pipeline stage by stage" model: one triangle through model, world, camera, clip, clipping, NDC and screen
// coordinates; the state (the parameters and the stage shown), its actions and derive (the table, the stage's points).
import { mat4 } from 'gl-matrix';
import { num, type ParamValues } from '../../services/params';
import { fmtVec } from '../../services/i18n';
import { clipPolygonNear, lookAt, ndcToViewport, perspective, transformPoint4, degToRad } from '../../core';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const STAGES = ['model', 'world', 'camera', 'clip', 'clipping', 'ndc', 'screen', 'raster'] as const;
export type Stage = (typeof STAGES)[number];
export const IMG_W = 320;
export const IMG_H = 240;
export const EYE: [number, number, number] = [0, 1, 4];

export const params = {
  rot: num(30, -180, 180, 'rot', 1),
  tz: num(0, -8, 3.5, 'tz', 0.1),
} as const;
export type Params = ParamValues<typeof params>;

/** The triangle in model coordinates (a right triangle standing in the xy plane). */
export const TRIANGLE: [number, number, number][] = [
  [-1, -0.5, 0],
  [1.5, -0.5, 0],
  [-0.5, 1.5, 0],
];

export interface Spaces {
  M: mat4;
  V: mat4;
  P: mat4;
  model: number[][];
  world: number[][];
  camera: number[][];
  clip: number[][];
  /** The polygon after near-plane clipping (clip coordinates). */
  clipped: number[][];
  /** NDC and screen of each original vertex, null where it lies behind the near plane. */
  ndc: (number[] | null)[];
  screen: (number[] | null)[];
  clippedScreen: number[][];
}

export function spaces(p: Params): Spaces {
  const M = mat4.create();
  mat4.translate(M, M, [0, 0, p.tz]);
  mat4.rotateY(M, M, degToRad(p.rot));
  const V = lookAt(EYE, [0, 0, 0], [0, 1, 0]).view;
  const P = perspective(Math.PI / 3, IMG_W / IMG_H, 1, 20);
  const world = TRIANGLE.map((q) => [...transformPoint4(M, q)]);
  const camera = world.map((q) => [...transformPoint4(V, q)]);
  const clip = camera.map((q) => [...transformPoint4(P, q)]);
  const clipped = clipPolygonNear(clip.map((c) => [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, c[3] ?? 0]));
  const div = (c: number[]): number[] => [
    (c[0] ?? 0) / (c[3] ?? 1),
    (c[1] ?? 0) / (c[3] ?? 1),
    (c[2] ?? 0) / (c[3] ?? 1),
  ];
  const inFront = (c: number[]): boolean => (c[2] ?? 0) + (c[3] ?? 0) >= 0 && (c[3] ?? 0) > 0;
  const ndc = clip.map((c) => (inFront(c) ? div(c) : null));
  const screen = ndc.map((n) => (n === null ? null : [...ndcToViewport(n, IMG_W, IMG_H)]));
  const clippedScreen = clipped.map((c) => [...ndcToViewport(div(c), IMG_W, IMG_H)]);
  return {
    M,
    V,
    P,
    model: TRIANGLE.map((q) => [...q, 1]),
    world,
    camera,
    clip,
    clipped,
    ndc,
    screen,
    clippedScreen,
  };
}

/** The parameters and the stage shown (0 … STAGES.length − 1; the stepper's cursor, not in the link). */
export interface State extends Params {
  stage: number;
}

export type Action = { type: 'set'; key: keyof Params; value: number } | { type: 'seek'; to: number };

const clampStage = (k: number): number =>
  Number.isFinite(k) ? Math.max(0, Math.min(STAGES.length - 1, Math.round(k))) : 0;

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const v = params[a.key].coerce(a.value);
      return v === s[a.key] ? s : { ...s, [a.key]: v };
    }
    case 'seek': {
      const stage = clampStage(a.to);
      return stage === s.stage ? s : { ...s, stage };
    }
  }
}

type Key = Parameters<typeof msg.t>[0];
export const COLS = ['model', 'world', 'camera', 'clip', 'ndc', 'screen'] as const;
/** The stage index from which each column is filled. */
const FROM: Record<(typeof COLS)[number], number> = {
  model: 0,
  world: 1,
  camera: 2,
  clip: 3,
  ndc: 5,
  screen: 6,
};

/** A vector as "(x, y, z, w)" on one line (`fmtVec`), its first n entries. */
const list = (v: readonly number[] | null | undefined, n = 4): string => (v == null ? '' : fmtVec(v, n));

export interface View {
  sp: Spaces;
  stage: Stage;
  k: number;
  title: string;
  /** The lighting note shows in the stages where lighting happens (world and camera space). */
  lighting: boolean;
  /**
   * The table, one row per space (model … screen) and one cell per vertex A, B, C ('…' for a space not reached
   * yet): a vector stays on one line, and the spaces read downwards in the order of the pipeline.
   */
  rows: { name: string; cells: string[] }[];
  /** The row of the space the current stage has just filled (highlighted). */
  currentRow: number;
  polygon: string;
  /** Screen and raster stages show the image; the others the stage's points in its own space. */
  showImage: boolean;
  /** The points shown in the space view (NDC: the clipped polygon divided by w). */
  shown: number[][];
  /** Labels of the shown points: A, B, C, or the clipped polygon's vertex numbers. */
  pointLabels: string[];
  /** The screen stage's labels on the image: "A (x, y)". */
  screenLabels: string[];
  say: string;
}

export function derive(s: State): View {
  const sp = spaces(s);
  const k = clampStage(s.stage);
  const stage = STAGES[k] ?? 'model';
  const n = sp.clipped.length;
  const polygon = k >= 4 ? msg.t('polygon', { n, t: Math.max(0, n - 2) }) : '';
  const div = (c: number[]): number[] => [
    (c[0] ?? 0) / (c[3] ?? 1),
    (c[1] ?? 0) / (c[3] ?? 1),
    (c[2] ?? 0) / (c[3] ?? 1),
  ];
  const byStage: Record<Stage, number[][]> = {
    model: sp.model,
    world: sp.world,
    camera: sp.camera,
    clip: sp.clip,
    clipping: sp.clipped,
    ndc: sp.clipped.map(div),
    screen: sp.clipped,
    raster: sp.clipped,
  };
  const shown = byStage[stage];
  const numbered = stage === 'clipping' || stage === 'ndc';
  const stageName = msg.t(`s_${stage}` as Key);
  return {
    sp,
    stage,
    k,
    title: `${msg.t('stage')} ${k + 1}: ${stageName}`,
    lighting: stage === 'world' || stage === 'camera',
    rows: COLS.map((c) => ({
      name: msg.t(c),
      cells: [0, 1, 2].map((i) => {
        if (k < FROM[c]) return '…';
        const v = sp[c][i];
        if (v === null) return msg.t('clipped');
        return list(v, c === 'ndc' || c === 'screen' ? 3 : 4);
      }),
    })),
    currentRow: COLS.reduce((last, c, j) => (FROM[c] <= k ? j : last), 0),
    polygon,
    showImage: stage === 'screen' || stage === 'raster',
    shown,
    pointLabels: shown.map((_q, i) => (numbered ? String(i + 1) : ('ABC'[i] ?? ''))),
    screenLabels: sp.world.map((_q, i) => `${'ABC'[i] ?? ''} ${list(sp.screen[i], 2)}`),
    say: msg.t('say', { k: k + 1, n: STAGES.length, stage: stageName, detail: polygon }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, stage: 0 }),
  reduce,
  toParams: ({ rot, tz }) => ({ rot, tz }),
  derive,
  presenter: {
    step: (s, d) => ({ type: 'seek', to: s.stage + d }),
    reset: () => ({ type: 'seek', to: 0 }),
    start: () => ({ type: 'seek', to: 0 }),
  },
};
