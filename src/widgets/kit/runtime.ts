// The widget runtime: a widget is its parameter table, a pure model (init, reduce, toParams, derive) and a view
// that only writes what derive gave it; the runtime does the wiring every widget shares (docs/architecture.md).
import type { ParamTable, ParamValues, Spec } from '../../services/params';
import type { WidgetContext, WidgetDef, WidgetInstance } from '../types';
import { LiveRegion } from './live';
import { MessageArea } from './message';

/**
 * The pure part of a widget (model.ts): no DOM, testable in Node. `derive` does the core calls and the
 * maths; a RangeError it throws (bad input the core refuses) becomes the widget's message.
 */
export interface WidgetModel<T extends ParamTable, S, A, V> {
  readonly params: T;
  /** The state for the parameters of a link (already decoded and coerced by the runtime). */
  init(values: ParamValues<T>): S;
  /** The next state; return the same object when nothing changes (nothing is redrawn then). */
  reduce(state: S, action: A): S;
  /** The link's parameters for a state (written after every action that changes them). */
  toParams(state: S): ParamValues<T>;
  /** Everything the view shows, computed from the state. */
  derive(state: S): V;
  /** Presenter keys (→/←/Home) and remotes as actions of this widget; absent: the keys do nothing here. */
  readonly presenter?: {
    step(state: S, delta: 1 | -1): A;
    reset(state: S): A;
    /** Stepping widgets: the action that shows step 0 (a widget opened on the projector starts there). */
    readonly start?: (state: S) => A;
  };
}

/** What a view may use: dispatch actions, read the state, and the runtime's message area and live region. */
export interface ViewIO<S, A> {
  dispatch(action: A): void;
  state(): S;
  readonly message: MessageArea;
  readonly live: LiveRegion;
}

/** The DOM side (view.ts): built once into `host`, then `render` after every change. */
export interface WidgetView<S, V> {
  /** Writes the view model into DOM and pixels. Called on mount, after every state change and theme change. */
  render(vm: V, state: S): void;
  /** What the live region says for this view model (in words what the canvas shows); '' says nothing. */
  announce?(vm: V, state: S): string;
  /** Called instead of `render` when derive failed (the message is shown): clear what would be stale. */
  fail?(state: S): void;
  destroy?(): void;
}

interface WidgetSpec<T extends ParamTable, S, A, V> {
  readonly model: WidgetModel<T, S, A, V>;
  /** The live region's accessible name. */
  liveLabel(): string;
  view(host: HTMLElement, io: ViewIO<S, A>): WidgetView<S, V>;
}

/** Brings every value into its spec's range (the same coercion the controls and the link use). */
export function coerceParams<T extends ParamTable>(table: T, values: ParamValues<T>): ParamValues<T> {
  const out: Record<string, unknown> = {};
  const vals = values as Record<string, unknown>;
  for (const key of Object.keys(table)) {
    const spec: Spec<unknown> | undefined = table[key];
    if (spec === undefined) continue;
    out[key] = spec.coerce(Object.hasOwn(vals, key) ? vals[key] : spec.default);
  }
  return out as ParamValues<T>;
}

/** True when both value sets are equal by each spec's own `equals`. */
export function sameParams<T extends ParamTable>(table: T, a: ParamValues<T>, b: ParamValues<T>): boolean {
  const va = a as Record<string, unknown>;
  const vb = b as Record<string, unknown>;
  for (const key of Object.keys(table)) {
    const spec = table[key];
    if (spec !== undefined && !spec.equals(va[key], vb[key])) return false;
  }
  return true;
}

/**
 * A reducer's last step for a state that is its parameters: every field coerced through its spec, and `prev`
 * itself when nothing changed (so the runtime sees no change and redraws nothing).
 */
export function settleParams<T extends ParamTable>(
  table: T,
  next: ParamValues<T>,
  prev: ParamValues<T>,
): ParamValues<T> {
  const out = coerceParams(table, next);
  return sameParams(table, out, prev) ? prev : out;
}

/**
 * The entry `delta` steps from `current` in `list`, wrapping round at both ends (a presenter's → and ←
 * through a choice). A `current` not in the list counts as standing just before the first entry.
 */
export function cycle<C>(list: readonly [C, ...C[]], current: C | null, delta: number): C {
  const n = list.length;
  const i = current === null ? -1 : list.indexOf(current);
  return list[(((i + delta) % n) + n) % n] ?? list[0];
}

/** The outcome of deriving a view model: the model, or the problem to show instead. */
export type Derived<V> = { ok: true; vm: V } | { ok: false; problem: unknown };

/**
 * The runtime's loop without the DOM: state, dispatch, link sync and the guarded derive. Actions that arrive
 * while an update runs (a control echoing a value during render) are queued and applied after it.
 */
export class Store<T extends ParamTable, S, A, V> {
  private current: S;
  private linked: ParamValues<T>;
  private busy = false;
  private readonly queue: A[] = [];

  constructor(
    private readonly model: WidgetModel<T, S, A, V>,
    values: ParamValues<T>,
    private readonly onParams: (values: ParamValues<T>) => void,
    private readonly onUpdate: (d: Derived<V>, state: S) => void,
    restored?: S,
  ) {
    this.current = restored ?? model.init(coerceParams(model.params, values));
    this.linked = model.toParams(this.current);
  }

  get state(): S {
    return this.current;
  }

  /** Derives and reports the current state (mount, theme change). */
  update(): void {
    this.busy = true;
    try {
      this.onUpdate(this.derive(), this.current);
    } finally {
      this.busy = false;
    }
    this.drain();
  }

  derive(): Derived<V> {
    try {
      return { ok: true, vm: this.model.derive(this.current) };
    } catch (problem) {
      return { ok: false, problem };
    }
  }

  dispatch(action: A): void {
    if (this.busy) {
      this.queue.push(action);
      return;
    }
    let next: S;
    try {
      next = this.model.reduce(this.current, action);
    } catch (problem) {
      // A reducer bug must not take the page down: show it, keep the state.
      this.onUpdate({ ok: false, problem }, this.current);
      return;
    }
    if (Object.is(next, this.current)) return;
    this.current = next;
    const params = this.model.toParams(next);
    if (!sameParams(this.model.params, params, this.linked)) {
      this.linked = params;
      this.onParams(params);
    }
    this.update();
  }

  private drain(): void {
    while (this.queue.length > 0 && !this.busy) {
      const a = this.queue.shift();
      if (a !== undefined) this.dispatch(a);
    }
  }
}

const SAVED = Symbol('runtime state');
interface Saved {
  [SAVED]: object;
  state: unknown;
}

/** A widget for the shell, from its model and view: the runtime owns link sync, messages, live region, theme. */
export function defineModelWidget<T extends ParamTable, S, A, V>(spec: WidgetSpec<T, S, A, V>): WidgetDef {
  const { model } = spec;
  const mount = (host: HTMLElement, ctx: WidgetContext<T>): WidgetInstance => {
    const message = new MessageArea();
    const live = new LiveRegion(spec.liveLabel());
    const r = ctx.restored as Partial<Saved> | null | undefined;
    const restored = r !== null && typeof r === 'object' && r[SAVED] === model ? (r.state as S) : undefined;
    let view: WidgetView<S, V> | null = null;
    const store = new Store<T, S, A, V>(
      model,
      ctx.values,
      (values) => ctx.setParams(values),
      (d, state) => {
        if (view === null) return;
        try {
          if (!d.ok) {
            message.show(d.problem);
            view.fail?.(state);
            return;
          }
          message.show(null);
          view.render(d.vm, state);
          const said = view.announce?.(d.vm, state) ?? '';
          if (said !== '') live.say(said);
        } catch (problem) {
          message.show(problem);
        }
      },
      restored,
    );
    const io: ViewIO<S, A> = {
      dispatch: (a) => store.dispatch(a),
      state: () => store.state,
      message,
      live,
    };
    view = spec.view(host, io);
    // The view may have placed the message area and the live region itself; otherwise they go last.
    if (message.el.parentNode === null) host.append(message.el);
    if (live.el.parentNode === null) host.append(live.el);
    store.update();
    const onTheme = (): void => store.update();
    window.addEventListener('cgc-theme', onTheme);
    const presenter = model.presenter;
    return {
      step: presenter === undefined ? undefined : (d) => store.dispatch(presenter.step(store.state, d)),
      reset: presenter === undefined ? undefined : () => store.dispatch(presenter.reset(store.state)),
      start: (() => {
        const start = presenter?.start;
        return start === undefined ? undefined : () => store.dispatch(start(store.state));
      })(),
      // The stepping models keep their cursor as `s` (kit/seek.ts); other widgets have one page.
      at: () => {
        const cursor = (store.state as { readonly s?: unknown }).s;
        return typeof cursor === 'number' ? cursor : 0;
      },
      save: (): Saved => ({ [SAVED]: model, state: store.state }),
      destroy: () => {
        window.removeEventListener('cgc-theme', onTheme);
        view?.destroy?.();
        live.destroy();
      },
    };
  };
  return { params: model.params, mount } as WidgetDef;
}

/** A model whose state is its link's parameters: `init` and `toParams` copy them, the rest is the widget's. */
export function paramsModel<T extends ParamTable, A, V>(
  m: Omit<WidgetModel<T, ParamValues<T>, A, V>, 'init' | 'toParams'>,
): WidgetModel<T, ParamValues<T>, A, V> {
  return { ...m, init: (values) => ({ ...values }), toParams: (s) => ({ ...s }) };
}
