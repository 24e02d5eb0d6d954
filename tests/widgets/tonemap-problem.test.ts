// The dynamic-range widget's model: the probe's numbers on the ramp against its closed form, the clipped share
// against the count of ramp columns, the link, clamping, and a loaded or broken .hdr or .exr file.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { srgbEncode, writeRGBE } from '../../src/core';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { fileAction, isExrFile } from '../../src/widgets/kit/hdr';
import { derive, model, params, reduce } from '../../src/widgets/tonemap-problem/model';
import { COMPRESSION, FLOAT, writeEXR } from '../exr-writer';

const start = model.init(defaults(params));
const ramp = reduce(start, { type: 'set', values: { source: 'ramp' } });

describe('tonemap-problem model', () => {
  it('the probe on the ramp: L = 10^(−3 + 6 (x + ½)/384), V = sRGB(min(1, kL))', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -6, max: 6, noNaN: true }),
        (u, ev) => {
          const s = reduce(ramp, { type: 'set', values: { pu: u, pv: 0.9, ev } });
          const v = derive(s);
          const x = Math.min(383, Math.floor(s.pu * 384));
          const L = Math.pow(10, -3 + (6 * (x + 0.5)) / 384);
          expect(v.probe.x).toBe(x);
          expect(v.probe.L / L).toBeCloseTo(1, 5);
          const k = Math.pow(2, s.ev);
          expect(v.probe.d).toBeCloseTo(srgbEncode(Math.min(1, k * L)), 5);
          expect(v.probe.byte).toBe(Math.round(255 * v.probe.d));
        },
      ),
      { seed: 5, numRuns: 40 },
    );
  });

  it('the clipped share is the share of ramp columns with k·L ≥ 1, and moves with the exposure', () => {
    for (const ev of [-3, 0, 2.5, 6]) {
      const v = derive(reduce(ramp, { type: 'set', values: { ev } }));
      const k = Math.pow(2, ev);
      let cols = 0;
      for (let x = 0; x < 384; x++) if (k * Math.pow(10, -3 + (6 * (x + 0.5)) / 384) >= 1) cols++;
      expect(v.clipped).toBeCloseTo(cols / 384, 6);
    }
    expect(derive(reduce(ramp, { type: 'set', values: { ev: 4 } })).clipped).toBeGreaterThan(
      derive(ramp).clipped,
    );
  });

  it('round-trips its link and clamps hostile values', () => {
    const s = reduce(ramp, { type: 'set', values: { ev: 3.3, pu: 0.25, pv: 0.75, sun: 2 } });
    const q = encodeParams(params, model.toParams(s));
    const back = model.init(decodeParams(params, q).values);
    expect(model.toParams(back)).toEqual(model.toParams(s));
    const bad = decodeParams(params, 'ev=1e9&pu=-4&source=<script>&sun=NaN');
    const b = model.init(bad.values);
    expect(b.ev).toBe(12);
    expect(b.pu).toBe(0);
    expect(b.source).toBe('room');
    expect(bad.notices.length).toBeGreaterThan(0);
    expect(reduce(s, { type: 'set', values: { ev: Number.NaN } }).ev).toBe(0);
    expect(reduce(s, { type: 'set', values: { ev: 3.3 } })).toBe(s);
  });

  it('a link asking for a file shows the room with a note; choosing "file" without one keeps the source', () => {
    const s = model.init({ ...defaults(params), source: 'file' });
    expect(s.source).toBe('room');
    expect(s.fileNote).not.toBe('');
    const t = reduce(ramp, { type: 'set', values: { source: 'file' } });
    expect(t.source).toBe('ramp');
  });

  it('loads a .hdr file, and keeps the previous image when a file is broken', () => {
    const w = 16;
    const h = 8;
    const data = new Float32Array(w * h * 3).map((_, i) => (i % 5) * 10 + 0.5);
    const file = writeRGBE({ width: w, height: h, data });
    const s = reduce(start, { type: 'file', name: 'test.hdr', bytes: file });
    expect(s.source).toBe('file');
    expect(s.fileFailed).toBe(false);
    expect(derive(s).picture.width).toBe(16);
    const broken = reduce(s, { type: 'file', name: 'broken.hdr', bytes: file.subarray(0, 60) });
    expect(broken.fileFailed).toBe(true);
    expect(broken.fileNote).toMatch(/broken\.hdr/);
    expect(broken.file).toBe(s.file);
    expect(derive(broken).picture.width).toBe(16);
    const junk = reduce(s, { type: 'file', name: 'x.exr', bytes: new Uint8Array([1, 2, 3]) });
    expect(junk.fileNote).toMatch(/RADIANCE/);
  });

  it('scales a file larger than 2048 × 2048 down, with a message', () => {
    const w = 2100;
    const h = 10;
    const data = new Float32Array(w * h * 3).fill(1);
    const s = reduce(start, {
      type: 'file',
      name: 'wide.hdr',
      bytes: writeRGBE({ width: w, height: h, data }),
    });
    expect(s.file?.img.width).toBe(2048);
    expect(s.fileNote).toMatch(/2100/);
  });

  it('loads an .exr file (decoded before the reducer), scales a wide one down, and keeps the image for a broken one', async () => {
    const exr = (width: number, height: number): Uint8Array => {
      const v = Array.from({ length: width * height }, (_, i) => (i % width < width / 2 ? 0.01 : 4));
      return writeEXR({
        width,
        height,
        channels: { R: v, G: v, B: v },
        type: FLOAT,
        compression: COMPRESSION.ZIP,
      });
    };
    const file = exr(16, 8);
    expect(isExrFile('steps.bin', file) && isExrFile('x.EXR', new Uint8Array(0))).toBe(true);
    expect(isExrFile('x.hdr', new Uint8Array([0x76, 0x2f, 0x31]))).toBe(false);
    const reading = reduce(start, { type: 'reading', name: 'steps.exr' });
    expect(reading.fileNote).toBe('„steps.exr“ wird gelesen …');
    expect(reading.source).toBe(start.source);
    const a = await fileAction('steps.exr', file);
    expect(a.type).toBe('decoded');
    const s = reduce(start, a);
    expect(s.source).toBe('file');
    expect(s.fileNote).toBe('„steps.exr“ geladen: 16 × 8 Pixel.');
    expect(Array.from(s.file?.img.data.subarray(45, 48) ?? [])).toEqual([4, 4, 4]);
    const wide = reduce(s, await fileAction('wide.exr', exr(2100, 20)));
    expect(wide.file?.img.width).toBe(2048);
    expect(wide.fileNote).toMatch(/2100/);
    const broken = reduce(s, await fileAction('broken.exr', file.subarray(0, file.length - 9)));
    expect(broken.fileFailed).toBe(true);
    expect(broken.fileNote).toMatch(
      /^„broken\.exr“ ließ sich nicht lesen: .*truncated.*Das vorige Bild bleibt\.$/,
    );
    expect(broken.file).toBe(s.file);
    // A name ending in .exr without the magic number goes to the EXR reader, which says so.
    const junk = reduce(s, await fileAction('x.exr', new Uint8Array([1, 2, 3])));
    expect(junk.fileNote).toMatch(/not an OpenEXR file/);
    expect((await fileAction('x.hdr', new Uint8Array([1, 2, 3]))).type).toBe('file');
  });
});
