// Occlusion with transparency through the pipeline: a small scene of opaque and transparent objects and the
// strategies that draw it —
//   'painter'   every object sorted back to front by its centre's distance from the eye, no depth test
//   'sorted'    the z-buffer for the opaque objects, then the transparent ones back to front, "over", depth
//               writes off (the lecture's recommendation)
//   'unsorted'  the same in the submission order ("fast but bad")
//   'peeling'   the opaque z-buffer, then k passes over the transparent objects, each keeping the nearest
//               fragment strictly behind the last layer (peel test, depth writes on), composited front to
//               back with the "under" operator (C += T·α·c, T *= 1 − α), the opaque colour last
//   'wboit'     the opaque z-buffer, then one accumulation pass (core wboitWeight) and the resolve
// and the exact reference: every fragment of every object collected per pixel (FragmentLists), sorted far to
// near and composited "over" in floating point. All scratch is made once per renderer (one per image size).
import type { ReadonlyMat4, ReadonlyVec3 } from 'gl-matrix';
import { compose3, perspective, rotate3, scale3, translate3 } from '../core';
import type { Cull } from './clipstage';
import { FragmentLists, WeightedBuffers } from './fragments';
import { Framebuffer, LITTLE_ENDIAN, packColor } from './framebuffer';
import { cube, icosphere, plane } from './meshes';
import { makeCamera, render, type Camera, type Mesh, type RenderOptions, type ShadeHook } from './pipeline';

export const STRATEGIES = ['painter', 'sorted', 'unsorted', 'peeling', 'wboit'] as const;
export type Strategy = (typeof STRATEGIES)[number];

export interface SceneObject {
  mesh: Mesh;
  model: ReadonlyMat4;
  color: readonly [number, number, number];
  /** 1 for an opaque object. */
  alpha: number;
  cull: Cull;
}

export interface StrategyOptions {
  /** The straight background colour, [0, 1]. */
  background: readonly [number, number, number];
  /** The transparent objects' submission order (indices into the objects), for 'unsorted'. */
  order: readonly number[];
  /** Depth peeling's passes. */
  layers: number;
  /** The eye, for the painter's and the sorted order. */
  eye: ReadonlyVec3;
  shade?: ShadeHook;
}

/** Indices back to front: the larger distance of the model's origin from the eye first (stable on ties). */
export function backToFront(
  objects: readonly SceneObject[],
  indices: readonly number[],
  eye: ReadonlyVec3,
): number[] {
  const dist = (i: number): number => {
    const m = (objects[i] as SceneObject).model;
    return Math.hypot((m[12] ?? 0) - eye[0], (m[13] ?? 0) - eye[1], (m[14] ?? 0) - eye[2]);
  };
  return [...indices].sort((a, b) => dist(b) - dist(a) || a - b);
}

const byte = (p: number, k: number): number =>
  LITTLE_ENDIAN ? (p >>> (8 * k)) & 255 : (p >>> (24 - 8 * k)) & 255;

type DrawMode = 'painter' | 'over' | 'peel' | 'weighted' | 'collect';
/** The options handed to the pipeline, rewritten for every draw (no object per draw). */
const DRAW: RenderOptions = {};

/** Pixel p becomes the premultiplied colour (r, g, b) over what it holds, seen through transmittance t. */
function overOpaque(color: Uint32Array, p: number, r: number, g: number, b: number, t: number): void {
  const c = color[p] as number;
  color[p] = packColor(r + (t * byte(c, 0)) / 255, g + (t * byte(c, 1)) / 255, b + (t * byte(c, 2)) / 255);
}

export class TransparencyRenderer {
  readonly width: number;
  readonly height: number;
  /** The exact reference's fragments (kept after reference(): a probe can read a pixel's list). */
  readonly lists: FragmentLists;
  private readonly layer: Framebuffer;
  private readonly prev: Float32Array;
  private readonly weighted: WeightedBuffers;
  /** Peeling's front-to-back sums: premultiplied colour and transmittance per pixel. */
  private readonly sum: Float32Array;
  private readonly trans: Float32Array;
  private sortIdx = new Int32Array(16);
  /** Passes the last 'peeling' render found a fragment in. */
  peeledLayers = 0;

  constructor(width: number, height: number) {
    this.width = width;
    this.height = height;
    const n = width * height;
    this.lists = new FragmentLists(width, height, 2 * n);
    this.layer = new Framebuffer(width, height);
    this.prev = new Float32Array(n);
    this.weighted = new WeightedBuffers(width, height);
    this.sum = new Float32Array(3 * n);
    this.trans = new Float32Array(n);
  }

  private clear(fb: Framebuffer, o: StrategyOptions): void {
    if (fb.width !== this.width || fb.height !== this.height)
      throw new RangeError(`the framebuffer must be ${this.width}×${this.height}`);
    fb.clear(packColor(o.background[0], o.background[1], o.background[2]));
  }

  /**
   * One object through the general fragment stage: 'painter' (no depth test, opaque or "over"), 'over' (depth
   * tested, not written), 'peel' (the nearest fragment behind the last layer, its opacity in the alpha byte),
   * 'weighted' (WBOIT accumulation), 'collect' (into the fragment lists, no test, as object `id`).
   */
  private draw(
    fb: Framebuffer,
    ob: SceneObject,
    camera: Camera,
    o: StrategyOptions,
    mode: DrawMode,
    id = 0,
  ): void {
    const d = DRAW;
    d.cull = ob.cull;
    d.color = ob.color;
    d.shade = o.shade;
    d.alpha = Math.min(1, ob.alpha);
    d.blend = mode === 'over' || (mode === 'painter' && ob.alpha < 1) ? 'over' : 'opaque';
    d.depthTest = mode !== 'painter' && mode !== 'collect';
    d.depthWrite = mode === 'painter' || mode === 'peel';
    d.peel = mode === 'peel' ? this.prev : undefined;
    d.fragments = mode === 'collect' ? this.lists : undefined;
    d.weighted = mode === 'weighted' ? this.weighted : undefined;
    d.object = id;
    render(fb, ob.mesh, ob.model, camera, d);
  }

  /** One object as if opaque, through the pipeline's fast path (the z-buffer): the baseline of the timings. */
  renderOpaque(fb: Framebuffer, ob: SceneObject, camera: Camera, shade?: ShadeHook): void {
    render(fb, ob.mesh, ob.model, camera, { cull: ob.cull, color: ob.color, shade });
  }

  /** The opaque objects through the fast path (the z-buffer), in list order; returns the transparent ones. */
  private opaquePass(
    fb: Framebuffer,
    objects: readonly SceneObject[],
    camera: Camera,
    o: StrategyOptions,
  ): number[] {
    const transparent: number[] = [];
    objects.forEach((ob, i) => {
      if (ob.alpha >= 1)
        render(fb, ob.mesh, ob.model, camera, { cull: ob.cull, color: ob.color, shade: o.shade });
      else transparent.push(i);
    });
    return transparent;
  }

  /** Draws the scene with one strategy into `fb` (cleared to the background first). */
  render(
    fb: Framebuffer,
    strategy: Strategy,
    objects: readonly SceneObject[],
    camera: Camera,
    o: StrategyOptions,
  ): void {
    this.clear(fb, o);
    if (strategy === 'painter') {
      for (const i of backToFront(
        objects,
        objects.map((_, k) => k),
        o.eye,
      )) {
        const ob = objects[i] as SceneObject;
        this.draw(fb, ob, camera, o, 'painter');
      }
      return;
    }
    const transparent = this.opaquePass(fb, objects, camera, o);
    if (strategy === 'sorted' || strategy === 'unsorted') {
      const order =
        strategy === 'sorted'
          ? backToFront(objects, transparent, o.eye)
          : [
              ...o.order.filter((i) => transparent.includes(i)),
              ...transparent.filter((i) => !o.order.includes(i)),
            ];
      for (const i of order) {
        const ob = objects[i] as SceneObject;
        this.draw(fb, ob, camera, o, 'over');
      }
    } else if (strategy === 'peeling') this.peel(fb, objects, transparent, camera, o);
    else this.weightedBlend(fb, objects, transparent, camera, o);
  }

  private peel(
    fb: Framebuffer,
    objects: readonly SceneObject[],
    transparent: readonly number[],
    camera: Camera,
    o: StrategyOptions,
  ): void {
    const { layer, prev, sum, trans } = this;
    const n = this.width * this.height;
    sum.fill(0);
    trans.fill(1);
    prev.fill(Number.NEGATIVE_INFINITY);
    this.peeledLayers = 0;
    for (let k = 0; k < o.layers; k++) {
      layer.color.fill(0);
      layer.depth.set(fb.depth);
      for (const i of transparent) {
        const ob = objects[i] as SceneObject;
        this.draw(layer, ob, camera, o, 'peel');
      }
      let found = false;
      for (let p = 0; p < n; p++) {
        if (!((layer.depth[p] as number) < (fb.depth[p] as number))) continue;
        found = true;
        const c = layer.color[p] as number;
        const a = byte(c, 3) / 255;
        const t = trans[p] as number;
        sum[3 * p] = (sum[3 * p] as number) + (t * a * byte(c, 0)) / 255;
        sum[3 * p + 1] = (sum[3 * p + 1] as number) + (t * a * byte(c, 1)) / 255;
        sum[3 * p + 2] = (sum[3 * p + 2] as number) + (t * a * byte(c, 2)) / 255;
        trans[p] = t * (1 - a);
      }
      if (!found) break;
      this.peeledLayers = k + 1;
      prev.set(layer.depth);
    }
    for (let p = 0; p < n; p++) {
      const t = trans[p] as number;
      if (t !== 1)
        overOpaque(fb.color, p, sum[3 * p] as number, sum[3 * p + 1] as number, sum[3 * p + 2] as number, t);
    }
  }

  private weightedBlend(
    fb: Framebuffer,
    objects: readonly SceneObject[],
    transparent: readonly number[],
    camera: Camera,
    o: StrategyOptions,
  ): void {
    const wb = this.weighted;
    wb.clear();
    for (const i of transparent) {
      const ob = objects[i] as SceneObject;
      this.draw(fb, ob, camera, o, 'weighted');
    }
    const { accum, reveal } = wb;
    for (let p = 0; p < reveal.length; p++) {
      const rv = reveal[p] as number;
      const aw = accum[4 * p + 3] as number;
      if (rv === 1 && aw === 0) continue;
      const s = (1 - rv) / Math.max(aw, 1e-5);
      const q = 4 * p;
      overOpaque(
        fb.color,
        p,
        (accum[q] as number) * s,
        (accum[q + 1] as number) * s,
        (accum[q + 2] as number) * s,
        rv,
      );
    }
  }

  /**
   * The exact reference into `fb`: every object's fragments collected (no depth test), then per pixel sorted
   * far to near (the earlier drawn in front on a tie, as core compositeExact) and composited "over" in floats.
   * Returns the largest number of fragments at one pixel in front of the nearest opaque one (the layers that
   * depth peeling needs there).
   */
  reference(fb: Framebuffer, objects: readonly SceneObject[], camera: Camera, o: StrategyOptions): number {
    this.clear(fb, o);
    const L = this.lists;
    L.clear();
    objects.forEach((ob, i) => {
      this.draw(fb, ob, camera, o, 'collect', i);
    });
    const [br, bg, bb] = o.background;
    let most = 0;
    for (let p = 0; p < this.width * this.height; p++) {
      let m = 0;
      for (let k = L.head[p] ?? -1; k >= 0; k = L.next[k] ?? -1) {
        if (m === this.sortIdx.length) {
          const more = new Int32Array(2 * m);
          more.set(this.sortIdx);
          this.sortIdx = more;
        }
        // Insertion far to near; a later fragment goes behind the equal ones already there.
        const d = L.depth[k] as number;
        let j = m++;
        while (j > 0 && (L.depth[this.sortIdx[j - 1] as number] as number) <= d) {
          this.sortIdx[j] = this.sortIdx[j - 1] as number;
          j--;
        }
        this.sortIdx[j] = k;
      }
      if (m === 0) continue;
      let r = br;
      let g = bg;
      let b = bb;
      let front = 0;
      for (let q = 0; q < m; q++) {
        const k = this.sortIdx[q] as number;
        const a = L.alpha[k] as number;
        if (a >= 1) front = 0;
        else front++;
        r = (1 - a) * r + a * (L.rgb[3 * k] as number);
        g = (1 - a) * g + a * (L.rgb[3 * k + 1] as number);
        b = (1 - a) * b + a * (L.rgb[3 * k + 2] as number);
      }
      most = Math.max(most, front);
      fb.color[p] = packColor(r, g, b);
    }
    return most;
  }
}

/**
 * The root mean square difference of two framebuffers over r, g, b in levels (0 … 255), and the difference
 * image into `diff` (|Δ| per channel, times `gain`, on black) when given.
 */
export function rmsDifference(a: Framebuffer, b: Framebuffer, diff?: Framebuffer, gain = 4): number {
  if (a.width !== b.width || a.height !== b.height) throw new RangeError('the framebuffers differ in size');
  let s = 0;
  const n = a.width * a.height;
  for (let p = 0; p < n; p++) {
    const ca = a.color[p] as number;
    const cb = b.color[p] as number;
    const dr = byte(ca, 0) - byte(cb, 0);
    const dg = byte(ca, 1) - byte(cb, 1);
    const db = byte(ca, 2) - byte(cb, 2);
    s += dr * dr + dg * dg + db * db;
    if (diff !== undefined)
      diff.color[p] = packColor(
        (Math.abs(dr) * gain) / 255,
        (Math.abs(dg) * gain) / 255,
        (Math.abs(db) * gain) / 255,
      );
  }
  return Math.sqrt(s / (3 * n));
}

// ---------------------------------------------------------------------------------------------------------
// The scene of the widget and the benchmark.

export const SCENE_LAYOUTS = ['pierce', 'apart'] as const;
export type SceneLayout = (typeof SCENE_LAYOUTS)[number];
export const VIEWS = ['front', 'side', 'top'] as const;
export type ViewPreset = (typeof VIEWS)[number];

const EYES: Record<ViewPreset, [number, number, number]> = {
  front: [0.4, 1.5, 5.6],
  side: [4.8, 1.4, 2.8],
  top: [1.0, 5.0, 2.4],
};

/** The transparent objects' names and colours (A red sphere, B green cube, C blue square). */
export const TRANSPARENT_NAMES = ['A', 'B', 'C'] as const;

const flat = (m: Mesh): Mesh => ({ positions: m.positions, normals: m.normals, indices: m.indices });

/**
 * The scene: an opaque floor and an opaque box, then the transparent A (a sphere), B (a cube) and C (a square
 * facing +z, both sides drawn), all with opacity `alpha`. 'pierce': C cuts through A and B overlaps A (no
 * order of the objects is right everywhere); 'apart': the three one behind the other (sorting by distance is).
 */
export function transparencyScene(layout: SceneLayout, alpha: number): SceneObject[] {
  const pierce = layout === 'pierce';
  const sphere = icosphere(0.8, 3);
  const box = flat(cube(1));
  const square = plane(1.2);
  return [
    { mesh: plane(3.2), model: translate3(0, -1, 0), color: [0.62, 0.62, 0.66], alpha: 1, cull: 'back' },
    {
      mesh: box,
      model: compose3(translate3(-1.4, -0.45, -1), rotate3('y', 0.5), scale3(0.55, 0.55, 0.55)),
      color: [0.95, 0.6, 0.15],
      alpha: 1,
      cull: 'back',
    },
    {
      mesh: sphere,
      model: pierce ? translate3(0.35, 0, 0) : translate3(1.1, -0.15, 1.2),
      color: [0.9, 0.12, 0.12],
      alpha,
      cull: 'back',
    },
    {
      mesh: box,
      model: pierce
        ? compose3(translate3(-0.45, -0.1, 0.55), rotate3('y', 0.6), scale3(0.5, 0.5, 0.5))
        : compose3(translate3(-0.9, -0.4, 2.3), rotate3('y', 0.6), scale3(0.45, 0.45, 0.45)),
      color: [0.1, 0.75, 0.25],
      alpha,
      cull: 'back',
    },
    {
      mesh: square,
      model: pierce
        ? compose3(translate3(0.1, 0.15, 0.05), rotate3('x', Math.PI / 2))
        : compose3(translate3(-0.2, 0.2, -1.9), rotate3('x', Math.PI / 2)),
      color: [0.15, 0.35, 0.95],
      alpha,
      cull: 'none',
    },
  ];
}

/** The index in the scene of transparent object k (A = 0). */
export const transparentIndex = (k: number): number => 2 + k;

/** The camera of a view preset for a w × h image, and its eye. */
export function transparencyCamera(
  view: ViewPreset,
  w: number,
  h: number,
): { camera: Camera; eye: [number, number, number] } {
  const eye = EYES[view];
  return {
    camera: makeCamera(eye, [0, -0.2, 0.2], [0, 1, 0], perspective(Math.PI / 4.8, w / h, 0.5, 20)),
    eye,
  };
}

/** One light from the upper left front, with some ambient (the scene's Gouraud shading). */
export const sceneShade: ShadeHook = (_p, n, c) => {
  const d = Math.max(0, -0.35 * (n[0] ?? 0) + 0.75 * (n[1] ?? 0) + 0.56 * (n[2] ?? 0));
  const k = 0.35 + 0.65 * d;
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
};
