// Raster benchmarks: drawLine against a plain Bresenham loop, fillTriangle against a plain per-pixel store loop.
import { availableParallelism, loadavg } from 'node:os';
import { rate, report, timeInterleaved } from './harness';
import { Framebuffer, packRGBA } from '../src/render/framebuffer';
import { drawLine } from '../src/render/lines';
import { fillTriangle, TRIANGLE_VERTEX_STRIDE } from '../src/render/triangles';

const W = 1920;
const H = 1080;

/** A small deterministic generator (mulberry32), so that every run draws the same scene. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The reference: the common all-octant integer Bresenham (one error term, both axes), no clipping. */
function plainBresenham(
  color: Uint32Array,
  w: number,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  rgba: number,
): void {
  const dx = Math.abs(x1 - x0);
  const sx = x0 < x1 ? 1 : -1;
  const dy = -Math.abs(y1 - y0);
  const sy = y0 < y1 ? 1 : -1;
  let err = dx + dy;
  for (;;) {
    color[y0 * w + x0] = rgba;
    if (x0 === x1 && y0 === y1) break;
    const e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

function benchLines(): void {
  const fb = new Framebuffer(W, H);
  const rnd = random(1);
  const n = 4000;
  const ends = new Int32Array(n * 4);
  let pixels = 0;
  for (let i = 0; i < n; i++) {
    const x0 = Math.floor(rnd() * W);
    const y0 = Math.floor(rnd() * H);
    const x1 = Math.floor(rnd() * W);
    const y1 = Math.floor(rnd() * H);
    ends.set([x0, y0, x1, y1], i * 4);
    pixels += Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0)) + 1;
  }
  const rgba = packRGBA(255, 255, 255);
  const at = (k: number): number => ends[k] ?? 0;
  const fns = [
    () => {
      for (let i = 0; i < n * 4; i += 4) drawLine(fb, at(i), at(i + 1), at(i + 2), at(i + 3), rgba);
    },
    () => {
      for (let i = 0; i < n * 4; i += 4)
        plainBresenham(fb.color, W, at(i), at(i + 1), at(i + 2), at(i + 3), rgba);
    },
  ];
  const [ours, plain] = timeInterleaved(fns, 31);
  const [oursCpu, plainCpu] = cpuInterleaved(fns, 31);
  if (ours === undefined || plain === undefined || oursCpu === undefined || plainCpu === undefined) return;
  report(
    `drawLine, ${n} lines, ${(pixels / 1e6).toFixed(2)} Mpx`,
    `${rate(pixels, ours.medianMs, 'px')} median, ${rate(pixels, ours.bestMs, 'px')} best`,
  );
  report(
    'plain Bresenham loop (reference)',
    `${rate(pixels, plain.medianMs, 'px')} median, ${rate(pixels, plain.bestMs, 'px')} best`,
  );
  const ratio = plain.medianMs / ours.medianMs;
  report('drawLine / reference (wall clock)', `${ratio.toFixed(2)}x`, { ok: ratio >= 1, text: '>= 1.0x' });
  const ratioCpu = plainCpu / oursCpu;
  report(
    'drawLine / reference (CPU time)',
    `${ratioCpu.toFixed(2)}x: ${rate(pixels, oursCpu, 'px')} vs ${rate(pixels, plainCpu, 'px')}`,
    { ok: ratioCpu >= 1, text: '>= 1.0x' },
  );
  report('  machine', load());
}

/** 10k triangles of ~100 px at random places and orientations: every triangle's rows miss the cache. */
function scatteredTriangles(n: number): Float32Array {
  const rnd = random(2);
  const v = new Float32Array(n * 3 * TRIANGLE_VERTEX_STRIDE);
  // Equilateral-ish triangles of area ~100 px: circumradius r with (3√3/4)·r² = 100.
  const r = Math.sqrt((100 * 4) / (3 * Math.sqrt(3)));
  for (let t = 0; t < n; t++) {
    const cx = r + rnd() * (W - 2 * r);
    const cy = r + rnd() * (H - 2 * r);
    const phi = rnd() * 2 * Math.PI;
    for (let k = 0; k < 3; k++) {
      const a = phi + (k * 2 * Math.PI) / 3 + (rnd() - 0.5) * 0.3;
      v.set(
        [cx + r * Math.cos(a), cy + r * Math.sin(a), rnd(), rnd(), rnd(), rnd()],
        (t * 3 + k) * TRIANGLE_VERTEX_STRIDE,
      );
    }
  }
  return v;
}

/**
 * 10k triangles of ~100 px as a mesh delivers them: a jittered grid of quads (two triangles each, cell
 * area 200 px) in row order, two overlapping layers at different depths so that the depth test works.
 */
function meshTriangles(n: number): Float32Array {
  const rnd = random(3);
  const v = new Float32Array(n * 3 * TRIANGLE_VERTEX_STRIDE);
  const cell = Math.sqrt(200);
  const cols = 100;
  const rowsPerLayer = Math.ceil(n / 2 / 2 / cols);
  let t = 0;
  const put = (x: number, y: number, z: number): void => {
    v.set([x, y, z, rnd(), rnd(), rnd()], t * TRIANGLE_VERTEX_STRIDE);
    t++;
  };
  for (let layer = 0; layer < 2; layer++) {
    const ox = 100 + layer * 300;
    const oy = 60 + layer * 200;
    const z = layer === 0 ? 0.6 : 0.4;
    const corner = (i: number, j: number): [number, number] => {
      // Deterministic jitter per grid vertex, so that neighbouring triangles share their vertices exactly.
      const h = Math.sin(i * 12.9898 + j * 78.233 + layer) * 43758.5453;
      const jx = (h - Math.floor(h) - 0.5) * 0.4 * cell;
      const jy = (h * 7 - Math.floor(h * 7) - 0.5) * 0.4 * cell;
      return [ox + i * cell + jx, oy + j * cell + jy];
    };
    for (let j = 0; j < rowsPerLayer && t < n * 3; j++) {
      for (let i = 0; i < cols && t < n * 3; i++) {
        const [p00, p10, p11, p01] = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)];
        for (const p of [p00, p10, p11, p00, p11, p01]) put(p[0], p[1], z + (rnd() - 0.5) * 0.1);
      }
    }
  }
  return v;
}

/**
 * Like timeInterleaved, but the median process CPU time of one run, in ms: on a machine shared with
 * other jobs the wall clock also counts the time this process waits for a core; CPU time does not.
 */
function cpuInterleaved(fns: ReadonlyArray<() => void>, runs: number): number[] {
  for (const f of fns) f();
  const ms: number[][] = fns.map(() => []);
  for (let i = 0; i < runs; i++) {
    fns.forEach((f, k) => {
      const u = process.cpuUsage();
      f();
      const d = process.cpuUsage(u);
      ms[k]?.push((d.user + d.system) / 1000);
    });
  }
  return ms.map((m) => {
    m.sort((a, b) => a - b);
    return m[Math.floor(m.length / 2)] ?? NaN;
  });
}

function load(): string {
  return `load average ${(loadavg()[0] ?? NaN).toFixed(1)} on ${availableParallelism()} cores`;
}

function benchTriangles(label: string, v: Float32Array, n: number): void {
  const fb = new Framebuffer(W, H);
  let covered = 0;
  const fill = (): void => {
    fb.depth.fill(Infinity);
    covered = 0;
    for (let t = 0; t < n; t++) covered += fillTriangle(fb, v, 3 * t, 3 * t + 1, 3 * t + 2);
  };
  fill();
  const pixels = covered;
  const color = fb.color;
  const depth = fb.depth;
  const size = W * H;
  // The ceiling: the same number of colour and depth stores, sequential, nothing computed.
  const store = (): void => {
    depth.fill(Infinity);
    for (let i = 0, j = 0; i < pixels; i++, j++) {
      if (j === size) j = 0;
      depth[j] = 0.5;
      color[j] = 0xff808080;
    }
  };
  const [tri, ceil] = timeInterleaved([fill, store], 15);
  const [triCpu, ceilCpu] = cpuInterleaved([fill, store], 15);
  if (tri === undefined || ceil === undefined || triCpu === undefined || ceilCpu === undefined) return;
  const mpx = (pixels / tri.medianMs) * 1e-3;
  const mpxCpu = (pixels / triCpu) * 1e-3;
  report(
    `fillTriangle, ${label}`,
    `${rate(pixels, tri.medianMs, 'px')} median, ${rate(pixels, tri.bestMs, 'px')} best (${(pixels / 1e6).toFixed(2)} Mpx, ${(n / tri.medianMs).toFixed(0)} k tris/s)`,
    { ok: mpx >= 100, text: '>= 100 Mpx/s' },
  );
  report(
    '  per-pixel store loop (ceiling)',
    `${rate(pixels, ceil.medianMs, 'px')} median, ${rate(pixels, ceil.bestMs, 'px')} best`,
  );
  report('  fillTriangle / ceiling', `${((ceil.medianMs / tri.medianMs) * 100).toFixed(0)}%`);
  report(
    '  fillTriangle by CPU time',
    `${rate(pixels, triCpu, 'px')}, ceiling ${rate(pixels, ceilCpu, 'px')}`,
    {
      ok: mpxCpu >= 100,
      text: '>= 100 Mpx/s',
    },
  );
  report('  machine', load());
}

export function run(): void {
  benchLines();
  const n = 10000;
  benchTriangles('10k mesh tris', meshTriangles(n), n);
  benchTriangles('10k scattered tris', scatteredTriangles(n), n);
}
