// The parametrisation model: a shape, a mapping and a picked point, either in the texture (u, v) (then the
// object points that the mapping sends there) or on the object (stored by the shape's own chart coordinates,
// then its (u, v)); derive runs core texmap for both directions, the stretch at the point and the formulas.
import {
  chartCount,
  chartOf,
  chartPoint,
  MAPPINGS,
  mapPoint,
  mappingStretch,
  ownMap,
  polePoints,
  seamPoints,
  SHAPES,
  TORUS_R,
  unmapPoints,
  type Mapping,
  type Shape,
  type Stretch,
  type Texture,
  type Vec3Tuple,
} from '../../core';
import { PATTERNS } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { bool, choice, defaults, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { cycle, type WidgetModel } from '../kit/runtime';
import {
  coerceWithImage,
  reduceTex,
  sameWithImage,
  texLinkParts,
  type TexAction,
  type WithImage,
} from '../kit/texstate';
import { msg } from './messages';

const SOURCES = ['texture', 'object'] as const;

export const params = {
  shape: choice(SHAPES, 'sphere', 'shape'),
  map: choice(MAPPINGS, 'spherical', 'map'),
  pattern: choice(PATTERNS, 'uvgrid', 'pattern'),
  yaw: int(140, -180, 180, 'yaw'),
  pitch: int(20, -85, 85, 'pitch'),
  fix: bool(true, 'fix'),
  from: choice(SOURCES, 'texture', 'from'),
  u: num(0.3, 0, 1, 'u', 0.01),
  v: num(0.8, 0, 1, 'v', 0.01),
  oc: int(0, 0, 5, 'oc'),
  os: num(0.6, 0, 1, 'os', 0.01),
  ot: num(0.55, 0, 1, 'ot', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
/** The link's values with an own image beside them (kit/texstate). */
export type State = WithImage<Params>;

export type Action =
  | TexAction<Params>
  /** A point picked in the texture square. */
  | { type: 'texpick'; u: number; v: number }
  /** A point picked on the object (object space, on the surface). */
  | { type: 'objpick'; p: Vec3Tuple }
  /** The object handle moved along the surface in its chart's own coordinates. */
  | { type: 'objmove'; chart: number; s: number; t: number }
  | { type: 'nextmap'; delta: 1 | -1 };

const r3 = (x: number): number => Math.round(x * 1000) / 1000;
const r4 = (x: number): number => Math.round(x * 10000) / 10000;

/** Charts whose own u (or v) goes all the way round: a handle crossing 1 comes back at 0. */
function periodic(shape: Shape, chart: number): [boolean, boolean] {
  if (shape === 'sphere') return [true, false];
  if (shape === 'torus') return [true, true];
  if (shape === 'cylinder' && chart === 0) return [true, false];
  return [false, false];
}

const wrap01 = (x: number): number => x - Math.floor(x);
const clamp01 = (x: number): number => Math.min(1, Math.max(0, x));

/** The object point's chart coordinates made valid for the shape (a chart it has, inside a cap's disc). */
function settle(s: State): State {
  const chart = Math.min(s.oc, chartCount(s.shape) - 1);
  let { os, ot } = s;
  if (s.shape === 'cylinder' && chart > 0) {
    const x = 2 * os - 1;
    const z = 2 * ot - 1;
    const r = Math.hypot(x, z);
    if (r > 1) {
      os = r4((x / r + 1) / 2 - 1e-4 * Math.sign(x));
      ot = r4((z / r + 1) / 2 - 1e-4 * Math.sign(z));
    }
  }
  return chart === s.oc && os === s.os && ot === s.ot ? s : { ...s, oc: chart, os, ot };
}

const coerce = (s: State): State => settle(coerceWithImage(params, s));

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
    case 'image':
      next = reduceTex(s, a, coerce);
      break;
    case 'texpick':
      if (!Number.isFinite(a.u) || !Number.isFinite(a.v)) return s;
      next = coerce({ ...s, from: 'texture', u: r3(clamp01(a.u)), v: r3(clamp01(a.v)) });
      break;
    case 'objpick': {
      if (!a.p.every(Number.isFinite)) return s;
      const chart = chartOf(s.shape, a.p);
      const [os, ot] = ownMap(s.shape, a.p);
      next = coerce({ ...s, from: 'object', oc: chart, os: r4(os), ot: r4(ot) });
      break;
    }
    case 'objmove': {
      if (!Number.isFinite(a.s) || !Number.isFinite(a.t)) return s;
      const [pu, pv] = periodic(s.shape, a.chart);
      const os = r4(pu ? wrap01(a.s) : clamp01(a.s));
      const ot = r4(pv ? wrap01(a.t) : clamp01(a.t));
      next = coerce({ ...s, from: 'object', oc: a.chart, os, ot });
      break;
    }
    case 'nextmap': {
      next = coerce({ ...s, map: cycle(MAPPINGS, s.map, a.delta) });
      break;
    }
  }
  return sameWithImage(params, next, s) ? s : next;
}

/** One point on the object: where it is, its chart coordinates (the object handle) and its stretch. */
export interface ObjectPoint {
  p: Vec3Tuple;
  chart: number;
  own: [number, number];
  stretch: Stretch;
}

export interface View {
  shape: Shape;
  mapping: Mapping;
  from: State['from'];
  yaw: number;
  pitch: number;
  fix: boolean;
  pattern: State['pattern'];
  image: Texture | null;
  /** The texture point: picked (from texture) or the object point's (u, v). */
  uv: [number, number];
  /** On the axis u is undefined (the map gives ½ + atan2(0, 0)/(2π) = ½). */
  singular: boolean;
  /** The object points: the picked one, or every point the mapping sends to uv (possibly none). */
  points: ObjectPoint[];
  seam: Vec3Tuple[];
  poles: Vec3Tuple[];
  tex: string;
  stretchText: string;
  say: string;
}

let seamCache: { key: string; seam: Vec3Tuple[]; poles: Vec3Tuple[] } | null = null;

function objectPoint(shape: Shape, mapping: Mapping, p: Vec3Tuple): ObjectPoint {
  const chart = chartOf(shape, p);
  return { p, chart, own: ownMap(shape, p), stretch: mappingStretch(shape, mapping, p) };
}

const vecText = (p: readonly number[]): string => `(${p.map((c) => fmt(c, 3)).join(', ')})`;
const vecTex = (p: readonly number[]): string => `(${p.map((c) => texNum(c, 3)).join(',\\ ')})`;
const sigma = (x: number): string => (Number.isFinite(x) ? fmt(x, 3) : '∞');

export function derive(s: State): View {
  const shape = s.shape;
  const mapping = s.map;
  const key = `${shape}/${mapping}`;
  if (seamCache?.key !== key)
    seamCache = { key, seam: seamPoints(shape, mapping), poles: polePoints(shape, mapping) };
  let uv: [number, number];
  let points: ObjectPoint[];
  if (s.from === 'texture') {
    uv = [s.u, s.v];
    points = unmapPoints(shape, mapping, s.u, s.v).map((p) => objectPoint(shape, mapping, p));
  } else {
    const p = chartPoint(shape, s.oc, s.os, s.ot);
    if (p === null) throw new RangeError('the object point lies outside its chart');
    const m = mapPoint(shape, mapping, p);
    uv = [m[0], m[1]];
    points = [objectPoint(shape, mapping, p)];
  }
  const first = points[0];
  const singular =
    first !== undefined &&
    mapping !== 'planar' &&
    mapping !== 'own' &&
    Math.hypot(first.p[0], first.p[2]) < 1e-9;
  const tex = formulaTex(shape, mapping, first?.p ?? null, uv, s.from, points.length);
  const st = first?.stretch;
  const stretchText =
    st === undefined
      ? ''
      : msg.t('stretchText', {
          s1: sigma(st.sigmaMax),
          // On the axis the Jacobian does not exist: σ₁ = ∞ says so, σ₂ has no value.
          s2: Number.isFinite(st.sigmaMax) ? sigma(st.sigmaMin) : '–',
          ratio: st.sigmaMin > 0 && Number.isFinite(st.sigmaMax) ? fmt(st.sigmaMax / st.sigmaMin, 2) : '∞',
          area: sigma(st.area),
        });
  const shapeName = msg.t(`shape.${shape}`);
  const say =
    s.from === 'texture'
      ? points.length === 0
        ? msg.t('sayNone', { u: fmt(uv[0], 3), v: fmt(uv[1], 3), shape: shapeName })
        : msg.t('sayTexture', {
            u: fmt(uv[0], 3),
            v: fmt(uv[1], 3),
            n: points.length,
            shape: shapeName,
            points: points.map((q) => vecText(q.p)).join('; '),
          })
      : msg.t(singular ? 'sayPole' : 'sayObject', {
          p: vecText(first?.p ?? [0, 0, 0]),
          shape: shapeName,
          u: fmt(uv[0], 3),
          v: fmt(uv[1], 3),
        });
  return {
    shape,
    mapping,
    from: s.from,
    yaw: s.yaw,
    pitch: s.pitch,
    fix: s.fix,
    pattern: s.pattern,
    image: s.image,
    uv,
    singular,
    points,
    seam: seamCache.seam,
    poles: seamCache.poles,
    tex,
    stretchText,
    say: `${say} ${stretchText}`.trim(),
  };
}

/** The mapping's formula with the current point's numbers (object → texture), and the projector (texture → object). */
function formulaTex(
  shape: Shape,
  mapping: Mapping,
  p: Vec3Tuple | null,
  uv: [number, number],
  from: State['from'],
  count: number,
): string {
  const [u, v] = uv;
  const rows =
    p === null ? [`(u, v) &= (${texNum(u, 3)},\\ ${texNum(v, 3)})`] : forwardRows(shape, mapping, p, uv);
  if (from === 'texture') rows.push(...projectorRows(mapping, u, v, count));
  return `\\begin{aligned} ${rows.join(' \\\\ ')} \\end{aligned}`;
}

const ATAN_U = `u &= \\tfrac12 + \\tfrac{\\operatorname{atan2}(x,\\ z)}{2\\pi}`;

/** Object → texture, one quantity per row (the formula, then its numbers), so that it fits a phone. */
function forwardRows(shape: Shape, mapping: Mapping, p: Vec3Tuple, uv: [number, number]): string[] {
  const U = texNum(uv[0], 3);
  const V = texNum(uv[1], 3);
  const [x, y, z] = p.map((c) => texNum(c, 3));
  const rows = [`p &= ${vecTex(p)}`];
  const atanU = `&= \\tfrac12 + \\tfrac{\\operatorname{atan2}(${x},\\ ${z})}{2\\pi} = ${U}`;
  switch (mapping === 'own' ? ownKind(shape, p) : mapping) {
    case 'planar':
      rows.push(
        `u &= \\tfrac{x + 1}{2} = \\tfrac{${x} + 1}{2} = ${U}`,
        `v &= \\tfrac{y + 1}{2} = \\tfrac{${y} + 1}{2} = ${V}`,
      );
      break;
    case 'cylindrical':
      rows.push(ATAN_U, atanU, `v &= \\tfrac{y + 1}{2} = \\tfrac{${y} + 1}{2} = ${V}`);
      break;
    case 'spherical':
      rows.push(
        ATAN_U,
        atanU,
        `v &= \\tfrac12 + \\tfrac{\\arcsin(y / \\lVert p \\rVert)}{\\pi}`,
        `&= \\tfrac12 + \\tfrac{\\arcsin(${y} / ${texNum(Math.hypot(...p), 3)})}{\\pi} = ${V}`,
      );
      break;
    case 'cubeface':
      rows.push(
        `u &= \\tfrac{\\mathbf a \\cdot p + 1}{2} = ${U}`,
        `v &= \\tfrac{\\mathbf b \\cdot p + 1}{2} = ${V}`,
        `&\\text{${msg.t('faceAxes')}}`,
      );
      break;
    case 'cap':
      rows.push(`u &= \\tfrac{x + 1}{2} = ${U}`, `v &= \\tfrac{1 \\mp z}{2} = ${V}`);
      break;
    case 'torus': {
      const q = Math.hypot(p[0], p[2]) - TORUS_R;
      const psi = Math.atan2(p[1], q);
      rows.push(
        ATAN_U,
        atanU,
        `v &= \\tfrac{\\psi}{2\\pi},\\quad \\psi = \\operatorname{atan2}\\big(y,\\ \\sqrt{x^2 + z^2} - R\\big)`,
        `\\psi &= \\operatorname{atan2}(${y},\\ ${texNum(q, 3)}) = ${texNum(((psi < 0 ? psi + 2 * Math.PI : psi) * 180) / Math.PI, 1)}^\\circ,\\quad v = ${V}`,
      );
      break;
    }
  }
  return rows;
}

type FormulaKind = 'planar' | 'cylindrical' | 'spherical' | 'cubeface' | 'cap' | 'torus';

function ownKind(shape: Shape, p: Vec3Tuple | null): FormulaKind {
  switch (shape) {
    case 'plane':
      return 'planar';
    case 'sphere':
      return 'spherical';
    case 'cube':
      return 'cubeface';
    case 'torus':
      return 'torus';
    case 'cylinder':
      return p !== null && chartOf('cylinder', p) > 0 ? 'cap' : 'cylindrical';
  }
}

/** Texture → object: the projector whose hits are the points, one part per row. */
function projectorRows(mapping: Mapping, u: number, v: number, count: number): string[] {
  const deg = (r: number): string => `${texNum((r * 180) / Math.PI, 1)}^\\circ`;
  const phi = `\\varphi &= 2\\pi(u - \\tfrac12) = ${deg(2 * Math.PI * (u - 0.5))}`;
  const hits = `&\\Rightarrow\\ ${count}\\ \\text{${msg.t('hits')}}`;
  const head = `\\text{${msg.t('projector')}} &:`;
  switch (mapping) {
    case 'planar':
      return [
        `${head}\\ (2u - 1,\\ 2v - 1,\\ z)`,
        `&= (${texNum(2 * u - 1, 3)},\\ ${texNum(2 * v - 1, 3)},\\ z)`,
        hits,
      ];
    case 'cylindrical':
      return [`${head}\\ (0,\\ 2v - 1,\\ 0) + t\\,(\\sin\\varphi,\\ 0,\\ \\cos\\varphi)`, phi, hits];
    case 'spherical':
      return [
        `${head}\\ t\\,(\\cos\\theta \\sin\\varphi,\\ \\sin\\theta,\\ \\cos\\theta\\cos\\varphi)`,
        phi,
        `\\theta &= \\pi(v - \\tfrac12) = ${deg(Math.PI * (v - 0.5))}`,
        hits,
      ];
    case 'own':
      return [`&\\text{${msg.t('ownCharts')}}`, hits];
  }
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  ...texLinkParts(params, coerce),
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'nextmap', delta: d }),
    reset: () => ({ type: 'set', values: defaults(params) }),
  },
};
