import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  bool,
  choice,
  custom,
  decodeParams,
  defaults,
  encodeParams,
  int,
  logNum,
  MAX_QUERY,
  num,
} from '../../src/services/params';
import { params as rasterParams } from '../../src/widgets/raster-images/model';

const table = {
  n: int(3, -5, 20, 'n'),
  f: num(0.5, -2, 2, 'f'),
  on: bool(false, 'on'),
  mode: choice(['rgb', 'hsv', 'cmy'] as const, 'rgb', 'mode'),
  pts: custom<number[], 'pts'>([1, 2], 'pts', {
    parse: (t) =>
      /^\d{1,3}(,\d{1,3}){0,20}$/.test(t)
        ? { ok: true, value: t.split(',').map(Number) }
        : { ok: false, reason: 'bad' },
    format: (v) => v.join(','),
    equals: (a, b) => a.join(',') === b.join(','),
  }),
};

const validValues = fc.record({
  n: fc.integer({ min: -5, max: 20 }),
  f: fc.double({ min: -2, max: 2, noNaN: true }).map((v) => Number(v.toPrecision(12))),
  on: fc.boolean(),
  mode: fc.constantFrom('rgb' as const, 'hsv' as const, 'cmy' as const),
  pts: fc.array(fc.integer({ min: 0, max: 999 }), { minLength: 1, maxLength: 21 }),
});

function isValid(v: ReturnType<typeof defaults<typeof table>>): boolean {
  return (
    Number.isInteger(v.n) &&
    v.n >= -5 &&
    v.n <= 20 &&
    Number.isFinite(v.f) &&
    v.f >= -2 &&
    v.f <= 2 &&
    typeof v.on === 'boolean' &&
    ['rgb', 'hsv', 'cmy'].includes(v.mode) &&
    Array.isArray(v.pts) &&
    v.pts.every((p) => Number.isInteger(p))
  );
}

describe('URL-state codec', () => {
  it('an empty query gives the defaults and no notice', () => {
    expect(decodeParams(table, '')).toEqual({ values: defaults(table), notices: [] });
  });

  it('encodes only what differs from the defaults', () => {
    expect(encodeParams(table, defaults(table))).toBe('');
    expect(encodeParams(table, { ...defaults(table), n: 7, mode: 'hsv' })).toBe('n=7&mode=hsv');
  });

  it('a valid state round-trips exactly', () => {
    fc.assert(
      fc.property(validValues, (v) => {
        const { values, notices } = decodeParams(table, encodeParams(table, v));
        expect(notices).toEqual([]);
        expect(values).toEqual(v);
      }),
      { seed: 20261214, numRuns: 500 },
    );
  });

  it('random and hostile strings never throw and always yield a valid state', () => {
    const hostile = fc.oneof(
      fc.string({ maxLength: 300 }),
      fc.string({ unit: 'binary', maxLength: 300 }),
      fc.constantFrom(
        '__proto__=1&constructor=2&prototype=3',
        'n=NaN&f=Infinity&on=maybe&mode=toString',
        'n=1e400&f=-1e400',
        'n=0x10&f=1_000',
        'mode=__proto__&mode=hasOwnProperty',
        'pts=<script>alert(1)</script>',
        '%E0%A4%A&n=%',
        'n=99999999999999999999',
        'f=.5e-3',
      ),
      fc
        .array(
          fc.tuple(
            fc.constantFrom('n', 'f', 'on', 'mode', 'pts', '__proto__', 'x'),
            fc.string({ maxLength: 30 }),
          ),
          { maxLength: 8 },
        )
        .map((kv) => kv.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&')),
    );
    fc.assert(
      fc.property(hostile, (q) => {
        const { values } = decodeParams(table, q);
        expect(isValid(values)).toBe(true);
        expect(Object.getPrototypeOf(values)).toBe(Object.prototype);
        expect(Object.keys(values).sort()).toEqual(['f', 'mode', 'n', 'on', 'pts']);
      }),
      { seed: 7, numRuns: 2000 },
    );
    expect(Object.keys(Object.prototype)).toEqual([]);
  });

  it('clamps out-of-range numbers with a notice and rejects malformed ones with a notice', () => {
    const r = decodeParams(table, 'n=50&f=abc&on=yes');
    expect(r.values).toEqual({ ...defaults(table), n: 20 });
    expect(r.notices).toEqual([
      { kind: 'clamped', key: 'n', value: '20' },
      { kind: 'bad', key: 'f', reason: 'not a number' },
      { kind: 'bad', key: 'on', reason: 'not 0 or 1' },
    ]);
  });

  it('ignores unknown keys and a too long query', () => {
    expect(decodeParams(table, 'zzz=1&toString=2').notices).toEqual([]);
    const long = decodeParams(table, `n=4&x=${'a'.repeat(MAX_QUERY)}`);
    expect(long.values).toEqual(defaults(table));
    expect(long.notices).toEqual([{ kind: 'tooLong' }]);
  });

  it('coerce brings values set in the app into range', () => {
    expect(table.n.coerce(7.6)).toBe(8);
    expect(table.n.coerce(NaN)).toBe(3);
    expect(table.f.coerce(9)).toBe(2);
    expect(table.mode.coerce('nope' as 'rgb')).toBe('rgb');
  });

  it('the raster-images table round-trips a painted image', () => {
    const v = {
      ...defaults(rasterParams),
      w: 20,
      ink: 'blue' as const,
      x: 3,
      y: 4,
      cells: [0, 0, 5, 5, 5, 0, 1],
    };
    const q = encodeParams(rasterParams, v);
    expect(q).toBe('w=20&ink=blue&x=3&y=4&cells=a2f3ab');
    expect(decodeParams(rasterParams, q).values).toEqual(v);
  });
});

describe('a logarithmic number', () => {
  it('reads, clamps and writes like num, marks its slider as logarithmic, and needs min > 0', () => {
    const near = logNum(0.1, 0.001, 10, 'near', 0.001);
    expect(near.scale).toBe('log');
    expect(near.kind).toBe('number');
    expect(near.parse('0.005')).toEqual({ ok: true, value: 0.005, clamped: false });
    expect(near.parse('0')).toEqual({ ok: true, value: 0.001, clamped: true });
    expect(near.coerce(Number.NaN)).toBe(0.1);
    expect(near.format(0.0025)).toBe('0.0025');
    expect(() => logNum(1, 0, 10, 'bad')).toThrow(RangeError);
  });
});
