// The global-operators widget's model: Reinhard at the probe by hand, the curve through the probe, luminance mode
// keeping the hue where per channel shifts it, the link and the presenter's operator steps.
import { describe, expect, it } from 'vitest';
import { setLang } from '../../src/services/i18n';
import { logAverageLuminance, srgbEncode } from '../../src/core';
import { rampImage } from '../../src/render/hdrsources';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce } from '../../src/widgets/tonemap-global/model';

const start = model.init(defaults(params));
const ramp = reduce(start, { type: 'set', values: { source: 'ramp' } });

describe('tonemap-global model', () => {
  it('Reinhard at the probe: Lm = a·L/L̄, Ld = Lm/(1 + Lm), V = sRGB(Ld) (L̄ of the ramp computed here)', () => {
    const avg = logAverageLuminance(rampImage().data);
    for (const [pu, key] of [
      [0.1, 0.18],
      [0.5, 0.18],
      [0.9, 0.5],
    ] as const) {
      const s = reduce(ramp, { type: 'set', values: { pu, pv: 0.9, key } });
      const v = derive(s);
      const x = Math.floor(pu * 384);
      const L = Math.pow(10, -3 + (6 * (x + 0.5)) / 384);
      const Lm = (key * L) / avg;
      expect(v.probe.Ld).toBeCloseTo(Lm / (1 + Lm), 5);
      expect(v.probe.V).toBeCloseTo(srgbEncode(Lm / (1 + Lm)), 5);
      expect(v.texOp).toContain('L_m');
    }
  });

  it('the probe sits on the plotted curve', () => {
    for (const op of ['clamp', 'drago', 'reinhard', 'reinhardWhite', 'aces'] as const) {
      const v = derive(reduce(ramp, { type: 'set', values: { op, pu: 0.62, pv: 0.8, ev: 1 } }));
      const main = v.curve.lines[1]!.points;
      const p = v.curve.probe!;
      const j = main.findIndex((q) => q[0] >= p[0]);
      const [a, b] = [main[j - 1]!, main[j]!];
      const y = a[1] + ((b[1] - a[1]) * (p[0] - a[0])) / (b[0] - a[0]);
      expect(Math.abs(y - p[1])).toBeLessThan(0.01);
    }
  });

  it('on luminance the orange of the ramp keeps its hue; per channel it drifts towards yellow in the highlights', () => {
    const v = derive(reduce(ramp, { type: 'set', values: { op: 'reinhard', pu: 0.62, pv: 0.2, key: 0.18 } }));
    const [input, lum, chan] = v.rows;
    expect(lum!.hue).toBeCloseTo(input!.hue, 1);
    expect(chan!.hue).toBeGreaterThan(input!.hue + 5);
    expect(chan!.sat).toBeLessThan(input!.sat);
    // The probe sentence marks L_{d} (shown as <sub>, spoken "L d"; #21.6).
    setLang('en');
    const said = derive(
      reduce(ramp, { type: 'set', values: { op: 'reinhard', pu: 0.62, pv: 0.2, key: 0.18 } }),
    ).say;
    expect(said).toMatch(/ becomes L_\{d\} = [\d.]+, /);
  });

  it('round-trips its link, clamps, and the presenter steps through the operators', () => {
    const s = reduce(ramp, {
      type: 'set',
      values: { op: 'drago', bias: 0.7, encoding: 'gamma', gamma: 2.4 },
    });
    const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(model.toParams(back)).toEqual(model.toParams(s));
    expect(reduce(s, { type: 'set', values: { bias: 5 } }).bias).toBe(0.99);
    expect(reduce(s, { type: 'set', values: { key: -1 } }).key).toBe(0.01);
    const next = reduce(s, model.presenter!.step(s, 1));
    expect(next.op).toBe('reinhard');
    expect(reduce(s, model.presenter!.step(s, -1)).op).toBe('clamp');
    expect(reduce(next, model.presenter!.reset(next)).op).toBe('reinhard');
  });
});
