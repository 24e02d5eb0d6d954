// The state of a texture widget: its link's values and an own image beside them (not in the link), with the two
// actions every such widget has: 'set' (a control; choosing a pattern drops the own image) and 'image'.
import type { Texture } from '../../core';
import type { ParamTable, ParamValues } from '../../services/params';

export type WithImage<P> = P & { image: Texture | null };

export type TexAction<P> = { type: 'set'; values: Partial<P> } | { type: 'image'; image: Texture | null };

/** Every value of the table coerced by its own spec (the own image kept as it is). */
export function coerceWithImage<T extends ParamTable>(
  table: T,
  s: WithImage<ParamValues<T>>,
): WithImage<ParamValues<T>> {
  const out: Record<string, unknown> = { image: s.image };
  for (const k of Object.keys(table)) out[k] = (table[k]?.coerce as (v: unknown) => unknown)(s[k]);
  return out as WithImage<ParamValues<T>>;
}

/** The 'set' and 'image' actions; `coerce` makes the next state valid. */
export function reduceTex<P extends { pattern: string }>(
  s: WithImage<P>,
  a: TexAction<P>,
  coerce: (s: WithImage<P>) => WithImage<P>,
): WithImage<P> {
  if (a.type === 'image') return { ...s, image: a.image };
  return coerce({ ...s, ...a.values, image: a.values.pattern !== undefined ? null : s.image });
}

/** Whether two states show the same: the same own image and the same value for every key of the table. */
export function sameWithImage<T extends ParamTable>(
  table: T,
  a: WithImage<ParamValues<T>>,
  b: WithImage<ParamValues<T>>,
): boolean {
  return a.image === b.image && Object.keys(table).every((k) => a[k] === b[k]);
}

/** The parts of a texture widget's model that only move values between the link and the state. */
export function texLinkParts<T extends ParamTable>(
  table: T,
  coerce: (s: WithImage<ParamValues<T>>) => WithImage<ParamValues<T>>,
): {
  params: T;
  init: (values: ParamValues<T>) => WithImage<ParamValues<T>>;
  toParams: (s: WithImage<ParamValues<T>>) => ParamValues<T>;
} {
  return {
    params: table,
    // An own image is never in a link: a link opens with the pattern.
    init: (values) => coerce({ ...values, image: null }),
    toParams: ({ image: _image, ...p }) => p as unknown as ParamValues<T>,
  };
}
