// Flat, Gouraud and Phong shading of the shading chapter's meshes: the 3D pipeline (render/pipeline.ts) with the lecture's Phong model as its hooks.
import { mat3, mat4, vec3 } from 'gl-matrix';
import { lookAt, ortho, requireFinite, type RGB } from '../core';
import type { Framebuffer } from './framebuffer';
import { faceNormals, flatMesh, type Mesh } from './meshshade';
import { render, type Camera, type RenderOptions, type ShadeHook } from './pipeline';

export type ShadingMode = 'flat' | 'gouraud' | 'phong';

export interface MeshCamera {
  /** Orbit angles of the eye around the origin, radians: yaw about y, pitch above the xz plane (|pitch| < π/2). */
  yaw: number;
  pitch: number;
  /** Half the visible width in model units (orthographic). */
  extent: number;
}

interface MeshLight {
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

interface MeshStats {
  /** Front-facing triangles drawn. */
  faces: number;
  /** Pixels covered (before the depth test). */
  covered: number;
}

/** A mesh ready for the three modes: `smooth` shares its vertices (vertex normals), `flat` has faces apart. */
export interface ShadedMesh {
  smooth: Mesh;
  flat: Mesh;
  /** Unit face normals, 3 floats per face of `smooth`. */
  faceNormals: Float32Array;
}

export function shadedMesh(mesh: Mesh): ShadedMesh {
  const fn = faceNormals(mesh);
  return { smooth: mesh, flat: flatMesh(mesh, fn), faceNormals: fn };
}

/** The orbit camera: core lookAt from 4 units away towards the origin, core ortho(±extent, near 1, far 7). */
function orbitCamera(cam: MeshCamera): Camera {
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
  ];
  const { view } = lookAt(eye, [0, 0, 0], [0, 1, 0]);
  return { view, projection: ortho(-cam.extent, cam.extent, -cam.extent, cam.extent, 1, 7) };
}

// The hooks' inputs, set by renderShaded before it renders: world directions towards the light (L) and the
// orthographic viewer (V), L·V, and the material.
const L = new Float64Array(3);
const V = new Float64Array(3);
const LV = new Float64Array(1);
let material: MeshMaterial = {
  ka: { r: 0, g: 0, b: 0 },
  kd: { r: 0, g: 0, b: 0 },
  ks: { r: 0, g: 0, b: 0 },
  shininess: 1,
  ia: 0,
  il: 0,
};
const IDENTITY = mat4.create();
const VIEW_TO_WORLD = mat3.create();
const WORLD_TO_VIEW = mat3.create();
const MVP = mat4.create();
const tmp = vec3.create();
const dir = vec3.create();

/**
 * Phong at a world unit normal n (the pipeline hands it normalised) for the light L and the viewer V:
 * ka·Ia + kd·I·max(0, n·l) + ks·I·max(0, r·v)^ns, 0 specular where n·l <= 0; r·v = 2(n·l)(n·v) − l·v.
 */
const phongHook: ShadeHook = (_position, n, color) => {
  const nx = n[0] ?? 0;
  const ny = n[1] ?? 0;
  const nz = n[2] ?? 0;
  const m = material;
  const nl = nx * (L[0] ?? 0) + ny * (L[1] ?? 0) + nz * (L[2] ?? 0);
  const rv = 2 * nl * (nx * (V[0] ?? 0) + ny * (V[1] ?? 0) + nz * (V[2] ?? 0)) - (LV[0] ?? 0);
  const d = nl > 0 ? nl * m.il : 0;
  const s = nl > 0 && rv > 0 ? rv ** m.shininess * m.il : 0;
  color[0] = m.ka.r * m.ia + m.kd.r * d + m.ks.r * s;
  color[1] = m.ka.g * m.ia + m.kd.g * d + m.ks.g * s;
  color[2] = m.ka.b * m.ia + m.kd.b * d + m.ks.b * s;
};

// Flat and Gouraud light the vertices (flat's vertices carry their face's normal), Phong every pixel.
const PER_VERTEX: RenderOptions = { cull: 'back', shade: phongHook };
const PER_PIXEL: RenderOptions = { cull: 'back', shadePixel: phongHook };

/**
 * Renders `mesh` into `fb` (cleared to `background` first) through the pipeline: the orbit camera, back faces
 * culled, depth-tested. Flat: one colour per face from its face normal. Gouraud: colours at the vertices from
 * the vertex normals, interpolated in screen space. Phong: the normals interpolated per pixel and lit there.
 * Throws a RangeError for a bad camera, a zero light direction or a shininess that is not > 0.
 */
export function renderShaded(
  fb: Framebuffer,
  mesh: ShadedMesh,
  cam: MeshCamera,
  light: MeshLight,
  m: MeshMaterial,
  mode: ShadingMode,
  background = 0,
): MeshStats {
  const camera = orbitCamera(cam);
  requireFinite('light x', light.x);
  requireFinite('light y', light.y);
  requireFinite('light z', light.z);
  requireFinite('shininess', m.shininess);
  if (!(m.shininess > 0)) throw new RangeError(`shininess must be > 0, got ${m.shininess}`);
  const ll = Math.hypot(light.x, light.y, light.z);
  if (!(ll > 0)) throw new RangeError('the light direction must not be (0, 0, 0)');
  // View space to world: the transpose of the view's rotation.
  mat3.fromMat4(VIEW_TO_WORLD, camera.view);
  mat3.transpose(VIEW_TO_WORLD, VIEW_TO_WORLD);
  vec3.transformMat3(tmp, vec3.set(dir, light.x / ll, light.y / ll, light.z / ll), VIEW_TO_WORLD);
  L.set(tmp);
  vec3.transformMat3(tmp, vec3.set(dir, 0, 0, 1), VIEW_TO_WORLD);
  V.set(tmp);
  LV[0] = (L[0] ?? 0) * (V[0] ?? 0) + (L[1] ?? 0) * (V[1] ?? 0) + (L[2] ?? 0) * (V[2] ?? 0);
  material = m;
  fb.clear(background, Infinity);
  const s = render(
    fb,
    mode === 'flat' ? mesh.flat : mesh.smooth,
    IDENTITY,
    camera,
    mode === 'phong' ? PER_PIXEL : PER_VERTEX,
  );
  return { faces: s.triangles - s.culled - s.rejected, covered: s.pixels };
}

/**
 * Line segments (x0, y0, x1, y1 in framebuffer pixels, 4 floats each) of the normals that renderShaded lights
 * front faces with: face normals from the face centroids (flat), or vertex normals (Gouraud, Phong), `len`
 * model units long, seen by the orbit camera on `fb`. Returns the number of segments written into `out`.
 */
export function normalSegments(
  mesh: ShadedMesh,
  cam: MeshCamera,
  kind: 'face' | 'vertex',
  len: number,
  fb: Framebuffer,
  out: Float32Array,
): number {
  const camera = orbitCamera(cam);
  mat4.multiply(MVP, camera.projection, camera.view);
  mat3.fromMat4(WORLD_TO_VIEW, camera.view);
  const s = fb.width / (2 * cam.extent);
  const W = fb.width;
  const H = fb.height;
  const m = mesh.smooth;
  const p = m.positions;
  let k = 0;
  // One normal at world point (px, py, pz), world direction (nx, ny, nz): kept when it faces the viewer.
  const push = (px: number, py: number, pz: number, nx: number, ny: number, nz: number): void => {
    vec3.transformMat3(dir, vec3.set(dir, nx, ny, nz), WORLD_TO_VIEW);
    if (!((dir[2] ?? 0) > 0) || k * 4 + 4 > out.length) return;
    vec3.transformMat4(tmp, vec3.set(tmp, px, py, pz), MVP);
    const x = (((tmp[0] ?? 0) + 1) / 2) * W;
    const y = ((1 - (tmp[1] ?? 0)) / 2) * H;
    out[k * 4] = x;
    out[k * 4 + 1] = y;
    out[k * 4 + 2] = x + (dir[0] ?? 0) * len * s;
    out[k * 4 + 3] = y - (dir[1] ?? 0) * len * s;
    k++;
  };
  if (kind === 'face') {
    const fn = mesh.faceNormals;
    for (let f = 0; f < m.indices.length / 3; f++) {
      let cx = 0;
      let cy = 0;
      let cz = 0;
      for (let j = 0; j < 3; j++) {
        const v = (m.indices[f * 3 + j] ?? 0) * 3;
        cx += (p[v] ?? 0) / 3;
        cy += (p[v + 1] ?? 0) / 3;
        cz += (p[v + 2] ?? 0) / 3;
      }
      push(cx, cy, cz, fn[f * 3] ?? 0, fn[f * 3 + 1] ?? 0, fn[f * 3 + 2] ?? 0);
    }
  } else {
    const n = m.normals;
    for (let i = 0; i < p.length / 3; i++) {
      push(
        p[i * 3] ?? 0,
        p[i * 3 + 1] ?? 0,
        p[i * 3 + 2] ?? 0,
        n[i * 3] ?? 0,
        n[i * 3 + 1] ?? 0,
        n[i * 3 + 2] ?? 0,
      );
    }
  }
  return k;
}
