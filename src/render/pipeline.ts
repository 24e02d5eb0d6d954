// The app's 3D software pipeline: model → world → camera → clip → clipping → NDC → viewport → rasterisation with a depth buffer.
//
// API (small on purpose; the shading, colour-solid and transformation chapters use it):
//
//   interface Mesh { positions: Float32Array; normals?: Float32Array; colors?: Float32Array; indices: Uint32Array }
//       3 floats per vertex each (colours r, g, b in [0, 1]); 3 indices per triangle, counter-clockwise seen
//       from the front. src/render/meshes.ts makes cubes, spheres, tori, planes and parses a small format.
//   interface Camera { view: ReadonlyMat4; projection: ReadonlyMat4 }
//       view from core lookAt(...).view, projection from core perspective/frustum/ortho (OpenGL: the camera
//       looks down −z, NDC [−1, 1]³); makeCamera(eye, target, up, projection) builds one.
//   render(fb, mesh, model, camera, options?) → RenderStats
//       options.cull: 'none' | 'back' | 'front' (default 'back'; front faces are counter-clockwise in NDC)
//       options.color: [r, g, b] for meshes without colours (default light grey)
//       options.shade(position, normal, color): per-vertex hook (Gouraud). position and normal are in world
//           space (the normal transformed by the inverse transpose of the model matrix, unit length), color
//           holds the vertex colour: overwrite it with the lit colour. Called once per vertex per render.
//       options.shadePixel(position, normal, color): per-pixel hook (Phong shading): the same arguments,
//           interpolated perspective-correctly for each covered pixel (normal re-normalised).
//           Without shadePixel, colours are interpolated linearly in screen space (the fast path).
//       options.blend: 'opaque' | 'over' (straight alpha, c = α·src + (1 − α)·dst), options.alpha (default 1),
//       options.depthTest / options.depthWrite (default true), options.depthConvention ('opengl': smaller
//           NDC depth wins, clear to +∞; 'summary': fb.depth holds −depth, clear to −∞, larger wins), options.peel (depth peeling: a fragment must lie
//           strictly behind this per-pixel depth), options.fragments (collect every fragment that passes into
//           per-pixel lists, for an exact reference, instead of writing colour), options.weighted (weighted
//           blended OIT accumulation), options.object (the object index stored with collected fragments):
//           any of them selects the general fragment stage (render/fragments.ts); without them the opaque
//           fast path runs as before. Not combinable with shadePixel.
//   The depth test runs against fb.depth (smaller is nearer; clear it to +Infinity per frame).
//   The Float32Arrays handed to the hooks are scratch: read them, write color, keep no reference.
//
// Clipping: every triangle that is not trivially inside is clipped (Sutherland-Hodgman in homogeneous clip
// space, core clipPolygonPlane) against the near and far planes and a guard band in x and y, so nothing
// behind the camera is ever divided by its w. Depth is NDC z mapped to [0, 1] (ndcToViewport's convention:
// pixel centres at integers, NDC (−1, 1) the top-left corner of pixel (0, 0), y down).
// Allocation-free per frame: all scratch lives at module scope and grows when a larger mesh comes.
import { mat3, mat4, vec4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { lookAt } from '../core/viewing';
import {
  clipPolygon,
  CORNERS,
  culled,
  fanCulled,
  loadClipVertex,
  outcode,
  OUTSIDE,
  setGuardBand,
  triangleCodes,
  type Cull,
} from './clipstage';
import { fillFragments, setFragmentStage, type FragmentStage } from './fragments';
import { LITTLE_ENDIAN, type Framebuffer } from './framebuffer';
import {
  fillTriangle,
  setupTriangle,
  SUBPIXEL,
  TRI,
  TRI_AREA2,
  TRI_EDGES,
  TRI_BC,
  TRI_X0,
  TRI_X1,
  TRI_Y0,
  TRI_Y1,
  TRIANGLE_VERTEX_STRIDE,
} from './triangles';

export interface Mesh {
  positions: Float32Array;
  normals?: Float32Array;
  colors?: Float32Array;
  indices: Uint32Array;
}

export interface Camera {
  view: ReadonlyMat4;
  projection: ReadonlyMat4;
}

/** A shading hook: world position, world unit normal, and the colour to overwrite (all scratch arrays). */
export type ShadeHook = (position: Float32Array, normal: Float32Array, color: Float32Array) => void;

export interface RenderOptions extends FragmentStage {
  cull?: Cull;
  color?: readonly [number, number, number];
  shade?: ShadeHook;
  shadePixel?: ShadeHook;
}

/** What one render call did (one object reused by every call: copy what you keep). */
export interface RenderStats {
  triangles: number;
  culled: number;
  /** Triangles entirely outside one clip plane. */
  rejected: number;
  /** Triangles that crossed a clip plane and were cut. */
  clipped: number;
  /** Triangles handed to the rasteriser (a clipped polygon counts its fan). */
  rasterized: number;
  /** Pixels covered (before the depth test). */
  pixels: number;
}

/** The camera of lookAt(eye, target, up) with a projection matrix (throws lookAt's RangeError when degenerate). */
export function makeCamera(
  eye: ReadonlyVec3,
  target: ReadonlyVec3,
  up: ReadonlyVec3,
  projection: ReadonlyMat4,
): Camera {
  return { view: lookAt(eye, target, up).view, projection };
}

// ---------------------------------------------------------------------------------------------------------
// Module-scope scratch

const stats: RenderStats = { triangles: 0, culled: 0, rejected: 0, clipped: 0, rasterized: 0, pixels: 0 };
// P·V and the normal matrix, doubles (gl-matrix works on any array of numbers).
const PV = new Float64Array(16);
const NM = new Float64Array(9);
const clipA = new Float64Array(4);
const clipB = new Float64Array(4);
const hookPos = new Float32Array(3);
const hookNrm = new Float32Array(3);
const hookCol = new Float32Array(3);

/** Per vertex: clip x, y, z, w. */
let vClip = new Float32Array(0);
/** Per vertex: colour r, g, b, world position x, y, z, world normal x, y, z. */
const ATTR = 9;
let vAttr = new Float32Array(0);
/** Per vertex: screen x, y, depth, r, g, b (fillTriangle's layout), valid where the outcode is 0. */
let vScreen = new Float32Array(0);
let vCode = new Uint8Array(0);

function grow(n: number): void {
  if (vCode.length >= n) return;
  const m = Math.max(n, vCode.length * 2);
  vClip = new Float32Array(m * 4);
  vAttr = new Float32Array(m * ATTR);
  vScreen = new Float32Array(m * TRIANGLE_VERTEX_STRIDE);
  vCode = new Uint8Array(m);
}

// Clip polygons: x, y, z, w + ATTR floats per vertex; a triangle cut by 6 planes has at most 9 vertices.
const CSTRIDE = 4 + ATTR;
const polyA = new Float64Array(16 * CSTRIDE);
const polyB = new Float64Array(16 * CSTRIDE);
const polyScreen = new Float32Array(16 * TRIANGLE_VERTEX_STRIDE);
/** Per-pixel path: x, y, depth, 1/w, then ATTR varyings divided by w. */
const PSTRIDE = 4 + ATTR;
const pixVerts = new Float32Array(16 * PSTRIDE);

/**
 * The inverse transpose of the model's upper 3×3, as its cofactor matrix (the transposed adjugate, which is
 * det · M^-T): its scale does not matter (normals are normalised), it exists for a singular model too, and
 * a mirroring model (det < 0) has it negated so that normals keep pointing outwards.
 */
function normalMatrix(out: mat3, m: ReadonlyMat4): void {
  mat3.fromMat4(out, m);
  const det = mat3.determinant(out);
  mat3.transpose(out, mat3.adjoint(out, out));
  if (det < 0) mat3.multiplyScalar(out, out, -1);
}

function requireMat(name: string, m: ArrayLike<number>): void {
  if (m.length !== 16) throw new RangeError(`${name} must be a 4×4 matrix (16 numbers)`);
  for (let k = 0; k < 16; k++) {
    if (!Number.isFinite(m[k])) throw new RangeError(`${name} must hold finite numbers`);
  }
}

function checkMesh(mesh: Mesh): number {
  const n = mesh.positions.length / 3;
  if (!Number.isInteger(n)) throw new RangeError('mesh.positions must hold 3 floats per vertex');
  if (mesh.normals !== undefined && mesh.normals.length !== mesh.positions.length)
    throw new RangeError('mesh.normals must hold 3 floats per vertex, as many as positions');
  if (mesh.colors !== undefined && mesh.colors.length !== mesh.positions.length)
    throw new RangeError('mesh.colors must hold 3 floats per vertex, as many as positions');
  if (mesh.indices.length % 3 !== 0) throw new RangeError('mesh.indices must hold 3 indices per triangle');
  return n;
}

/** True while a render call runs the general fragment stage (render/fragments.ts) instead of fillTriangle. */
let general = false;

function selectStage(fb: Framebuffer, o: RenderOptions): boolean {
  if (
    o.blend === undefined &&
    o.alpha === undefined &&
    o.depthTest === undefined &&
    o.depthWrite === undefined &&
    o.depthConvention === undefined &&
    o.peel === undefined &&
    o.fragments === undefined &&
    o.weighted === undefined
  )
    return false;
  if (o.shadePixel !== undefined)
    throw new RangeError('blend, depth and fragment options do not combine with shadePixel');
  setFragmentStage(fb, o);
  return true;
}

/**
 * Renders `mesh`, placed in the world by `model`, as seen by `camera`, into `fb`. Returns the (shared)
 * statistics object. Throws a RangeError for a malformed mesh, an index out of range or a non-finite matrix;
 * a vertex whose transformed position is not finite is dropped with its triangles (nothing NaN is drawn).
 */
export function render(
  fb: Framebuffer,
  mesh: Mesh,
  model: ReadonlyMat4,
  camera: Camera,
  options: RenderOptions = {},
): RenderStats {
  const nv = checkMesh(mesh);
  requireMat('model', model);
  requireMat('view', camera.view);
  requireMat('projection', camera.projection);
  grow(nv);
  const cull = options.cull ?? 'back';
  const base = options.color ?? [0.8, 0.8, 0.8];
  const shade = options.shade;
  const shadePixel = options.shadePixel;
  general = selectStage(fb, options);
  stats.triangles = mesh.indices.length / 3;
  stats.culled = stats.rejected = stats.clipped = stats.rasterized = stats.pixels = 0;

  const G = setGuardBand(fb.width, fb.height);
  const sx = fb.width / 2;
  const sy = fb.height / 2;
  transformVertices(mesh, nv, model, camera, base, shade, G, sx, sy);
  drawTriangles(fb, mesh.indices, nv, cull, shadePixel, sx, sy);
  return stats;
}

/**
 * The vertex stage: model → world (positions, normals, the shading hook), world → clip with P·V, the outcode
 * against the near and far planes and the guard band `G`, and for vertices inside, the divide and viewport.
 * Fills vClip, vAttr, vCode and vScreen for vertices 0 … nv − 1.
 */
function transformVertices(
  mesh: Mesh,
  nv: number,
  model: ReadonlyMat4,
  camera: Camera,
  base: readonly [number, number, number],
  shade: ShadeHook | undefined,
  G: number,
  sx: number,
  sy: number,
): void {
  mat4.multiply(PV, camera.projection, camera.view);
  normalMatrix(NM, model);
  const P = mesh.positions;
  const Nn = mesh.normals;
  const Cc = mesh.colors;
  const m = model;
  const m0 = m[0] ?? 0,
    m1 = m[1] ?? 0,
    m2 = m[2] ?? 0,
    m4 = m[4] ?? 0,
    m5 = m[5] ?? 0,
    m6 = m[6] ?? 0;
  const m8 = m[8] ?? 0,
    m9 = m[9] ?? 0,
    m10 = m[10] ?? 0,
    m12 = m[12] ?? 0,
    m13 = m[13] ?? 0,
    m14 = m[14] ?? 0;
  const p0 = PV[0] ?? 0,
    p1 = PV[1] ?? 0,
    p2 = PV[2] ?? 0,
    p3 = PV[3] ?? 0;
  const p4 = PV[4] ?? 0,
    p5 = PV[5] ?? 0,
    p6 = PV[6] ?? 0,
    p7 = PV[7] ?? 0;
  const p8 = PV[8] ?? 0,
    p9 = PV[9] ?? 0,
    p10 = PV[10] ?? 0,
    p11 = PV[11] ?? 0;
  const p12 = PV[12] ?? 0,
    p13 = PV[13] ?? 0,
    p14 = PV[14] ?? 0,
    p15 = PV[15] ?? 0;
  for (let i = 0; i < nv; i++) {
    const o = i * 3;
    const x = P[o] ?? 0;
    const y = P[o + 1] ?? 0;
    const z = P[o + 2] ?? 0;
    const wx = m0 * x + m4 * y + m8 * z + m12;
    const wy = m1 * x + m5 * y + m9 * z + m13;
    const wz = m2 * x + m6 * y + m10 * z + m14;
    const cx = p0 * wx + p4 * wy + p8 * wz + p12;
    const cy = p1 * wx + p5 * wy + p9 * wz + p13;
    const cz = p2 * wx + p6 * wy + p10 * wz + p14;
    const cw = p3 * wx + p7 * wy + p11 * wz + p15;
    const q = i * 4;
    vClip[q] = cx;
    vClip[q + 1] = cy;
    vClip[q + 2] = cz;
    vClip[q + 3] = cw;
    const a = i * ATTR;
    let r = Cc !== undefined ? (Cc[o] ?? 0) : base[0];
    let g = Cc !== undefined ? (Cc[o + 1] ?? 0) : base[1];
    let b = Cc !== undefined ? (Cc[o + 2] ?? 0) : base[2];
    let nx = 0,
      ny = 0,
      nz = 0;
    if (Nn !== undefined) {
      const ax = Nn[o] ?? 0,
        ay = Nn[o + 1] ?? 0,
        az = Nn[o + 2] ?? 0;
      nx = (NM[0] ?? 0) * ax + (NM[3] ?? 0) * ay + (NM[6] ?? 0) * az;
      ny = (NM[1] ?? 0) * ax + (NM[4] ?? 0) * ay + (NM[7] ?? 0) * az;
      nz = (NM[2] ?? 0) * ax + (NM[5] ?? 0) * ay + (NM[8] ?? 0) * az;
      const l = Math.sqrt(nx * nx + ny * ny + nz * nz);
      if (l > 0) {
        nx /= l;
        ny /= l;
        nz /= l;
      }
    }
    if (shade !== undefined) {
      hookPos[0] = wx;
      hookPos[1] = wy;
      hookPos[2] = wz;
      hookNrm[0] = nx;
      hookNrm[1] = ny;
      hookNrm[2] = nz;
      hookCol[0] = r;
      hookCol[1] = g;
      hookCol[2] = b;
      shade(hookPos, hookNrm, hookCol);
      r = hookCol[0] ?? 0;
      g = hookCol[1] ?? 0;
      b = hookCol[2] ?? 0;
    }
    vAttr[a] = r;
    vAttr[a + 1] = g;
    vAttr[a + 2] = b;
    vAttr[a + 3] = wx;
    vAttr[a + 4] = wy;
    vAttr[a + 5] = wz;
    vAttr[a + 6] = nx;
    vAttr[a + 7] = ny;
    vAttr[a + 8] = nz;
    // A non-finite vertex gets every bit: its triangles are rejected, never divided or drawn.
    const finite = Number.isFinite(cx + cy + cz + cw);
    const c = finite ? outcode(cx, cy, cz, cw, G) : OUTSIDE;
    vCode[i] = c;
    if (c === 0) {
      // Perspective divide and viewport (core ndcToViewport's mapping), once per vertex.
      const s = i * TRIANGLE_VERTEX_STRIDE;
      vScreen[s] = (cx / cw + 1) * sx - 0.5;
      vScreen[s + 1] = (1 - cy / cw) * sy - 0.5;
      vScreen[s + 2] = (cz / cw + 1) * 0.5;
      vScreen[s + 3] = r;
      vScreen[s + 4] = g;
      vScreen[s + 5] = b;
    }
  }
}

/**
 * The triangle stage: trivial reject, culling and rasterisation of the triangles inside; the others are
 * clipped (drawClipped). Counts into `stats`; a RangeError for an index past the vertices.
 */
function drawTriangles(
  fb: Framebuffer,
  I: Uint32Array,
  nv: number,
  cull: Cull,
  shadePixel: ShadeHook | undefined,
  sx: number,
  sy: number,
): void {
  const nt = I.length / 3;
  for (let t = 0; t < nt; t++) {
    const mask = triangleCodes(I, t, nv, vCode);
    if (mask < 0) {
      stats.rejected++;
      continue;
    }
    const ia = CORNERS[0] as number;
    const ib = CORNERS[1] as number;
    const ic = CORNERS[2] as number;
    if (mask === 0) {
      const S = TRIANGLE_VERTEX_STRIDE;
      if (culled(vScreen, ia * S, ib * S, ic * S, cull)) {
        stats.culled++;
        continue;
      }
      stats.rasterized++;
      if (shadePixel === undefined)
        stats.pixels += general
          ? fillFragments(fb, vScreen, ia, ib, ic)
          : fillTriangle(fb, vScreen, ia, ib, ic);
      else {
        writePixVertex(0, ia * 4, vClip, ia * ATTR, vAttr, sx, sy);
        writePixVertex(1, ib * 4, vClip, ib * ATTR, vAttr, sx, sy);
        writePixVertex(2, ic * 4, vClip, ic * ATTR, vAttr, sx, sy);
        stats.pixels += fillPerspective(fb, 0, 1, 2, shadePixel);
      }
      continue;
    }
    drawClipped(fb, ia, ib, ic, mask, cull, shadePixel, sx, sy);
  }
}

/**
 * One triangle that crosses a clip plane: Sutherland-Hodgman against every plane in `mask` (a vertex is
 * outside of it), then the divide, culling of the whole polygon and its fan into the rasteriser.
 */
function drawClipped(
  fb: Framebuffer,
  ia: number,
  ib: number,
  ic: number,
  mask: number,
  cull: Cull,
  shadePixel: ShadeHook | undefined,
  sx: number,
  sy: number,
): void {
  // Clipping: Sutherland-Hodgman against every plane that one of the vertices is outside of.
  stats.clipped++;
  loadClipVertex(polyA, 0, ia, vClip, vAttr, ATTR);
  loadClipVertex(polyA, 1, ib, vClip, vAttr, ATTR);
  loadClipVertex(polyA, 2, ic, vClip, vAttr, ATTR);
  const n = clipPolygon(polyA, polyB, 3, CSTRIDE, mask);
  if (n < 3) return;
  const src = polyA;
  // Divide and map to the viewport (w >= a positive bound now: the near plane is z >= -w with w = -z_eye).
  for (let k = 0; k < n; k++) {
    const o = k * CSTRIDE;
    const w = src[o + 3] ?? 1;
    const s = k * TRIANGLE_VERTEX_STRIDE;
    polyScreen[s] = ((src[o] ?? 0) / w + 1) * sx - 0.5;
    polyScreen[s + 1] = (1 - (src[o + 1] ?? 0) / w) * sy - 0.5;
    polyScreen[s + 2] = ((src[o + 2] ?? 0) / w + 1) * 0.5;
    polyScreen[s + 3] = src[o + 4] ?? 0;
    polyScreen[s + 4] = src[o + 5] ?? 0;
    polyScreen[s + 5] = src[o + 6] ?? 0;
    if (shadePixel !== undefined) writePixVertex(k, o, src, o + 4, src, sx, sy);
  }
  if (fanCulled(polyScreen, n, TRIANGLE_VERTEX_STRIDE, cull)) {
    stats.culled++;
    return;
  }
  for (let k = 1; k + 1 < n; k++) {
    stats.rasterized++;
    if (shadePixel === undefined)
      stats.pixels += general
        ? fillFragments(fb, polyScreen, 0, k, k + 1)
        : fillTriangle(fb, polyScreen, 0, k, k + 1);
    else stats.pixels += fillPerspective(fb, 0, k, k + 1, shadePixel);
  }
}

/** Fills slot `slot` of pixVerts from a clip position (at clip[co]) and ATTR attributes (at attr[ao]). */
function writePixVertex(
  slot: number,
  co: number,
  clip: ArrayLike<number>,
  ao: number,
  attr: ArrayLike<number>,
  sx: number,
  sy: number,
): void {
  const w = clip[co + 3] ?? 1;
  const iw = 1 / w;
  const o = slot * PSTRIDE;
  pixVerts[o] = ((clip[co] ?? 0) * iw + 1) * sx - 0.5;
  pixVerts[o + 1] = (1 - (clip[co + 1] ?? 0) * iw) * sy - 0.5;
  pixVerts[o + 2] = ((clip[co + 2] ?? 0) * iw + 1) * 0.5;
  pixVerts[o + 3] = iw;
  for (let k = 0; k < ATTR; k++) pixVerts[o + 4 + k] = (attr[ao + k] ?? 0) * iw;
}

const pixOut = new Float32Array(3);

/**
 * The per-pixel rasteriser: fillTriangle's set-up (setupTriangle: the same snapped edge functions and fill
 * rule, so it covers the same pixels), depth linear in screen space, and the varyings (colour, world position,
 * normal) interpolated perspective-correctly: each vertex carries a/w and 1/w, both linear in screen space,
 * and the pixel's value is their quotient (core perspectiveCorrect). Calls `hook` per covered pixel that
 * passes the depth test.
 */
function fillPerspective(fb: Framebuffer, ia: number, ib: number, ic: number, hook: ShadeHook): number {
  const oa = ia * PSTRIDE;
  let ob = ib * PSTRIDE;
  let oc = ic * PSTRIDE;
  if (setupTriangle(pixVerts, oa, ob, oc, fb.width, fb.height) === 0) return 0;
  ob = TRI_BC[0] as number;
  oc = TRI_BC[1] as number;
  return perspectivePixels(fb, oa, ob, oc, hook);
}

/** The candidate pixels of the triangle set up in TRI (vertices at pixVerts oa, ob, oc in TRI's order). */
function perspectivePixels(fb: Framebuffer, oa: number, ob: number, oc: number, hook: ShadeHook): number {
  const x0 = (TRI[TRI_X0] as number) | 0;
  const y0 = (TRI[TRI_Y0] as number) | 0;
  const nx = ((TRI[TRI_X1] as number) | 0) - x0;
  const ny = ((TRI[TRI_Y1] as number) | 0) - y0;
  const E = TRI_EDGES;
  const A0 = (TRI[E] as number) * SUBPIXEL,
    B0 = (TRI[E + 1] as number) * SUBPIXEL,
    C0 = TRI[E + 2] as number,
    bias0 = TRI[E + 3] as number;
  const A1 = (TRI[E + 4] as number) * SUBPIXEL,
    B1 = (TRI[E + 5] as number) * SUBPIXEL,
    C1 = TRI[E + 6] as number,
    bias1 = TRI[E + 7] as number;
  const A2 = (TRI[E + 8] as number) * SUBPIXEL,
    B2 = (TRI[E + 9] as number) * SUBPIXEL,
    C2 = TRI[E + 10] as number,
    bias2 = TRI[E + 11] as number;
  const inv = 1 / (TRI[TRI_AREA2] as number);
  const W = fb.width;
  const color = fb.color;
  const depth = fb.depth;
  let covered = 0;
  for (let j = 0; j <= ny; j++) {
    for (let i = 0; i <= nx; i++) {
      const e0 = A0 * i + B0 * j + C0;
      const e1 = A1 * i + B1 * j + C1;
      const e2 = A2 * i + B2 * j + C2;
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      covered++;
      const l0 = e0 * inv,
        l1 = e1 * inv,
        l2 = e2 * inv;
      const z = l0 * (pixVerts[oa + 2] ?? 0) + l1 * (pixVerts[ob + 2] ?? 0) + l2 * (pixVerts[oc + 2] ?? 0);
      const p = (y0 + j) * W + x0 + i;
      if (!(z < (depth[p] ?? 0))) continue;
      const iw = l0 * (pixVerts[oa + 3] ?? 0) + l1 * (pixVerts[ob + 3] ?? 0) + l2 * (pixVerts[oc + 3] ?? 0);
      const q = 1 / iw;
      for (let k = 0; k < 3; k++) {
        const c = 4 + k;
        pixOut[k] =
          (l0 * (pixVerts[oa + c] ?? 0) + l1 * (pixVerts[ob + c] ?? 0) + l2 * (pixVerts[oc + c] ?? 0)) * q;
        hookPos[k] =
          (l0 * (pixVerts[oa + c + 3] ?? 0) +
            l1 * (pixVerts[ob + c + 3] ?? 0) +
            l2 * (pixVerts[oc + c + 3] ?? 0)) *
          q;
        hookNrm[k] =
          (l0 * (pixVerts[oa + c + 6] ?? 0) +
            l1 * (pixVerts[ob + c + 6] ?? 0) +
            l2 * (pixVerts[oc + c + 6] ?? 0)) *
          q;
      }
      const nl = Math.hypot(hookNrm[0] ?? 0, hookNrm[1] ?? 0, hookNrm[2] ?? 0);
      if (nl > 0) for (let k = 0; k < 3; k++) hookNrm[k] = (hookNrm[k] ?? 0) / nl;
      hook(hookPos, hookNrm, pixOut);
      depth[p] = z;
      const r = to8(pixOut[0] ?? 0),
        g = to8(pixOut[1] ?? 0),
        b = to8(pixOut[2] ?? 0);
      color[p] = LITTLE_ENDIAN
        ? 0xff000000 | r | (g << 8) | (b << 16)
        : (r << 24) | (g << 16) | (b << 8) | 0xff;
    }
  }
  return covered;
}

function to8(v: number): number {
  return v > 0 ? (v < 1 ? (v * 255 + 0.5) | 0 : 255) : 0;
}

/** Where a world point lands on a W×H screen: [x, y (pixels, y down), depth in [0, 1]], or null behind the near plane. */
export function projectPoint(
  camera: Camera,
  p: ReadonlyVec3,
  W: number,
  H: number,
): [number, number, number] | null {
  mat4.multiply(PV, camera.projection, camera.view);
  vec4.transformMat4(clipA, vec4.set(clipA, p[0] ?? 0, p[1] ?? 0, p[2] ?? 0, 1), PV);
  const cx = clipA[0] ?? 0,
    cy = clipA[1] ?? 0,
    cz = clipA[2] ?? 0,
    cw = clipA[3] ?? 1;
  if (!(cz + cw >= 0) || !(cw > 0)) return null;
  return [(cx / cw + 1) * (W / 2) - 0.5, (1 - cy / cw) * (H / 2) - 0.5, (cz / cw + 1) / 2];
}

/**
 * A world segment as seen by the camera, clipped to the near plane first (so a segment reaching behind the
 * camera still draws its visible part): screen end points [x0, y0, x1, y1], or null when all of it is behind.
 */
export function projectSegment(
  camera: Camera,
  a: ReadonlyVec3,
  b: ReadonlyVec3,
  W: number,
  H: number,
): [number, number, number, number] | null {
  mat4.multiply(PV, camera.projection, camera.view);
  const clip = (p: ReadonlyVec3, out: Float64Array): [number, number, number, number] => {
    vec4.transformMat4(out, vec4.set(out, p[0] ?? 0, p[1] ?? 0, p[2] ?? 0, 1), PV);
    return [out[0] ?? 0, out[1] ?? 0, out[2] ?? 0, out[3] ?? 1];
  };
  let ca = clip(a, clipA);
  let cb = clip(b, clipB);
  // Clip against z >= -w, and w >= a tiny epsilon (an orthographic camera has w = 1 throughout).
  const da = ca[2] + ca[3];
  const db = cb[2] + cb[3];
  if (da < 0 && db < 0) return null;
  if (da < 0 || db < 0) {
    const t = da / (da - db);
    const q = ca.map((v, k) => v + t * ((cb[k] ?? 0) - v)) as [number, number, number, number];
    if (da < 0) ca = q;
    else cb = q;
  }
  if (!(ca[3] > 0) || !(cb[3] > 0)) return null;
  return [
    (ca[0] / ca[3] + 1) * (W / 2) - 0.5,
    (1 - ca[1] / ca[3]) * (H / 2) - 0.5,
    (cb[0] / cb[3] + 1) * (W / 2) - 0.5,
    (1 - cb[1] / cb[3]) * (H / 2) - 0.5,
  ];
}
