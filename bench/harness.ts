// Benchmark helpers: time a function over repeated runs and print rates and ratios measured in this same run.
import { PerformanceObserver } from 'node:perf_hooks';
import type { ShadeHook } from '../src/render/pipeline';

export interface Timing {
  /** Best (smallest) time of one run, in milliseconds. */
  bestMs: number;
  /** Median time of one run, in milliseconds. */
  medianMs: number;
}

/** Runs `fn` once to warm up, then `runs` times, and returns the best and median time of one run. */
export function time(fn: () => void, runs = 7): Timing {
  fn();
  const ms: number[] = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    ms.push(performance.now() - t0);
  }
  ms.sort((a, b) => a - b);
  return { bestMs: ms[0] ?? NaN, medianMs: ms[Math.floor(ms.length / 2)] ?? NaN };
}

/** Times several functions interleaved (a, b, c, a, b, c, …) so that machine noise hits them alike. */
export function timeInterleaved(fns: ReadonlyArray<() => void>, runs = 7): Timing[] {
  for (const f of fns) f();
  const ms: number[][] = fns.map(() => []);
  for (let i = 0; i < runs; i++) {
    fns.forEach((f, k) => {
      const t0 = performance.now();
      f();
      ms[k]?.push(performance.now() - t0);
    });
  }
  return ms.map((m) => {
    m.sort((a, b) => a - b);
    return { bestMs: m[0] ?? NaN, medianMs: m[Math.floor(m.length / 2)] ?? NaN };
  });
}

/**
 * The garbage collections (minor and major) V8 reports while `fn` runs `runs` times, after one warm-up run.
 * A frame that allocates per pixel (a heap number is 16 bytes; a 1920×1080 frame at least 16 MB) fills the
 * young generation at least once per frame; an allocation-free frame causes none, or one now and then from
 * the bench's own small per-call objects.
 */
export async function collections(fn: () => void, runs: number): Promise<number> {
  fn();
  let n = 0;
  const observer = new PerformanceObserver((list) => {
    n += list.getEntries().length;
  });
  observer.observe({ entryTypes: ['gc'] });
  for (let i = 0; i < runs; i++) fn();
  // The entries arrive asynchronously: let them in before counting.
  await new Promise((resolve) => setTimeout(resolve, 100));
  observer.disconnect();
  return n;
}

/** "12.3 M/s" style rate of `count` items per `ms` milliseconds. */
export function rate(count: number, ms: number, unit: string): string {
  const perS = (count / ms) * 1000;
  if (perS >= 1e6) return `${(perS / 1e6).toFixed(1)} M${unit}/s`;
  if (perS >= 1e3) return `${(perS / 1e3).toFixed(1)} k${unit}/s`;
  return `${perS.toFixed(0)} ${unit}/s`;
}

/** Prints one result line, with the pass/fail of a stated target where there is one. */
export function report(name: string, detail: string, target?: { ok: boolean; text: string }): void {
  const verdict = target === undefined ? '' : `  [${target.ok ? 'meets' : 'MISSES'} ${target.text}]`;
  process.stdout.write(`${name.padEnd(44)} ${detail}${verdict}\n`);
}

/** A Lambert term with one directional light: the per-vertex work a Gouraud frame pays (the 3D suites' shading). */
export const lambert: ShadeHook = (_p, n, c) => {
  const d = Math.max(0, 0.48 * (n[0] ?? 0) + 0.6 * (n[1] ?? 0) + 0.64 * (n[2] ?? 0));
  c[0] = (c[0] ?? 0) * (0.15 + 0.85 * d);
  c[1] = (c[1] ?? 0) * (0.15 + 0.85 * d);
  c[2] = (c[2] ?? 0) * (0.15 + 0.85 * d);
};
