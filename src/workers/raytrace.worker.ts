// A ray-tracing worker: renders its bands of rows progressively (coarse, then fine), checks for cancellation between bands, and answers ray-tree requests.
import { RayTracer } from '../render/raytracer';
import { buildScene, type FromWorker, type RenderRequest, type ToWorker } from '../render/rtjob';

let tracer: RayTracer | null = null;
let tracerKey = '';
/** The newest job seen: a band loop stops as soon as a newer one (or a cancel) arrives. */
let latest = 0;

function post(m: FromWorker, transfer: Transferable[] = []): void {
  (self as unknown as { postMessage(m: unknown, t: Transferable[]): void }).postMessage(m, transfer);
}

function tracerFor(r: { spec: RenderRequest['spec']; opts: RenderRequest['opts'] }): RayTracer {
  // The acceleration structure depends on the scene and the build choice only; other options change per job.
  const key = JSON.stringify([r.spec, r.opts.accel, r.opts.strategy]);
  if (tracer === null || key !== tracerKey) {
    tracer = new RayTracer(buildScene(r.spec), r.opts);
    tracerKey = key;
  }
  tracer.opts = r.opts;
  return tracer;
}

const pause = (): Promise<void> => new Promise((res) => setTimeout(res, 0));

async function render(r: RenderRequest): Promise<void> {
  const t0 = performance.now();
  const rt = tracerFor(r);
  rt.resetStats();
  const full = r.shared !== null ? new Uint8ClampedArray(r.shared) : null;
  for (const step of r.steps) {
    for (const b of r.bands) {
      if (r.job !== latest) return;
      const y0 = b * r.band;
      const y1 = Math.min(r.h, y0 + r.band);
      if (y0 >= y1) continue;
      let pixels: ArrayBuffer | null = null;
      if (full !== null) rt.renderRows(r.w, r.h, y0, y1, full, step);
      else {
        // Rows rendered into their own buffer (starting at row y0), then transferred.
        const rows = new Uint8ClampedArray(r.w * (y1 - y0) * 4);
        rt.renderRows(r.w, r.h, y0, y1, rows, step, y0);
        pixels = rows.buffer;
      }
      post({ type: 'rows', job: r.job, y0, y1, step, pixels }, pixels === null ? [] : [pixels]);
      await pause();
    }
  }
  if (r.job !== latest) return;
  rt.syncStats();
  post({
    type: 'done',
    job: r.job,
    stats: { ...rt.stats },
    buildMs: rt.buildMs,
    depth: rt.accelDepth,
    nodes: rt.accelNodes,
    triangles: rt.triangleCount,
    ms: performance.now() - t0,
  });
}

self.onmessage = (e: MessageEvent<ToWorker>) => {
  const m = e.data;
  try {
    if (m.type === 'cancel') {
      latest = Math.max(latest, m.job);
    } else if (m.type === 'render') {
      latest = m.job;
      render(m).catch((err: unknown) => post({ type: 'error', job: m.job, message: String(err) }));
    } else {
      const rt = tracerFor(m);
      post({ type: 'tree', job: m.job, nodes: rt.rayTree(m.x, m.y, m.w, m.h) });
    }
  } catch (err) {
    post({ type: 'error', job: m.job, message: err instanceof Error ? err.message : String(err) });
  }
};
