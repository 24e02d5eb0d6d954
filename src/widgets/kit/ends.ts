// A line's two end points as widget state: the `ends` action of the raster widgets that drag a line (pure, no DOM).
import type { Spec } from '../../services/params';

/** The end points (x0, y0) and (x1, y1). */
export interface Ends {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

/** An end point moved (dragged, keys, typed): the coordinates given change, the others stay. */
export interface EndsAction {
  type: 'ends';
  x0?: number;
  y0?: number;
  x1?: number;
  y1?: number;
}

type EndSpecs = { readonly [K in keyof Ends]: Spec<number> };

/** The state with the moved ends coerced by their parameter specs; the same object when nothing changed. */
export function moveEnds<S extends Ends>(specs: EndSpecs, state: S, a: EndsAction): S {
  const x0 = specs.x0.coerce(a.x0 ?? state.x0);
  const y0 = specs.y0.coerce(a.y0 ?? state.y0);
  const x1 = specs.x1.coerce(a.x1 ?? state.x1);
  const y1 = specs.y1.coerce(a.y1 ?? state.y1);
  if (x0 === state.x0 && y0 === state.y0 && x1 === state.x1 && y1 === state.y1) return state;
  return { ...state, x0, y0, x1, y1 };
}

/** The action for a dragged handle `start` or `end`. */
export function endsMoved(id: string, x: number, y: number): EndsAction {
  return id === 'start' ? { type: 'ends', x0: x, y0: y } : { type: 'ends', x1: x, y1: y };
}
