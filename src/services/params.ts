// Widget parameters as a typed table: one table gives the controls, the URL encoding, validation and defaults.
// Nothing read from a URL is used as an object key: the table's own keys are iterated and looked up.

export type ParseResult<V> = { ok: true; value: V; clamped?: boolean } | { ok: false; reason: string };

/** One parameter: its default, its label key, and how it travels through a URL. */
export interface Spec<V, K extends string = string> {
  readonly kind: 'int' | 'number' | 'bool' | 'choice' | 'custom';
  readonly default: V;
  readonly label: K;
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
  readonly choices?: readonly string[];
  /** 'log': the slider moves through the decades (a range like 0.001 … 10); the value and the link are plain. */
  readonly scale?: 'log';
  parse(text: string): ParseResult<V>;
  format(value: V): string;
  equals(a: V, b: V): boolean;
  /** Brings a value set in the app into range (clamping, rounding); the identity where it is valid. */
  coerce(value: V): V;
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- a table holds specs of different value types
export type ParamTable = Readonly<Record<string, Spec<any>>>;
export type ParamValues<T extends ParamTable> = {
  -readonly [P in keyof T]: T[P] extends Spec<infer V> ? V : never;
};

const INT = /^-?\d{1,9}$/;
const NUM = /^-?(\d{1,20}(\.\d{0,30})?|\.\d{1,30})([eE][-+]?\d{1,3})?$/;

function clampNum(v: number, min: number, max: number): number {
  return v < min ? min : v > max ? max : v;
}

export function int<K extends string>(def: number, min: number, max: number, label: K): Spec<number, K> {
  return {
    kind: 'int',
    default: def,
    label,
    min,
    max,
    step: 1,
    parse(text) {
      if (!INT.test(text)) return { ok: false, reason: 'not an integer' };
      const v = Number(text);
      const c = clampNum(v, min, max);
      return { ok: true, value: c, clamped: c !== v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isFinite(v) ? clampNum(Math.round(v), min, max) : def),
  };
}

export function num<K extends string>(
  def: number,
  min: number,
  max: number,
  label: K,
  step = 0.01,
): Spec<number, K> {
  return {
    kind: 'number',
    default: def,
    label,
    min,
    max,
    step,
    parse(text) {
      if (!NUM.test(text)) return { ok: false, reason: 'not a number' };
      const v = Number(text);
      if (!Number.isFinite(v)) return { ok: false, reason: 'not a finite number' };
      const c = clampNum(v, min, max);
      return { ok: true, value: c, clamped: c !== v };
    },
    // Twelve significant digits keep a round trip exact for the values the controls produce.
    format: (v) => String(Number(v.toPrecision(12))),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isFinite(v) ? clampNum(v, min, max) : def),
  };
}

/** A positive number whose slider is logarithmic (min > 0): near and far planes, tiny offsets. */
export function logNum<K extends string>(
  def: number,
  min: number,
  max: number,
  label: K,
  step = 0.0001,
): Spec<number, K> {
  if (!(min > 0)) throw new RangeError(`a logarithmic parameter needs min > 0, got ${min}`);
  return { ...num(def, min, max, label, step), scale: 'log' };
}

export function bool<K extends string>(def: boolean, label: K): Spec<boolean, K> {
  return {
    kind: 'bool',
    default: def,
    label,
    parse(text) {
      if (text === '1' || text === 'true') return { ok: true, value: true };
      if (text === '0' || text === 'false') return { ok: true, value: false };
      return { ok: false, reason: 'not 0 or 1' };
    },
    format: (v) => (v ? '1' : '0'),
    equals: (a, b) => a === b,
    coerce: (v) => v === true,
  };
}

export function choice<const C extends string, K extends string>(
  choices: readonly C[],
  def: C,
  label: K,
): Spec<C, K> {
  const list: readonly string[] = choices;
  return {
    kind: 'choice',
    default: def,
    label,
    choices,
    parse(text) {
      const i = list.indexOf(text);
      return i < 0
        ? { ok: false, reason: `not one of ${list.join(', ')}` }
        : { ok: true, value: choices[i] ?? def };
    },
    format: (v) => v,
    equals: (a, b) => a === b,
    coerce: (v) => (list.includes(v) ? v : def),
  };
}

/** A parameter with its own text form (a point list, a cell pattern); `parse` must validate fully. */
export function custom<V, K extends string>(
  def: V,
  label: K,
  codec: {
    parse: (text: string) => ParseResult<V>;
    format: (v: V) => string;
    equals: (a: V, b: V) => boolean;
    coerce?: (v: V) => V;
  },
): Spec<V, K> {
  const coerce = codec.coerce ?? ((v: V) => v);
  return {
    kind: 'custom',
    default: def,
    label,
    parse: codec.parse,
    format: codec.format,
    equals: codec.equals,
    coerce,
  };
}

export type ParamNotice =
  | { kind: 'bad'; key: string; reason: string }
  | { kind: 'clamped'; key: string; value: string }
  | { kind: 'tooLong' };

/** The longest query we read at all; anything longer falls back to the defaults. */
export const MAX_QUERY = 8192;

export function defaults<T extends ParamTable>(table: T): ParamValues<T> {
  const out: Record<string, unknown> = {};
  for (const key of Object.keys(table)) out[key] = table[key]?.default;
  return out as ParamValues<T>;
}

/** Reads a query string ("a=1&b=2") against the table. Never throws; unknown keys are ignored. */
export function decodeParams<T extends ParamTable>(
  table: T,
  query: string,
): { values: ParamValues<T>; notices: ParamNotice[] } {
  const values = defaults(table) as Record<string, unknown>;
  const notices: ParamNotice[] = [];
  if (query.length > MAX_QUERY) return { values: values as ParamValues<T>, notices: [{ kind: 'tooLong' }] };
  let search: URLSearchParams;
  try {
    search = new URLSearchParams(query);
  } catch {
    return { values: values as ParamValues<T>, notices: [{ kind: 'tooLong' }] };
  }
  for (const key of Object.keys(table)) {
    const spec = table[key];
    const text = search.get(key);
    if (spec === undefined || text === null) continue;
    let r: ParseResult<unknown>;
    try {
      r = spec.parse(text);
    } catch {
      r = { ok: false, reason: 'unreadable' };
    }
    if (!r.ok) {
      notices.push({ kind: 'bad', key, reason: r.reason });
      continue;
    }
    values[key] = r.value;
    if (r.clamped === true) notices.push({ kind: 'clamped', key, value: spec.format(r.value) });
  }
  return { values: values as ParamValues<T>, notices };
}

/** The query string of the values that differ from the defaults, in table order ("" when all are defaults). */
export function encodeParams<T extends ParamTable>(table: T, values: ParamValues<T>): string {
  const out = new URLSearchParams();
  const vals = values as Record<string, unknown>;
  for (const key of Object.keys(table)) {
    const spec = table[key];
    if (spec === undefined || !Object.hasOwn(vals, key)) continue;
    const v = vals[key];
    if (!spec.equals(v, spec.default)) out.set(key, spec.format(v));
  }
  return out.toString();
}
