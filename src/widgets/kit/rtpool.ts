// The page's side of the ray-tracing workers: one worker per core, a job split into row bands, progressive rows into a framebuffer, cancellation by a shared job counter (or by message without cross-origin isolation).
import { Framebuffer } from '../../render/framebuffer';
import type { RayNode, TraceOptions } from '../../render/raytracer';
import type { FromWorker, SceneSpec, ToWorker, WorkerStats } from '../../render/rtjob';

export interface RenderResult {
  /** Wall time from the request to the last worker's 'done' (with the tree build when one was built). */
  ms: number;
  /** The slowest worker's tracing time, without the build. */
  traceMs: number;
  stats: WorkerStats;
  buildMs: number;
  depth: number;
  nodes: number;
  triangles: number;
  workers: number;
  shared: boolean;
}

/** How a render proceeds: block sizes up to 'done' (the last the finest), then samples to accumulate. */
export interface RenderPlan {
  steps: number[];
  samples: number;
}

/** Coarse (1 ray per 8 × 8 block), then every pixel; no accumulation. */
const PLAN_PLAIN: RenderPlan = { steps: [8, 1], samples: 1 };

const BAND = 8;

export class TracerPool {
  private readonly workers: Worker[] = [];
  private job = 0;
  private pending = 0;
  private t0 = 0;
  private acc: RenderResult | null = null;
  private shared: SharedArrayBuffer | null = null;
  private sharedView: Uint8ClampedArray | null = null;
  private fb: Framebuffer | null = null;
  /** Int32 [0]: the current job, read by the workers between pixels (null without cross-origin isolation). */
  private generation: SharedArrayBuffer | null = null;
  private passes = new Map<number, number>();
  private treeWaiter: ((n: RayNode[]) => void) | null = null;
  private dirty = false;
  private raf = 0;
  /** Called (at most once a frame) when new rows arrived; step: the block size of the newest rows. */
  onRows: ((fb: Framebuffer, step: number) => void) | null = null;
  private lastStep = 1;
  onDone: ((r: RenderResult) => void) | null = null;
  onError: ((message: string) => void) | null = null;
  /** Every worker has finished accumulation pass `pass`: the image has pass + 1 samples per pixel. */
  onPass: ((pass: number) => void) | null = null;
  /** Whether a job is running. */
  busy = false;

  constructor(count = Math.max(1, Math.min(8, navigator.hardwareConcurrency || 2))) {
    for (let i = 0; i < count; i++) {
      const w = new Worker(new URL('../../workers/raytrace.worker.ts', import.meta.url), { type: 'module' });
      w.onmessage = (e: MessageEvent<FromWorker>) => this.receive(e.data);
      w.onerror = (e) => this.onError?.(e.message);
      this.workers.push(w);
    }
  }

  get size(): number {
    return this.workers.length;
  }

  /** Starts a render (cancelling any running one); rows arrive in `fb` progressively. */
  render(spec: SceneSpec, opts: TraceOptions, fb: Framebuffer, plan: RenderPlan = PLAN_PLAIN): number {
    const job = this.next();
    this.passes.clear();
    const { width: w, height: h } = fb;
    this.fb = fb;
    // SharedArrayBuffer only exists on cross-origin isolated pages (the app's servers send COOP/COEP).
    const canShare = typeof SharedArrayBuffer === 'function' && globalThis.crossOriginIsolated === true;
    if (canShare) {
      if (this.shared === null || this.shared.byteLength !== w * h * 4) {
        this.shared = new SharedArrayBuffer(w * h * 4);
        this.sharedView = new Uint8ClampedArray(this.shared);
      }
    } else {
      // A plain static host (no COOP/COEP): rows travel as transferred buffers, a cancel as a message.
      this.shared = null;
      this.sharedView = null;
    }
    const nb = Math.ceil(h / BAND);
    this.pending = this.workers.length;
    this.busy = true;
    this.t0 = performance.now();
    this.acc = {
      ms: 0,
      traceMs: 0,
      stats: { rays: 0, shadowRays: 0, meshRays: 0, nodeVisits: 0, triangleTests: 0 },
      buildMs: 0,
      depth: 0,
      nodes: 0,
      triangles: 0,
      workers: this.workers.length,
      shared: canShare,
    };
    this.workers.forEach((wk, k) => {
      const bands: number[] = [];
      for (let b = k; b < nb; b += this.workers.length) bands.push(b);
      const m: ToWorker = {
        type: 'render',
        job,
        spec,
        opts,
        w,
        h,
        bands,
        band: BAND,
        steps: plan.steps,
        samples: plan.samples,
        shared: this.shared,
        generation: this.generation,
      };
      wk.postMessage(m);
    });
    return job;
  }

  /** The next job number, published to the workers at once (they check it before every pixel). */
  private next(): number {
    this.job++;
    const canShare = typeof SharedArrayBuffer === 'function' && globalThis.crossOriginIsolated === true;
    if (canShare) {
      this.generation ??= new SharedArrayBuffer(4);
      Atomics.store(new Int32Array(this.generation), 0, this.job);
    } else this.generation = null;
    return this.job;
  }

  /** Stops the running job within a pixel's rays (without shared memory: within a few ms); the image stays. */
  cancel(): void {
    const job = this.next();
    this.busy = false;
    for (const w of this.workers) w.postMessage({ type: 'cancel', job } satisfies ToWorker);
  }

  /** The ray tree of one pixel, computed by the first worker with the same scene and options. */
  tree(spec: SceneSpec, opts: TraceOptions, w: number, h: number, x: number, y: number): Promise<RayNode[]> {
    return new Promise((resolve) => {
      this.treeWaiter = resolve;
      this.workers[0]?.postMessage({
        type: 'tree',
        job: this.job,
        spec,
        opts,
        w,
        h,
        x,
        y,
      } satisfies ToWorker);
    });
  }

  private receive(m: FromWorker): void {
    if (m.type === 'tree') {
      this.treeWaiter?.(m.nodes);
      this.treeWaiter = null;
      return;
    }
    if (m.job !== this.job) return;
    const fb = this.fb;
    if (fb === null) return;
    if (m.type === 'rows') {
      const src =
        m.pixels !== null
          ? new Uint8ClampedArray(m.pixels)
          : this.sharedView?.subarray(m.y0 * fb.width * 4, m.y1 * fb.width * 4);
      if (src !== undefined) fb.bytes.set(src, m.y0 * fb.width * 4);
      this.lastStep = m.step;
      this.schedule();
    } else if (m.type === 'done') {
      const a = this.acc;
      if (a === null) return;
      for (const k of ['rays', 'shadowRays', 'meshRays', 'nodeVisits', 'triangleTests'] as const)
        a.stats[k] += m.stats[k];
      a.buildMs = Math.max(a.buildMs, m.buildMs);
      a.traceMs = Math.max(a.traceMs, m.ms);
      a.depth = m.depth;
      a.nodes = m.nodes;
      a.triangles = m.triangles;
      this.pending--;
      if (this.pending === 0) {
        a.ms = performance.now() - this.t0;
        this.busy = false;
        this.flush();
        this.onDone?.(a);
      }
    } else if (m.type === 'pass') {
      const n = (this.passes.get(m.pass) ?? 0) + 1;
      this.passes.set(m.pass, n);
      if (n === this.workers.length) {
        this.flush();
        this.onPass?.(m.pass);
      }
    } else {
      this.busy = false;
      this.onError?.(m.message);
    }
  }

  private schedule(): void {
    if (this.dirty) return;
    this.dirty = true;
    this.raf = requestAnimationFrame(() => this.flush());
  }

  private flush(): void {
    cancelAnimationFrame(this.raf);
    this.dirty = false;
    if (this.fb !== null) this.onRows?.(this.fb, this.lastStep);
  }

  destroy(): void {
    cancelAnimationFrame(this.raf);
    for (const w of this.workers) w.terminate();
    this.workers.length = 0;
  }
}
