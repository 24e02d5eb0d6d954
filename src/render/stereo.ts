// The VR chapter's pictures: a scene in metres in front of the head (objects before, on and behind the screen)
// rendered per eye with the pipeline, and the ways two eye images become one display (anaglyph, row interleave,
// side by side) and what one eye receives through its filter. All loops write straight into framebuffers.
import { mat4 } from 'gl-matrix';
import type { Mat3Rows } from '../core/anaglyph';
import { stereoCamera, type StereoParams } from '../core/stereo';
import { packRGBA, type Framebuffer } from './framebuffer';
import { cube, icosphere, plane, torus } from './meshes';
import { render, type Camera, type Mesh, type ShadeHook } from './pipeline';

export interface VrObject {
  /** Message key of its name ('near', 'screen', 'far', 'farthest'). */
  id: 'near' | 'screen' | 'far' | 'farthest';
  /** Centre in world coordinates (head at the origin looking down −z), metres. */
  centre: [number, number, number];
}

/** Where the objects stand: one in front of a 2 m screen, one on it, two behind. */
export const VR_OBJECTS: readonly VrObject[] = [
  { id: 'near', centre: [-0.35, -0.15, -1.2] },
  { id: 'screen', centre: [0.45, 0.05, -2] },
  { id: 'far', centre: [-0.55, 0.2, -4] },
  { id: 'farthest', centre: [1.5, -0.1, -7] },
];

interface Item {
  mesh: Mesh;
  model: mat4;
  color: [number, number, number];
  twoSided?: boolean;
}

let items: Item[] | null = null;

function at(c: readonly number[], s: number, rx = 0, ry = 0): mat4 {
  const m = mat4.fromTranslation(mat4.create(), [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0]);
  if (ry !== 0) mat4.rotateY(m, m, ry);
  if (rx !== 0) mat4.rotateX(m, m, rx);
  return mat4.scale(m, m, [s, s, s]);
}

function scene(): Item[] {
  if (items !== null) return items;
  const [near, screen, far, farthest] = VR_OBJECTS.map((o) => o.centre);
  items = [
    // The floor from the feet to 9 m away, in 0.5 m tiles so that its perspective is seen.
    {
      mesh: plane(1, 8, 18),
      model: mat4.scale(mat4.create(), mat4.fromTranslation(mat4.create(), [0, -0.6, -4.5]), [4, 1, 4.5]),
      color: [0.78, 0.76, 0.7],
      twoSided: true,
    },
    { mesh: cube(0.18), model: at(near ?? [0, 0, 0], 1, 0.3, 0.6), color: [0.9, 0.45, 0.2] },
    { mesh: icosphere(0.25, 2), model: at(screen ?? [0, 0, 0], 1), color: [0.25, 0.55, 0.9] },
    { mesh: torus(0.4, 0.13, 32, 12), model: at(far ?? [0, 0, 0], 1, 1.1), color: [0.3, 0.72, 0.4] },
    { mesh: cube(0.5), model: at(farthest ?? [0, 0, 0], 1, 0, 0.5), color: [0.75, 0.4, 0.75] },
  ];
  return items;
}

const LIGHT: [number, number, number] = [0.36, 0.86, 0.36];
const lambert: ShadeHook = (_p, n, c) => {
  const d = Math.max(0, LIGHT[0] * (n[0] ?? 0) + LIGHT[1] * (n[1] ?? 0) + LIGHT[2] * (n[2] ?? 0));
  const k = 0.3 + 0.7 * d;
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
};

/** The sky behind the scene (packed RGBA, the same in every theme: it is part of the picture). */
export const SKY = packRGBA(220, 230, 240);

/** Renders the VR scene for one eye's camera (clears colour and depth first). Returns the pixels covered. */
export function drawVrScene(fb: Framebuffer, camera: Camera): number {
  fb.clear(SKY);
  let pixels = 0;
  for (const it of scene()) {
    const s = render(fb, it.mesh, it.model, camera, {
      color: it.color,
      cull: it.twoSided === true ? 'none' : 'back',
      shade: lambert,
    });
    pixels += s.pixels;
  }
  return pixels;
}

function requireSame(a: Framebuffer, b: Framebuffer, what: string): void {
  if (a.width !== b.width || a.height !== b.height)
    throw new RangeError(
      `${what}: the images must have the same size, got ${a.width}×${a.height} and ${b.width}×${b.height}`,
    );
}

const to8 = (v: number): number => (v > 0 ? (v < 255 ? Math.round(v) : 255) : 0);

// Matrices and the filter as numbers in a module array, read by the loop without property lookups.
const MIX = new Float64Array(9 + 9 + 3 + 2);

function mixLoop(out: Uint8ClampedArray, a: Uint8ClampedArray, b: Uint8ClampedArray | null, n: number): void {
  const m = MIX;
  const gain = m[21] ?? 1;
  const abs = (m[22] ?? 0) > 0;
  for (let i = 0; i < n; i += 4) {
    const ar = a[i] ?? 0;
    const ag = a[i + 1] ?? 0;
    const ab = a[i + 2] ?? 0;
    let r = (m[0] ?? 0) * ar + (m[1] ?? 0) * ag + (m[2] ?? 0) * ab;
    let g = (m[3] ?? 0) * ar + (m[4] ?? 0) * ag + (m[5] ?? 0) * ab;
    let bl = (m[6] ?? 0) * ar + (m[7] ?? 0) * ag + (m[8] ?? 0) * ab;
    if (b !== null) {
      const br = b[i] ?? 0;
      const bg = b[i + 1] ?? 0;
      const bb = b[i + 2] ?? 0;
      r += (m[9] ?? 0) * br + (m[10] ?? 0) * bg + (m[11] ?? 0) * bb;
      g += (m[12] ?? 0) * br + (m[13] ?? 0) * bg + (m[14] ?? 0) * bb;
      bl += (m[15] ?? 0) * br + (m[16] ?? 0) * bg + (m[17] ?? 0) * bb;
    }
    // The display clamps what it shows; then the filter passes its share of each channel.
    r = to8(abs ? Math.abs(r) * gain : r) * (m[18] ?? 1);
    g = to8(abs ? Math.abs(g) * gain : g) * (m[19] ?? 1);
    bl = to8(abs ? Math.abs(bl) * gain : bl) * (m[20] ?? 1);
    out[i] = r;
    out[i + 1] = g;
    out[i + 2] = bl;
    out[i + 3] = 255;
  }
}

const IDENTITY: Mat3Rows = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const ZERO: Mat3Rows = [0, 0, 0, 0, 0, 0, 0, 0, 0];

/**
 * out = filter ⊙ clamp(Ma · a + Mb · b) per pixel (b may be null). With `ghost` the sum's absolute value times
 * `gain` is shown instead (a ghost image: what leaks through, brightened). out may be a or b.
 */
export function mixInto(
  out: Framebuffer,
  a: Framebuffer,
  ma: Mat3Rows,
  b: Framebuffer | null,
  mb: Mat3Rows | null,
  filter: readonly [number, number, number] = [1, 1, 1],
  ghost: { gain: number } | null = null,
): void {
  requireSame(out, a, 'mix');
  if (b !== null) requireSame(out, b, 'mix');
  MIX.set(ma, 0);
  MIX.set(mb ?? ZERO, 9);
  MIX.set(filter, 18);
  MIX[21] = ghost?.gain ?? 1;
  MIX[22] = ghost === null ? 0 : 1;
  mixLoop(out.bytes, a.bytes, b?.bytes ?? null, out.bytes.length);
}

/** The anaglyph out = M_L · left + M_R · right (clamped). */
export function anaglyphInto(
  out: Framebuffer,
  left: Framebuffer,
  right: Framebuffer,
  m: { left: Mat3Rows; right: Mat3Rows },
): void {
  mixInto(out, left, m.left, right, m.right);
}

/** What an eye receives through a filter with transmissions (r, g, b). */
export function filterInto(
  out: Framebuffer,
  src: Framebuffer,
  filter: readonly [number, number, number],
): void {
  mixInto(out, src, IDENTITY, null, null, filter);
}

function rowsLoop(out: Uint32Array, a: Uint32Array, b: Uint32Array, w: number, h: number): void {
  for (let row = 0; row < h; row++) {
    const src = (row & 1) === 0 ? a : b;
    const o = row * w;
    for (let x = 0; x < w; x++) out[o + x] = src[o + x] ?? 0;
  }
}

/** A polarised (line-interleaved) display: even rows (0, 2, …, counted from the top) left, odd rows right. */
export function interleaveRowsInto(out: Framebuffer, left: Framebuffer, right: Framebuffer): void {
  requireSame(out, left, 'interleave');
  requireSame(out, right, 'interleave');
  rowsLoop(out.color, left.color, right.color, out.width, out.height);
}

const BLACK = packRGBA(0, 0, 0);

function keepRowsLoop(out: Uint32Array, src: Uint32Array, w: number, h: number, parity: number): void {
  for (let row = 0; row < h; row++) {
    const o = row * w;
    const keep = (row & 1) === parity;
    for (let x = 0; x < w; x++) out[o + x] = keep ? (src[o + x] ?? 0) : BLACK;
  }
}

/** What one eye sees of an interleaved display through its polariser: its own rows, the others dark. */
export function eyeRowsInto(out: Framebuffer, display: Framebuffer, eye: 'left' | 'right'): void {
  requireSame(out, display, 'eye rows');
  keepRowsLoop(out.color, display.color, out.width, out.height, eye === 'left' ? 0 : 1);
}

function copyBlock(out: Uint32Array, ow: number, src: Uint32Array, w: number, h: number, dx: number): void {
  for (let row = 0; row < h; row++) {
    const o = row * ow + dx;
    const s = row * w;
    for (let x = 0; x < w; x++) out[o + x] = src[s + x] ?? 0;
  }
}

/** Two images side by side into an image twice as wide: `first` on the left half, `second` on the right. */
export function sideBySideInto(out: Framebuffer, first: Framebuffer, second: Framebuffer): void {
  requireSame(first, second, 'side by side');
  if (out.width !== 2 * first.width || out.height !== first.height)
    throw new RangeError(`side by side: the output must be ${2 * first.width}×${first.height}`);
  copyBlock(out.color, out.width, first.color, first.width, first.height, 0);
  copyBlock(out.color, out.width, second.color, second.width, second.height, first.width);
}

/** Both eyes' images of the VR scene for one set of stereo parameters (core stereoCamera). */
export function renderEyePair(left: Framebuffer, right: Framebuffer, p: StereoParams): void {
  drawVrScene(left, stereoCamera('left', p));
  drawVrScene(right, stereoCamera('right', p));
}
