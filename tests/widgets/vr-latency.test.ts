// The latency model: the sum and the lag with numbers, the error at the cursor against a direct computation
// of the sinusoidal head turn, the peaks falling with prediction, the accelerometer drift, the link.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, model, params, reduce, STEPS } from '../../src/widgets/vr-latency/model';

const start = model.init(defaults(params));

describe('vr-latency model', () => {
  it('5 + 17 + 11 = 33 ms; a ±30° turn at 0.5 Hz peaks at 94.2 °/s and lags 3.11°', () => {
    const v = derive(start);
    expect(v.latencyMs).toBe(33);
    expect(v.omegaPeak).toBeCloseTo(30 * Math.PI, 9);
    expect(v.lagPeak).toBeCloseTo(30 * Math.PI * 0.033, 9);
  });

  it('the error at the cursor: the frame on screen was sampled at ⌊(t − L)·fps⌋ / fps', () => {
    const s = reduce(start, { type: 'seek', to: 10 });
    const v = derive(s);
    const t = 0.25;
    const k = Math.floor((t - 0.033) * 90);
    const theta = (x: number): number => 30 * Math.sin(Math.PI * x);
    expect(v.now.sample).toBeCloseTo(k / 90, 12);
    expect(v.now.error).toBeCloseTo(theta(t) - theta(k / 90), 9);
    // With ω: the image is the sample pushed forward by ω·L (ω = dθ/dt = 30π cos(πt) °/s).
    const w = derive(reduce(s, { type: 'set', values: { pred: 'omega' } }));
    expect(w.now.shown).toBeCloseTo(theta(k / 90) + 30 * Math.PI * Math.cos((Math.PI * k) / 90) * 0.033, 9);
  });

  it('the peak error falls with prediction; at a high frame rate ω and α wins clearly', () => {
    const v = derive(
      reduce(start, { type: 'set', values: { fps: 240, track: 20, render: 30, display: 20 } }),
    );
    const [none, omega, both] = v.traces.map((t) => t.peak);
    expect(none).toBeGreaterThan(omega!);
    expect(omega).toBeGreaterThan(both!);
    // Without prediction the peak is about the lag plus a frame's hold: ω_max·(L + 1/fps).
    expect(none).toBeLessThanOrEqual(30 * Math.PI * (0.07 + 1 / 240) + 1e-6);
    expect(none).toBeGreaterThan(30 * Math.PI * 0.07 * 0.95);
  });

  it('the accelerometer drift after 10 s is ½·b·t² (within one step)', () => {
    const v = derive(reduce(start, { type: 'set', values: { bias: 0.1 } }));
    expect(v.drift.closed).toBeCloseTo(5, 12);
    expect(Math.abs(v.drift.integrated - 5)).toBeLessThan(0.01);
  });

  it('stepping, clamping and the link', () => {
    const p = model.presenter!;
    let s = reduce(start, p.step(start, 1));
    expect(s.k).toBe(11);
    s = reduce(s, { type: 'seek', to: 999 });
    expect(s.k).toBe(STEPS);
    expect(reduce(s, { type: 'set', values: { fps: 1e9 } }).fps).toBe(240);
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    expect(decodeParams(params, 'k=x&pred=magic&track=-').notices).toHaveLength(3);
    expect(reduce(s, p.reset(s))).toEqual(start);
  });
});
