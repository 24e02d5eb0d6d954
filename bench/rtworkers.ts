// The ray tracer's parallel speedup: the browser workers' job (src/workers/raytrace.worker.ts: each worker
// builds the scene itself, then renders interleaved bands of rows into one shared image) on Node worker
// threads, with 1 thread against one per core, the same image checked byte for byte.
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { availableParallelism, loadavg } from 'node:os';
import { DEFAULT_OPTIONS, RayTracer } from '../src/render/raytracer';
import { buildScene, type SceneSpec } from '../src/render/rtjob';
import { report } from './harness';

// The tracer widget's classic scene with a 20k-triangle mesh, shadows, reflection and refraction on.
const SPEC: SceneSpec = { preset: 'classic', triangles: 20000, areaLight: false, lightSize: 0.8 };
const W = 400;
const H = 300;
const BAND = 8;
const ROUNDS = 5;

interface Setup {
  shared: SharedArrayBuffer;
}

/** The worker side: build the tracer, then render each list of bands it is sent into the shared image. */
export function rtWorkerMain(): void {
  const port = parentPort;
  if (port === null) return;
  const { shared } = workerData as Setup;
  const image = new Uint8ClampedArray(shared);
  const rt = new RayTracer(buildScene(SPEC), DEFAULT_OPTIONS);
  port.on('message', (bands: number[]) => {
    for (const b of bands) rt.renderRows(W, H, b * BAND, Math.min(H, (b + 1) * BAND), image, 1);
    port.postMessage('done');
  });
  port.postMessage('ready');
}

export const isBenchWorker = !isMainThread;

function once(w: Worker): Promise<unknown> {
  return new Promise((resolve, reject) => {
    w.once('message', resolve);
    w.once('error', reject);
  });
}

interface Pool {
  workers: Worker[];
  lists: number[][];
  shared: SharedArrayBuffer;
  times: number[];
}

async function pool(n: number): Promise<Pool> {
  const shared = new SharedArrayBuffer(W * H * 4);
  const workers = Array.from(
    { length: n },
    () => new Worker(new URL(import.meta.url), { workerData: { shared } }),
  );
  await Promise.all(workers.map(once));
  const bands = Math.ceil(H / BAND);
  const lists = workers.map((_, k) => Array.from({ length: bands }, (_, b) => b).filter((b) => b % n === k));
  return { workers, lists, shared, times: [] };
}

/** One whole image on the pool's threads, timed. */
async function image(p: Pool): Promise<void> {
  const t0 = performance.now();
  await Promise.all(
    p.workers.map((w, k) => {
      const done = once(w);
      w.postMessage(p.lists[k]);
      return done;
    }),
  );
  p.times.push(performance.now() - t0);
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)] ?? NaN;
}

export async function runWorkers(): Promise<void> {
  const cores = availableParallelism();
  if (cores < 2) {
    report('ray tracer parallel speedup', 'not measured: this machine has one core');
    return;
  }
  const one = await pool(1);
  const many = await pool(cores);
  try {
    // Round 0 warms the JIT up in every thread; then the two pools take turns, so that load from other
    // jobs on the machine falls on both alike.
    for (let r = 0; r <= ROUNDS; r++) {
      await image(one);
      await image(many);
    }
    const t1 = median(one.times.slice(1));
    const tn = median(many.times.slice(1));
    const a = new Uint8Array(one.shared);
    const b = new Uint8Array(many.shared);
    const same = a.every((v, i) => v === b[i]);
    report(
      `ray tracer ${W}x${H}, ${SPEC.triangles} tris, 1 thread`,
      `${t1.toFixed(0)} ms per image (median of ${ROUNDS})`,
    );
    report(
      `  ${cores} threads (one per core)`,
      `${tn.toFixed(0)} ms per image, same image: ${same ? 'yes' : 'NO'}`,
    );
    const speedup = t1 / tn;
    report('  parallel speedup', `${speedup.toFixed(2)}x on ${cores} threads`);
    report('  machine', `load average ${(loadavg()[0] ?? NaN).toFixed(1)} on ${cores} cores`);
  } finally {
    await Promise.all([...one.workers, ...many.workers].map((w) => w.terminate()));
  }
}
