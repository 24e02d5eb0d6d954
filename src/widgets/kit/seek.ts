// The stepping widgets' frame cursor `s`: its link parameter and the presenter keys for a `seek` action (pure,
// no DOM).
import { custom, type Spec } from '../../services/params';

/**
 * A frame cursor as a link parameter: 0 … max, written with at most `digits` digits (a larger number is
 * clamped to max, anything else is refused); `coerce` maps a non-integer or negative value to 0.
 */
export function stepParam<K extends string>(label: K, max: number, digits: number): Spec<number, K> {
  const pattern = new RegExp(`^\\d{1,${digits}}$`);
  return custom<number, K>(0, label, {
    parse(text) {
      if (!pattern.test(text)) return { ok: false, reason: 'not a step number' };
      const v = Number(text);
      return v > max ? { ok: true, value: max, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isInteger(v) && v >= 0 ? Math.min(v, max) : 0),
  });
}

/** →/← seek one frame forward or back, Home seeks frame 0; the model's reducer clamps the cursor. */
export const seekPresenter = {
  step: (state: { readonly s: number }, d: 1 | -1): { type: 'seek'; to: number } => ({
    type: 'seek',
    to: state.s + d,
  }),
  reset: (): { type: 'seek'; to: number } => ({ type: 'seek', to: 0 }),
  start: (): { type: 'seek'; to: number } => ({ type: 'seek', to: 0 }),
};
