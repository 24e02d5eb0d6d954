// The two columns most widget views are made of (the figure, the side panels), joined into one WidgetView.
import { h } from './dom';
import type { WidgetView } from './runtime';

/** One column of a view: its element and how it renders, fails and ends. */
interface Column<S, V> {
  readonly el: HTMLElement;
  render(v: V, s: S): void;
  fail?(s: S): void;
  destroy?(): void;
}

/** Puts the figure and the side column into `host` and renders, fails and ends both. */
export function twoColumns<S, V>(
  host: HTMLElement,
  figure: Column<S, V>,
  side: Column<S, V>,
  announce: (v: V, s: S) => string,
  bodyClass = 'widget-body',
): WidgetView<S, V> {
  host.append(h('div', { class: bodyClass }, figure.el, side.el));
  return {
    render(v, s) {
      figure.render(v, s);
      side.render(v, s);
    },
    announce,
    fail(s) {
      figure.fail?.(s);
      side.fail?.(s);
    },
    destroy() {
      figure.destroy?.();
      side.destroy?.();
    },
  };
}

/**
 * Redraws on a window resize (figures that size themselves to their width): `render` with the derived view
 * model, `fail` when derive throws. Returns the function that stops listening.
 */
export function redrawOnResize<S, V>(
  state: () => S,
  derive: (s: S) => V,
  render: (v: V, s: S) => void,
  fail: (s: S) => void,
): () => void {
  const onResize = (): void => {
    const s = state();
    try {
      render(derive(s), s);
    } catch {
      fail(s);
    }
  };
  window.addEventListener('resize', onResize);
  return () => window.removeEventListener('resize', onResize);
}

/** A piece of a column: it renders, may fail and may end (a figure, a caption, a panel). */
export interface Part<S, V> {
  render(v: V, s: S): void;
  fail?(s: S): void;
  destroy?(): void;
}

/**
 * A figure column made of parts that size themselves to their width: renders, fails and ends them all, and
 * redraws them on a window resize.
 */
export function resizingColumn<S, V>(
  el: HTMLElement,
  parts: ReadonlyArray<Part<S, V>>,
  state: () => S,
  derive: (s: S) => V,
): Column<S, V> {
  const render = (v: V, s: S): void => parts.forEach((p) => p.render(v, s));
  const fail = (s: S): void => parts.forEach((p) => p.fail?.(s));
  const stop = redrawOnResize(state, derive, render, fail);
  return {
    el,
    render,
    fail,
    destroy() {
      stop();
      parts.forEach((p) => p.destroy?.());
    },
  };
}
