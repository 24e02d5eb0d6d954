// The "Scanline fill" model: the polygon as a strict URL list, presets, vertex edits as pure functions, and the trace.
import { custom, type ParamValues } from '../../services/params';
import {
  orientSign,
  scanlineEdgeTable,
  scanlineSteps,
  type EdgeTable,
  type EdgeTableEntry,
  type Polygon,
  type ScanlineStep,
} from '../../core';

/** The grid: x 0 … W − 1, y 0 … H − 1. */
export const W = 16;
export const H = 12;
export const MIN_VERTICES = 3;
export const MAX_VERTICES = 12;

export type Vertex = [number, number];

/** Presets: the lecture's kind of example first (its AET at y = 3 holds BC and DA, its ET then still AB). */
export const PRESETS = {
  lecture: [
    [0, 5],
    [4, 6],
    [6, 2],
    [2, 1],
  ],
  concave: [
    [1, 1],
    [13, 1],
    [13, 10],
    [9, 10],
    [7, 4],
    [4, 10],
    [1, 10],
  ],
  star: [
    [2, 1],
    [7, 10],
    [12, 1],
    [1, 7],
    [13, 7],
  ],
  house: [
    [2, 1],
    [11, 1],
    [11, 6],
    [6.5, 10],
    [2, 6],
  ],
  triangle: [
    [1, 1],
    [14, 4],
    [5, 10],
  ],
} as const satisfies Record<string, ReadonlyArray<readonly [number, number]>>;
export type PresetName = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

const COORD = '(\\d{1,2}(?:\\.5)?)';
const VERTEX = new RegExp(`^${COORD},${COORD}$`);

/** "x,y;x,y;…": 3 to 12 vertices, coordinates integers or halves inside the grid; anything else is refused. */
export function parsePolygon(text: string): { ok: true; value: Vertex[] } | { ok: false; reason: string } {
  if (text.length > 200) return { ok: false, reason: 'too long' };
  const parts = text.split(';');
  if (parts.length < MIN_VERTICES || parts.length > MAX_VERTICES) {
    return { ok: false, reason: `needs ${MIN_VERTICES} to ${MAX_VERTICES} vertices "x,y" separated by ";"` };
  }
  const out: Vertex[] = [];
  for (const part of parts) {
    const m = VERTEX.exec(part.trim());
    if (m === null) return { ok: false, reason: `"${part}" is not a vertex x,y (integers or .5)` };
    const x = Number(m[1]);
    const y = Number(m[2]);
    if (x > W - 1 || y > H - 1)
      return { ok: false, reason: `(${x}, ${y}) lies outside 0…${W - 1} × 0…${H - 1}` };
    out.push([x, y]);
  }
  return { ok: true, value: out };
}

export function formatPolygon(poly: readonly Vertex[]): string {
  return poly.map(([x, y]) => `${x},${y}`).join(';');
}

function clonePreset(name: PresetName): Vertex[] {
  return PRESETS[name].map(([x, y]) => [x, y] as Vertex);
}

export const params = {
  poly: custom<Vertex[], 'poly'>(clonePreset('lecture'), 'poly', {
    parse: parsePolygon,
    format: formatPolygon,
    equals: (a, b) => formatPolygon(a) === formatPolygon(b),
  }),
  // The scanline index; a custom parameter so that the stepper is its only control.
  s: custom<number, 'scanline'>(0, 'scanline', {
    parse(text) {
      if (!/^\d{1,2}$/.test(text)) return { ok: false, reason: 'not a scanline number' };
      return { ok: true, value: Number(text) };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
  }),
} as const;

export type Params = ParamValues<typeof params>;

export function presetPolygon(name: PresetName): Vertex[] {
  return clonePreset(name);
}

/** The letter name of vertex i, as the core names edges (A, B, …). */
export function vertexName(i: number): string {
  return String.fromCharCode(65 + (i % 26));
}

export function moveVertex(poly: readonly Vertex[], i: number, x: number, y: number): Vertex[] {
  const cx = Math.max(0, Math.min(W - 1, x));
  const cy = Math.max(0, Math.min(H - 1, y));
  return poly.map((v, k) => (k === i ? [cx, cy] : [v[0], v[1]]));
}

/** Inserts a vertex after vertex i (on edge i → i + 1); refused (same list) at MAX_VERTICES. */
export function insertVertex(poly: readonly Vertex[], i: number, at: Vertex): Vertex[] {
  if (poly.length >= MAX_VERTICES || i < 0 || i >= poly.length) return poly.map((v) => [v[0], v[1]]);
  const out = poly.map((v) => [v[0], v[1]] as Vertex);
  out.splice(i + 1, 0, [Math.max(0, Math.min(W - 1, at[0])), Math.max(0, Math.min(H - 1, at[1]))]);
  return out;
}

/** The midpoint of edge i snapped to the half grid: where "add vertex" puts the new one. */
export function edgeMidpoint(poly: readonly Vertex[], i: number): Vertex {
  const a = poly[i] ?? [0, 0];
  const b = poly[(i + 1) % poly.length] ?? [0, 0];
  return [Math.round(a[0] + b[0]) / 2, Math.round(a[1] + b[1]) / 2];
}

/** Removes vertex i; refused (same list) when only MIN_VERTICES are left. */
export function deleteVertex(poly: readonly Vertex[], i: number): Vertex[] {
  if (poly.length <= MIN_VERTICES) return poly.map((v) => [v[0], v[1]]);
  return poly.filter((_v, k) => k !== i).map((v) => [v[0], v[1]]);
}

/** The edge (its start vertex index) within `maxDist` of the point, nearest first, or -1. */
export function nearestEdge(poly: readonly Vertex[], x: number, y: number, maxDist = 0.45): number {
  let best = -1;
  let bestD = maxDist;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i] ?? [0, 0];
    const b = poly[(i + 1) % poly.length] ?? [0, 0];
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / len2));
    const d = Math.hypot(x - (a[0] + t * dx), y - (a[1] + t * dy));
    if (d <= bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

/** All vertices on one line (or one point): the polygon has no area and fills nothing. */
export function isCollapsed(poly: Polygon): boolean {
  const a = poly[0];
  if (a === undefined) return true;
  const b = poly.find((v) => v[0] !== a[0] || v[1] !== a[1]);
  if (b === undefined) return true;
  return poly.every((c) => orientSign(a[0], a[1], b[0], b[1], c[0], c[1]) === 0);
}

export interface ScanTrace {
  et: EdgeTable;
  steps: ScanlineStep[];
}

/** The edge table and every scanline of the algorithm (RangeError from the core for a bad polygon). */
export function scanTrace(poly: Polygon): ScanTrace {
  return { et: scanlineEdgeTable(poly), steps: [...scanlineSteps(poly)] };
}

/** Where an ET edge is while scanline y is processed. */
export type EdgeStatus = 'waiting' | 'active' | 'done' | 'never';
export function edgeStatus(e: EdgeTableEntry, y: number): EdgeStatus {
  if (!e.crossesScanline) return 'never';
  if (y < e.firstScanline) return 'waiting';
  if (y > e.lastScanline) return 'done';
  return 'active';
}
