// The tone-mapping chapter's HDR images: a luminance ramp over six decades, a grey card beside a lamp, and a
// sunlit room ray-traced as linear radiance (no clamping) at a chosen sun strength.
import { downscaleHdr, luminance, type HdrImage } from '../core';
import { RayTracer, DEFAULT_OPTIONS, type Material, type SceneDesc, type V3 } from './raytracer';

export const HDR_SOURCES = ['ramp', 'card', 'room', 'file'] as const;
export type HdrSource = (typeof HDR_SOURCES)[number];

/** The largest side a loaded file keeps (bigger files are scaled down, with a message). */
const MAX_FILE_SIDE = 2048;

/** Six decades, 10⁻³ … 10³, left to right: grey above, a saturated orange of the same luminance below. */
export function rampImage(width = 384, height = 96): HdrImage {
  const data = new Float32Array(width * height * 3);
  const orange = { r: 1, g: 0.45, b: 0.12 };
  const lo = luminance(orange);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const L = Math.pow(10, -3 + (6 * (x + 0.5)) / width);
      const o = (y * width + x) * 3;
      if (y < height / 2) {
        data[o] = data[o + 1] = data[o + 2] = L;
      } else {
        data[o] = (orange.r * L) / lo;
        data[o + 1] = (orange.g * L) / lo;
        data[o + 2] = (orange.b * L) / lo;
      }
    }
  }
  return { width, height, data };
}

/**
 * A grey card (18 %) with a white (90 %) and a black (3 %) patch, lit with irradiance 1, in a dim room (0.005 …
 * 0.02), beside a lamp of radiance 2000 with a glow falling off as 1/r²: almost five decades (the black patch 0.03 to the lamp).
 */
export function greyCardImage(width = 320, height = 200): HdrImage {
  const data = new Float32Array(width * height * 3);
  const lx = width * 0.74;
  const ly = height * 0.42;
  const lr = height * 0.1;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const o = (y * width + x) * 3;
      const dx = x + 0.5 - lx;
      const dy = y + 0.5 - ly;
      const d2 = dx * dx + dy * dy;
      let r: number;
      let g: number;
      let b: number;
      if (d2 <= lr * lr) {
        r = 2000;
        g = 1800;
        b = 1400;
      } else {
        const room = 0.005 + (0.015 * y) / height;
        const glow = (40 * lr * lr) / d2;
        r = room + glow;
        g = room + 0.9 * glow;
        b = room + 0.7 * glow;
      }
      const cx = x / width;
      const cy = y / height;
      if (cx >= 0.12 && cx < 0.46 && cy >= 0.22 && cy < 0.78) {
        let refl = 0.18;
        if (cx >= 0.16 && cx < 0.24 && cy >= 0.3 && cy < 0.42) refl = 0.9;
        if (cx >= 0.34 && cx < 0.42 && cy >= 0.3 && cy < 0.42) refl = 0.03;
        r = g = b = refl;
      }
      data[o] = r;
      data[o + 1] = g;
      data[o + 2] = b;
    }
  }
  return { width, height, data };
}

const ROOM_MATERIALS: Material[] = [
  // 0 floor: a light and dark checkerboard
  {
    color: [0.8, 0.75, 0.65],
    color2: [0.25, 0.2, 0.15],
    kd: 0.9,
    ks: 0.05,
    shininess: 20,
    reflect: 0,
    transparency: 0,
    ior: 1,
  },
  // 1 walls and ceiling
  { color: [0.75, 0.72, 0.66], kd: 0.9, ks: 0, shininess: 1, reflect: 0, transparency: 0, ior: 1 },
  // 2 red sphere in the sun
  { color: [0.8, 0.12, 0.08], kd: 0.85, ks: 0.4, shininess: 60, reflect: 0, transparency: 0, ior: 1 },
  // 3 the lamp: no diffuse or specular part, so its radiance is ambient · colour (set by the scene)
  { color: [1, 1, 1], kd: 0, ks: 0, shininess: 1, reflect: 0, transparency: 0, ior: 1 },
];

/** Two triangles of the quad a, b, c, d (in order round its edge) into `out` at triangle `t`. */
function quad(out: number[], a: V3, b: V3, c: V3, d: V3): void {
  out.push(...a, ...b, ...c, ...a, ...c, ...d);
}

const AMBIENT = 0.002;
const LAMP_RADIANCE = 50;

/**
 * A room 6 × 3 × 7 with a window in the back wall, the sun outside shining through it onto the floor, a dim lamp in a
 * corner and deep shadow elsewhere: the sun (and the sky seen through the window) is 10^sun times as strong as at
 * sun = 0; the rest stays, so the range grows with the sun (≥ 10⁴ : 1 from sun = 1 on).
 */
export function roomScene(sun: number): SceneDesc {
  const S = Math.pow(10, sun);
  const t: number[] = [];
  const [x0, x1, y1, z0, z1] = [-3, 3, 3, -5, 2];
  const [wx0, wx1, wy0, wy1] = [-1.2, 1.2, 1, 2.4];
  quad(t, [x0, y1, z0], [x1, y1, z0], [x1, y1, z1], [x0, y1, z1]); // ceiling
  quad(t, [x0, 0, z0], [x0, y1, z0], [x0, y1, z1], [x0, 0, z1]); // left wall
  quad(t, [x1, 0, z0], [x1, 0, z1], [x1, y1, z1], [x1, y1, z0]); // right wall
  quad(t, [x0, 0, z1], [x0, y1, z1], [x1, y1, z1], [x1, 0, z1]); // front wall (behind the camera)
  // The back wall around the window: below, above, left and right of it.
  quad(t, [x0, 0, z0], [x1, 0, z0], [x1, wy0, z0], [x0, wy0, z0]);
  quad(t, [x0, wy1, z0], [x1, wy1, z0], [x1, y1, z0], [x0, y1, z0]);
  quad(t, [x0, wy0, z0], [wx0, wy0, z0], [wx0, wy1, z0], [x0, wy1, z0]);
  quad(t, [wx1, wy0, z0], [x1, wy0, z0], [x1, wy1, z0], [wx1, wy1, z0]);
  const materials = ROOM_MATERIALS.map((m) => ({ ...m }));
  const lamp = materials[3]!;
  lamp.color = [LAMP_RADIANCE / AMBIENT, (0.9 * LAMP_RADIANCE) / AMBIENT, (0.7 * LAMP_RADIANCE) / AMBIENT];
  return {
    spheres: [
      { c: [0.5, 0.5, -2.6], r: 0.5, m: 2, name: 'red' },
      { c: [-2.5, 2.5, -4.4], r: 0.18, m: 3, name: 'lamp' },
    ],
    planes: [{ p: [0, 0, 0], n: [0, 1, 0], m: 0, name: 'floor' }],
    mesh: Float32Array.from(t),
    meshMaterial: 1,
    materials,
    lights: [
      { pos: [1.5, 14, -25], color: [S, 0.95 * S, 0.85 * S], radius: 0 },
      { pos: [-2.5, 2.2, -4.4], color: [0.03, 0.027, 0.02], radius: 0 },
    ],
    ambient: AMBIENT,
    camera: { eye: [0.3, 1.5, 1.7], target: [0, 1.1, -5], up: [0, 1, 0], fovY: 62 },
    background: [0.35 * S, 0.45 * S, 0.7 * S],
  };
}

/** The room rendered as linear radiance (w × h, no clamping). */
export function roomImage(sun: number, width = 256, height = 160): HdrImage {
  const tracer = new RayTracer(roomScene(sun), { ...DEFAULT_OPTIONS, maxDepth: 2 });
  const data = tracer.renderRadiance(width, height, new Float32Array(width * height * 3));
  return { width, height, data };
}

let cached: { key: string; img: HdrImage } | null = null;

/** A built-in source's image (the last one kept, so a widget's redraw does not render the room again). */
export function builtinImage(source: Exclude<HdrSource, 'file'>, sun: number): HdrImage {
  const key = source === 'room' ? `room/${sun}` : source;
  if (cached?.key !== key) {
    const img = source === 'ramp' ? rampImage() : source === 'card' ? greyCardImage() : roomImage(sun);
    cached = { key, img };
  }
  return cached.img;
}

/** A file's image, scaled down to MAX_FILE_SIDE when larger, with its original size. */
export function fitFileImage(img: HdrImage): { img: HdrImage; scaledFrom: [number, number] | null } {
  const out = downscaleHdr(img, MAX_FILE_SIDE);
  return { img: out, scaledFrom: out === img ? null : [img.width, img.height] };
}
