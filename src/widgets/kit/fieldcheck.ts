// What a typed value means for a number parameter: the link's own parser (`Spec.parse`), with a message for the field.
import { num, type Spec } from '../../services/params';
import { shellMsg } from '../../services/messages';
import { fmt } from '../../services/i18n';

type FieldCheck = { ok: true; value: number } | { ok: false; message: string };

/**
 * Reads the text of a number field exactly as a link would be read: `spec.parse`, and out of range is an
 * error here (a field says so instead of clamping behind the user's back). The value passed on is the one
 * its own link text gives back, so the widget's state and the link never differ.
 */
export function checkTyped(spec: Spec<number>, text: string): FieldCheck {
  const t = text.trim();
  const isInt = spec.kind === 'int';
  const notNumber = (): FieldCheck => ({
    ok: false,
    message: shellMsg.t(isInt && t !== '' && Number.isFinite(Number(t)) ? 'invalidInteger' : 'invalidNumber'),
  });
  if (t === '') return notNumber();
  let r: ReturnType<Spec<number>['parse']>;
  try {
    r = spec.parse(t);
  } catch {
    return notNumber();
  }
  if (!r.ok) return notNumber();
  if (r.clamped === true || !(r.value >= (spec.min ?? -Infinity) && r.value <= (spec.max ?? Infinity))) {
    return outOfRange(spec);
  }
  let back: ReturnType<Spec<number>['parse']>;
  try {
    back = spec.parse(spec.format(r.value));
  } catch {
    return notNumber();
  }
  if (!back.ok || back.clamped === true) return outOfRange(spec);
  return { ok: true, value: back.value };
}

function outOfRange(spec: Spec<number>): FieldCheck {
  return {
    ok: false,
    message: shellMsg.t('outOfRange', { min: fmt(spec.min ?? -Infinity), max: fmt(spec.max ?? Infinity) }),
  };
}

/** The spec of a field that has no parameter of its own (a picker's channel): a number in [min, max]. */
export function rangeSpec(min: number, max: number, step: number): Spec<number> {
  return num(min, min, max, '', step);
}

type CellCheck =
  | { kind: 'ok'; value: number }
  | { kind: 'clamped'; value: number; message: string }
  | { kind: 'bad'; message: string };

/**
 * A matrix cell keeps what the model does with a value out of range (it clamps), but says so: the value
 * passed on, and the message naming the cell, the value it was set to and the range.
 */
export function checkCell(spec: Spec<number> | undefined, text: string, cell: string): CellCheck {
  const t = text.trim();
  const v = t === '' ? NaN : Number(t);
  if (!Number.isFinite(v)) return { kind: 'bad', message: `${cell}: ${shellMsg.t('invalidNumber')}` };
  if (spec === undefined) return { kind: 'ok', value: v };
  const c = spec.coerce(v);
  // The value that its own link text gives back, so the cell, the model and the link agree.
  const back = spec.parse(spec.format(c));
  const value = back.ok ? back.value : spec.default;
  if (c === v) return { kind: 'ok', value };
  return {
    kind: 'clamped',
    value,
    message: shellMsg.t('cellClamped', {
      cell,
      value: spec.format(value),
      min: fmt(spec.min ?? -Infinity),
      max: fmt(spec.max ?? Infinity),
    }),
  };
}
