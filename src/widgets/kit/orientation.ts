// Drawing an orientation in 3D for the rotation widgets: world axes, a box coloured by its own axes, its axis
// arrows, optional gimbal rings, a rotation axis and a path; one camera and scratch buffers shared by the views.
import { degToRad } from '../../core';
import type { ReadonlyMat4 } from 'gl-matrix';
import { withAlpha, type View2D } from '../../render/scene2d';
import { Camera3D } from '../../render/wire3d';
import type { ScenePalette } from './scene-canvas';

const IDENTITY = Float64Array.from([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const RING = 49;
const ring = new Float64Array(RING * 3);
const EYE = [3.4, 2.6, 4.6] as const;
const ORIGIN = [0, 0, 0] as const;
const UP = [0, 1, 0] as const;
const A: [number, number, number] = [0, 0, 0];
const B: [number, number, number] = [0, 0, 0];

const camera = new Camera3D();

interface OrientationExtras {
  /** Unit rotation axis to draw through the origin. */
  axis?: readonly [number, number, number];
  /** Gimbal axes (outer α, middle β, inner γ) as world vectors; rings are drawn perpendicular to them. */
  gimbal?: ReadonlyArray<readonly [number, number, number]>;
  /** Paths as packed xyz triples (world), each with its point count and colour key. */
  paths?: ReadonlyArray<{ xyz: Float64Array; n: number; style: 'accent' | 'accent2' | 'muted' }>;
  /** Faint orientations (start and end) drawn as axis arrows only. */
  ghosts?: readonly ReadonlyMat4[];
}

/** Sets the camera for the view's framebuffer (a fixed eye on the diagonal, y up, 40° field of view). */
function setCamera(view: View2D): void {
  camera.set(EYE, ORIGIN, UP, degToRad(40), view.fb.width, view.fb.height);
}

function circle(
  view: View2D,
  n: readonly [number, number, number],
  r: number,
  c: ReturnType<typeof withAlpha>,
  width: number,
): void {
  // Two unit vectors perpendicular to n span the ring's plane.
  const [nx, ny, nz] = n;
  const len = Math.hypot(nx, ny, nz) || 1;
  const ux = nx / len,
    uy = ny / len,
    uz = nz / len;
  // Pick the coordinate axis least parallel to n.
  const ax = Math.abs(ux) < 0.9 ? 1 : 0;
  const ay = ax === 1 ? 0 : 1;
  // p = a × u, q = u × p
  let px = ay * uz - 0 * uy,
    py = 0 * ux - ax * uz,
    pz = ax * uy - ay * ux;
  const pl = Math.hypot(px, py, pz) || 1;
  px /= pl;
  py /= pl;
  pz /= pl;
  const qx = uy * pz - uz * py,
    qy = uz * px - ux * pz,
    qz = ux * py - uy * px;
  for (let i = 0; i < RING; i++) {
    const t = (2 * Math.PI * i) / (RING - 1);
    const c0 = Math.cos(t) * r,
      s0 = Math.sin(t) * r;
    ring[3 * i] = px * c0 + qx * s0;
    ring[3 * i + 1] = py * c0 + qy * s0;
    ring[3 * i + 2] = pz * c0 + qz * s0;
  }
  camera.polyline(view, IDENTITY, ring, RING, c, width);
}

/** Draws the whole scene for orientation R (a rotation mat4). */
export function drawOrientation(
  view: View2D,
  pal: ScenePalette,
  R: ReadonlyMat4,
  extras: OrientationExtras = {},
): void {
  setCamera(view);
  view.clear(pal.bg);
  const dim = withAlpha(pal.muted, 0.55);
  for (let k = 0; k < 3; k++) {
    A[0] = A[1] = A[2] = 0;
    B[0] = B[1] = B[2] = 0;
    A[k] = -2.2;
    B[k] = 2.2;
    camera.line(view, IDENTITY, A, B, dim, 1.5);
  }
  if (extras.gimbal !== undefined) {
    const colours = [pal.accent2, pal.good, pal.accent];
    extras.gimbal.forEach((g, i) => circle(view, g, 2.0 - 0.25 * i, withAlpha(colours[i] ?? pal.fg, 0.8), 3));
  }
  if (extras.axis !== undefined) {
    const [x, y, z] = extras.axis;
    A[0] = -2.4 * x;
    A[1] = -2.4 * y;
    A[2] = -2.4 * z;
    B[0] = 2.4 * x;
    B[1] = 2.4 * y;
    B[2] = 2.4 * z;
    camera.line(view, IDENTITY, A, B, pal.fg, 3);
  }
  for (const g of extras.ghosts ?? []) {
    camera.arrow(view, g, 1.5, 0, 0, withAlpha(pal.accent2, 0.35), 2);
    camera.arrow(view, g, 0, 1.5, 0, withAlpha(pal.good, 0.35), 2);
    camera.arrow(view, g, 0, 0, 1.5, withAlpha(pal.accent, 0.35), 2);
  }
  camera.box(view, R, 1.0, 0.55, 0.3, [pal.accent2, pal.good, pal.accent], pal.fg);
  camera.arrow(view, R, 1.7, 0, 0, pal.accent2, 3);
  camera.arrow(view, R, 0, 1.7, 0, pal.good, 3);
  camera.arrow(view, R, 0, 0, 1.7, pal.accent, 3);
  for (const p of extras.paths ?? []) {
    // The method's own path strong, the other one faint: both must stay readable where they cross.
    const c =
      p.style === 'accent' ? pal.fg : p.style === 'accent2' ? pal.accent2 : withAlpha(pal.muted, 0.35);
    camera.polyline(view, IDENTITY, p.xyz, p.n, c, p.style === 'muted' ? 2 : 3.5);
  }
}

/** Axis names at the ends of the world axes (overlay text). */
export function axisNames(ctx: CanvasRenderingContext2D, pal: ScenePalette, dpr: number): void {
  ctx.save();
  ctx.fillStyle = pal.css.muted;
  ctx.font = `${Math.round(13 * dpr * pal.fontScale)}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const names = ['x', 'y', 'z'];
  for (let k = 0; k < 3; k++) {
    const p = [0, 0, 0];
    p[k] = 2.45;
    const [x, y] = camera.toDevice(IDENTITY, p[0] ?? 0, p[1] ?? 0, p[2] ?? 0);
    if (Number.isFinite(x)) ctx.fillText(names[k] ?? '', x, y);
  }
  ctx.restore();
}
