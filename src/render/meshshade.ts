// Small triangle meshes (UV sphere, torus, icosahedron) shaded flat, Gouraud or Phong into a framebuffer through core viewing.
import { mat4 } from 'gl-matrix';
import { lookAt, ortho, requireFinite, type RGB } from '../core';
import { packColor, type Framebuffer } from './framebuffer';
import { fillTriangle, SUBPIXEL, TRIANGLE_VERTEX_STRIDE } from './triangles';

/** An indexed triangle mesh: positions and unit vertex normals (3 floats each), 3 indices per triangle, counter-clockwise seen from outside. */
export interface Mesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

function checkCount(name: string, v: number, lo: number, hi: number): void {
  if (!Number.isInteger(v) || v < lo || v > hi)
    throw new RangeError(`${name} must be an integer from ${lo} to ${hi}, got ${v}`);
}

/** A UV sphere of radius 1: `stacks` bands from pole to pole, `slices` around; the normal is the position. */
export function uvSphere(stacks: number, slices: number): Mesh {
  checkCount('stacks', stacks, 2, 256);
  checkCount('slices', slices, 3, 512);
  const nv = (stacks + 1) * (slices + 1);
  const pos = new Float32Array(nv * 3);
  for (let i = 0; i <= stacks; i++) {
    const th = (i / stacks) * Math.PI;
    for (let j = 0; j <= slices; j++) {
      const ph = (j / slices) * 2 * Math.PI;
      const k = (i * (slices + 1) + j) * 3;
      pos[k] = Math.sin(th) * Math.sin(ph);
      pos[k + 1] = Math.cos(th);
      pos[k + 2] = Math.sin(th) * Math.cos(ph);
    }
  }
  const idx: number[] = [];
  for (let i = 0; i < stacks; i++) {
    for (let j = 0; j < slices; j++) {
      const a = i * (slices + 1) + j;
      const b = a + slices + 1;
      // The pole rows would make zero-area triangles: leave them out.
      if (i !== 0) idx.push(a, b, a + 1);
      if (i !== stacks - 1) idx.push(a + 1, b, b + 1);
    }
  }
  return { positions: pos, normals: pos.slice(), indices: Uint32Array.from(idx) };
}

/** A torus around the y axis: tube centre radius R, tube radius r, `major` segments around, `minor` around the tube. */
export function torus(major: number, minor: number, R = 0.7, r = 0.3): Mesh {
  checkCount('major', major, 3, 512);
  checkCount('minor', minor, 3, 256);
  const nv = (major + 1) * (minor + 1);
  const pos = new Float32Array(nv * 3);
  const nor = new Float32Array(nv * 3);
  for (let i = 0; i <= major; i++) {
    const u = (i / major) * 2 * Math.PI;
    for (let j = 0; j <= minor; j++) {
      const v = (j / minor) * 2 * Math.PI;
      const k = (i * (minor + 1) + j) * 3;
      // The normal points from the tube's centre circle to the surface point.
      const nx = Math.cos(v) * Math.sin(u);
      const ny = Math.sin(v);
      const nz = Math.cos(v) * Math.cos(u);
      nor[k] = nx;
      nor[k + 1] = ny;
      nor[k + 2] = nz;
      pos[k] = R * Math.sin(u) + r * nx;
      pos[k + 1] = r * ny;
      pos[k + 2] = R * Math.cos(u) + r * nz;
    }
  }
  const idx: number[] = [];
  for (let i = 0; i < major; i++) {
    for (let j = 0; j < minor; j++) {
      const a = i * (minor + 1) + j;
      const b = a + minor + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  return { positions: pos, normals: nor, indices: Uint32Array.from(idx) };
}

/** The icosahedron inscribed in the unit sphere (12 vertices, 20 faces); vertex normals are the positions. */
export function icosahedron(): Mesh {
  const t = (1 + Math.sqrt(5)) / 2;
  const raw = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ];
  const pos = new Float32Array(36);
  raw.forEach((p, i) => {
    const l = Math.hypot(p[0] ?? 0, p[1] ?? 0, p[2] ?? 0);
    pos[i * 3] = (p[0] ?? 0) / l;
    pos[i * 3 + 1] = (p[1] ?? 0) / l;
    pos[i * 3 + 2] = (p[2] ?? 0) / l;
  });
  const idx = [
    0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4,
    3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1,
  ];
  return { positions: pos, normals: pos.slice(), indices: Uint32Array.from(idx) };
}

/** Unit face normals (3 floats per triangle) from the counter-clockwise winding: (b − a) × (c − a) normalised. */
export function faceNormals(mesh: Mesh): Float32Array {
  const n = mesh.indices.length / 3;
  const out = new Float32Array(n * 3);
  const p = mesh.positions;
  for (let f = 0; f < n; f++) {
    const a = (mesh.indices[f * 3] ?? 0) * 3;
    const b = (mesh.indices[f * 3 + 1] ?? 0) * 3;
    const c = (mesh.indices[f * 3 + 2] ?? 0) * 3;
    const ux = (p[b] ?? 0) - (p[a] ?? 0);
    const uy = (p[b + 1] ?? 0) - (p[a + 1] ?? 0);
    const uz = (p[b + 2] ?? 0) - (p[a + 2] ?? 0);
    const vx = (p[c] ?? 0) - (p[a] ?? 0);
    const vy = (p[c + 1] ?? 0) - (p[a + 1] ?? 0);
    const vz = (p[c + 2] ?? 0) - (p[a + 2] ?? 0);
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    const l = Math.hypot(nx, ny, nz) || 1;
    out[f * 3] = nx / l;
    out[f * 3 + 1] = ny / l;
    out[f * 3 + 2] = nz / l;
  }
  return out;
}

export type ShadingMode = 'flat' | 'gouraud' | 'phong';

export interface MeshCamera {
  /** Orbit angles of the eye around the origin, radians: yaw about y, pitch above the xz plane (|pitch| < π/2). */
  yaw: number;
  pitch: number;
  /** Half the visible width in model units (orthographic). */
  extent: number;
}

export interface MeshLight {
  /** Direction towards the light in view space (x right, y up, z towards the viewer). */
  x: number;
  y: number;
  z: number;
}

export interface MeshMaterial {
  ka: RGB;
  kd: RGB;
  ks: RGB;
  shininess: number;
  ia: number;
  il: number;
}

/** The view matrix (core lookAt) and the orthographic projection (core ortho) of a camera. */
export function cameraMatrices(cam: MeshCamera): { view: mat4; proj: mat4 } {
  requireFinite('yaw', cam.yaw);
  requireFinite('pitch', cam.pitch);
  requireFinite('extent', cam.extent);
  if (!(Math.abs(cam.pitch) < Math.PI / 2 - 1e-3))
    throw new RangeError('pitch must lie strictly between −90° and 90°');
  if (!(cam.extent > 0)) throw new RangeError('extent must be > 0');
  const d = 4;
  const eye = [
    d * Math.cos(cam.pitch) * Math.sin(cam.yaw),
    d * Math.sin(cam.pitch),
    d * Math.cos(cam.pitch) * Math.cos(cam.yaw),
  ] as const;
  const { view } = lookAt([...eye], [0, 0, 0], [0, 1, 0]);
  const proj = ortho(-cam.extent, cam.extent, -cam.extent, cam.extent, 1, 7);
  return { view, proj };
}

/** Scratch buffers, grown to the largest mesh seen: screen vertices for fillTriangle and view-space normals. */
let screen = new Float32Array(0);
let viewNormals = new Float32Array(0);
let viewFaceNormals = new Float32Array(0);
const MVP = mat4.create();
const COL = new Float64Array(3);

function grow(nv: number, nf: number): void {
  if (screen.length < nv * TRIANGLE_VERTEX_STRIDE) screen = new Float32Array(nv * TRIANGLE_VERTEX_STRIDE);
  if (viewNormals.length < nv * 3) viewNormals = new Float32Array(nv * 3);
  if (viewFaceNormals.length < nf * 3) viewFaceNormals = new Float32Array(nf * 3);
}

/**
 * Phong at a normal (nx, ny, nz) (normalised here) for light l (unit) and the orthographic viewer v = (0, 0, 1):
 * ka·Ia + kd·I·max(0, n·l) + ks·I·max(0, r·v)^ns, 0 specular where n·l <= 0; r·v = 2(n·l)n_z − l_z. Into COL.
 */
function shade(
  m: MeshMaterial,
  lx: number,
  ly: number,
  lz: number,
  nx: number,
  ny: number,
  nz: number,
): void {
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
  nx /= len;
  ny /= len;
  nz /= len;
  const nl = nx * lx + ny * ly + nz * lz;
  const rv = 2 * nl * nz - lz;
  const d = nl > 0 ? nl * m.il : 0;
  const s = nl > 0 && rv > 0 ? rv ** m.shininess * m.il : 0;
  COL[0] = m.ka.r * m.ia + m.kd.r * d + m.ks.r * s;
  COL[1] = m.ka.g * m.ia + m.kd.g * d + m.ks.g * s;
  COL[2] = m.ka.b * m.ia + m.kd.b * d + m.ks.b * s;
}

export interface MeshStats {
  /** Front-facing triangles drawn. */
  faces: number;
  /** Pixels covered (before the depth test). */
  covered: number;
}

/**
 * Renders `mesh` into `fb` (cleared to `background` first): vertices through the core's lookAt and ortho and
 * the viewport map of ndcToViewport, back faces culled, depth-tested. Flat: one colour per face from its face
 * normal. Gouraud: colours at the vertices from the vertex normals, interpolated by fillTriangle. Phong: the
 * vertex normals interpolated per pixel and lit there. Allocates nothing per pixel or per frame once the
 * scratch buffers fit the mesh.
 */
export function renderMesh(
  fb: Framebuffer,
  mesh: Mesh,
  faceN: Float32Array,
  cam: MeshCamera,
  light: MeshLight,
  m: MeshMaterial,
  mode: ShadingMode,
  background = 0,
): MeshStats {
  const { view, proj } = cameraMatrices(cam);
  requireFinite('light x', light.x);
  requireFinite('light y', light.y);
  requireFinite('light z', light.z);
  requireFinite('shininess', m.shininess);
  if (!(m.shininess > 0)) throw new RangeError(`shininess must be > 0, got ${m.shininess}`);
  const ll = Math.hypot(light.x, light.y, light.z);
  if (!(ll > 0)) throw new RangeError('the light direction must not be (0, 0, 0)');
  const lx = light.x / ll;
  const ly = light.y / ll;
  const lz = light.z / ll;
  mat4.multiply(MVP, proj, view);
  const nv = mesh.positions.length / 3;
  const nf = mesh.indices.length / 3;
  grow(nv, nf);
  fb.clear(background, Infinity);
  const W = fb.width;
  const H = fb.height;
  const p = mesh.positions;
  // Vertices: clip = P·V·p (w = 1 for ortho), then ndcToViewport's map; normals by the view's rotation.
  for (let i = 0; i < nv; i++) {
    const x = p[i * 3] ?? 0;
    const y = p[i * 3 + 1] ?? 0;
    const z = p[i * 3 + 2] ?? 0;
    const cx = (MVP[0] ?? 0) * x + (MVP[4] ?? 0) * y + (MVP[8] ?? 0) * z + (MVP[12] ?? 0);
    const cy = (MVP[1] ?? 0) * x + (MVP[5] ?? 0) * y + (MVP[9] ?? 0) * z + (MVP[13] ?? 0);
    const cz = (MVP[2] ?? 0) * x + (MVP[6] ?? 0) * y + (MVP[10] ?? 0) * z + (MVP[14] ?? 0);
    const o = i * TRIANGLE_VERTEX_STRIDE;
    screen[o] = ((cx + 1) / 2) * W - 0.5;
    screen[o + 1] = ((1 - cy) / 2) * H - 0.5;
    screen[o + 2] = (cz + 1) / 2;
    const n = mesh.normals;
    const ax = n[i * 3] ?? 0;
    const ay = n[i * 3 + 1] ?? 0;
    const az = n[i * 3 + 2] ?? 0;
    const vnx = (view[0] ?? 0) * ax + (view[4] ?? 0) * ay + (view[8] ?? 0) * az;
    const vny = (view[1] ?? 0) * ax + (view[5] ?? 0) * ay + (view[9] ?? 0) * az;
    const vnz = (view[2] ?? 0) * ax + (view[6] ?? 0) * ay + (view[10] ?? 0) * az;
    viewNormals[i * 3] = vnx;
    viewNormals[i * 3 + 1] = vny;
    viewNormals[i * 3 + 2] = vnz;
    if (mode === 'gouraud') {
      shade(m, lx, ly, lz, vnx, vny, vnz);
      screen[o + 3] = COL[0] ?? 0;
      screen[o + 4] = COL[1] ?? 0;
      screen[o + 5] = COL[2] ?? 0;
    }
  }
  let faces = 0;
  let covered = 0;
  for (let f = 0; f < nf; f++) {
    const ax = faceN[f * 3] ?? 0;
    const ay = faceN[f * 3 + 1] ?? 0;
    const az = faceN[f * 3 + 2] ?? 0;
    const fnx = (view[0] ?? 0) * ax + (view[4] ?? 0) * ay + (view[8] ?? 0) * az;
    const fny = (view[1] ?? 0) * ax + (view[5] ?? 0) * ay + (view[9] ?? 0) * az;
    const fnz = (view[2] ?? 0) * ax + (view[6] ?? 0) * ay + (view[10] ?? 0) * az;
    viewFaceNormals[f * 3] = fnx;
    viewFaceNormals[f * 3 + 1] = fny;
    viewFaceNormals[f * 3 + 2] = fnz;
    // Back-face culling: the orthographic viewer looks along −z, so a face is visible when n_z > 0.
    if (!(fnz > 0)) continue;
    faces++;
    const ia = mesh.indices[f * 3] ?? 0;
    const ib = mesh.indices[f * 3 + 1] ?? 0;
    const ic = mesh.indices[f * 3 + 2] ?? 0;
    if (mode === 'flat') {
      shade(m, lx, ly, lz, fnx, fny, fnz);
      setVertexColour(ia);
      setVertexColour(ib);
      setVertexColour(ic);
      covered += fillTriangle(fb, screen, ia, ib, ic);
    } else if (mode === 'gouraud') {
      covered += fillTriangle(fb, screen, ia, ib, ic);
    } else {
      covered += phongTriangle(fb, m, lx, ly, lz, ia, ib, ic);
    }
  }
  return { faces, covered };
}

/** Writes the last shade() colour into vertex v of the screen array (flat: all three corners of a face). */
function setVertexColour(v: number): void {
  const o = v * TRIANGLE_VERTEX_STRIDE;
  screen[o + 3] = COL[0] ?? 0;
  screen[o + 4] = COL[1] ?? 0;
  screen[o + 5] = COL[2] ?? 0;
}

/**
 * The per-pixel triangle loop for Phong shading: the same snapped edge functions and fill rule as fillTriangle
 * (so it covers the same pixels), with the barycentric weights interpolating z and the view-space vertex normals.
 */
function phongTriangle(
  fb: Framebuffer,
  m: MeshMaterial,
  lx: number,
  ly: number,
  lz: number,
  ia: number,
  ib: number,
  ic: number,
): number {
  const a = ia;
  let b = ib;
  let c = ic;
  const S = TRIANGLE_VERTEX_STRIDE;
  const X = (v: number): number => Math.round((screen[v * S] ?? 0) * SUBPIXEL);
  const Y = (v: number): number => Math.round((screen[v * S + 1] ?? 0) * SUBPIXEL);
  const xa = X(a);
  const ya = Y(a);
  let xb = X(b);
  let yb = Y(b);
  let xc = X(c);
  let yc = Y(c);
  let area2 = (xb - xa) * (yc - ya) - (yb - ya) * (xc - xa);
  if (area2 === 0) return 0;
  if (area2 < 0) {
    // Counter-clockwise in the numbers, as fillTriangle does, so the interior is positive.
    let t = b;
    b = c;
    c = t;
    t = xb;
    xb = xc;
    xc = t;
    t = yb;
    yb = yc;
    yc = t;
    area2 = -area2;
  }
  const x0 = Math.max(0, Math.ceil(Math.min(xa, xb, xc) / SUBPIXEL));
  const x1 = Math.min(fb.width - 1, Math.ceil(Math.max(xa, xb, xc) / SUBPIXEL) - 1);
  const y0 = Math.max(0, Math.ceil(Math.min(ya, yb, yc) / SUBPIXEL));
  const y1 = Math.min(fb.height - 1, Math.ceil(Math.max(ya, yb, yc) / SUBPIXEL) - 1);
  if (x0 > x1 || y0 > y1) return 0;
  const A0 = yb - yc,
    B0 = xc - xb,
    C0 = xb * yc - yb * xc;
  const A1 = yc - ya,
    B1 = xa - xc,
    C1 = xc * ya - yc * xa;
  const A2 = ya - yb,
    B2 = xb - xa,
    C2 = xa * yb - ya * xb;
  // The fill rule's tie-break as in fillTriangle: an edge owns its zero set when its interior lies towards +x,
  // or (horizontal edge) towards +y.
  const bias0 = A0 > 0 || (A0 === 0 && B0 > 0) ? 0 : -1;
  const bias1 = A1 > 0 || (A1 === 0 && B1 > 0) ? 0 : -1;
  const bias2 = A2 > 0 || (A2 === 0 && B2 > 0) ? 0 : -1;
  const inv = 1 / area2;
  const za = screen[a * S + 2] ?? 0,
    zb = screen[b * S + 2] ?? 0,
    zc = screen[c * S + 2] ?? 0;
  const nax = viewNormals[a * 3] ?? 0,
    nay = viewNormals[a * 3 + 1] ?? 0,
    naz = viewNormals[a * 3 + 2] ?? 0;
  const nbx = viewNormals[b * 3] ?? 0,
    nby = viewNormals[b * 3 + 1] ?? 0,
    nbz = viewNormals[b * 3 + 2] ?? 0;
  const ncx = viewNormals[c * 3] ?? 0,
    ncy = viewNormals[c * 3 + 1] ?? 0,
    ncz = viewNormals[c * 3 + 2] ?? 0;
  const color = fb.color;
  const depth = fb.depth;
  let covered = 0;
  for (let y = y0; y <= y1; y++) {
    const py = y * SUBPIXEL;
    for (let x = x0; x <= x1; x++) {
      const px = x * SUBPIXEL;
      const e0 = A0 * px + B0 * py + C0;
      const e1 = A1 * px + B1 * py + C1;
      const e2 = A2 * px + B2 * py + C2;
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      covered++;
      const w0 = e0 * inv;
      const w1 = e1 * inv;
      const w2 = e2 * inv;
      const z = w0 * za + w1 * zb + w2 * zc;
      const i = y * fb.width + x;
      if (!(z < (depth[i] ?? 0))) continue;
      depth[i] = z;
      shade(
        m,
        lx,
        ly,
        lz,
        w0 * nax + w1 * nbx + w2 * ncx,
        w0 * nay + w1 * nby + w2 * ncy,
        w0 * naz + w1 * nbz + w2 * ncz,
      );
      color[i] = packColor(COL[0] ?? 0, COL[1] ?? 0, COL[2] ?? 0);
    }
  }
  return covered;
}

/**
 * Line segments (x0, y0, x1, y1 in framebuffer pixels, 4 floats each) of the normals the last renderMesh call
 * used on front faces: face normals from the face centroids (flat), or vertex normals (Gouraud, Phong), `len`
 * model units long. Call right after renderMesh with the same mesh. Returns the number of segments.
 */
export function normalSegments(
  mesh: Mesh,
  cam: MeshCamera,
  kind: 'face' | 'vertex',
  len: number,
  fb: Framebuffer,
  out: Float32Array,
): number {
  const s = fb.width / (2 * cam.extent);
  let k = 0;
  const S = TRIANGLE_VERTEX_STRIDE;
  const nf = mesh.indices.length / 3;
  const push = (x: number, y: number, nx: number, ny: number): void => {
    if (k * 4 + 4 > out.length) return;
    out[k * 4] = x + 0.5;
    out[k * 4 + 1] = y + 0.5;
    out[k * 4 + 2] = x + 0.5 + nx * len * s;
    out[k * 4 + 3] = y + 0.5 - ny * len * s;
    k++;
  };
  if (kind === 'face') {
    for (let f = 0; f < nf; f++) {
      if (!((viewFaceNormals[f * 3 + 2] ?? 0) > 0)) continue;
      let cx = 0;
      let cy = 0;
      for (let j = 0; j < 3; j++) {
        const v = mesh.indices[f * 3 + j] ?? 0;
        cx += (screen[v * S] ?? 0) / 3;
        cy += (screen[v * S + 1] ?? 0) / 3;
      }
      push(cx, cy, viewFaceNormals[f * 3] ?? 0, viewFaceNormals[f * 3 + 1] ?? 0);
    }
  } else {
    const nv = mesh.positions.length / 3;
    for (let i = 0; i < nv; i++) {
      if (!((viewNormals[i * 3 + 2] ?? 0) > 0)) continue;
      push(screen[i * S] ?? 0, screen[i * S + 1] ?? 0, viewNormals[i * 3] ?? 0, viewNormals[i * 3 + 1] ?? 0);
    }
  }
  return k;
}
