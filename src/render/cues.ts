// The depth-cue scene: four equal balls at different depths on a ground plane under a directional light, drawn
// with the pipeline with each cue on or off (shading, relative size, planar projected shadows), and two passes
// over a finished image that read its depth buffer: aerial perspective (the colour mixed towards the sky) and
// depth of field (a box blur as wide as each pixel's circle of confusion, from a summed-area table).
import { mat4 } from 'gl-matrix';
import { planarShadowMatrix } from '../core/cues';
import { packRGBA, type Framebuffer } from './framebuffer';
import { icosphere, plane } from './meshes';
import { render, type Camera, type ShadeHook } from './pipeline';

export type CueObjectId = 'near' | 'mid' | 'far' | 'farthest';

export interface CueObject {
  id: CueObjectId;
  /** Where the ball stands on the ground (x, z; metres, the head at the origin looking down −z). */
  x: number;
  z: number;
}

/** The ground's height below the eyes and the balls' radius (metres). */
export const CUE_GROUND_Y = -0.8;
export const CUE_RADIUS = 0.3;
/** With the size cue off every ball is scaled by its distance over this one: all look as big as a ball here. */
export const CUE_SIZE_REFERENCE = 3;

export const CUE_OBJECTS: readonly CueObject[] = [
  { id: 'near', x: 0.5, z: -2 },
  { id: 'mid', x: -0.65, z: -3 },
  { id: 'far', x: 1.9, z: -6 },
  { id: 'farthest', x: -1.9, z: -10 },
];

/** The sky (the same in every theme: it is part of the picture) as bytes, and what aerial perspective mixes in. */
export const CUE_SKY: readonly [number, number, number] = [190, 214, 240];
const SKY = packRGBA(CUE_SKY[0], CUE_SKY[1], CUE_SKY[2]);
/** The balls' colour (bytes; unlit). */
export const CUE_BALL: readonly [number, number, number] = [235, 117, 46];
const BALL: [number, number, number] = [CUE_BALL[0] / 255, CUE_BALL[1] / 255, CUE_BALL[2] / 255];
const GROUND: [number, number, number] = [0.5, 0.6, 0.36];
const SHADOW: [number, number, number] = [0.22, 0.27, 0.16];

/** Towards the light (unit length): from the upper left, a little in front of the viewer. */
export const CUE_LIGHT: readonly [number, number, number] = (() => {
  const l = [-0.55, 1, 0.35];
  const n = Math.hypot(l[0] ?? 0, l[1] ?? 0, l[2] ?? 0);
  return [(l[0] ?? 0) / n, (l[1] ?? 0) / n, (l[2] ?? 0) / n];
})();

const lambert: ShadeHook = (_p, n, c) => {
  const d = Math.max(0, CUE_LIGHT[0] * (n[0] ?? 0) + CUE_LIGHT[1] * (n[1] ?? 0) + CUE_LIGHT[2] * (n[2] ?? 0));
  const k = 0.28 + 0.72 * d;
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
};

const ball = icosphere(CUE_RADIUS, 3);
const ground = plane(1, 12, 16);
const groundModel = mat4.scale(
  mat4.create(),
  mat4.fromTranslation(mat4.create(), [0, CUE_GROUND_Y, -8]),
  [12, 1, 7.5],
);
// The shadows lie 3 mm above the ground, so that the depth test keeps them on top of it.
const shadowMatrix = planarShadowMatrix(CUE_LIGHT, CUE_GROUND_Y + 0.003);
const ballModel = mat4.create();
const shadowModel = mat4.create();

/** How much a ball is scaled: 1 with the size cue, its distance over the reference without it. */
export function cueBallScale(o: CueObject, sizeCue: boolean): number {
  return sizeCue ? 1 : -o.z / CUE_SIZE_REFERENCE;
}

/** The ball's centre: it stands on the ground whatever its size. */
export function cueBallCentre(o: CueObject, sizeCue: boolean): [number, number, number] {
  return [o.x, CUE_GROUND_Y + CUE_RADIUS * cueBallScale(o, sizeCue), o.z];
}

export interface CueDraw {
  shading: boolean;
  size: boolean;
  shadows: boolean;
}

/** Draws the scene for one camera (clears colour and depth first). */
export function drawCueScene(fb: Framebuffer, camera: Camera, cues: CueDraw): void {
  fb.clear(SKY);
  const shade = cues.shading ? lambert : undefined;
  render(fb, ground, groundModel, camera, { color: GROUND, cull: 'none', shade });
  for (const o of CUE_OBJECTS) {
    const s = cueBallScale(o, cues.size);
    mat4.fromTranslation(ballModel, cueBallCentre(o, cues.size));
    mat4.scale(ballModel, ballModel, [s, s, s]);
    if (cues.shadows) {
      // Flattened, its triangles may turn round: no culling.
      mat4.multiply(shadowModel, shadowMatrix, ballModel);
      render(fb, ball, shadowModel, camera, { color: SHADOW, cull: 'none' });
    }
    render(fb, ball, ballModel, camera, { color: BALL, shade });
  }
}

// Numbers for the pixel loops (no heap numbers): near, far, then the pass's own.
const PASS = new Float64Array(8);

function aerialLoop(bytes: Uint8ClampedArray, depth: Float32Array, n: number): void {
  const near = PASS[0]!,
    far = PASS[1]!,
    beta = PASS[2]!;
  const sr = CUE_SKY[0],
    sg = CUE_SKY[1],
    sb = CUE_SKY[2];
  for (let i = 0; i < n; i++) {
    // The depth buffer's z in [0, 1] back to the distance along the view axis: d = n f / (f − z (f − n)).
    const d = (near * far) / (far - depth[i]! * (far - near));
    // The sky (z = +∞) gives d = −0 here: it is the sky colour already (t = 1).
    if (!(d > 0)) continue;
    const t = 1 - Math.exp(-beta * d);
    const o = 4 * i;
    // A Uint8ClampedArray rounds what it is given to the nearest byte itself.
    bytes[o] = bytes[o]! + t * (sr - bytes[o]!);
    bytes[o + 1] = bytes[o + 1]! + t * (sg - bytes[o + 1]!);
    bytes[o + 2] = bytes[o + 2]! + t * (sb - bytes[o + 2]!);
  }
}

/**
 * Aerial perspective over a finished image: every pixel mixed towards the sky by t = 1 − e^(−β·d) (core
 * aerialFactor), d its distance along the view axis from the depth buffer of a projection with `near`, `far`.
 */
export function aerialInto(fb: Framebuffer, near: number, far: number, beta: number): void {
  PASS[0] = near;
  PASS[1] = far;
  PASS[2] = beta;
  aerialLoop(fb.bytes, fb.depth, fb.width * fb.height);
}

let sat = new Float64Array(0);

/** The summed-area table of r, g, b: sat[(y·(w+1) + x)·3 + c] is the sum over the pixels left of x and above y. */
function satLoop(bytes: Uint8ClampedArray, w: number, h: number): void {
  const s = sat;
  const w1 = w + 1;
  for (let y = 0; y < h; y++) {
    let r = 0,
      g = 0,
      b = 0;
    const up = y * w1 * 3;
    const row = (y + 1) * w1 * 3;
    for (let x = 0; x < w; x++) {
      const o = 4 * (y * w + x);
      r += bytes[o]!;
      g += bytes[o + 1]!;
      b += bytes[o + 2]!;
      const q = row + (x + 1) * 3;
      s[q] = s[up + (x + 1) * 3]! + r;
      s[q + 1] = s[up + (x + 1) * 3 + 1]! + g;
      s[q + 2] = s[up + (x + 1) * 3 + 2]! + b;
    }
  }
}

function blurLoop(bytes: Uint8ClampedArray, depth: Float32Array, w: number, h: number): void {
  const near = PASS[0]!,
    far = PASS[1]!,
    inv = 1 / PASS[2]!,
    k = PASS[3]! * PASS[4]!,
    maxR = PASS[5]!;
  const s = sat;
  const w1 = w + 1;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = y * w + x;
      const d = (near * far) / (far - depth[i]! * (far - near));
      // The circle's diameter in pixels, f·A·|1/d − 1/d_f| (core cocAngle); the sky (d < 0 here) is at 1/d = 0.
      const diameter = k * Math.abs((d > 0 ? 1 / d : 0) - inv);
      const r = Math.min(maxR, (diameter / 2 + 0.5) | 0);
      if (r === 0) continue;
      const x0 = x - r > 0 ? x - r : 0;
      const x1 = x + r + 1 < w ? x + r + 1 : w;
      const y0 = y - r > 0 ? y - r : 0;
      const y1 = y + r + 1 < h ? y + r + 1 : h;
      const a = (y0 * w1 + x0) * 3,
        b = (y0 * w1 + x1) * 3,
        c = (y1 * w1 + x0) * 3,
        e = (y1 * w1 + x1) * 3;
      const area = 1 / ((x1 - x0) * (y1 - y0));
      const o = 4 * i;
      bytes[o] = (s[e]! - s[b]! - s[c]! + s[a]!) * area;
      bytes[o + 1] = (s[e + 1]! - s[b + 1]! - s[c + 1]! + s[a + 1]!) * area;
      bytes[o + 2] = (s[e + 2]! - s[b + 2]! - s[c + 2]! + s[a + 2]!) * area;
    }
  }
}

/**
 * Depth of field over a finished image: each pixel becomes the mean of the square as wide as its circle of
 * confusion, f·A·|1/d − 1/d_f| pixels (f: the focal length in pixels of this image, A the aperture, d_f the
 * focus distance, d from the depth buffer), at most `maxRadius` pixels either side. A gather from the sharp
 * image (a blurred object in front does not spread over a sharp one behind it): a simple approximation.
 */
export function depthOfFieldInto(
  fb: Framebuffer,
  near: number,
  far: number,
  focusDistance: number,
  aperture: number,
  focalPx: number,
  maxRadius = 24,
): void {
  const w = fb.width;
  const h = fb.height;
  const need = (w + 1) * (h + 1) * 3;
  if (sat.length < need) sat = new Float64Array(need);
  // Row 0 of the table stays 0 (nothing above the first row); each use rewrites the rest.
  sat.fill(0, 0, (w + 1) * 3);
  for (let y = 1; y <= h; y++) sat.fill(0, y * (w + 1) * 3, y * (w + 1) * 3 + 3);
  PASS[0] = near;
  PASS[1] = far;
  PASS[2] = focusDistance;
  PASS[3] = focalPx;
  PASS[4] = aperture;
  PASS[5] = maxRadius;
  satLoop(fb.bytes, w, h);
  blurLoop(fb.bytes, fb.depth, w, h);
}
