// The viewing-methods model: the anaglyph's matrices and crosstalk, the shutter's timeline at double the
// rate, the side-by-side halves, the link, and the render helpers' pixels against the core's formulas.
import { describe, expect, it } from 'vitest';
import { anaglyphPixel } from '../../src/core';
import { Framebuffer, packRGBA, unpackRGBA } from '../../src/render/framebuffer';
import {
  anaglyphInto,
  eyeRowsInto,
  interleaveRowsInto,
  mixInto,
  sideBySideInto,
} from '../../src/render/stereo';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, FRAMES, model, params, reduce } from '../../src/widgets/vr-methods/model';

const start = model.init(defaults(params));

function image(w: number, h: number, f: (x: number, y: number) => [number, number, number]): Framebuffer {
  const fb = new Framebuffer(w, h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) fb.set(x, y, packRGBA(...f(x, y)));
  return fb;
}

describe('vr-methods model', () => {
  it('shutter: frames alternate L, R at twice the per-eye rate (60 Hz per eye → 120 Hz, 8.33 ms)', () => {
    const v = derive(reduce(start, { type: 'set', values: { method: 'shutter', hz: 60 } }));
    expect(v.displayHz).toBe(120);
    expect(v.frames.map((f) => f.eye).join()).toBe('left,right,left,right,left,right,left,right');
    expect(v.frames[1]!.t0).toBeCloseTo(1000 / 120, 9);
    const s3 = reduce(reduce(start, { type: 'set', values: { method: 'shutter' } }), { type: 'seek', to: 3 });
    expect(derive(s3).shownEye).toBe('right');
    expect(reduce(s3, { type: 'seek', to: 99 }).f).toBe(FRAMES - 1);
  });

  it('anaglyph crosstalk follows the leak; polarised gives each eye half the rows; cross-eyed swaps the halves', () => {
    const v = derive(reduce(start, { type: 'set', values: { leak: 0.1 } }));
    expect(v.crosstalk.left).toBeCloseTo(0.2, 12);
    expect(v.crosstalk.right).toBeCloseTo(0.05, 12);
    expect(derive(reduce(start, { type: 'set', values: { method: 'polarised' } })).rowsPerEye).toBe(540);
    expect(derive(reduce(start, { type: 'set', values: { method: 'cross' } })).halves).toEqual([
      'right',
      'left',
    ]);
    expect(derive(reduce(start, { type: 'set', values: { method: 'parallel' } })).halves).toEqual([
      'left',
      'right',
    ]);
  });

  it('the software anaglyph equals the core’s per-pixel mix (within a byte); red is the left image', () => {
    const L = image(7, 5, (x, y) => [30 * x, 40 * y, 200 - 20 * x]);
    const R = image(7, 5, (x, y) => [250 - 30 * x, 10 + 35 * y, 60 + 10 * x]);
    for (const kind of ['colour', 'half', 'dubois'] as const) {
      const out = new Framebuffer(7, 5);
      anaglyphInto(out, L, R, derive(reduce(start, { type: 'set', values: { kind } })).matrices);
      for (let y = 0; y < 5; y++) {
        for (let x = 0; x < 7; x++) {
          const l = unpackRGBA(L.get(x, y))
            .slice(0, 3)
            .map((c) => c / 255);
          const r = unpackRGBA(R.get(x, y))
            .slice(0, 3)
            .map((c) => c / 255);
          const want = anaglyphPixel(kind, l, r).map((c) => c * 255);
          const got = unpackRGBA(out.get(x, y));
          want.forEach((c, k) => expect(Math.abs((got[k] ?? -9) - c)).toBeLessThanOrEqual(1));
          if (kind === 'colour') expect(got[0]).toBe(unpackRGBA(L.get(x, y))[0]);
        }
      }
    }
    // The ghost with ideal filters is black: nothing of the right image passes the red glass.
    const g = new Framebuffer(7, 5);
    const m = derive(start).matrices;
    mixInto(g, R, m.right, null, null, [1, 0, 0], { gain: 4 });
    expect(Array.from(g.color).every((p) => p === packRGBA(0, 0, 0) >>> 0)).toBe(true);
  });

  it('the mix’s run cache gives the pixels of mixing one pixel at a time (runs, a short tail, out = left)', () => {
    // Flat runs (whole groups of eight equal pairs) broken by single pixels, a run that ends inside a group, and
    // a tail shorter than a group: 21 × 3 = 63 pixels.
    const L = image(21, 3, (x, y) => (x === 4 || (x > 16 && y === 1) ? [250, 20 * y, 90] : [32, 32, 32]));
    const R = image(21, 3, (x, y) =>
      x === 5 || (x === 0 && y === 2) ? [10, 240, 200 - 50 * y] : [32, 32, 32],
    );
    const m = derive(reduce(start, { type: 'set', values: { kind: 'dubois' } })).matrices;
    const one = (p: number, q: number): number => {
      const a = image(1, 1, () => unpackRGBA(p).slice(0, 3) as [number, number, number]);
      const b = image(1, 1, () => unpackRGBA(q).slice(0, 3) as [number, number, number]);
      const o = new Framebuffer(1, 1);
      anaglyphInto(o, a, b, m);
      return o.color[0]!;
    };
    const want = Array.from(L.color, (p, i) => one(p, R.color[i]!));
    const out = new Framebuffer(21, 3);
    anaglyphInto(out, L, R, m);
    expect(Array.from(out.color)).toEqual(want);
    anaglyphInto(L, L, R, m);
    expect(Array.from(L.color)).toEqual(want);
  });

  it('row interleave, each eye’s rows and side by side, pixel by pixel', () => {
    const L = image(4, 4, () => [255, 0, 0]);
    const R = image(4, 4, () => [0, 0, 255]);
    const D = new Framebuffer(4, 4);
    interleaveRowsInto(D, L, R);
    expect([0, 1, 2, 3].map((row) => unpackRGBA(D.get(1, row))[0])).toEqual([255, 0, 255, 0]);
    const E = new Framebuffer(4, 4);
    eyeRowsInto(E, D, 'right');
    expect([0, 1, 2, 3].map((row) => unpackRGBA(E.get(2, row))[2])).toEqual([0, 255, 0, 255]);
    const S = new Framebuffer(8, 4);
    sideBySideInto(S, R, L);
    expect(unpackRGBA(S.get(0, 0))[2]).toBe(255);
    expect(unpackRGBA(S.get(7, 3))[0]).toBe(255);
    expect(() => sideBySideInto(D, L, R)).toThrow(RangeError);
  });

  it('presenter keys go through the methods (shutter frames first), the link round trips', () => {
    const p = model.presenter!;
    let s = reduce(start, p.step(start, 1));
    expect(s.method).toBe('polarised');
    s = reduce(s, p.step(s, 1));
    expect(s.method).toBe('shutter');
    s = reduce(s, p.step(s, 1));
    expect(s.f).toBe(1);
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    expect(decodeParams(params, 'method=holo&f=x&leak=2').notices).toHaveLength(3);
    expect(reduce(s, p.reset(s))).toEqual(start);
  });
});
