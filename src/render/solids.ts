// Ray casting the colour solids (the RGB cube and the HSV hexcone) with an orthographic camera; allocation-free per pixel.
import { degToRad, radToDeg } from '../core';
import { packColor, type Framebuffer } from './framebuffer';
import { hsvInto } from './colourpics';

/**
 * An orthographic camera orbiting the solid's centre: yaw turns about the vertical axis, pitch tilts towards
 * it. `u` (right), `v` (up) and `w` (towards the viewer) are the lecture's camera axes, as core lookAt builds
 * them from eye, target and up; they are computed in place here so that a drag allocates nothing.
 */
export class OrbitCamera {
  readonly u = new Float64Array(3);
  readonly v = new Float64Array(3);
  readonly w = new Float64Array(3);
  /** World units across the picture's shorter side. */
  span = 2;

  constructor(yawDeg = 30, pitchDeg = 25) {
    this.set(yawDeg, pitchDeg);
  }

  /** World z is up (blue for the cube, value for the cone). */
  set(yawDeg: number, pitchDeg: number): void {
    const y = degToRad(yawDeg);
    const p = degToRad(pitchDeg);
    // w: from the target to the eye.
    const wx = Math.cos(p) * Math.cos(y);
    const wy = Math.cos(p) * Math.sin(y);
    const wz = Math.sin(p);
    this.w[0] = wx;
    this.w[1] = wy;
    this.w[2] = wz;
    // u = up × w, normalised (up = z); v = w × u.
    const ul = Math.hypot(wy, wx) || 1;
    const ux = -wy / ul;
    const uy = wx / ul;
    this.u[0] = ux;
    this.u[1] = uy;
    this.u[2] = 0;
    this.v[0] = wy * 0 - wz * uy;
    this.v[1] = wz * ux - wx * 0;
    this.v[2] = wx * uy - wy * ux;
  }
}

/**
 * Projects world point (x, y, z) relative to `centre` into picture pixels (y down) of a width×height picture;
 * writes [px, py, depth] into out (depth grows towards the viewer).
 */
export function project(
  out: Float64Array,
  cam: OrbitCamera,
  cx: number,
  cy: number,
  cz: number,
  x: number,
  y: number,
  z: number,
  width: number,
  height: number,
): Float64Array {
  const dx = x - cx;
  const dy = y - cy;
  const dz = z - cz;
  const scale = Math.min(width, height) / cam.span;
  const { u, v, w } = cam;
  out[0] = width / 2 + (dx * (u[0] ?? 0) + dy * (u[1] ?? 0) + dz * (u[2] ?? 0)) * scale;
  out[1] = height / 2 - (dx * (v[0] ?? 0) + dy * (v[1] ?? 0) + dz * (v[2] ?? 0)) * scale;
  out[2] = dx * (w[0] ?? 0) + dy * (w[1] ?? 0) + dz * (w[2] ?? 0);
  return out;
}

const HEX_APOTHEM = Math.cos(Math.PI / 6);
/** Outward normals of the hexagon's six sides (vertices at 0°, 60°, …; sides face 30°, 90°, …). */
const SIDE_NX = new Float64Array(6);
const SIDE_NY = new Float64Array(6);
for (let k = 0; k < 6; k++) {
  SIDE_NX[k] = Math.cos(Math.PI / 6 + (k * Math.PI) / 3);
  SIDE_NY[k] = Math.sin(Math.PI / 6 + (k * Math.PI) / 3);
}

/** The hexagonal norm: 1 on the hexagon with vertices at radius 1 at 0°, 60°, … */
export function hexNorm(x: number, y: number): number {
  let m = 0;
  for (let k = 0; k < 6; k++) {
    const d = x * (SIDE_NX[k] ?? 0) + y * (SIDE_NY[k] ?? 0);
    if (d > m) m = d;
  }
  return m / HEX_APOTHEM;
}

/**
 * The hexcone point of an HSV colour: height v, hue angle h, hexagonal radius s·v (so the side faces hold the
 * pure hues, s = 1, and the axis the greys). Written into out as [x, y, z].
 */
export function hsvToConePoint(out: Float64Array, h: number, s: number, v: number): Float64Array {
  const a = degToRad(h);
  const cx = Math.cos(a);
  const cy = Math.sin(a);
  const n = hexNorm(cx, cy);
  const r = (s * v) / n;
  out[0] = r * cx;
  out[1] = r * cy;
  out[2] = v;
  return out;
}

const rgbScratch = new Float64Array(3);

/** Where a ray from pixel centre (px, row) starts and goes: origin on a plane far in front, direction −w. */
function rayOrigin(
  cam: OrbitCamera,
  cx: number,
  cy: number,
  cz: number,
  px: number,
  py: number,
  width: number,
  height: number,
  o: Float64Array,
): void {
  const scale = Math.min(width, height) / cam.span;
  const a = (px - width / 2) / scale;
  const b = (height / 2 - py) / scale;
  const { u, v, w } = cam;
  o[0] = cx + a * (u[0] ?? 0) + b * (v[0] ?? 0) + 4 * (w[0] ?? 0);
  o[1] = cy + a * (u[1] ?? 0) + b * (v[1] ?? 0) + 4 * (w[1] ?? 0);
  o[2] = cz + a * (u[2] ?? 0) + b * (v[2] ?? 0) + 4 * (w[2] ?? 0);
}

const orig = new Float64Array(3);

/**
 * The RGB cube cut to [0, cut]³ (cut = 1: the whole cube), each surface point in its own colour (r, g, b) = (x, y, z).
 * Edges are darkened slightly so the shape reads; returns nothing, writes colour and depth (−t, smaller is nearer).
 */
export function renderCube(fb: Framebuffer, cam: OrbitCamera, cut: number, bg: number, edge: number): void {
  const { width, height, color, depth } = fb;
  const dx = -(cam.w[0] ?? 0);
  const dy = -(cam.w[1] ?? 0);
  const dz = -(cam.w[2] ?? 0);
  const m = cut > 0 ? cut : 1e-6;
  const edgeW = (1.6 * cam.span) / Math.min(width, height);
  for (let row = 0; row < height; row++) {
    for (let x = 0; x < width; x++) {
      rayOrigin(cam, 0.5, 0.5, 0.5, x + 0.5, row + 0.5, width, height, orig);
      const i = row * width + x;
      // Slab test against [0, m]^3.
      let t0 = -Infinity;
      let t1 = Infinity;
      for (let k = 0; k < 3; k++) {
        const o = orig[k] ?? 0;
        const d = k === 0 ? dx : k === 1 ? dy : dz;
        if (Math.abs(d) < 1e-12) {
          if (o < 0 || o > m) {
            t0 = Infinity;
            break;
          }
          continue;
        }
        let ta = (0 - o) / d;
        let tb = (m - o) / d;
        if (ta > tb) {
          const s = ta;
          ta = tb;
          tb = s;
        }
        if (ta > t0) t0 = ta;
        if (tb < t1) t1 = tb;
      }
      if (!(t0 <= t1) || t0 === Infinity) {
        color[i] = bg;
        depth[i] = Infinity;
        continue;
      }
      const px = (orig[0] ?? 0) + dx * t0;
      const py = (orig[1] ?? 0) + dy * t0;
      const pz = (orig[2] ?? 0) + dz * t0;
      const r = clamp(px, m);
      const g = clamp(py, m);
      const b = clamp(pz, m);
      // On an edge two coordinates sit at a bound.
      let bounds = 0;
      if (r < edgeW || r > m - edgeW) bounds++;
      if (g < edgeW || g > m - edgeW) bounds++;
      if (b < edgeW || b > m - edgeW) bounds++;
      color[i] = bounds >= 2 ? edge : packColor(r, g, b);
      depth[i] = t0;
    }
  }
}

function clamp(v: number, m: number): number {
  return v < 0 ? 0 : v > m ? m : v;
}

/**
 * The HSV hexcone (apex = black at z = 0, the hexagon of pure hues around white at z = 1), cut at height `cut`
 * (the top face is then the hue-saturation hexagon of value cut). Each surface point gets its HSV colour.
 */
export function renderCone(fb: Framebuffer, cam: OrbitCamera, cut: number, bg: number, edge: number): void {
  const { width, height, color, depth } = fb;
  const dx = -(cam.w[0] ?? 0);
  const dy = -(cam.w[1] ?? 0);
  const dz = -(cam.w[2] ?? 0);
  const top = cut > 0 ? cut : 1e-6;
  const edgeW = (1.6 * cam.span) / Math.min(width, height);
  for (let row = 0; row < height; row++) {
    for (let x = 0; x < width; x++) {
      rayOrigin(cam, 0, 0, 0.5, x + 0.5, row + 0.5, width, height, orig);
      const i = row * width + x;
      const ox = orig[0] ?? 0;
      const oy = orig[1] ?? 0;
      const oz = orig[2] ?? 0;
      // Convex polyhedron: side k is n_k·(x, y) − apothem·z ≤ 0, the top z ≤ top. Kay-Kajiya style entry/exit.
      let t0 = -Infinity;
      let t1 = Infinity;
      let face = -1;
      let miss = false;
      for (let k = 0; k <= 6; k++) {
        let num: number;
        let den: number;
        if (k < 6) {
          const nx = SIDE_NX[k] ?? 0;
          const ny = SIDE_NY[k] ?? 0;
          num = -(nx * ox + ny * oy - HEX_APOTHEM * oz);
          den = nx * dx + ny * dy - HEX_APOTHEM * dz;
        } else {
          num = top - oz;
          den = dz;
        }
        if (Math.abs(den) < 1e-12) {
          if (num < 0) {
            miss = true;
            break;
          }
          continue;
        }
        const t = num / den;
        if (den < 0) {
          if (t > t0) {
            t0 = t;
            face = k;
          }
        } else if (t < t1) t1 = t;
      }
      if (miss || !(t0 <= t1) || face < 0) {
        color[i] = bg;
        depth[i] = Infinity;
        continue;
      }
      const px = ox + dx * t0;
      const py = oy + dy * t0;
      let pz = oz + dz * t0;
      // The upward side planes also bound the region z < 0 beyond the apex: only the cone above it counts.
      if (pz < -1e-9) {
        color[i] = bg;
        depth[i] = Infinity;
        continue;
      }
      if (pz < 0) pz = 0;
      const rad = hexNorm(px, py);
      let a = radToDeg(Math.atan2(py, px));
      if (a < 0) a += 360;
      const s = pz > 1e-9 ? Math.min(1, rad / pz) : 0;
      // Edges: the rim of the top face, and the six slanted edges where two sides meet.
      // Seen at a grazing angle the top face is squeezed by |dz|: widen its rim so the line stays solid.
      const rim =
        face === 6
          ? top - rad < (edgeW * 1.2) / Math.max(0.35, Math.abs(dz))
          : pz - rad < edgeW * 1.2 && pz > top - edgeW;
      let slant = false;
      if (face < 6 && rad > 1e-9) {
        const frac = (a / 60) % 1;
        slant = Math.min(frac, 1 - frac) * degToRad(60) * rad < edgeW * 0.9;
      }
      if (rim || slant) color[i] = edge;
      else {
        hsvInto(rgbScratch, a, s, pz);
        color[i] = packColor(rgbScratch[0] ?? 0, rgbScratch[1] ?? 0, rgbScratch[2] ?? 0);
      }
      depth[i] = t0;
    }
  }
}
