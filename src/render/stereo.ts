// The VR chapter's pictures: a scene in metres in front of the head (objects before, on and behind the screen)
// rendered per eye with the pipeline, and the ways two eye images become one display (anaglyph, row interleave,
// side by side) and what one eye receives through its filter. All loops write straight into framebuffers.
import { mat4 } from 'gl-matrix';
import type { Mat3Rows } from '../core/anaglyph';
import { stereoCamera, type StereoParams } from '../core/stereo';
import { LITTLE_ENDIAN, packRGBA, type Framebuffer } from './framebuffer';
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
const SKY = packRGBA(220, 230, 240);

/** Renders the VR scene for one eye's camera (clears colour and depth first). Returns the pixels covered. */
export function drawVrScene(fb: Framebuffer, camera: Camera): number {
  fb.clear(SKY);
  return drawItems(fb, camera, scene());
}

/**
 * Renders the scene's objects without the floor onto a transparent image (alpha 0 where nothing is drawn, 255
 * where an object is): the virtual layer of an AR display. Returns the pixels covered.
 */
export function drawVrObjects(fb: Framebuffer, camera: Camera): number {
  fb.clear(0);
  return drawItems(fb, camera, scene().slice(1));
}

function drawItems(fb: Framebuffer, camera: Camera, list: readonly Item[]): number {
  let pixels = 0;
  for (const it of list) {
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
const MIX = new Float64Array(9 + 9 + 3 + 1);

// The one-image loop reads the matrices into locals first (no typed-array lookups per pixel); no loop has a rare
// branch inside: the two-image mix and the one-image filter/ghost are separate functions (docs: hot loops and
// the JIT).

// Int32 views of the colour buffers, made once per buffer: the mix compares packed pixels as int32 (a Uint32 of
// an opaque pixel is above 2³¹, which the JIT would carry as a double).
const INT32 = new WeakMap<ArrayBufferLike, Int32Array>();
function int32(fb: Framebuffer): Int32Array {
  const buf = fb.color.buffer;
  let v = INT32.get(buf);
  if (v === undefined) {
    v = new Int32Array(buf, fb.color.byteOffset, fb.color.length);
    INT32.set(buf, v);
  }
  return v;
}

/** One mixed pixel of the two-image mix: filter ⊙ clamp(Ma · a + Mb · b), packed little-endian. */
function mixPixel(pa: number, pb: number): number {
  const m = MIX;
  const ar = pa & 255,
    ag = (pa >>> 8) & 255,
    ab = (pa >>> 16) & 255;
  const br = pb & 255,
    bg = (pb >>> 8) & 255,
    bb = (pb >>> 16) & 255;
  // The display clamps what it shows; then the filter passes its share.
  const r = clamp255(m[0]! * ar + m[1]! * ag + m[2]! * ab + m[9]! * br + m[10]! * bg + m[11]! * bb) * m[18]!;
  const g = clamp255(m[3]! * ar + m[4]! * ag + m[5]! * ab + m[12]! * br + m[13]! * bg + m[14]! * bb) * m[19]!;
  const bl =
    clamp255(m[6]! * ar + m[7]! * ag + m[8]! * ab + m[15]! * br + m[16]! * bg + m[17]! * bb) * m[20]!;
  return 0xff000000 | ((bl + 0.5) << 16) | ((g + 0.5) << 8) | (r + 0.5);
}

/**
 * The two-image mix over packed pixels (little-endian: r in the low byte; mixInto takes the byte path
 * otherwise), with a one-entry cache: a pixel pair equal to the previous one takes the previous result, so the
 * 18 products are paid only where an image changes (the background and flat areas, most of a frame, cost a
 * compare). Eight pixels are compared at once; the results are the same as mixing every pixel. The first pair
 * never matches the start value, so the cache is filled before it is used. out may be a or b: each pixel is
 * read before its own index is written.
 */
function mixTwoLoop(out: Int32Array, a: Int32Array, b: Int32Array, n: number): void {
  let lastA = (a[0] ?? 0) ^ 1;
  let lastB = 0;
  let last = 0;
  let i = 0;
  for (; i + 8 <= n; i += 8) {
    const same =
      (a[i]! ^ lastA) |
      (b[i]! ^ lastB) |
      (a[i + 1]! ^ lastA) |
      (b[i + 1]! ^ lastB) |
      (a[i + 2]! ^ lastA) |
      (b[i + 2]! ^ lastB) |
      (a[i + 3]! ^ lastA) |
      (b[i + 3]! ^ lastB) |
      (a[i + 4]! ^ lastA) |
      (b[i + 4]! ^ lastB) |
      (a[i + 5]! ^ lastA) |
      (b[i + 5]! ^ lastB) |
      (a[i + 6]! ^ lastA) |
      (b[i + 6]! ^ lastB) |
      (a[i + 7]! ^ lastA) |
      (b[i + 7]! ^ lastB);
    if (same === 0) {
      out[i] = out[i + 1] = out[i + 2] = out[i + 3] = last;
      out[i + 4] = out[i + 5] = out[i + 6] = out[i + 7] = last;
      continue;
    }
    for (let j = i; j < i + 8; j++) {
      const pa = a[j]!;
      const pb = b[j]!;
      if (((pa ^ lastA) | (pb ^ lastB)) !== 0) {
        last = mixPixel(pa, pb);
        lastA = pa;
        lastB = pb;
      }
      out[j] = last;
    }
  }
  for (; i < n; i++) out[i] = mixPixel(a[i]!, b[i]!);
}

const clamp255 = (v: number): number => (v > 0 ? (v < 255 ? v : 255) : 0);

/** The same mix on bytes, for a big-endian platform. */
function mixTwoBytes(out: Uint8ClampedArray, a: Uint8ClampedArray, b: Uint8ClampedArray, n: number): void {
  const m = MIX;
  for (let i = 0; i < n; i += 4) {
    for (let c = 0; c < 3; c++) {
      let v = 0;
      for (let k = 0; k < 3; k++) v += m[3 * c + k]! * a[i + k]! + m[9 + 3 * c + k]! * b[i + k]!;
      out[i + c] = to8(v) * m[18 + c]!;
    }
    out[i + 3] = 255;
  }
}

function mixOneLoop(out: Uint8ClampedArray, a: Uint8ClampedArray, n: number): void {
  const m = MIX;
  const a0 = m[0]!,
    a1 = m[1]!,
    a2 = m[2]!,
    a3 = m[3]!,
    a4 = m[4]!,
    a5 = m[5]!,
    a6 = m[6]!,
    a7 = m[7]!,
    a8 = m[8]!;
  const fr = m[18]!,
    fg = m[19]!,
    fb = m[20]!;
  const gain = m[21]!;
  // Ghost images show |M·c|·gain; a plain filter has gain 1 and the sums are never negative then.
  for (let i = 0; i < n; i += 4) {
    const ar = a[i]!,
      ag = a[i + 1]!,
      ab = a[i + 2]!;
    out[i] = to8(Math.abs(a0 * ar + a1 * ag + a2 * ab) * gain) * fr;
    out[i + 1] = to8(Math.abs(a3 * ar + a4 * ag + a5 * ab) * gain) * fg;
    out[i + 2] = to8(Math.abs(a6 * ar + a7 * ag + a8 * ab) * gain) * fb;
    out[i + 3] = 255;
  }
}

const IDENTITY: Mat3Rows = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const ZERO: Mat3Rows = [0, 0, 0, 0, 0, 0, 0, 0, 0];

/**
 * out = filter ⊙ clamp(Ma · a + Mb · b) per pixel. With b null: out = filter ⊙ clamp(|Ma · a| · gain), where
 * `ghost` gives the gain (a ghost image: what leaks through, brightened; the absolute value shows Dubois'
 * negative terms too). out may be a or b.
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
  if (b === null) mixOneLoop(out.bytes, a.bytes, out.bytes.length);
  else if (LITTLE_ENDIAN) mixTwoLoop(int32(out), int32(a), int32(b), out.color.length);
  else mixTwoBytes(out.bytes, a.bytes, b.bytes, out.bytes.length);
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
