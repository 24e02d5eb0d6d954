// The worker's render loop under a fake clock: a cancel stops it within one pixel (shared counter) or one time slice (messages only), passes and messages come in order, and a band cut into slices renders the same pixels as one piece.
import { describe, expect, it } from 'vitest';
import { DEFAULT_OPTIONS, RayTracer, type BandJob } from '../../src/render/raytracer';
import type { FromWorker, RenderRequest } from '../../src/render/rtjob';
import { classicScene } from '../../src/render/rtscenes';
import { runJob, SLICE_MS, type LoopIO, type LoopTracer } from '../../src/workers/jobloop';

/** A tracer whose every pixel costs 1 ms of the fake clock. */
function fakeTracer(clock: { t: number; pixels: number }): LoopTracer {
  return {
    renderBand(b: BandJob, from: number, stop: () => boolean): number {
      const total = Math.ceil((b.y1 - b.y0) / b.step) * Math.ceil(b.w / b.step);
      let k = from;
      for (; k < total; k++) {
        if (stop()) break;
        clock.t += 1;
        clock.pixels++;
      }
      return k < total ? k : -1;
    },
    resetStats: () => undefined,
    syncStats: () => undefined,
    stats: { rays: 0, shadowRays: 0, meshRays: 0, nodeVisits: 0, triangleTests: 0 },
    buildMs: 0,
    accelDepth: 0,
    accelNodes: 0,
    triangleCount: 0,
  };
}

function request(shared: boolean, over: Partial<RenderRequest> = {}): RenderRequest {
  const w = 16;
  const h = 32;
  return {
    type: 'render',
    job: 1,
    spec: { preset: 'classic', triangles: 0, areaLight: false, lightSize: 0 },
    opts: DEFAULT_OPTIONS,
    w,
    h,
    bands: [0, 1, 2, 3],
    band: 8,
    steps: [8, 1],
    samples: 1,
    shared: shared ? new SharedArrayBuffer(w * h * 4) : null,
    generation: null,
    ...over,
  };
}

/** Runs a job with the counter changing to 2 at fake time `at`; the pixels rendered after it. */
async function cancelAt(
  shared: boolean,
  at: number,
): Promise<{ after: number; ok: boolean; posts: FromWorker[] }> {
  const clock = { t: 0, pixels: 0 };
  let pixelsAtCancel = -1;
  const posts: FromWorker[] = [];
  // With a shared counter the loop sees the change at once; by message only at its next pause.
  let delivered = 1;
  const io: LoopIO = {
    current: () => {
      const now = clock.t >= at ? 2 : 1;
      if (now === 2 && pixelsAtCancel < 0) pixelsAtCancel = clock.pixels;
      return shared ? now : delivered;
    },
    now: () => clock.t,
    pause: () => {
      if (clock.t >= at) delivered = 2;
      return Promise.resolve();
    },
    post: (m) => posts.push(m),
  };
  const ok = await runJob(request(shared), fakeTracer(clock), io, null, 0);
  return { after: clock.pixels - Math.max(0, pixelsAtCancel), ok, posts };
}

describe('the worker render loop', () => {
  it('with the shared counter, stops before the next pixel once the job is cancelled', async () => {
    for (const at of [3, 40, 100, 333]) {
      const r = await cancelAt(true, at);
      expect(r.ok).toBe(false);
      expect(r.after).toBe(0);
      expect(r.posts.some((m) => m.type === 'done')).toBe(false);
    }
  });

  it('with messages only, stops within one time slice (it lets messages in every SLICE_MS)', async () => {
    for (const at of [3, 40, 100, 333]) {
      const r = await cancelAt(false, at);
      expect(r.ok).toBe(false);
      expect(r.after).toBeLessThanOrEqual(SLICE_MS + 1);
    }
  });

  it('without a cancel, renders every pass and posts the rows of each band, then done, then each pass', async () => {
    const clock = { t: 0, pixels: 0 };
    const posts: FromWorker[] = [];
    const io: LoopIO = {
      current: () => 1,
      now: () => clock.t,
      pause: () => Promise.resolve(),
      post: (m) => posts.push(m),
    };
    const ok = await runJob(request(false, { samples: 3 }), fakeTracer(clock), io, null, 0);
    expect(ok).toBe(true);
    // Coarse: 2 × 4 blocks; fine and two accumulation passes: 16 × 32 pixels each.
    expect(clock.pixels).toBe(2 * 4 + 3 * 16 * 32);
    const kinds = posts.map((m) => (m.type === 'rows' ? `rows${m.step}/${m.pass}` : m.type));
    expect(kinds).toEqual([
      ...Array<string>(4).fill('rows8/0'),
      ...Array<string>(4).fill('rows1/0'),
      'done',
      ...Array<string>(4).fill('rows1/1'),
      'pass',
      ...Array<string>(4).fill('rows1/2'),
      'pass',
    ]);
  });
});

describe('RayTracer.renderBand', () => {
  const scene = classicScene(200, false);
  const opts = { ...DEFAULT_OPTIONS, spp: 1, packets: false };

  it('a band cut into pieces by stop() gives the same pixels as one piece', () => {
    const w = 24;
    const job = (rgba: Uint8ClampedArray): BandJob => ({
      w,
      h: 24,
      y0: 8,
      y1: 16,
      rgba,
      originRow: 0,
      step: 1,
      pass: 0,
      acc: null,
    });
    const whole = new Uint8ClampedArray(w * 24 * 4);
    const rt = new RayTracer(scene, opts);
    expect(rt.renderBand(job(whole), 0, () => false)).toBe(-1);
    const pieces = new Uint8ClampedArray(w * 24 * 4);
    let next = 0;
    let calls = 0;
    while (next >= 0) {
      let budget = 7;
      next = rt.renderBand(job(pieces), next, () => budget-- <= 0);
      calls++;
    }
    expect(calls).toBe(Math.ceil((w * 8) / 7));
    expect(pieces).toEqual(whole);
  });

  it('camera rays as packets give the same image as one ray at a time (pixels and the mesh counters)', () => {
    const w = 40;
    const big = classicScene(3000, false);
    const one = new Uint8ClampedArray(w * w * 4);
    const packed = new Uint8ClampedArray(w * w * 4);
    const a = new RayTracer(big, opts);
    const b = new RayTracer(big, { ...opts, packets: true });
    const band = (rgba: Uint8ClampedArray): BandJob => ({
      w,
      h: w,
      y0: 0,
      y1: w,
      rgba,
      originRow: 0,
      step: 1,
      pass: 0,
      acc: null,
    });
    // Stopped after every tile: resuming is part of the path.
    let calls = 0;
    let next = 0;
    while (next >= 0) {
      let budget = 1;
      next = b.renderBand(band(packed), next, () => budget-- <= 0);
      calls++;
    }
    expect(calls).toBe((w / 4) * (w / 4));
    a.renderBand(band(one), 0, () => false);
    expect(packed).toEqual(one);
    expect(b.stats.meshRays).toBe(a.stats.meshRays);
  }, 30_000);

  it('accumulated passes average their samples: a flat background stays exactly its colour', () => {
    const w = 8;
    const rt = new RayTracer({ ...scene, spheres: [], planes: [], mesh: null }, opts);
    const rgba = new Uint8ClampedArray(w * w * 4);
    const acc = new Float32Array(w * w * 3);
    const first = new Uint8ClampedArray(w * w * 4);
    for (let pass = 0; pass < 4; pass++) {
      rt.renderBand({ w, h: w, y0: 0, y1: w, rgba, originRow: 0, step: 1, pass, acc }, 0, () => false);
      if (pass === 0) first.set(rgba);
    }
    expect(rgba).toEqual(first);
    expect(acc[0]).toBeCloseTo(4 * scene.background[0], 5);
  });
});
