// The AR picture: a procedural room (no camera: a tiny ray caster of a box-shaped room with a window and a door)
// as the world behind an optical see-through display, and the display's mix of its rendered layer with that
// world (core arMix per pixel, inside the display's field only). The loops write straight into framebuffers.
import type { ArMix } from '../core/hmd';
import { packRGBA, type Framebuffer } from './framebuffer';

/** The room, metres: the eye 1.6 m above the floor, the back wall 4 m ahead, side walls 2.5 m to each side. */
const EYE_H = 1.6;
const BACK = 4;
const SIDE = 2.5;
const CEIL = 2.7;

const WALL = [214, 200, 176] as const;
const SIDEWALL = [190, 176, 152] as const;
const CEILING = [236, 232, 224] as const;
const PLANK_A = [150, 106, 66] as const;
const PLANK_B = [128, 88, 52] as const;
const DOOR = [112, 70, 40] as const;
const FRAME = [245, 245, 240] as const;
const SKY_TOP = [120, 170, 225] as const;
const SKY_LOW = [200, 225, 245] as const;

/** Darker with distance: 5 % per metre, at most 35 %. */
const k = (d: number): number => 1 - Math.min(0.35, d * 0.05);

function put(out: Uint32Array, i: number, c: readonly number[], k: number): void {
  out[i] = packRGBA((c[0] ?? 0) * k, (c[1] ?? 0) * k, (c[2] ?? 0) * k);
}

/** The back wall's colour at (x, y) on it (y above the floor): the window with the sky, the door, the skirting. */
function backWall(out: Uint32Array, i: number, x: number, y: number, k: number): void {
  if (x > -1.7 && x < -0.3 && y > 0.9 && y < 2.2) {
    const inner = x > -1.62 && x < -0.38 && y > 0.98 && y < 2.12 && Math.abs(x + 1) > 0.03;
    if (!inner) return put(out, i, FRAME, k);
    const s = (y - 0.98) / 1.14;
    out[i] = packRGBA(
      SKY_LOW[0] + (SKY_TOP[0] - SKY_LOW[0]) * s,
      SKY_LOW[1] + (SKY_TOP[1] - SKY_LOW[1]) * s,
      SKY_LOW[2] + (SKY_TOP[2] - SKY_LOW[2]) * s,
    );
    return;
  }
  if (x > 0.7 && x < 1.6 && y < 2.05)
    return put(out, i, Math.abs(x - 1.5) < 0.03 && y > 0.95 && y < 1.05 ? FRAME : DOOR, k);
  put(out, i, y < 0.1 ? FRAME : WALL, k);
}

/**
 * The room as the eye sees it looking straight at the back wall, with a horizontal field of view `fovX`
 * (radians) across the image's width (square pixels). Every pixel casts one ray and takes the nearest of the
 * floor, the ceiling, the side walls and the back wall, darkened a little with distance.
 */
export function drawRoomInto(fb: Framebuffer, fovX: number): void {
  const w = fb.width;
  const hgt = fb.height;
  const out = fb.color;
  const f = w / 2 / Math.tan(fovX / 2);
  const cx = w / 2;
  const cy = hgt / 2;
  for (let row = 0; row < hgt; row++) {
    const v = (cy - row - 0.5) / f;
    for (let col = 0; col < w; col++) {
      const u = (col + 0.5 - cx) / f;
      const i = row * w + col;
      // Distances along the ray (its depth component is 1): back wall, side wall, floor or ceiling.
      let t = BACK;
      const ts = u !== 0 ? SIDE / Math.abs(u) : Infinity;
      const tf = v < 0 ? EYE_H / -v : v > 0 ? (CEIL - EYE_H) / v : Infinity;
      if (tf < t && tf <= ts) {
        t = tf;
        if (v > 0) {
          put(out, i, CEILING, k(t));
          continue;
        }
        // Planks 0.2 m wide along the depth, joints every 1.2 m, staggered.
        const x = u * t;
        const p = Math.floor(x / 0.2);
        const joint = (t + (p & 1) * 0.6) % 1.2 < 0.02;
        put(out, i, joint ? PLANK_B : (p & 1) === 0 ? PLANK_A : PLANK_B, k(t) * (joint ? 0.8 : 1));
        continue;
      }
      if (ts < t) {
        put(out, i, SIDEWALL, k(ts));
        continue;
      }
      backWall(out, i, u * t, EYE_H + v * t, k(t));
    }
  }
}

/** The display's field in pixels of the picture: columns x0 ≤ x < x1, rows y0 ≤ row < y1. */
export interface PixelRect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * out = the see-through display: inside `rect` core arMix of the rendered layer (its alpha the coverage) with
 * the world behind, outside it the world through the glass (coverage 0: T·B). The same float operations as
 * core arMix per channel, so the bytes are arMix's rounded. out may be `world` or `layer`.
 */
export function arCompositeInto(
  out: Framebuffer,
  layer: Framebuffer,
  world: Framebuffer,
  transmission: number,
  opacity: number,
  mode: ArMix,
  rect: PixelRect,
): void {
  if (
    layer.width !== out.width ||
    world.width !== out.width ||
    layer.height !== out.height ||
    world.height !== out.height
  )
    throw new RangeError('AR mix: the images must have the same size');
  if (!(transmission >= 0 && transmission <= 1 && opacity >= 0 && opacity <= 1))
    throw new RangeError('AR mix: transmission and opacity must lie in [0, 1]');
  const o = out.bytes;
  const l = layer.bytes;
  const b = world.bytes;
  const w = out.width;
  const additive = mode === 'additive';
  // The byte view is r, g, b, a on every platform.
  for (let row = 0; row < out.height; row++) {
    const inRows = row >= rect.y0 && row < rect.y1;
    for (let col = 0; col < w; col++) {
      const j = 4 * (row * w + col);
      const a = inRows && col >= rect.x0 && col < rect.x1 ? opacity * (l[j + 3]! / 255) : 0;
      const keep = additive ? transmission : (1 - a) * transmission;
      o[j] = Math.round(255 * Math.min(1, a * (l[j]! / 255) + keep * (b[j]! / 255)));
      o[j + 1] = Math.round(255 * Math.min(1, a * (l[j + 1]! / 255) + keep * (b[j + 1]! / 255)));
      o[j + 2] = Math.round(255 * Math.min(1, a * (l[j + 2]! / 255) + keep * (b[j + 2]! / 255)));
      o[j + 3] = 255;
    }
  }
}

/** Makes a layer opaque for showing it: where nothing was drawn (alpha 0, colour 0) it becomes black. */
export function onBlack(fb: Framebuffer): void {
  const c = fb.color;
  const opaque = packRGBA(0, 0, 0, 255);
  for (let i = 0; i < c.length; i++) c[i] = (c[i]! | opaque) >>> 0;
}
