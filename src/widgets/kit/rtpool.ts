// The page's side of the ray-tracing workers: one worker per core, a job split into row bands, progressive rows into a framebuffer, cancellation by job number.
import { Framebuffer } from '../../render/framebuffer';
import type { RayNode, TraceOptions } from '../../render/raytracer';
import type { FromWorker, SceneSpec, ToWorker, WorkerStats } from '../../render/rtjob';

export interface RenderResult {
  ms: number;
  stats: WorkerStats;
  buildMs: number;
  depth: number;
  nodes: number;
  triangles: number;
  workers: number;
  shared: boolean;
}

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
  private treeWaiter: ((n: RayNode[]) => void) | null = null;
  private dirty = false;
  private raf = 0;
  /** Called (at most once a frame) when new rows arrived. */
  onRows: ((fb: Framebuffer) => void) | null = null;
  onDone: ((r: RenderResult) => void) | null = null;
  onError: ((message: string) => void) | null = null;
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
  render(spec: SceneSpec, opts: TraceOptions, fb: Framebuffer): number {
    this.job++;
    const job = this.job;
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
      this.shared = null;
      this.sharedView = null;
    }
    const nb = Math.ceil(h / BAND);
    this.pending = this.workers.length;
    this.busy = true;
    this.t0 = performance.now();
    this.acc = {
      ms: 0,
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
        steps: [4, 1],
        shared: this.shared,
      };
      wk.postMessage(m);
    });
    return job;
  }

  /** Stops the running job (workers stop after their current band). */
  cancel(): void {
    this.job++;
    this.busy = false;
    for (const w of this.workers) w.postMessage({ type: 'cancel', job: this.job } satisfies ToWorker);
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
      this.schedule();
    } else if (m.type === 'done') {
      const a = this.acc;
      if (a === null) return;
      for (const k of ['rays', 'shadowRays', 'meshRays', 'nodeVisits', 'triangleTests'] as const)
        a.stats[k] += m.stats[k];
      a.buildMs = Math.max(a.buildMs, m.buildMs);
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
    if (this.fb !== null) this.onRows?.(this.fb);
  }

  destroy(): void {
    cancelAnimationFrame(this.raf);
    for (const w of this.workers) w.terminate();
    this.workers.length = 0;
  }
}
