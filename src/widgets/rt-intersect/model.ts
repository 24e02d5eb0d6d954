// The "Rays and intersections" model: the parameter table, the 3D objects of the cross-section z = 0 (and the 2D
// segment), the pure state machine (handles dragged, object chosen) and derive, which gives every number shown.
import { choice, num, type ParamValues } from '../../services/params';
import {
  discDetail,
  polygonDetail,
  segmentDetail,
  sphereDetail,
  triangleDetail,
  type DiscDetail,
  type PolygonDetail,
  type SegmentDetail,
  type SphereDetail,
  type TriangleDetail,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texMatrix, texNum } from '../../services/tex';
import { paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const SHAPES = ['sphere', 'triangle', 'disc', 'square', 'line'] as const;
export type Shape = (typeof SHAPES)[number];

export const params = {
  shape: choice(SHAPES, 'sphere', 'shape'),
  ex: num(-4, -6, 6, 'ex', 0.01),
  ey: num(-1, -4, 4, 'ey', 0.01),
  // The aim point: d = aim − e, so p(1) is the aim point.
  ax: num(-2, -6, 6, 'ax', 0.01),
  ay: num(-0.5, -4, 4, 'ay', 0.01),
  // Object anchor (sphere/disc centre, triangle end P) and second point (rim point, triangle end Q).
  px: num(1.5, -6, 6, 'px', 0.01),
  py: num(0.5, -4, 4, 'py', 0.01),
  qx: num(3, -6, 6, 'qx', 0.01),
  qy: num(0.5, -4, 4, 'qy', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
type V3 = [number, number, number];

/** The triangle stands across the figure's plane: A, B below it (z = −1), C above it (z = 1). */
export function triangleOf(p: Params): { A: V3; B: V3; C: V3 } {
  const mx = (p.px + p.qx) / 2;
  const my = (p.py + p.qy) / 2;
  return { A: [p.px, p.py, -1], B: [p.qx, p.qy, -1], C: [mx, my, 1] };
}

/** Disc and square: centre P, radius |Q − P|, in-plane direction u = (Q − P)/r, normal ⟂ u in the figure. */
export function discOf(p: Params): { centre: V3; normal: V3; radius: number; u: V3 } {
  const dx = p.qx - p.px;
  const dy = p.qy - p.py;
  const radius = Math.hypot(dx, dy);
  const u: V3 = radius > 0 ? [dx / radius, dy / radius, 0] : [0, 0, 0];
  return { centre: [p.px, p.py, 0], normal: [-u[1], u[0], 0], radius, u };
}

function squareOf(p: Params): V3[] {
  const { centre: c, radius: r, u } = discOf(p);
  const corner = (su: number, sz: number): V3 => [c[0] + su * r * u[0], c[1] + su * r * u[1], sz * r];
  return [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
}

export type Analysis =
  | { shape: 'sphere'; e: V3; d: V3; centre: V3; radius: number; r: SphereDetail }
  | { shape: 'triangle'; e: V3; d: V3; tri: { A: V3; B: V3; C: V3 }; r: TriangleDetail }
  | { shape: 'disc'; e: V3; d: V3; disc: ReturnType<typeof discOf>; r: DiscDetail }
  | { shape: 'square'; e: V3; d: V3; disc: ReturnType<typeof discOf>; vertices: V3[]; r: PolygonDetail }
  | { shape: 'line'; e: V3; d: V3; P: [number, number]; Q: [number, number]; r: SegmentDetail };

/** The hit computation for the current parameters (throws the core's RangeError on degenerate input). */
export function analyse(p: Params): Analysis {
  const e: V3 = [p.ex, p.ey, 0];
  const d: V3 = [p.ax - p.ex, p.ay - p.ey, 0];
  switch (p.shape) {
    case 'sphere': {
      const centre: V3 = [p.px, p.py, 0];
      const radius = Math.hypot(p.qx - p.px, p.qy - p.py);
      return { shape: 'sphere', e, d, centre, radius, r: sphereDetail(e, d, centre, radius) };
    }
    case 'triangle': {
      const tri = triangleOf(p);
      return { shape: 'triangle', e, d, tri, r: triangleDetail(e, d, tri.A, tri.B, tri.C) };
    }
    case 'disc': {
      const disc = discOf(p);
      return { shape: 'disc', e, d, disc, r: discDetail(e, d, disc.centre, disc.normal, disc.radius) };
    }
    case 'square': {
      const disc = discOf(p);
      const vertices = squareOf(p);
      return { shape: 'square', e, d, disc, vertices, r: polygonDetail(e, d, vertices) };
    }
    case 'line': {
      // The 2D case the lecture lists first: the segment PQ lies in the drawing plane itself.
      const P: [number, number] = [p.px, p.py];
      const Q: [number, number] = [p.qx, p.qy];
      return { shape: 'line', e, d, P, Q, r: segmentDetail([e[0], e[1]], [d[0], d[1]], P, Q) };
    }
  }
}

/** The t that counts (null for a miss; the triangle's t is the plane's even when the inside test fails). */
export function hitT(a: Analysis): number | null {
  if (a.shape === 'triangle' || a.shape === 'line') return a.r.hit ? a.r.t : null;
  return a.r.t;
}

/** Moves one handle; handles are e (eye), a (aim), p, q. */
export function moveHandle(p: Params, id: string, x: number, y: number): Params {
  const cx = Math.max(-6, Math.min(6, x));
  const cy = Math.max(-4, Math.min(4, y));
  switch (id) {
    case 'e':
      return { ...p, ex: cx, ey: cy };
    case 'a':
      return { ...p, ax: cx, ay: cy };
    case 'p': {
      // The object moves as a whole when its anchor is dragged.
      const dx = cx - p.px;
      const dy = cy - p.py;
      return { ...p, px: cx, py: cy, qx: clampX(p.qx + dx), qy: clampY(p.qy + dy) };
    }
    case 'q':
      return { ...p, qx: cx, qy: cy };
    default:
      return p;
  }
}

const clampX = (v: number): number => Math.max(-6, Math.min(6, Math.round(v * 100) / 100));
const clampY = (v: number): number => Math.max(-4, Math.min(4, Math.round(v * 100) / 100));

/** The state is the link's parameters: the shape and the four handles. */
export type State = Params;

/** A handle dragged or moved by keys, or another object chosen. */
export type Action = { type: 'move'; id: string; x: number; y: number } | { type: 'shape'; shape: Shape };

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'move': {
      if (!Number.isFinite(a.x) || !Number.isFinite(a.y)) return s;
      const next = moveHandle(s, a.id, a.x, a.y);
      const same = next.ex === s.ex && next.ey === s.ey && next.ax === s.ax && next.ay === s.ay;
      return same && next.px === s.px && next.py === s.py && next.qx === s.qx && next.qy === s.qy ? s : next;
    }
    case 'shape': {
      const shape = params.shape.coerce(a.shape);
      return shape === s.shape ? s : { ...s, shape };
    }
  }
}

/** A handle as the figure shows it: its id, position and accessible name. */
export interface HandleView {
  id: string;
  x: number;
  y: number;
  label: string;
}

/** The handles of a state (also drawn when derive fails, so that a bad state can be dragged away). */
export function handlesOf(p: State): HandleView[] {
  const at = (x: number, y: number): { x: string; y: string } => ({ x: fmt(x, 2), y: fmt(y, 2) });
  const seg = p.shape === 'triangle' ? 'tri' : p.shape === 'line' ? 'line' : null;
  return [
    { id: 'e', x: p.ex, y: p.ey, label: msg.t('hEye', at(p.ex, p.ey)) },
    { id: 'a', x: p.ax, y: p.ay, label: msg.t('hAim', at(p.ax, p.ay)) },
    {
      id: 'p',
      x: p.px,
      y: p.py,
      label: msg.t(seg === 'tri' ? 'hP' : seg === 'line' ? 'hLineP' : 'hCentre', at(p.px, p.py)),
    },
    {
      id: 'q',
      x: p.qx,
      y: p.qy,
      label: msg.t(seg === 'tri' ? 'hQ' : seg === 'line' ? 'hLineQ' : 'hRim', at(p.qx, p.qy)),
    },
  ];
}

/** One block of the computation panel: a formula, a sub-heading or a sentence. */
export type Block = { kind: 'tex'; tex: string } | { kind: 'h4'; text: string } | { kind: 'p'; text: string };

/** A root or plane hit on the ray, drawn as a ring; the one that counts filled. */
export interface Ring {
  t: number;
  counts: boolean;
}

export interface View {
  a: Analysis;
  handles: HandleView[];
  setup: string;
  rayTex: string;
  blocks: Block[];
  rings: Ring[];
  verdict: string;
  hit: boolean;
  say: string;
}

const n = (v: number): string => texNum(v, 3);
const vec = (v: readonly number[]): string => `\\begin{pmatrix}${v.map(n).join('\\\\')}\\end{pmatrix}`;
const mark = (ok: boolean): string => (ok ? '\\;\\checkmark' : '\\;\\times');
const orDash = (v: number | null): string => (v === null ? '-' : n(v));

/**
 * The sphere: the quadratic a_q t² + b_q t + c_q = 0. Its coefficients carry a subscript q, so that c_q is not
 * mistaken for the centre c; a_q = d·d is 1 only for a unit d (the lecture's a = 1).
 */
function sphereBlocks(r: SphereDetail, d: V3): Block[] {
  const quad = `a_q\\,t^2 + b_q\\,t + c_q = 0,\\quad c:\\ \\text{${msg.t('centreName')}}`;
  const coeff = `\\begin{aligned}a_q &= d\\cdot d = ${n(r.a)}\\\\ b_q &= 2\\,d\\cdot(e-c) = ${n(r.b)}\\\\ c_q &= (e-c)\\cdot(e-c)-r^2 = ${n(r.c)}\\\\ b_q^2-4a_qc_q &= ${n(r.discriminant)}\\end{aligned}`;
  const roots =
    r.roots.length === 2
      ? `t_{1,2} = \\frac{-b_q \\mp \\sqrt{b_q^2-4a_qc_q}}{2a_q} = ${n(r.roots[0] ?? 0)},\\ ${n(r.roots[1] ?? 0)}`
      : r.roots.length === 1
        ? `t = \\frac{-b_q}{2a_q} = ${n(r.roots[0] ?? 0)}`
        : `b_q^2-4a_qc_q < 0`;
  const len = Math.hypot(d[0], d[1], d[2]);
  const unit = Math.abs(len - 1) < 1e-9;
  const which =
    r.discriminant < 0
      ? msg.t('discNeg')
      : r.which === 'near'
        ? msg.t('whichNear')
        : r.which === 'far'
          ? msg.t('whichFar')
          : r.which === 'tangent'
            ? msg.t('whichTangent')
            : msg.t('whichNone');
  return [
    { kind: 'tex', tex: quad },
    { kind: 'tex', tex: coeff },
    { kind: 'p', text: msg.t(unit ? 'unitYes' : 'unitNo', { len: fmt(len, 3), a: fmt(r.a, 3) }) },
    { kind: 'tex', tex: roots },
    { kind: 'p', text: which },
  ];
}

function triangleBlocks(r: TriangleDetail, tri: { A: V3; B: V3; C: V3 }): Block[] {
  const { A, B, C } = tri;
  const blocks: Block[] = [
    {
      kind: 'tex',
      tex: `\\underbrace{${texMatrix(r.matrix, 2)}}_{[\\,d,\\;A-B,\\;A-C\\,]}\\begin{pmatrix}t\\\\ \\beta\\\\ \\gamma\\end{pmatrix} = \\underbrace{${vec(r.rhs)}}_{A-e},\\quad A = ${vec(A)}, B = ${vec(B)}, C = ${vec(C)}`,
    },
    {
      kind: 'tex',
      tex: `\\begin{aligned}|M| &= ${n(r.det)}\\\\ t &= \\tfrac{|M_t|}{|M|} = \\tfrac{${n(r.detT)}}{${n(r.det)}} = ${orDash(r.t)}\\\\ \\beta &= \\tfrac{|M_\\beta|}{|M|} = \\tfrac{${n(r.detBeta)}}{${n(r.det)}} = ${orDash(r.beta)}\\\\ \\gamma &= \\tfrac{|M_\\gamma|}{|M|} = \\tfrac{${n(r.detGamma)}}{${n(r.det)}} = ${orDash(r.gamma)}\\end{aligned}`,
    },
  ];
  if (r.parallel) return [...blocks, { kind: 'p', text: msg.t('parallel') }];
  const t = r.tests;
  return [
    ...blocks,
    { kind: 'h4', text: msg.t('insideTests') },
    {
      kind: 'tex',
      tex: `\\beta \\ge 0${mark(t.betaNonNegative)},\\quad \\gamma \\ge 0${mark(t.gammaNonNegative)},\\quad \\beta+\\gamma = ${n((r.beta ?? 0) + (r.gamma ?? 0))} \\le 1${mark(t.sumAtMostOne)},\\quad t > 0${mark(t.tAfterTMin)}`,
    },
  ];
}

/** The 2D segment: e + t d = P + s (Q − P), a 2 × 2 system solved by Cramer's rule. */
function lineBlocks(r: SegmentDetail, P: [number, number], Q: [number, number]): Block[] {
  const blocks: Block[] = [
    { kind: 'tex', tex: `e + t\\,d = P + s\\,(Q-P),\\quad P = ${vec(P)},\\ Q = ${vec(Q)}` },
    {
      kind: 'tex',
      tex: `\\underbrace{${texMatrix(r.matrix, 2)}}_{[\\,d,\\;P-Q\\,]}\\begin{pmatrix}t\\\\ s\\end{pmatrix} = \\underbrace{${vec(r.rhs)}}_{P-e}`,
    },
    {
      kind: 'tex',
      tex: `\\begin{aligned}|M| &= ${n(r.det)}\\\\ t &= \\tfrac{|M_t|}{|M|} = \\tfrac{${n(r.detT)}}{${n(r.det)}} = ${orDash(r.t)}\\\\ s &= \\tfrac{|M_s|}{|M|} = \\tfrac{${n(r.detS)}}{${n(r.det)}} = ${orDash(r.s)}\\end{aligned}`,
    },
  ];
  if (r.parallel) return [...blocks, { kind: 'p', text: msg.t('parallelLine') }];
  return [
    ...blocks,
    { kind: 'h4', text: msg.t('onSegment') },
    {
      kind: 'tex',
      tex: `0 \\le s = ${orDash(r.s)} \\le 1${mark(r.onSegment)},\\quad t > 0${mark((r.t ?? 0) > 0)}`,
    },
  ];
}

function planeBlocks(a: Extract<Analysis, { shape: 'disc' | 'square' }>): Block[] {
  const pl = a.r.plane;
  const blocks: Block[] = [
    { kind: 'h4', text: msg.t('planeStep') },
    {
      kind: 'tex',
      tex: `t = \\frac{(p_1-e)\\cdot n}{d\\cdot n} = \\frac{${n(pl.numerator)}}{${n(pl.denominator)}} = ${orDash(pl.t)}${pl.point === null ? '' : `,\\quad p = e + t\\,d = ${vec(pl.point)}`}`,
    },
  ];
  if (pl.parallel) return [...blocks, { kind: 'p', text: msg.t('parallel') }];
  if (a.shape === 'disc' && a.r.distance !== null)
    return [
      ...blocks,
      { kind: 'h4', text: msg.t('insideStep') },
      { kind: 'tex', tex: `|p - c| = ${n(a.r.distance)} \\le r = ${n(a.disc.radius)}${mark(a.r.inside)}` },
    ];
  if (a.shape === 'square' && a.r.crossings !== null) {
    const c = a.r.crossings;
    return [
      ...blocks,
      { kind: 'h4', text: msg.t('insideStep') },
      { kind: 'p', text: msg.t('crossings', { n: c, parity: msg.t(c % 2 === 1 ? 'odd' : 'even') }) },
    ];
  }
  return blocks;
}

function blocksOf(a: Analysis): Block[] {
  switch (a.shape) {
    case 'sphere':
      return sphereBlocks(a.r, a.d);
    case 'triangle':
      return triangleBlocks(a.r, a.tri);
    case 'line':
      return lineBlocks(a.r, a.P, a.Q);
    default:
      return planeBlocks(a);
  }
}

function ringsOf(a: Analysis): Ring[] {
  if (a.shape === 'sphere') return a.r.roots.map((t) => ({ t, counts: t === a.r.t }));
  if (a.shape === 'triangle' || a.shape === 'line')
    return a.r.t === null ? [] : [{ t: a.r.t, counts: a.r.hit }];
  return a.r.plane.t === null ? [] : [{ t: a.r.plane.t, counts: a.r.hit }];
}

export function derive(s: State): View {
  const a = analyse(s);
  const t = hitT(a);
  const pt = t === null ? null : [a.e[0] + t * a.d[0], a.e[1] + t * a.d[1], a.e[2] + t * a.d[2]];
  const verdict =
    pt === null || t === null
      ? msg.t('miss')
      : a.shape === 'line'
        ? msg.t('hitAt2', { t: fmt(t), x: fmt(pt[0] ?? 0), y: fmt(pt[1] ?? 0) })
        : msg.t('hitAt', { t: fmt(t), x: fmt(pt[0] ?? 0), y: fmt(pt[1] ?? 0), z: fmt(pt[2] ?? 0) });
  const setup =
    s.shape === 'triangle'
      ? msg.t('triSetup')
      : s.shape === 'sphere'
        ? ''
        : s.shape === 'line'
          ? msg.t('lineSetup')
          : msg.t('discSetup');
  const rayTex =
    a.shape === 'line'
      ? `p(t) = e + t\\,d = ${vec([a.e[0], a.e[1]])} + t\\,${vec([a.d[0], a.d[1]])}`
      : `p(t) = e + t\\,d = ${vec(a.e)} + t\\,${vec(a.d)}`;
  return {
    a,
    handles: handlesOf(s),
    setup,
    rayTex,
    blocks: blocksOf(a),
    rings: ringsOf(a),
    verdict,
    hit: pt !== null,
    say: msg.t('say', { shape: msg.t(`s_${s.shape}`), result: verdict }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
});
