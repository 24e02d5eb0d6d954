// The reducer of a widget whose state is its link's parameters, one of which is a step (a frame, a time step):
// set values, seek the step, reset. Pure: models import it.
import { defaults, type ParamTable, type ParamValues } from '../../services/params';
import { coerceParams, sameParams } from './runtime';

export type StepAction<S> =
  { type: 'set'; values: Partial<S> } | { type: 'seek'; to: number } | { type: 'reset' };

/** The next state: values coerced into the table's ranges, `seek` rounds into `stepKey`; the same object when nothing changed. */
export function reduceStepped<T extends ParamTable>(
  table: T,
  stepKey: keyof ParamValues<T> & string,
  s: ParamValues<T>,
  a: StepAction<ParamValues<T>>,
): ParamValues<T> {
  const next =
    a.type === 'set'
      ? coerceParams(table, { ...s, ...a.values })
      : a.type === 'seek'
        ? coerceParams(table, { ...s, [stepKey]: Math.round(a.to) })
        : defaults(table);
  return sameParams(table, next, s) ? s : next;
}
