// The "flat vs Gouraud vs Phong shading" model: mesh, tessellation, camera, light, and the lost-highlight preset.
import { degToRad, radToDeg } from '../../core';
import { bool, choice, defaults, int, num, type ParamValues } from '../../services/params';
import { faceNormals, icosahedron, torus, uvSphere, type Mesh } from '../../render/meshshade';

export const MESHES = ['sphere', 'torus', 'ico'] as const;
export type MeshKind = (typeof MESHES)[number];
export const DIFFS = ['none', 'gouraud-phong', 'flat-gouraud', 'flat-phong'] as const;
export type DiffKind = (typeof DIFFS)[number];

export const params = {
  mesh: choice(MESHES, 'sphere', 'mesh'),
  tess: int(8, 3, 40, 'tess'),
  ns: int(40, 1, 256, 'ns'),
  yaw: num(25, -180, 180, 'yaw', 1),
  pitch: num(20, -85, 85, 'pitch', 1),
  laz: int(-40, -180, 180, 'lightAz'),
  lel: int(35, -85, 85, 'lightEl'),
  normals: bool(true, 'showNormals'),
  diff: choice(DIFFS, 'none', 'diff'),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'set'; p: Partial<Params> }
  | { type: 'orbit'; dyaw: number; dpitch: number }
  | { type: 'presetLostHighlight' }
  | { type: 'reset' };

const wrap = (d: number): number => {
  let a = d % 360;
  if (a > 180) a -= 360;
  if (a < -180) a += 360;
  return a;
};

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'set':
      return { ...p, ...a.p };
    case 'orbit':
      return {
        ...p,
        yaw: Math.round(wrap(p.yaw + a.dyaw) * 10) / 10,
        pitch: Math.round(Math.max(-85, Math.min(85, p.pitch + a.dpitch)) * 10) / 10,
      };
    case 'presetLostHighlight': {
      // Look straight at a face of the icosahedron with the light from the viewer: the mirror highlight falls
      // on the face's centre, 37° from every vertex normal, so Gouraud's vertex colours miss it.
      const mesh = icosahedron();
      const fn = faceNormals(mesh);
      const [x, y, z] = [fn[0] ?? 0, fn[1] ?? 0, fn[2] ?? 1];
      return {
        ...p,
        mesh: 'ico',
        ns: 100,
        yaw: Math.round(radToDeg(Math.atan2(x, z)) * 10) / 10,
        pitch: Math.round(radToDeg(Math.asin(y)) * 10) / 10,
        laz: 0,
        lel: 0,
        diff: 'gouraud-phong',
      };
    }
    case 'reset':
      return defaults(params);
  }
}

/** The mesh a setup shows: a UV sphere with tess stacks and 2·tess slices, a torus with 2·tess × tess, the icosahedron. */
export function buildMesh(kind: MeshKind, tess: number): Mesh {
  if (kind === 'torus') return torus(2 * tess, tess);
  if (kind === 'ico') return icosahedron();
  return uvSphere(tess, 2 * tess);
}

/** The direction towards the light in view space from azimuth (about y, 0 = from the viewer) and elevation. */
export function lightDir(p: Params): { x: number; y: number; z: number } {
  const a = degToRad(p.laz);
  const e = degToRad(p.lel);
  return { x: Math.cos(e) * Math.sin(a), y: Math.sin(e), z: Math.cos(e) * Math.cos(a) };
}

/**
 * The difference image of two colour buffers: |a − b| per channel, amplified by `gain`, into `out` (opaque);
 * returns the largest channel difference and the number of pixels that differ at all.
 */
export function diffImage(
  a: Uint8ClampedArray,
  b: Uint8ClampedArray,
  out: Uint8ClampedArray,
  gain = 4,
): { max: number; differing: number } {
  let max = 0;
  let differing = 0;
  for (let i = 0; i < a.length; i += 4) {
    let any = false;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs((a[i + c] ?? 0) - (b[i + c] ?? 0));
      if (d > max) max = d;
      if (d > 0) any = true;
      out[i + c] = d * gain;
    }
    out[i + 3] = (a[i + 3] ?? 0) > 0 || (b[i + 3] ?? 0) > 0 ? 255 : 0;
    if (any) differing++;
  }
  return { max, differing };
}
