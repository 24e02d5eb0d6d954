// The "Transformation hierarchy" model: a robot arm as a scene graph (base → upper arm → forearm → hand → two
// fingers), each node's local matrix from the parameters, the chain to the selected node and its world matrix;
// reduce and derive for the widget runtime.
import { vec2, type mat3 } from 'gl-matrix';
import {
  chainOf,
  compose2,
  degToRad,
  mat3Rows,
  rotate2,
  type SceneNode,
  translate2,
  worldMatrices,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, defaults, num, type ParamValues } from '../../services/params';
import { texMatrix, texNum } from '../../services/tex';
import { linkModel } from '../kit/linkmodel';
import { msg } from './messages';

export const NODE_IDS = ['base', 'upper', 'fore', 'hand', 'fingerL', 'fingerR'] as const;
export type NodeId = (typeof NODE_IDS)[number];

export const params = {
  bx: num(-2, -4, 4, 'bx', 0.1),
  th1: num(50, -180, 180, 'th1', 1),
  th2: num(-70, -180, 180, 'th2', 1),
  th3: num(-20, -180, 180, 'th3', 1),
  grip: num(25, 0, 60, 'grip', 1),
  sel: choice(NODE_IDS, 'fore', 'sel'),
} as const;

export type Params = ParamValues<typeof params>;
export type NumKey = Exclude<keyof Params, 'sel'>;
export interface State {
  p: Params;
}
export type Action = { type: 'set'; key: NumKey; value: number } | { type: 'select'; id: NodeId };

export const LENGTHS = { upper: 3, fore: 2.4, palm: 0.7 } as const;

/** Each node's parent and local transform as the lecture writes it: factors as TeX beside the matrix. */
interface ArmNode {
  id: NodeId;
  parent: number;
  local: mat3;
  /** The local matrix as a product of elementary ones, e.g. "T(3, 0)·R(−70°)". */
  factors: Array<{ k: 'T'; x: number; y: number } | { k: 'R'; deg: number }>;
}

export function armNodes(p: Params): ArmNode[] {
  const make = (id: NodeId, parent: number, factors: ArmNode['factors']): ArmNode => ({
    id,
    parent,
    factors,
    local: compose2(...factors.map((f) => (f.k === 'T' ? translate2(f.x, f.y) : rotate2(degToRad(f.deg))))),
  });
  return [
    make('base', -1, [{ k: 'T', x: p.bx, y: 0 }]),
    make('upper', 0, [
      { k: 'T', x: 0, y: 0.6 },
      { k: 'R', deg: p.th1 },
    ]),
    make('fore', 1, [
      { k: 'T', x: LENGTHS.upper, y: 0 },
      { k: 'R', deg: p.th2 },
    ]),
    make('hand', 2, [
      { k: 'T', x: LENGTHS.fore, y: 0 },
      { k: 'R', deg: p.th3 },
    ]),
    make('fingerL', 3, [
      { k: 'T', x: LENGTHS.palm, y: 0.25 },
      { k: 'R', deg: p.grip },
    ]),
    make('fingerR', 3, [
      { k: 'T', x: LENGTHS.palm, y: -0.25 },
      { k: 'R', deg: -p.grip },
    ]),
  ];
}

function sceneOf(nodes: readonly ArmNode[]): SceneNode[] {
  return nodes.map((n) => ({ parent: n.parent, local: n.local }));
}

export function world(p: Params): mat3[] {
  return worldMatrices(sceneOf(armNodes(p)));
}

export function chainTo(p: Params, id: NodeId): number[] {
  return chainOf(sceneOf(armNodes(p)), NODE_IDS.indexOf(id));
}

/** Node i and everything below it (what moves when node i's matrix changes). */
export function subtree(nodes: readonly ArmNode[], i: number): Set<number> {
  const out = new Set<number>([i]);
  nodes.forEach((n, k) => {
    if (out.has(n.parent)) out.add(k);
  });
  return out;
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const v = params[a.key].coerce(a.value);
      return v === s.p[a.key] ? s : { p: { ...s.p, [a.key]: v } };
    }
    case 'select': {
      const sel = params.sel.coerce(a.id);
      return sel === s.p.sel ? s : { p: { ...s.p, sel } };
    }
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

/** Outline of each node's part in its own frame (x along the link). */
const SHAPES: Readonly<Record<NodeId, ReadonlyArray<readonly [number, number]>>> = {
  base: [
    [-1, -0.1],
    [1, -0.1],
    [0.7, 0.6],
    [-0.7, 0.6],
  ],
  upper: [
    [-0.25, -0.25],
    [LENGTHS.upper + 0.2, -0.22],
    [LENGTHS.upper + 0.2, 0.22],
    [-0.25, 0.25],
  ],
  fore: [
    [-0.2, -0.2],
    [LENGTHS.fore + 0.15, -0.17],
    [LENGTHS.fore + 0.15, 0.17],
    [-0.2, 0.2],
  ],
  hand: [
    [-0.15, -0.38],
    [LENGTHS.palm, -0.38],
    [LENGTHS.palm, 0.38],
    [-0.15, 0.38],
  ],
  fingerL: [
    [0, -0.07],
    [0.75, -0.05],
    [0.75, 0.05],
    [0, 0.07],
  ],
  fingerR: [
    [0, -0.07],
    [0.75, -0.05],
    [0.75, 0.05],
    [0, 0.07],
  ],
};

/** A node's part in world coordinates: its outline under W, its origin, and how it is drawn. */
export interface Part {
  id: NodeId;
  xs: Float64Array;
  ys: Float64Array;
  origin: [number, number];
  /** The selected node, a node that moves with it, or one that stays. */
  role: 'selected' | 'moves' | 'stays';
}

export interface View {
  parts: Part[];
  /** The selected node's frame: its origin and the images of its x and y unit vectors (the columns of W). */
  frame: { o: [number, number]; x: [number, number]; y: [number, number] };
  texLocal: string;
  texChain: string;
  say: string;
}

const nodeName = (id: NodeId): string => msg.t(`n_${id}`);

function factorTex(n: ArmNode): string {
  return n.factors
    .map((f) => (f.k === 'T' ? `T(${texNum(f.x)}, ${texNum(f.y)})` : `R(${texNum(f.deg)}^\\circ)`))
    .join('\\,');
}

/** The node's outline under its world matrix (gl-matrix's transformMat3, Float64 scratch). */
function partOf(n: ArmNode, w: mat3, role: Part['role']): Part {
  const shape = SHAPES[n.id];
  const xs = new Float64Array(shape.length);
  const ys = new Float64Array(shape.length);
  const q = new Float64Array(2);
  shape.forEach(([x, y], i) => {
    vec2.transformMat3(q, vec2.set(q, x, y), w);
    xs[i] = q[0] ?? 0;
    ys[i] = q[1] ?? 0;
  });
  return { id: n.id, xs, ys, origin: [w[6] ?? 0, w[7] ?? 0], role };
}

export function derive(s: State): View {
  const nodes = armNodes(s.p);
  const worlds = worldMatrices(sceneOf(nodes));
  const i = NODE_IDS.indexOf(s.p.sel);
  const node = nodes[i];
  const w = worlds[i];
  if (node === undefined || w === undefined) throw new RangeError(`no node ${s.p.sel}`);
  const moving = subtree(nodes, i);
  const chain = chainOf(sceneOf(nodes), i);
  const sub = (id: NodeId): string => `M_{\\text{${nodeName(id)}}}`;
  const local = (k: number): mat3 => nodes[k]?.local ?? w;
  const moves = [...moving].filter((k) => k !== i).map((k) => nodeName(nodes[k]?.id ?? 'base'));
  return {
    parts: nodes.map((n, k) =>
      partOf(n, worlds[k] ?? w, k === i ? 'selected' : moving.has(k) ? 'moves' : 'stays'),
    ),
    frame: {
      o: [w[6] ?? 0, w[7] ?? 0],
      x: [(w[6] ?? 0) + (w[0] ?? 0), (w[7] ?? 0) + (w[1] ?? 0)],
      y: [(w[6] ?? 0) + (w[3] ?? 0), (w[7] ?? 0) + (w[4] ?? 0)],
    },
    texLocal: `${sub(node.id)} = ${factorTex(node)} = ${texMatrix(mat3Rows(node.local))}`,
    texChain: `\\begin{aligned} W &= ${chain.map((k) => sub(nodes[k]?.id ?? 'base')).join('\\,')} \\\\ &= ${chain
      .map((k) => texMatrix(mat3Rows(local(k)), 2))
      .join('')} \\\\ &= ${texMatrix(mat3Rows(w))} \\end{aligned}`,
    say: msg.t('say', {
      node: nodeName(node.id),
      x: fmt(w[6] ?? 0, 2),
      y: fmt(w[7] ?? 0, 2),
      chain: chain.map((k) => `M_{${nodeName(nodes[k]?.id ?? 'base')}}`).join('·'),
      moves: moves.length === 0 ? '—' : moves.join(', '),
    }),
  };
}

export const model = linkModel(params, reduce, derive);
