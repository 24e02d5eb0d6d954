// The "Rays and intersections" model: the parameter table and the 3D objects of the cross-section z = 0, fed to the core's detail functions.
import { choice, num, type ParamValues } from '../../services/params';
import {
  discDetail,
  polygonDetail,
  sphereDetail,
  triangleDetail,
  type DiscDetail,
  type PolygonDetail,
  type SphereDetail,
  type TriangleDetail,
} from '../../core';

export const SHAPES = ['sphere', 'triangle', 'disc', 'square'] as const;
export type Shape = (typeof SHAPES)[number];

export const params = {
  shape: choice(SHAPES, 'sphere', 'shape'),
  ex: num(-4, -6, 6, 'ex', 0.01),
  ey: num(-1, -4, 4, 'ey', 0.01),
  // The aim point: d = aim − e, so p(1) is the aim point.
  ax: num(-2, -6, 6, 'ax', 0.01),
  ay: num(-0.5, -4, 4, 'ay', 0.01),
  // Object anchor (sphere/disc centre, triangle end P) and second point (rim point, triangle end Q).
  px: num(1.5, -6, 6, 'px', 0.01),
  py: num(0.5, -4, 4, 'py', 0.01),
  qx: num(3, -6, 6, 'qx', 0.01),
  qy: num(0.5, -4, 4, 'qy', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type V3 = [number, number, number];

/** The triangle stands across the figure's plane: A, B below it (z = −1), C above it (z = 1). */
export function triangleOf(p: Params): { A: V3; B: V3; C: V3 } {
  const mx = (p.px + p.qx) / 2;
  const my = (p.py + p.qy) / 2;
  return { A: [p.px, p.py, -1], B: [p.qx, p.qy, -1], C: [mx, my, 1] };
}

/** Disc and square: centre P, radius |Q − P|, in-plane direction u = (Q − P)/r, normal ⟂ u in the figure. */
export function discOf(p: Params): { centre: V3; normal: V3; radius: number; u: V3 } {
  const dx = p.qx - p.px;
  const dy = p.qy - p.py;
  const radius = Math.hypot(dx, dy);
  const u: V3 = radius > 0 ? [dx / radius, dy / radius, 0] : [0, 0, 0];
  return { centre: [p.px, p.py, 0], normal: [-u[1], u[0], 0], radius, u };
}

export function squareOf(p: Params): V3[] {
  const { centre: c, radius: r, u } = discOf(p);
  const corner = (su: number, sz: number): V3 => [c[0] + su * r * u[0], c[1] + su * r * u[1], sz * r];
  return [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
}

export type Analysis =
  | { shape: 'sphere'; e: V3; d: V3; centre: V3; radius: number; r: SphereDetail }
  | { shape: 'triangle'; e: V3; d: V3; tri: { A: V3; B: V3; C: V3 }; r: TriangleDetail }
  | { shape: 'disc'; e: V3; d: V3; disc: ReturnType<typeof discOf>; r: DiscDetail }
  | { shape: 'square'; e: V3; d: V3; disc: ReturnType<typeof discOf>; vertices: V3[]; r: PolygonDetail };

/** The hit computation for the current parameters (throws the core's RangeError on degenerate input). */
export function analyse(p: Params): Analysis {
  const e: V3 = [p.ex, p.ey, 0];
  const d: V3 = [p.ax - p.ex, p.ay - p.ey, 0];
  switch (p.shape) {
    case 'sphere': {
      const centre: V3 = [p.px, p.py, 0];
      const radius = Math.hypot(p.qx - p.px, p.qy - p.py);
      return { shape: 'sphere', e, d, centre, radius, r: sphereDetail(e, d, centre, radius) };
    }
    case 'triangle': {
      const tri = triangleOf(p);
      return { shape: 'triangle', e, d, tri, r: triangleDetail(e, d, tri.A, tri.B, tri.C) };
    }
    case 'disc': {
      const disc = discOf(p);
      return { shape: 'disc', e, d, disc, r: discDetail(e, d, disc.centre, disc.normal, disc.radius) };
    }
    case 'square': {
      const disc = discOf(p);
      const vertices = squareOf(p);
      return { shape: 'square', e, d, disc, vertices, r: polygonDetail(e, d, vertices) };
    }
  }
}

/** The t that counts (null for a miss; the triangle's t is the plane's even when the inside test fails). */
export function hitT(a: Analysis): number | null {
  if (a.shape === 'triangle') return a.r.hit ? a.r.t : null;
  return a.r.t;
}

/** Moves one handle; handles are e (eye), a (aim), p, q. */
export function moveHandle(p: Params, id: string, x: number, y: number): Params {
  const cx = Math.max(-6, Math.min(6, x));
  const cy = Math.max(-4, Math.min(4, y));
  switch (id) {
    case 'e':
      return { ...p, ex: cx, ey: cy };
    case 'a':
      return { ...p, ax: cx, ay: cy };
    case 'p': {
      // The object moves as a whole when its anchor is dragged.
      const dx = cx - p.px;
      const dy = cy - p.py;
      return { ...p, px: cx, py: cy, qx: clampX(p.qx + dx), qy: clampY(p.qy + dy) };
    }
    case 'q':
      return { ...p, qx: cx, qy: cy };
    default:
      return p;
  }
}

const clampX = (v: number): number => Math.max(-6, Math.min(6, Math.round(v * 100) / 100));
const clampY = (v: number): number => Math.max(-4, Math.min(4, Math.round(v * 100) / 100));
