// The local-operators widget's model: on the ramp (no edges across rows) the bilateral and Gaussian bases agree,
// at the grey card's lamp they differ (the halo); dodging gives one scale per pixel; the link round-trips.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { derive, greyBytes, model, params, reduce } from '../../src/widgets/tonemap-local/model';

const start = model.init(defaults(params));

describe('tonemap-local model', () => {
  it('shows four pictures for base/detail and three for dodging, on the working size', () => {
    const card = reduce(start, { type: 'set', values: { source: 'card' } });
    const v = derive(card);
    expect(v.pictures).toHaveLength(4);
    expect(v.pictures[0]!.pic.width).toBe(320);
    const d = derive(reduce(card, { type: 'set', values: { method: 'dodge' } }));
    expect(d.pictures).toHaveLength(3);
    expect(d.tex).toContain('s_m');
  });

  it('beside the lamp the Gaussian base leaves a large detail (a halo), the bilateral base does not', () => {
    // The grey card's lamp: centre (0.74 W, 0.42 H), radius 0.1 H; just outside it, to the left.
    const s = reduce(start, { type: 'set', values: { source: 'card', pu: 0.74 - 0.07, pv: 1 - 0.42 } });
    const v = derive(s);
    const dg = v.probe.detailGauss;
    const db = v.probe.detail;
    expect(Math.abs(dg)).toBeGreaterThan(Math.abs(db) + 0.3);
  });

  it('greyBytes maps lo to 0 and hi to 255', () => {
    const g = greyBytes([0, 0.5, 1], 0, 1);
    expect([g[0], g[4], g[8], g[11]]).toEqual([0, 128, 255, 255]);
  });

  it('round-trips its link and clamps', () => {
    const s = reduce(start, { type: 'set', values: { method: 'dodge', eps: 0.1, sigmaS: 6.5 } });
    const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(model.toParams(back)).toEqual(model.toParams(s));
    expect(reduce(s, { type: 'set', values: { sigmaS: 99 } }).sigmaS).toBe(16);
    expect(reduce(s, { type: 'set', values: { sigmaR: 0 } }).sigmaR).toBe(0.1);
  });
});
