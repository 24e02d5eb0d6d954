// The global-against-local model: the contrast numbers against core's measure computed here, kept = out / in.
import { describe, expect, it } from 'vitest';
import { downscaleHdr, localContrast, logLuminance } from '../../src/core';
import { rampImage } from '../../src/render/hdrsources';
import { defaults } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/tonemap-compare/model';

describe('tonemap-compare model', () => {
  it('the input row is the measure of the source; kept is output over input', () => {
    const s = reduce(model.init(defaults(params)), { type: 'set', values: { source: 'ramp', radius: 3 } });
    const v = derive(s);
    const img = downscaleHdr(rampImage(), 320);
    const cIn = localContrast(logLuminance(img.data), img.width, img.height, 3);
    expect(v.rows[0]!.contrast).toBeCloseTo(cIn, 6);
    for (const r of v.rows.slice(1)) {
      expect(r.kept).toBeCloseTo(r.contrast / cIn, 9);
      expect(r.ms).toBeGreaterThanOrEqual(0);
    }
    expect(v.global.width).toBe(img.width);
  });
});
