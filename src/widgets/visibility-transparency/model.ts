// The "occlusion with transparency" model: which strategy, scene, camera, opacity, drawing order and number of
// peeling layers; derive names the strategy's formula and the transparent objects' drawing order (scene
// indices). The pictures, errors and times are the view's (render/transparency draws them).
import { choice, int, num, type ParamValues } from '../../services/params';
import {
  SCENE_LAYOUTS,
  STRATEGIES,
  transparentIndex,
  VIEWS,
  type SceneLayout,
  type Strategy,
  type ViewPreset,
} from '../../render/transparency';
import { ORDERS_ABC } from '../kit/orders';
import { coerceParams, cycle, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  strategy: choice(STRATEGIES, 'sorted', 'strategy'),
  layout: choice(SCENE_LAYOUTS, 'pierce', 'layout'),
  view: choice(VIEWS, 'front', 'view'),
  alpha: num(0.5, 0.05, 0.95, 'alpha', 0.05),
  order: choice(ORDERS_ABC, 'ABC', 'order'),
  layers: int(2, 1, 8, 'layers'),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;
export type Action = { type: 'set'; values: Partial<Params> };

export interface View {
  strategy: Strategy;
  layout: SceneLayout;
  view: ViewPreset;
  alpha: number;
  layers: number;
  /** The transparent objects' drawing order as scene indices. */
  order: number[];
  /** The strategy's formula (KaTeX). */
  tex: string;
}

const TEX: Record<Strategy, Parameters<typeof msg.t>[0]> = {
  painter: 'texPainter',
  sorted: 'texSorted',
  unsorted: 'texUnsorted',
  peeling: 'texPeeling',
  wboit: 'texWboit',
};

const coerce = (s: State): State => coerceParams(params, s);

export function reduce(s: State, a: Action): State {
  const next = coerce({ ...s, ...a.values });
  return sameParams(params, next, s) ? s : next;
}

export function derive(s: State): View {
  if (!(s.alpha > 0 && s.alpha < 1))
    throw new RangeError(`α must lie strictly between 0 and 1, got ${s.alpha}`);
  return {
    strategy: s.strategy,
    layout: s.layout,
    view: s.view,
    alpha: s.alpha,
    layers: s.layers,
    order: [...s.order].map((c) => transparentIndex(c.charCodeAt(0) - 65)),
    tex: msg.t(TEX[s.strategy]),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    step: (s, d) => {
      return { type: 'set', values: { strategy: cycle(STRATEGIES, s.strategy, d) } };
    },
    reset: () => ({
      type: 'set',
      values: { strategy: 'sorted', layout: 'pierce', view: 'front', alpha: 0.5 },
    }),
  },
};
