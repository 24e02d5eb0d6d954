// The "simple projections" model: the summary's two projections before any frustum, onto the plane z = 0 (drop z)
// and through the origin onto the plane z = 1 (divide by z), for a dragged point and a cube on the z axis.
import { choice, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texMatrix, texNum } from '../../services/tex';
import { projectOntoPlane, simpleProjectionMatrix, type SimplePlane } from '../../core';
import { cycle, paramsModel, settleParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const SHOWS = ['both', 'z0', 'z1'] as const;
export type Show = (typeof SHOWS)[number];

export const params = {
  show: choice(SHOWS, 'both', 'show'),
  px: num(1.2, -3, 3, 'px', 0.05),
  py: num(1, -3, 3, 'py', 0.05),
  pz: num(3, -2, 8, 'pz', 0.05),
  size: num(1, 0.2, 3, 'size', 0.05),
  depth: num(2, 0.2, 6, 'depth', 0.05),
} as const;
export type Params = ParamValues<typeof params>;
type State = Params;

export type Action =
  | { type: 'set'; key: keyof Params; value: number | string }
  /** The point's handle dragged in the side view: horizontal is z, vertical is y. */
  | { type: 'move'; z: number; y: number }
  /** The presenter's step: both projections, then onto z = 0 alone, then onto z = 1 alone. */
  | { type: 'cycle'; delta: 1 | -1 };

export function reduce(p: Params, a: Action): Params {
  let next: Params;
  switch (a.type) {
    case 'set':
      next = { ...p, [a.key]: a.value };
      break;
    case 'move':
      next = { ...p, pz: Math.round(a.z * 100) / 100, py: Math.round(a.y * 100) / 100 };
      break;
    case 'cycle':
      next = { ...p, show: cycle(SHOWS, p.show, a.delta) };
      break;
  }
  return settleParams(params, next, p);
}

type V3 = [number, number, number];

/** The cube: edge `size`, centred on the z axis, its front face at z = depth; corners front (bl, br, tr, tl), back. */
export function cubeCorners(p: Params): V3[] {
  const h = p.size / 2;
  const out: V3[] = [];
  for (const z of [p.depth, p.depth + p.size]) out.push([-h, -h, z], [h, -h, z], [h, h, z], [-h, h, z]);
  return out;
}

const project = (plane: SimplePlane, q: V3): V3 => {
  const r = projectOntoPlane(plane, q).point;
  return [r?.[0] ?? 0, r?.[1] ?? 0, r?.[2] ?? 0];
};

/** Where the point's perspective image stands: on z = 1, at the eye (none), or mirrored behind the eye. */
export type PointCase = 'front' | 'eye' | 'behind';

export interface View {
  show: Show;
  point: V3;
  /** The point's image on z = 0, and on z = 1 (null when it lies in the eye's plane z = 0). */
  onZ0: V3;
  onZ1: V3 | null;
  pointCase: PointCase;
  /** The cube's corners and their images (the cube lies in front of the eye, depth > 0, so both exist). */
  cube: V3[];
  cubeZ0: V3[];
  cubeZ1: V3[];
  /** How much larger the front face is than the back face in each image: 1 and (depth + size) / depth. */
  ratioZ0: number;
  ratioZ1: number;
  texZ0: string;
  texZ1: string;
  status: string;
  say: string;
}

const col = (v: readonly number[]): string => texMatrix(v.map((x) => [x]));

/** M · p = q with the summary's matrix and the live numbers, then (for z = 1) the divide by w. */
function texFor(plane: SimplePlane, p: V3): string {
  const M = simpleProjectionMatrix(plane);
  const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => M[c * 4 + r] ?? 0));
  const r = projectOntoPlane(plane, p);
  const hom = [...r.homogeneous];
  const name = plane === 'z0' ? 'M_{z=0}' : 'M_{z=1}';
  const head = `${name}\\,p = ${texMatrix(rows, 0)} ${col([...p, 1])} = ${col(hom)}`;
  if (plane === 'z0') return `${head} \\;\\Rightarrow\\; p' = ${col([p[0], p[1], 0])}`;
  if (r.point === null) return `${head} \\;\\Rightarrow\\; w = z = 0:\\ ${msg.t('texNoDivide')}`;
  const w = texNum(hom[3] ?? 0);
  const div = `\\frac{1}{${w}} ${col(hom.slice(0, 3))}`;
  return `\\begin{aligned} ${head} \\\\ p' = ${div} = ${col([...r.point])} = \\begin{bmatrix} x/z \\\\ y/z \\\\ 1 \\end{bmatrix} \\end{aligned}`;
}

const vec = (v: readonly number[]): string => `(${v.map((x) => fmt(x, 2)).join(', ')})`;

export function derive(p: Params): View {
  const point: V3 = [p.px, p.py, p.pz];
  const r1 = projectOntoPlane('z1', point);
  const pointCase: PointCase = r1.point === null ? 'eye' : r1.behind ? 'behind' : 'front';
  const onZ1: V3 | null = r1.point === null ? null : [r1.point[0] ?? 0, r1.point[1] ?? 0, 1];
  const cube = cubeCorners(p);
  const ratioZ1 = (p.depth + p.size) / p.depth;
  const status = msg.t(`case_${pointCase}`);
  const onZ0 = project('z0', point);
  return {
    show: p.show,
    point,
    onZ0,
    onZ1,
    pointCase,
    cube,
    cubeZ0: cube.map((q) => project('z0', q)),
    cubeZ1: cube.map((q) => project('z1', q)),
    ratioZ0: 1,
    ratioZ1,
    texZ0: texFor('z0', point),
    texZ1: texFor('z1', point),
    status,
    say: msg.t('say', {
      p: vec(point),
      z0: vec(onZ0),
      z1: onZ1 === null ? msg.t('none') : vec(onZ1),
      status,
      ratio: fmt(ratioZ1, 2),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'cycle', delta: d }),
    reset: () => ({ type: 'set', key: 'show', value: 'both' }),
  },
});
