// The "flat vs Gouraud vs Phong shading" model: mesh, tessellation, camera, light, the lost-highlight preset, and derive,
// which renders the three views and the difference image through the pipeline (render/shaded.ts).
import { degToRad, radToDeg } from '../../core';
import { bool, choice, defaults, int, num, type ParamValues } from '../../services/params';
import { Framebuffer } from '../../render/framebuffer';
import { faceNormals, icosahedron, torus, uvSphere, type Mesh } from '../../render/meshshade';
import {
  normalSegments,
  renderShaded,
  shadedMesh,
  type MeshMaterial,
  type ShadedMesh,
  type ShadingMode,
} from '../../render/shaded';
import { brightestPixel } from '../kit/spherefigure';
import { coerceParams, paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const MESHES = ['sphere', 'torus', 'ico'] as const;
export type MeshKind = (typeof MESHES)[number];
const DIFFS = ['none', 'gouraud-phong', 'flat-gouraud', 'flat-phong'] as const;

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

/** The state is the link's parameters; every action's result is coerced into the table's ranges. */
export type State = Params;

export function reduce(p: State, a: Action): State {
  return coerceParams(params, step(p, a));
}

function step(p: Params, a: Action): Params {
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

/** The side of each square view, in pixels. */
export const SIZE = 220;
export const MODES: readonly ShadingMode[] = ['flat', 'gouraud', 'phong'];
const MAT: MeshMaterial = {
  ka: { r: 0.9, g: 0.45, b: 0.1 },
  kd: { r: 0.9, g: 0.45, b: 0.1 },
  ks: { r: 0.8, g: 0.8, b: 0.8 },
  shininess: 40,
  ia: 0.12,
  il: 1,
};

/** One shading view: its pixels, its accessible label, the brightest luma and the normals as an SVG path. */
export interface ModeView {
  mode: ShadingMode;
  fb: Framebuffer;
  label: string;
  peak: number;
  normals: string;
}

export interface View {
  views: ModeView[];
  /** The difference image, when one is asked for. */
  diff: { fb: Framebuffer; caption: string; label: string; stats: string } | null;
  say: string;
}

// The framebuffers and the mesh are reused from one derive to the next (a drag derives every pointer move);
// the view presents them before the next derive.
const frames = new Map<ShadingMode | 'diff', Framebuffer>();
let cached: { key: string; mesh: ShadedMesh; segs: Float32Array } | null = null;

function frame(k: ShadingMode | 'diff'): Framebuffer {
  let fb = frames.get(k);
  if (fb === undefined) {
    fb = new Framebuffer(SIZE, SIZE);
    frames.set(k, fb);
  }
  return fb;
}

function meshFor(p: Params): { mesh: ShadedMesh; segs: Float32Array } {
  const key = `${p.mesh}:${p.tess}`;
  if (cached?.key !== key) {
    const mesh = shadedMesh(buildMesh(p.mesh, p.tess));
    const n = Math.max(mesh.smooth.positions.length / 3, mesh.smooth.indices.length / 3);
    cached = { key, mesh, segs: new Float32Array(n * 4) };
  }
  return cached;
}

/** The normals as one SVG path (M x0 y0 L x1 y1 per segment); 'M0 0' for none. */
function normalsPath(segs: Float32Array, n: number): string {
  let d = '';
  for (let k = 0; k < n; k++) {
    const c = (i: number): string => (segs[k * 4 + i] ?? 0).toFixed(1);
    d += `M${c(0)} ${c(1)}L${c(2)} ${c(3)}`;
  }
  return d === '' ? 'M0 0' : d;
}

/** Renders the three views (and the difference image) of a state; RangeError from the renderer for bad input. */
export function derive(p: State): View {
  const { mesh, segs } = meshFor(p);
  const cam = { yaw: degToRad(p.yaw), pitch: degToRad(p.pitch), extent: p.mesh === 'torus' ? 1.15 : 1.2 };
  const light = lightDir(p);
  const mat = { ...MAT, shininess: p.ns };
  const meshName = msg.t(`m_${p.mesh}`);
  let faces = 0;
  const views = MODES.map((mode): ModeView => {
    const fb = frame(mode);
    const stats = renderShaded(fb, mesh, cam, light, mat, mode, 0);
    faces = stats.faces;
    const peak = Math.round(brightestPixel(fb).luma);
    const n = p.normals ? normalSegments(mesh, cam, mode === 'flat' ? 'face' : 'vertex', 0.18, fb, segs) : 0;
    return {
      mode,
      fb,
      peak,
      label: msg.t('viewLabel', { mode: msg.t(mode), mesh: meshName, faces: stats.faces, peak }),
      normals: normalsPath(segs, n),
    };
  });
  let diff: View['diff'] = null;
  if (p.diff !== 'none') {
    const [aName, bName] = p.diff.split('-') as [ShadingMode, ShadingMode];
    const fb = frame('diff');
    const r = diffImage(frame(aName).bytes, frame(bName).bytes, fb.bytes);
    const what = msg.t(`d_${p.diff}`);
    const stats = msg.t('diffStats', { max: r.max, n: r.differing });
    diff = { fb, caption: msg.t('diffTitle', { what }), label: msg.t('diffLabel', { what, stats }), stats };
  }
  const say = msg.t('say', {
    mesh: meshName,
    faces,
    f: views[0]?.peak ?? 0,
    g: views[1]?.peak ?? 0,
    p: views[2]?.peak ?? 0,
    diff: diff === null ? '' : msg.t('sayDiff', { what: msg.t(`d_${p.diff}`), stats: diff.stats }),
  });
  return { views, diff, say };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'orbit', dyaw: 15 * d, dpitch: 0 }),
    reset: () => ({ type: 'reset' }),
  },
});
