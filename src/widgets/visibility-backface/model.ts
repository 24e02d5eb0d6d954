// The "back-face culling" model: a prism (an n-gon extruded along y) seen from above, an eye and the point
// it looks at; per wall the normal, the vector to the eye, the viewing direction and the signs of the three
// dot products and of the screen winding, from the core's tests.
import { backFaceTest, degToRad, isBackFace, screenWinding, viewDirectionDot } from '../../core';
import { fmt } from '../../services/i18n';
import { choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const SIDES = ['4', '6', '8', '12'] as const;
/** The prism's radius and half height (world units; y is up, the figure shows x and z from above). */
const RADIUS = 2.5;
const HALF = 1;
export const LIMIT = 7;

export const params = {
  n: choice(SIDES, '6', 'sides'),
  rot: num(0, 0, 360, 'rot', 1),
  ex: num(0, -LIMIT, LIMIT, 'ex', 0.1),
  ez: num(7, -LIMIT, LIMIT, 'ez', 0.1),
  tx: num(0, -LIMIT, LIMIT, 'tx', 0.1),
  tz: num(0, -LIMIT, LIMIT, 'tz', 0.1),
  sel: int(0, 0, 11, 'sel'),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'move'; id: 'eye' | 'target'; x: number; z: number }
  | { type: 'preset'; name: 'far' | 'near' };

type V3 = [number, number, number];

const sub = (a: readonly number[], b: readonly number[]): V3 => [
  (a[0] ?? 0) - (b[0] ?? 0),
  (a[1] ?? 0) - (b[1] ?? 0),
  (a[2] ?? 0) - (b[2] ?? 0),
];
const dot = (a: readonly number[], b: readonly number[]): number =>
  (a[0] ?? 0) * (b[0] ?? 0) + (a[1] ?? 0) * (b[1] ?? 0) + (a[2] ?? 0) * (b[2] ?? 0);

/** The walls of the prism: for wall i the two triangles, counter-clockwise seen from outside. */
export function prismWalls(n: number, rotDeg: number): Array<{ tris: [V3, V3, V3][]; p: V3; q: V3 }> {
  const rot = degToRad(rotDeg);
  const ring: V3[] = [];
  for (let i = 0; i < n; i++) {
    const a = rot + (2 * Math.PI * i) / n;
    ring.push([RADIUS * Math.cos(a), 0, RADIUS * Math.sin(a)]);
  }
  return ring.map((p0, i) => {
    const q0 = ring[(i + 1) % n] as V3;
    // Going round with the angle, the outside is on the right seen from above (+y): q, p is the
    // counter-clockwise order seen from outside.
    const p: V3 = q0;
    const q: V3 = p0;
    const pb: V3 = [p[0], -HALF, p[2]];
    const qb: V3 = [q[0], -HALF, q[2]];
    const pt: V3 = [p[0], HALF, p[2]];
    const qt: V3 = [q[0], HALF, q[2]];
    return {
      p,
      q,
      tris: [
        [pb, qb, qt],
        [pb, qt, pt],
      ],
    };
  });
}

function coerce(s: State): State {
  // Each spec coerces its own value: the table's keys only.
  const out = coerceParams(params, s);
  out.sel = Math.min(out.sel, Number(out.n) - 1);
  return out;
}

const same = (a: State, b: State): boolean => sameParams(params, a, b);

const round1 = (v: number): number => Math.round(v * 10) / 10;

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      next = coerce({ ...s, ...a.values });
      break;
    case 'move':
      next = coerce(
        a.id === 'eye'
          ? { ...s, ex: round1(a.x), ez: round1(a.z) }
          : { ...s, tx: round1(a.x), tz: round1(a.z) },
      );
      break;
    case 'preset':
      // 'near': the eye close to a wide prism, where one fixed viewing direction misjudges the side walls.
      next = coerce(
        a.name === 'far'
          ? { ...s, n: '6', rot: 0, ex: 0, ez: 7, tx: 0, tz: 0 }
          : { ...s, n: '8', rot: 0, ex: 0, ez: 3.2, tx: 0, tz: 0 },
      );
      break;
  }
  return same(next, s) ? s : next;
}

export interface FaceRow {
  index: number;
  /** The wall's ends seen from above (x, z). */
  p: [number, number];
  q: [number, number];
  mid: [number, number];
  normal: V3;
  toEye: V3;
  dir: V3;
  /** (eye − a) · n: > 0 visible (the summary's form with the vector towards the viewer). */
  towardsEye: number;
  /** (a − eye) · n: < 0 visible. */
  viewDir: number;
  /** g · n with the one viewing direction g of the camera: < 0 "visible" (only right without perspective). */
  constDir: number;
  /** Twice the signed area on screen, > 0 counter-clockwise = front; null when the wall is behind the eye. */
  winding: number | null;
  visible: boolean;
  constVisible: boolean;
  /** The two triangles culled by the core's isBackFace (both walls' triangles agree). */
  culledTris: number;
  /** The wall's image on the screen (u, v corners), null when behind the eye. */
  screen: Array<[number, number]> | null;
}

export interface View {
  faces: FaceRow[];
  eye: V3;
  target: V3;
  gaze: V3;
  sel: FaceRow;
  culled: number;
  triangles: number;
  constWrong: number;
  texSel: string;
  say: string;
}

/** A pinhole image (image plane at distance 1) for the screen figure: u right, v up; null behind the eye. */
function project(p: V3, eye: V3, f: V3, r: V3): [number, number] | null {
  const d = sub(p, eye);
  const depth = dot(d, f);
  if (!(depth > 1e-6)) return null;
  return [dot(d, r) / depth, d[1] / depth];
}

const sgn = (v: number): string => (v > 1e-12 ? '> 0' : v < -1e-12 ? '< 0' : '= 0');
const texVec = (v: readonly number[]): string =>
  `\\begin{pmatrix}${v.map((x) => texNum(x + 0, 2)).join('\\\\')}\\end{pmatrix}`;

export function derive(s: State): View {
  const eye: V3 = [s.ex, 0, s.ez];
  const target: V3 = [s.tx, 0, s.tz];
  const g = sub(target, eye);
  const gl = Math.hypot(g[0], g[2]);
  if (gl < 1e-9) throw new RangeError(msg.t('errSame'));
  const gaze: V3 = [g[0] / gl, 0, g[2] / gl];
  // right = forward × up with up = +y.
  const right: V3 = [-gaze[2], 0, gaze[0]];
  const walls = prismWalls(Number(s.n), s.rot);
  let culled = 0;
  const faces = walls.map((w, index): FaceRow => {
    const [a, b, c] = w.tris[0] as [V3, V3, V3];
    const t = backFaceTest(a, b, c, eye);
    const dir = sub(a, eye);
    const viewDir = viewDirectionDot(a, b, c, dir);
    const constDir = viewDirectionDot(a, b, c, gaze);
    const winding = screenWinding(a, b, c, eye, gaze, [0, 1, 0]);
    const culledTris = w.tris.filter(([x, y, z]) => isBackFace(x, y, z, eye)).length;
    culled += culledTris;
    const corners = [a, b, c, (w.tris[1] as [V3, V3, V3])[2]].map((p) => project(p, eye, gaze, right));
    return {
      index,
      p: [w.p[0], w.p[2]],
      q: [w.q[0], w.q[2]],
      mid: [(w.p[0] + w.q[0]) / 2, (w.p[2] + w.q[2]) / 2],
      normal: t.normal,
      toEye: sub(eye, a),
      dir,
      towardsEye: t.towardsEye,
      viewDir,
      constDir,
      winding,
      visible: !t.backFace,
      constVisible: constDir < 0,
      culledTris,
      screen: corners.every((p) => p !== null) ? corners : null,
    };
  });
  const sel = faces[Math.min(s.sel, faces.length - 1)] as FaceRow;
  const constWrong = faces.filter((f) => f.visible !== f.constVisible).length;
  const texSel =
    `\\begin{aligned} \\mathbf n &= (\\mathbf b - \\mathbf a) \\times (\\mathbf c - \\mathbf a) = ${texVec(sel.normal)} \\\\ \\mathbf v &= \\mathbf e - \\mathbf a = ${texVec(sel.toEye)} \\\\ ` +
    `\\mathbf n \\cdot \\mathbf v &= ${texNum(sel.towardsEye, 2)} ${sgn(sel.towardsEye)} \\;\\Rightarrow\\; \\text{${sel.visible ? msg.t('visible') : msg.t('back')}} \\\\ ` +
    `\\mathbf n \\cdot \\mathbf d &= ${texNum(sel.viewDir, 2)} ${sgn(sel.viewDir)}, \\quad \\mathbf d = \\mathbf a - \\mathbf e \\\\ ` +
    `\\mathbf n \\cdot \\mathbf g &= ${texNum(sel.constDir, 2)} ${sgn(sel.constDir)}, \\quad \\mathbf g = ${texVec(gaze)} \\end{aligned}`;
  const total = faces.length * 2;
  return {
    faces,
    eye,
    target,
    gaze,
    sel,
    culled,
    triangles: total,
    constWrong,
    texSel,
    say: msg.t('say', {
      n: faces.length,
      v: faces.filter((f) => f.visible).length,
      c: culled,
      t: total,
      p: fmt((100 * culled) / total, 0),
      w: constWrong,
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    step: (s, d) => ({ type: 'set', values: { sel: (s.sel + d + Number(s.n)) % Number(s.n) } }),
    reset: () => ({ type: 'preset', name: 'far' }),
  },
};
