// A worker's render loop, apart from the worker's globals so that it runs under test: passes over the worker's bands, a cancel check before every pixel, a yield every few milliseconds.
import type { BandJob, RayTracer } from '../render/raytracer';
import type { FromWorker, RenderRequest } from '../render/rtjob';

/** What the loop needs from its surroundings (the worker's globals, or a test's fakes). */
export interface LoopIO {
  /** The newest job number the page has asked for: the loop stops as soon as it is not its own. */
  current(): number;
  /** Milliseconds (performance.now in the worker; a fake clock in the tests). */
  now(): number;
  /** Lets queued messages in (the only way a cancel arrives without shared memory). */
  pause(): Promise<void>;
  post(m: FromWorker, transfer?: Transferable[]): void;
}

/** The part of RayTracer the loop uses. */
export type LoopTracer = Pick<
  RayTracer,
  | 'renderBand'
  | 'resetStats'
  | 'syncStats'
  | 'stats'
  | 'buildMs'
  | 'accelDepth'
  | 'accelNodes'
  | 'triangleCount'
>;

/** How long the loop renders before it lets messages in and posts nothing meanwhile. */
export const SLICE_MS = 8;

/**
 * Renders the request's passes over its bands: steps (coarse, then fine) and then `samples − 1`
 * accumulation passes. Posts each band when done, 'done' after the last step, 'pass' after each
 * accumulation pass. Returns false when a newer job (or a cancel) stopped it: whatever was posted stays.
 */
export async function runJob(
  r: RenderRequest,
  rt: LoopTracer,
  io: LoopIO,
  acc: Float32Array | null,
  t0: number,
): Promise<boolean> {
  rt.resetStats();
  const full = r.shared !== null ? new Uint8ClampedArray(r.shared) : null;
  let sliceEnd = 0;
  // Before every pixel: a newer job, or (without shared memory) the end of the time slice.
  const stop = (): boolean => io.current() !== r.job || (full === null && io.now() > sliceEnd);
  const passes: { step: number; pass: number }[] = r.steps.map((step) => ({ step, pass: 0 }));
  for (let k = 1; k < r.samples; k++) passes.push({ step: 1, pass: k });
  for (let i = 0; i < passes.length; i++) {
    const { step, pass } = passes[i]!;
    for (const b of r.bands) {
      const y0 = b * r.band;
      const y1 = Math.min(r.h, y0 + r.band);
      if (y0 >= y1) continue;
      const rows = full ?? new Uint8ClampedArray(r.w * (y1 - y0) * 4);
      const job: BandJob = {
        w: r.w,
        h: r.h,
        y0,
        y1,
        rgba: rows,
        originRow: full === null ? y0 : 0,
        step,
        pass,
        acc,
      };
      let next = 0;
      for (;;) {
        sliceEnd = io.now() + SLICE_MS;
        next = rt.renderBand(job, next, stop);
        if (io.current() !== r.job) return false;
        if (next < 0) break;
        await io.pause();
        if (io.current() !== r.job) return false;
      }
      // Without shared memory rows is this band's own buffer (an ArrayBuffer), transferred to the page.
      const pixels = full === null ? (rows.buffer as ArrayBuffer) : null;
      io.post({ type: 'rows', job: r.job, y0, y1, step, pass, pixels }, pixels === null ? [] : [pixels]);
      if (full !== null && io.now() > sliceEnd) {
        // With shared memory the loop still lets messages in now and then (ray-tree requests).
        await io.pause();
        if (io.current() !== r.job) return false;
      }
    }
    if (i === r.steps.length - 1) {
      rt.syncStats();
      io.post({
        type: 'done',
        job: r.job,
        stats: { ...rt.stats },
        buildMs: rt.buildMs,
        depth: rt.accelDepth,
        nodes: rt.accelNodes,
        triangles: rt.triangleCount,
        ms: io.now() - t0,
      });
    } else if (pass > 0) io.post({ type: 'pass', job: r.job, pass });
    await io.pause();
    if (io.current() !== r.job) return false;
  }
  return true;
}
