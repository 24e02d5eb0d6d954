// What a widget is to the shell: a parameter table, a mount function, and optional step/reset hooks.
import type { ParamTable, ParamValues } from '../services/params';

export interface WidgetContext<T extends ParamTable> {
  /** The parameters decoded from the link (defaults where absent or invalid). */
  values: ParamValues<T>;
  /** Call after every change of a parameter: the shell rewrites the link (without a history entry). */
  setParams(values: ParamValues<T>): void;
  /** What `save()` returned before a language switch remounted the widget. */
  restored: unknown;
}

export interface WidgetInstance {
  /** Presenter keys and remotes: one step forward (+1) or back (−1). */
  step?(delta: 1 | -1): void;
  /** Presenter Home key: back to the first step. */
  reset?(): void;
  /** Shows step 0 (stepping widgets only; the parameters stay): a widget opened on the projector starts there. */
  start?(): void;
  /** Which step is shown (the presenter's pen keeps its strokes per step); absent: one page, no steps. */
  at?(): number;
  /** Transient state (cursor, selection) kept across a remount. */
  save?(): unknown;
  destroy(): void;
}

export interface WidgetDef<T extends ParamTable = ParamTable> {
  params: T;
  mount(host: HTMLElement, ctx: WidgetContext<T>): WidgetInstance;
}
