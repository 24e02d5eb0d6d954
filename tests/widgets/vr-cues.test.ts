// The depth-cues model: motion-parallax shifts (near more than far, against the head, the same as projecting
// with the moved camera), the swing and its pause, the haze and blur columns per cue, one or two cameras, the
// presenter's walk through the cues, the link.
import { describe, expect, it } from 'vitest';
import { projectPoint } from '../../src/render/pipeline';
import { cueBallCentre, CUE_OBJECTS } from '../../src/render/cues';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { CUES, derive, FOCAL_PX, headCm, model, params, reduce } from '../../src/widgets/vr-cues/model';

const start = model.init(defaults(params));

describe('vr-cues model', () => {
  it('motion parallax: near shifts more than far, against the head, as the moved camera projects', () => {
    const s = reduce(start, { type: 'head', cm: 10 });
    const v = derive(s);
    const [near, , , farthest] = v.balls;
    expect(near!.shift).toBeCloseTo((-FOCAL_PX * 0.1) / 2, 9);
    expect(Math.abs(near!.shift)).toBeGreaterThan(4 * Math.abs(farthest!.shift));
    // The camera moved by 10 cm sees each ball's centre Δx pixels (of a 1080-row image) from where h = 0 sees it.
    const still = derive(reduce(start, { type: 'head', cm: 0 })).cameras[0]!;
    const moved = v.cameras[0]!;
    CUE_OBJECTS.forEach((o, i) => {
      const c = cueBallCentre(o, true);
      const a = projectPoint(still, c, 1920, 1080)!;
      const b = projectPoint(moved, c, 1920, 1080)!;
      expect(b[0] - a[0]).toBeCloseTo(v.balls[i]!.shift, 3);
    });
    expect(v.texMotion).toContain('-57.9');
    // Off: the head stays at 0, nothing shifts.
    const off = derive(reduce(s, { type: 'set', values: { motion: false } }));
    expect(off.head).toBe(0);
    expect(off.balls.every((b) => b.shift === 0)).toBe(true);
  });

  it('the swing moves the head without touching the link; pausing keeps where it was', () => {
    let s = reduce(start, { type: 'play', on: true });
    expect(s.playing).toBe(true);
    s = reduce(s, { type: 'tick', t: 0.5 }); // sin(π/2): the full swing
    expect(s.osc).toBe(10);
    expect(headCm(s)).toBe(10);
    expect(model.toParams(s)).toEqual(model.toParams(start));
    const same = reduce(s, { type: 'tick', t: 0.5 });
    expect(same).toBe(s);
    s = reduce(s, { type: 'tick', t: 1 / 6 }); // sin(π/6) = 0.5
    expect(s.osc).toBe(5);
    const paused = reduce(s, { type: 'play', on: false });
    expect(paused.playing).toBe(false);
    expect(paused.head).toBe(5);
    expect(reduce(paused, { type: 'tick', t: 0.3 })).toBe(paused);
    // Dragging stops the swing; switching motion parallax off too.
    expect(reduce(s, { type: 'head', cm: -3.3 })).toMatchObject({ playing: false, head: -3.5 });
    expect(reduce(s, { type: 'set', values: { motion: false } }).playing).toBe(false);
  });

  it('haze, blur and stereo follow their switches; the farthest ball is the haziest', () => {
    const v = derive(start);
    expect(v.balls.map((b) => b.coc)).toEqual([null, null, null, null]);
    expect(v.balls[3]!.haze).toBeCloseTo(1 - Math.exp(-0.12 * 10), 12);
    expect(v.balls[0]!.haze).toBeLessThan(v.balls[3]!.haze);
    expect(v.cameras).toHaveLength(1);
    const f = derive(reduce(start, { type: 'set', values: { focus: true, aerial: false, stereo: true } }));
    expect(f.balls.every((b) => b.haze === 0)).toBe(true);
    // Focused at 3 m with A = 60 mm: the middle ball (3 m) is sharp, the near one f·A·|1/2 − 1/3| px.
    expect(f.balls[1]!.coc).toBe(0);
    expect(f.balls[0]!.coc).toBeCloseTo(FOCAL_PX * 0.06 * (1 / 2 - 1 / 3), 9);
    // The eye: 0.004 · 0.017 · 1 / (2 · 2.983) m = 11.4 µm.
    expect(f.texRetina).toContain('= {11.4}');
    expect(f.cameras).toHaveLength(2);
    expect(f.say).toMatch(/anaglyph/i);
  });

  it('presenter → switches the next cue on, ← the last one off; the link round trips', () => {
    const p = model.presenter!;
    const s = reduce(start, p.step(start, 1));
    expect(s.stereo).toBe(true);
    const t = reduce(s, p.step(s, -1));
    expect(t.focus).toBe(false);
    expect(t.shadows).toBe(false);
    const allOff = CUES.reduce((a, c) => reduce(a, { type: 'set', values: { [c]: false } }), start);
    expect(derive(allOff).say).toMatch(/^(Ein|On): (keiner|none)\./);
    const q = encodeParams(params, model.toParams(s));
    expect(model.init(decodeParams(params, q).values)).toEqual(s);
    expect(decodeParams(params, 'head=x&beta=9&stereo=2').notices).toHaveLength(3);
  });
});
