// The minification scene: a textured floor receding to the horizon, its camera, the (u, v) under any screen point
// (a ray through the pixel met with the floor), a reference image supersampled n×n per pixel, and error images.
import { mat4 } from 'gl-matrix';
import { mipLevel, perspective, type Texture } from '../core';
import { Framebuffer, packRGBA, unpackRGBA } from './framebuffer';
import { makeCamera, type Camera } from './pipeline';
import { texturedFloor } from './texmeshes';
import { renderTextured, type TexFilter, type TexMesh } from './texpipe';
import { sampleNearestInto } from './texsample';

/** Half the floor's side in world units; (u, v) run 0…repeat over it. */
const FLOOR_HALF = 60;

export interface FloorScene {
  W: number;
  H: number;
  camera: Camera;
  mesh: TexMesh;
  repeat: number;
  /** The inverse of projection · view: NDC → world. */
  inv: mat4;
}

/** The camera at height h above the floor, looking a little down towards −z; an image of W×H pixels. */
export function floorScene(W: number, H: number, height: number, repeat: number): FloorScene {
  if (!(height > 0)) throw new RangeError('the camera must be above the floor (height > 0)');
  const camera = makeCamera(
    [0, height, FLOOR_HALF * 0.9],
    [0, height * 0.55, FLOOR_HALF * 0.9 - 4],
    [0, 1, 0],
    perspective(Math.PI / 3, W / H, 0.05, 500),
  );
  const inv = new Float64Array(16) as unknown as mat4;
  mat4.multiply(inv, camera.projection, camera.view);
  if (mat4.invert(inv, inv) === null) throw new RangeError('the floor camera is singular');
  return { W, H, camera, mesh: texturedFloor(FLOOR_HALF, repeat, 4), repeat, inv };
}

const near = new Float64Array(4);
const far = new Float64Array(4);

function unproject(m: mat4, nx: number, ny: number, z: number, o: Float64Array): void {
  o[0] = (m[0] ?? 0) * nx + (m[4] ?? 0) * ny + (m[8] ?? 0) * z + (m[12] ?? 0);
  o[1] = (m[1] ?? 0) * nx + (m[5] ?? 0) * ny + (m[9] ?? 0) * z + (m[13] ?? 0);
  o[2] = (m[2] ?? 0) * nx + (m[6] ?? 0) * ny + (m[10] ?? 0) * z + (m[14] ?? 0);
  o[3] = (m[3] ?? 0) * nx + (m[7] ?? 0) * ny + (m[11] ?? 0) * z + (m[15] ?? 0);
}

/**
 * (u, v) of the floor under the screen point (sx, sy) (pixels, pixel centres at integers, y down) into `out`;
 * returns false when the ray through it misses the floor (the sky) or meets it outside the floor's square.
 */
export function floorUvAt(s: FloorScene, sx: number, sy: number, out: Float64Array): boolean {
  const nx = ((sx + 0.5) / s.W) * 2 - 1;
  const ny = 1 - ((sy + 0.5) / s.H) * 2;
  unproject(s.inv, nx, ny, -1, near);
  unproject(s.inv, nx, ny, 1, far);
  const ax = (near[0] ?? 0) / (near[3] ?? 1);
  const ay = (near[1] ?? 0) / (near[3] ?? 1);
  const az = (near[2] ?? 0) / (near[3] ?? 1);
  const dx = (far[0] ?? 0) / (far[3] ?? 1) - ax;
  const dy = (far[1] ?? 0) / (far[3] ?? 1) - ay;
  const dz = (far[2] ?? 0) / (far[3] ?? 1) - az;
  if (!(dy < 0)) return false;
  const t = -ay / dy;
  if (t > 1) return false; // beyond the far plane
  const x = ax + t * dx;
  const z = az + t * dz;
  if (Math.abs(x) > FLOOR_HALF || Math.abs(z) > FLOOR_HALF) return false;
  out[0] = (s.repeat * (x + FLOOR_HALF)) / (2 * FLOOR_HALF);
  out[1] = (s.repeat * (FLOOR_HALF - z)) / (2 * FLOOR_HALF);
  return true;
}

export const SKY = packRGBA(150, 190, 230);

/** The floor by the textured pipeline with one filter (repeat wrap), the sky behind it. */
export function renderFloor(
  fb: Framebuffer,
  s: FloorScene,
  chain: readonly Texture[],
  filter: TexFilter,
): void {
  fb.clear(SKY);
  renderTextured(fb, s.mesh, IDENTITY, s.camera, { chain, filter, wrap: 'repeat' });
}

const IDENTITY = mat4.create();
const uv = new Float64Array(2);
const rgb = new Float64Array(4);

/**
 * The reference: each pixel the mean of n×n point samples of the texture (nearest, i.e. the texture as the
 * piecewise-constant picture it is) spread evenly over the pixel's square; sky samples count as sky.
 */
export function supersampleFloor(fb: Framebuffer, s: FloorScene, tex: Texture, n = 16): void {
  const sky = unpackRGBA(SKY);
  for (let y = 0; y < s.H; y++) {
    for (let x = 0; x < s.W; x++) {
      let r = 0;
      let g = 0;
      let b = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          if (floorUvAt(s, x - 0.5 + (i + 0.5) / n, y - 0.5 + (j + 0.5) / n, uv)) {
            sampleNearestInto(rgb, tex, uv[0] ?? 0, uv[1] ?? 0, 'repeat');
            r += rgb[0] ?? 0;
            g += rgb[1] ?? 0;
            b += rgb[2] ?? 0;
          } else {
            r += sky[0] / 255;
            g += sky[1] / 255;
            b += sky[2] / 255;
          }
        }
      }
      const k = 255 / (n * n);
      fb.color[y * s.W + x] = packRGBA(Math.round(r * k), Math.round(g * k), Math.round(b * k));
    }
  }
}

/** |a − b| per pixel (the largest channel, times `gain`) into `out`; returns the RMS over all channels (0…255). */
export function errorImage(out: Framebuffer, a: Framebuffer, b: Framebuffer, gain = 4): number {
  let sum = 0;
  for (let i = 0; i < a.color.length; i++) {
    const p = unpackRGBA(a.color[i] ?? 0);
    const q = unpackRGBA(b.color[i] ?? 0);
    let m = 0;
    for (let k = 0; k < 3; k++) {
      const d = (p[k] ?? 0) - (q[k] ?? 0);
      sum += d * d;
      if (Math.abs(d) > m) m = Math.abs(d);
    }
    const e = Math.min(255, m * gain);
    out.color[i] = packRGBA(e, e, e);
  }
  return Math.sqrt(sum / (3 * a.color.length));
}

export interface PixelFootprint {
  /** (u, v) at the pixel's centre and its four corners (top-left, top-right, bottom-right, bottom-left). */
  centre: [number, number];
  corners: Array<[number, number]>;
  /** The pipeline's differences over the pixel's 2×2 quad (first pixel at even x and y). */
  dudx: number;
  dvdx: number;
  dudy: number;
  dvdy: number;
  /** core mipLevel of those differences: the λ the pipeline uses for this pixel. */
  lambda: number;
}

/** Where pixel (x, y) looks on the floor, or null when it shows sky (or a corner of it does). */
export function pixelFootprint(
  s: FloorScene,
  x: number,
  y: number,
  texW: number,
  texH: number,
): PixelFootprint | null {
  const at = (sx: number, sy: number): [number, number] | null =>
    floorUvAt(s, sx, sy, uv) ? [uv[0] ?? 0, uv[1] ?? 0] : null;
  const centre = at(x, y);
  const corners = [at(x - 0.5, y - 0.5), at(x + 0.5, y - 0.5), at(x + 0.5, y + 0.5), at(x - 0.5, y + 0.5)];
  const qx = x & ~1;
  const qy = y & ~1;
  const q00 = at(qx, qy);
  const q10 = at(qx + 1, qy);
  const q01 = at(qx, qy + 1);
  if (centre === null || q00 === null || q10 === null || q01 === null || corners.some((c) => c === null))
    return null;
  const dudx = q10[0] - q00[0];
  const dvdx = q10[1] - q00[1];
  const dudy = q01[0] - q00[0];
  const dvdy = q01[1] - q00[1];
  return {
    centre,
    corners: corners as Array<[number, number]>,
    dudx,
    dvdx,
    dudy,
    dvdy,
    lambda: mipLevel(dudx, dvdx, dudy, dvdy, texW, texH),
  };
}
