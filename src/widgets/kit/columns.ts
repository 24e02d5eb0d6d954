// The layout most widget views share: a figure column and a side column, each rendering its part of the view model.
import { h } from './dom';
import type { WidgetView } from './runtime';

/** One column of a view: its element, how it renders, what it clears when derive failed. */
export interface Column<S, V> {
  readonly el: HTMLElement;
  render(vm: V, state: S): void;
  fail?(state: S): void;
  destroy?(): void;
}

/** Puts the figure and the side column into `host` and renders, fails and destroys both in turn. */
export function twoColumns<S, V>(
  host: HTMLElement,
  figure: Column<S, V>,
  side: Column<S, V>,
  announce: (vm: V, state: S) => string,
): WidgetView<S, V> {
  host.append(h('div', { class: 'widget-body' }, figure.el, side.el));
  return {
    render(vm, s) {
      figure.render(vm, s);
      side.render(vm, s);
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
