// The pipeline's blending modes, depth writes and fragment lists, and the transparency strategies rendered
// through it, against the core's per-pixel strategies applied to the collected fragments and against a
// per-pixel nearest-fragment search.
import { describe, expect, it } from 'vitest';
import {
  blendOver,
  compositeExact,
  compositeOpaqueThenBlend,
  compositePainter,
  compositePeeled,
  compositeWeighted,
  perspective,
  translate3,
  type RGB,
} from '../../src/core';
import { FragmentLists } from '../../src/render/fragments';
import { Framebuffer, packColor, unpackRGBA } from '../../src/render/framebuffer';
import { makeCamera, render, type Mesh } from '../../src/render/pipeline';
import {
  backToFront,
  rmsDifference,
  sceneShade,
  TransparencyRenderer,
  transparencyCamera,
  transparencyScene,
  transparentIndex,
  VIEWS,
  type SceneLayout,
  type Strategy,
  type StrategyOptions,
  type ViewPreset,
} from '../../src/render/transparency';

const W = 96;
const H = 72;
const BG: [number, number, number] = [0.95, 0.95, 0.97];
const BGC: RGB = { r: BG[0], g: BG[1], b: BG[2] };

function setup(layout: SceneLayout, view: ViewPreset, alpha = 0.5) {
  const objects = transparencyScene(layout, alpha);
  const { camera, eye } = transparencyCamera(view, W, H);
  const opts: StrategyOptions = {
    background: BG,
    order: [transparentIndex(0), transparentIndex(1), transparentIndex(2)],
    layers: 8,
    eye,
    shade: sceneShade,
  };
  const tr = new TransparencyRenderer(W, H);
  const ref = new Framebuffer(W, H);
  const needed = tr.reference(ref, objects, camera, opts);
  return { objects, camera, eye, opts, tr, ref, needed };
}

function image(s: ReturnType<typeof setup>, strategy: Strategy, layers = s.opts.layers): Framebuffer {
  const fb = new Framebuffer(W, H);
  s.tr.render(fb, strategy, s.objects, s.camera, { ...s.opts, layers });
  return fb;
}

/** The largest channel difference between a framebuffer and a per-pixel colour function. */
function maxDiff(fb: Framebuffer, want: (p: number) => RGB): number {
  let worst = 0;
  for (let p = 0; p < W * H; p++) {
    const [r, g, b] = unpackRGBA(fb.color[p] ?? 0);
    const [wr, wg, wb] = unpackRGBA(packColor(want(p).r, want(p).g, want(p).b));
    worst = Math.max(worst, Math.abs(r - wr), Math.abs(g - wg), Math.abs(b - wb));
  }
  return worst;
}

describe('pipeline: blend modes, depth write, fragment lists', () => {
  const quad: Mesh = {
    positions: Float32Array.from([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]),
    indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
  };
  const camera = makeCamera([0, 0, 3], [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, 1, 0.5, 10));

  it("'over' with straight alpha gives P = (1 − α)·B + α·O at a covered pixel", () => {
    const fb = new Framebuffer(16, 16);
    fb.clear(packColor(1, 1, 1));
    render(fb, quad, translate3(0, 0, 0), camera, { color: [0.2, 0.4, 1], blend: 'over', alpha: 0.25 });
    const want = blendOver({ r: 1, g: 1, b: 1 }, { r: 0.2, g: 0.4, b: 1 }, 0.25);
    const [r, g, b] = unpackRGBA(fb.get(8, 8));
    expect(Math.abs(r - want.r * 255)).toBeLessThanOrEqual(1);
    expect(Math.abs(g - want.g * 255)).toBeLessThanOrEqual(1);
    expect(Math.abs(b - want.b * 255)).toBeLessThanOrEqual(1);
  });

  it('depth write off leaves the depth buffer as it was; on writes it; the fast path is the same picture', () => {
    const a = new Framebuffer(16, 16);
    const b = new Framebuffer(16, 16);
    render(a, quad, translate3(0, 0, 0), camera, { color: [0.5, 0.5, 0.5], depthWrite: false });
    expect(a.depth.every((d) => d === Infinity)).toBe(true);
    render(a, quad, translate3(0, 0, 0), camera, { color: [0.5, 0.5, 0.5], depthWrite: true });
    render(b, quad, translate3(0, 0, 0), camera, { color: [0.5, 0.5, 0.5] });
    expect(Array.from(a.depth)).toEqual(Array.from(b.depth));
    expect(Array.from(a.color)).toEqual(Array.from(b.color));
  });

  it('fragment lists hold one fragment per covered pixel and leave colour and depth untouched', () => {
    const fb = new Framebuffer(16, 16);
    const lists = new FragmentLists(16, 16, 4);
    render(fb, quad, translate3(0, 0, 0), camera, { fragments: lists, alpha: 0.5, object: 3 });
    render(fb, quad, translate3(0, 0, -1), camera, { fragments: lists, alpha: 0.5, object: 4 });
    expect(fb.color.every((c) => c === 0)).toBe(true);
    const f = lists.at(8 * 16 + 8);
    expect(f.map((x) => x.object)).toEqual([3, 4]);
    expect(f[0]!.depth).toBeLessThan(f[1]!.depth);
    expect(lists.count).toBeGreaterThan(16);
  });

  it('the z-buffer result equals a per-pixel nearest-fragment search over every fragment', () => {
    const s = setup('pierce', 'front');
    const fb = new Framebuffer(W, H);
    fb.clear(packColor(...BG));
    for (const ob of s.objects)
      render(fb, ob.mesh, ob.model, s.camera, { cull: ob.cull, color: ob.color, shade: sceneShade });
    expect(
      maxDiff(fb, (p) => {
        let best = null as null | { d: number; c: RGB };
        for (const f of s.tr.lists.at(p))
          if (best === null || f.depth < best.d) best = { d: f.depth, c: f.color };
        return best === null ? BGC : best.c;
      }),
    ).toBeLessThanOrEqual(1);
  });
});

describe('the strategies against the core on the same fragments', () => {
  for (const view of VIEWS) {
    it(`view ${view}: exact, sorted, unsorted, painter, peeling and WBOIT as the core composites them`, () => {
      const s = setup('pierce', view);
      const at = (p: number) => s.tr.lists.at(p);
      expect(maxDiff(s.ref, (p) => compositeExact(BGC, at(p)))).toBeLessThanOrEqual(1);
      const transparent = [2, 3, 4];
      const sorted = backToFront(s.objects, transparent, s.eye);
      expect(
        maxDiff(image(s, 'sorted'), (p) => compositeOpaqueThenBlend(BGC, at(p), sorted)),
      ).toBeLessThanOrEqual(3);
      expect(
        maxDiff(image(s, 'unsorted'), (p) => compositeOpaqueThenBlend(BGC, at(p), s.opts.order)),
      ).toBeLessThanOrEqual(3);
      const all = backToFront(s.objects, [0, 1, 2, 3, 4], s.eye);
      expect(maxDiff(image(s, 'painter'), (p) => compositePainter(BGC, at(p), all))).toBeLessThanOrEqual(3);
      for (const k of [1, 2, 8])
        expect(maxDiff(image(s, 'peeling', k), (p) => compositePeeled(BGC, at(p), k))).toBeLessThanOrEqual(3);
      expect(maxDiff(image(s, 'wboit'), (p) => compositeWeighted(BGC, at(p)))).toBeLessThanOrEqual(3);
    });
  }
});

describe('the errors against the exact reference', () => {
  it('pierce: unsorted > sorted > peeling with enough layers ≈ 0', () => {
    for (const view of VIEWS) {
      const s = setup('pierce', view);
      const e = (st: Strategy, k?: number) => rmsDifference(image(s, st, k), s.ref);
      expect(s.needed).toBeGreaterThanOrEqual(2);
      const peel = e('peeling', s.needed);
      expect(peel).toBeLessThan(0.6);
      expect(e('sorted')).toBeGreaterThan(peel + 0.5);
      expect(e('unsorted')).toBeGreaterThan(e('sorted'));
      // Fewer layers than the scene needs lose the deepest ones.
      expect(e('peeling', 1)).toBeGreaterThan(peel);
    }
  });
  it('apart: sorted equals the reference (up to 8-bit rounding), so does WBOIT with one layer; painter fails on the floor', () => {
    let single = 0;
    for (const view of VIEWS) {
      const s = setup('apart', view);
      expect(rmsDifference(image(s, 'sorted'), s.ref)).toBeLessThan(0.6);
      expect(rmsDifference(image(s, 'painter'), s.ref)).toBeGreaterThan(2);
      // One transparent layer per pixel (the views from the side and from above): WBOIT is "over" there.
      if (s.needed === 1) {
        single++;
        expect(rmsDifference(image(s, 'wboit'), s.ref)).toBeLessThan(0.6);
      }
    }
    expect(single).toBeGreaterThan(0);
  });
  it('rmsDifference: hand-worked, and the difference image', () => {
    const a = new Framebuffer(2, 1);
    const b = new Framebuffer(2, 1);
    a.clear(packColor(0, 0, 0));
    b.clear(packColor(0, 0, 0));
    b.color[1] = packColor(12 / 255, 0, 0);
    const d = new Framebuffer(2, 1);
    // One channel of six differs by 12: sqrt(144 / 6).
    expect(rmsDifference(a, b, d)).toBeCloseTo(Math.sqrt(24), 12);
    expect(unpackRGBA(d.color[1] ?? 0)[0]).toBe(48);
    expect(unpackRGBA(d.color[0] ?? 0)[0]).toBe(0);
  });
});
