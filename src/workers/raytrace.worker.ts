// A ray-tracing worker: renders its bands of rows progressively (coarse, fine, then accumulated samples), sees a cancel within a pixel through the shared job counter (or within a few milliseconds without one), and answers ray-tree requests.
import { RayTracer } from '../render/raytracer';
import { buildScene, cameraOf, type FromWorker, type RenderRequest, type ToWorker } from '../render/rtjob';
import { runJob, type LoopIO } from './jobloop';

let tracer: RayTracer | null = null;
let tracerKey = '';
/** The newest job seen in a message (without shared memory, the only news of a cancel). */
let latest = 0;
let generation: Int32Array | null = null;
let acc: Float32Array | null = null;

function post(m: FromWorker, transfer: Transferable[] = []): void {
  (self as unknown as { postMessage(m: unknown, t: Transferable[]): void }).postMessage(m, transfer);
}

function tracerFor(r: { spec: RenderRequest['spec']; opts: RenderRequest['opts'] }): RayTracer {
  // The acceleration structure depends on the scene and the build choice only; the camera and the other
  // options change per job without a rebuild.
  const { orbit, ...scene } = r.spec;
  void orbit;
  const key = JSON.stringify([scene, r.opts.accel, r.opts.strategy]);
  if (tracer === null || key !== tracerKey) {
    tracer = new RayTracer(buildScene(r.spec), r.opts);
    tracerKey = key;
  }
  tracer.opts = r.opts;
  tracer.setCamera(cameraOf(r.spec, tracer.scene));
  return tracer;
}

// A message to ourselves: a yield that lets queued messages in without setTimeout's 4 ms clamp.
const channel = new MessageChannel();
let wake: (() => void) | null = null;
channel.port1.onmessage = () => {
  const w = wake;
  wake = null;
  w?.();
};
const io: LoopIO = {
  current: () => (generation !== null ? Atomics.load(generation, 0) : latest),
  now: () => performance.now(),
  pause: () =>
    new Promise<void>((res) => {
      wake = res;
      channel.port2.postMessage(0);
    }),
  post,
};

async function render(r: RenderRequest): Promise<void> {
  const rt = tracerFor(r);
  if (r.samples > 1) {
    const n = r.w * r.h * 3;
    if (acc === null || acc.length !== n) acc = new Float32Array(n);
  }
  await runJob(r, rt, io, r.samples > 1 ? acc : null, performance.now());
}

self.onmessage = (e: MessageEvent<ToWorker>) => {
  const m = e.data;
  try {
    if (m.type === 'cancel') {
      latest = Math.max(latest, m.job);
    } else if (m.type === 'render') {
      latest = m.job;
      generation = m.generation !== null ? new Int32Array(m.generation) : null;
      render(m).catch((err: unknown) => post({ type: 'error', job: m.job, message: String(err) }));
    } else {
      // A separate tracer would build the tree again; the render's own (same scene) answers between pixels.
      const rt = tracerFor(m);
      post({ type: 'tree', job: m.job, nodes: rt.rayTree(m.x, m.y, m.w, m.h) });
    }
  } catch (err) {
    post({ type: 'error', job: m.job, message: err instanceof Error ? err.message : String(err) });
  }
};
