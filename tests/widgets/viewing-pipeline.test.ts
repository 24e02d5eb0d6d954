// The pipeline widget's model: the stage cursor in the state, the table filling stage by stage, near-plane clipping.
import { describe, expect, it } from 'vitest';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import {
  COLS,
  derive,
  EYE,
  model,
  params,
  reduce,
  spaces,
  STAGES,
  TRIANGLE,
} from '../../src/widgets/viewing-pipeline/model';
import { msg } from '../../src/widgets/viewing-pipeline/messages';

const s0 = model.init(defaults(params));

describe('viewing-pipeline reducer', () => {
  it('seek clamps into the stages; the same stage gives the same state; fields are clamped', () => {
    expect(reduce(s0, { type: 'seek', to: 3 }).stage).toBe(3);
    expect(reduce(s0, { type: 'seek', to: 99 }).stage).toBe(STAGES.length - 1);
    expect(reduce(s0, { type: 'seek', to: Number.NaN }).stage).toBe(0);
    expect(reduce(s0, { type: 'seek', to: 0 })).toBe(s0);
    expect(reduce(s0, { type: 'set', key: 'tz', value: 9 }).tz).toBe(3.5);
    expect(reduce(s0, { type: 'set', key: 'rot', value: s0.rot })).toBe(s0);
  });

  it('presenter keys step the stages and Home goes back to the model space', () => {
    const p = model.presenter;
    if (p === undefined) throw new Error('no presenter');
    let s = s0;
    for (let i = 0; i < 10; i++) s = reduce(s, p.step(s, 1));
    expect(s.stage).toBe(7);
    expect(reduce(s, p.step(s, -1)).stage).toBe(6);
    expect(reduce(s, p.reset(s)).stage).toBe(0);
  });

  it('the link carries rot and tz, not the stage', () => {
    const s = reduce(reduce(s0, { type: 'set', key: 'rot', value: -45 }), { type: 'seek', to: 5 });
    const q = encodeParams(params, model.toParams(s));
    expect(q).toBe('rot=-45');
    expect(model.init(decodeParams(params, q).values)).toEqual({ ...s, stage: 0 });
  });
});

describe('viewing-pipeline derive', () => {
  it('without rotation and translation the world is the model, and the camera at (0, 1, 4) looks at the origin', () => {
    const sp = spaces({ rot: 0, tz: 0 });
    expect(sp.world.map((q) => q.slice(0, 3))).toEqual(TRIANGLE);
    // The origin is at distance |e| = √17 straight ahead: camera (0, 0, −√17).
    expect(sp.V[14]).toBeCloseTo(-Math.hypot(...EYE), 12);
  });

  it('the table fills row by row (one row per space, a column per vertex): stage 0 only the model row, the last all six', () => {
    const first = derive(s0);
    expect(first.rows.map((r) => r.name)).toEqual(COLS.map((c) => msg.t(c)));
    expect(first.rows[0]?.cells[0]).toBe('(-1, -0.5, 0, 1)'.replace(/-/g, '−'));
    expect(first.rows.slice(1).every((r) => r.cells.every((c) => c === '…'))).toBe(true);
    expect(first.currentRow).toBe(0);
    expect(first.lighting).toBe(false);
    const world = derive(reduce(s0, { type: 'seek', to: 1 }));
    expect(world.lighting).toBe(true);
    expect(world.currentRow).toBe(1);
    // The clipping stage (4) fills no new row: the clip row stays marked; raster (7) marks the screen row.
    expect(derive(reduce(s0, { type: 'seek', to: 4 })).currentRow).toBe(3);
    const last = derive(reduce(s0, { type: 'seek', to: STAGES.length - 1 }));
    expect(last.rows.every((r) => r.cells.every((c) => c !== '…'))).toBe(true);
    expect(last.currentRow).toBe(5);
    expect(last.showImage).toBe(true);
    expect(last.title).toContain('8');
  });

  it('pushed through the near plane, vertices are clipped: k in front give a polygon of k + 2 corners', () => {
    const v = derive({ ...s0, tz: 3.5, stage: 5 });
    expect(v.rows[4]?.cells).toContain(msg.t('clipped'));
    // A triangle crossing the plane keeps its k vertices in front and gains two on the plane.
    const behind = v.sp.ndc.filter((q) => q === null).length;
    expect(behind).toBeGreaterThan(0);
    expect(behind).toBeLessThan(3);
    expect(v.sp.clipped).toHaveLength(3 - behind + 2);
    // Each clipped vertex lies on the near plane: z_clip = −w_clip.
    for (const c of v.sp.clipped) expect((c[2] ?? 0) + (c[3] ?? 0)).toBeGreaterThanOrEqual(-1e-9);
    expect(v.polygon).not.toBe('');
  });
});
