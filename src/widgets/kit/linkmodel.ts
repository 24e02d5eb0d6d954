// The runtime model of a widget whose whole state is its link's values ({ p }): init and toParams written once.
import type { ParamTable, ParamValues } from '../../services/params';
import type { WidgetModel } from './runtime';

/** The state of such a widget: the link's values, nothing else. */
interface LinkState<T extends ParamTable> {
  p: ParamValues<T>;
}

/** A WidgetModel whose state is `{ p }`: the link's values go in and out unchanged. */
export function linkModel<T extends ParamTable, A, V>(
  params: T,
  reduce: (s: LinkState<T>, a: A) => LinkState<T>,
  derive: (s: LinkState<T>) => V,
  presenter?: WidgetModel<T, LinkState<T>, A, V>['presenter'],
): WidgetModel<T, LinkState<T>, A, V> {
  return {
    params,
    init: (values) => ({ p: { ...values } }),
    reduce,
    toParams: (s) => s.p,
    derive,
    ...(presenter === undefined ? {} : { presenter }),
  };
}
