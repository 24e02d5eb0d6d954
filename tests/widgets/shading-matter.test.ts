// The light-meeting-matter model: the light's drag, the presets and the presenter's cycle, Snell's angle and the
// shares against closed forms, the probe's raw and normalised factors, and too much light refused in words.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  derive,
  lightPos,
  model,
  params,
  presetOf,
  PRESETS,
  reduce,
} from '../../src/widgets/shading-matter/model';
import { msg } from '../../src/widgets/shading-matter/messages';

const s0 = model.init(defaults(params));

describe('shading-matter reducer', () => {
  it('the light dragged to (x, y) sets the angle from the normal; it is clamped to ±85°', () => {
    expect(reduce(s0, { type: 'light', x: -1, y: 1 }).angle).toBe(45);
    expect(reduce(s0, { type: 'light', x: 2, y: 2 }).angle).toBe(-45);
    expect(reduce(s0, { type: 'light', x: -1, y: -0.2 }).angle).toBe(85);
  });

  it('a preset sets the three shares; the presenter walks the presets in order and wraps', () => {
    const glass = reduce(s0, { type: 'preset', name: 'glass' });
    expect([glass.refl, glass.scat, glass.trans]).toEqual([...PRESETS.glass]);
    expect(presetOf(glass)).toBe('glass');
    expect(presetOf(s0)).toBeNull();
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    const names: (string | null)[] = [];
    let s = s0;
    for (let i = 0; i < 6; i++) {
      s = reduce(s, p.step(s, 1));
      names.push(presetOf(s));
    }
    expect(names).toEqual(['mirror', 'chalk', 'glass', 'tinted', 'velvet', 'mirror']);
    expect(presetOf(reduce(s, p.step(s, -1)))).toBe('velvet');
  });

  it('the link round-trips; a hostile value falls back to the default with a notice', () => {
    const s = reduce(s0, { type: 'preset', name: 'chalk' });
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
    const bad = decodeParams(params, 'refl=%3Cimg%20onerror%3D1%3E&angle=NaN');
    expect(model.init(bad.values)).toEqual(s0);
    expect(bad.notices.length).toBeGreaterThan(0);
  });
});

describe('shading-matter derive', () => {
  it('Snell at 35° into n = 1.5: sin θt = sin 35° / 1.5, θt ≈ 22.48°; the mirror angle equals the incoming one', () => {
    const v = derive(s0);
    expect(v.thetaT).toBeCloseTo((Math.asin(Math.sin((35 * Math.PI) / 180) / 1.5) * 180) / Math.PI, 9);
    expect(v.thetaT).toBeCloseTo(22.48, 2);
    // The mirror keeps the tangential part and flips the normal part.
    expect(v.reflectedDir[0]).toBeCloseTo(v.incoming[0], 12);
    expect(v.reflectedDir[1]).toBeCloseTo(-v.incoming[1], 12);
    expect(v.shares.absorbed).toBeCloseTo(0.2, 12);
    expect(v.texEnergy).toContain('{0.2}');
  });

  it('the probe p = (0, 0, r): raw n · l = r (L_z − r), normalised (L_z − r) / |L − p|', () => {
    const s = reduce(reduce(s0, { type: 'set', key: 'radius', value: 1.5 }), {
      type: 'set',
      key: 'dist',
      value: 6,
    });
    const L = lightPos(6);
    const l = [L[0], L[1], L[2] - 1.5];
    const v = derive(s);
    expect(v.probe.raw).toBeCloseTo(1.5 * (L[2] - 1.5), 12);
    expect(v.probe.cos).toBeCloseTo((L[2] - 1.5) / Math.hypot(l[0] ?? 0, l[1] ?? 0, l[2] ?? 0), 12);
    expect(v.probe.cos).toBeLessThanOrEqual(1);
  });

  it('more than all of the light is refused with a sentence in the current language', () => {
    const s = reduce(reduce(s0, { type: 'set', key: 'refl', value: 0.6 }), {
      type: 'set',
      key: 'scat',
      value: 0.6,
    });
    expect(() => derive(s)).toThrow(RangeError);
    expect(() => derive(s)).toThrow(msg.t('tooMuch', { sum: '140 %' }));
  });
});
