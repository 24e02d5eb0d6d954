// The meshes of the 3D composition view: the letter F as three boxes (front, back and side faces told apart) and the world axes as thin bars.
import type { Mesh } from '../../render/pipeline';
import { F_SHAPE } from '../kit/fshape';
import { F_BOXES } from './model';

/** Which colour a face gets: the F's front (+z), its back (−z), its sides; an axis bar's axis. */
export type FaceTag = 'front' | 'back' | 'side' | 'x' | 'y' | 'z';

export interface TaggedMesh {
  mesh: Mesh & { colors: Float32Array };
  /** One tag per vertex, so colours can be repainted in place when the theme changes. */
  tags: FaceTag[];
}

/** Boxes with flat faces (4 vertices per face, counter-clockwise from outside), each face tagged. */
function boxes(
  list: ReadonlyArray<{ box: readonly number[]; tag: (n: readonly number[]) => FaceTag }>,
): TaggedMesh {
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  const tags: FaceTag[] = [];
  // Each face: normal n and in-plane axes a, b with a × b = n.
  const faces: [number[], number[], number[]][] = [
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
    [
      [0, 1, 0],
      [0, 0, 1],
      [1, 0, 0],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ],
    [
      [0, 0, -1],
      [0, 1, 0],
      [1, 0, 0],
    ],
  ];
  for (const { box, tag } of list) {
    const lo = [box[0] ?? 0, box[2] ?? 0, box[4] ?? 0];
    const hi = [box[1] ?? 0, box[3] ?? 0, box[5] ?? 0];
    const mid = [0, 1, 2].map((k) => ((lo[k] ?? 0) + (hi[k] ?? 0)) / 2);
    const half = [0, 1, 2].map((k) => ((hi[k] ?? 0) - (lo[k] ?? 0)) / 2);
    for (const [n, a, b] of faces) {
      const base = pos.length / 3;
      const t = tag(n);
      for (const [sa, sb] of [
        [-1, -1],
        [1, -1],
        [1, 1],
        [-1, 1],
      ] as const) {
        for (let k = 0; k < 3; k++)
          pos.push((mid[k] ?? 0) + (half[k] ?? 0) * ((n[k] ?? 0) + sa * (a[k] ?? 0) + sb * (b[k] ?? 0)));
        nrm.push(...n);
        tags.push(t);
      }
      idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
    }
  }
  return {
    mesh: {
      positions: Float32Array.from(pos),
      normals: Float32Array.from(nrm),
      colors: new Float32Array(pos.length),
      indices: Uint32Array.from(idx),
    },
    tags,
  };
}

export function fMesh(): TaggedMesh {
  return boxes(
    F_BOXES.map((box) => ({ box, tag: (n) => (n[2] === 1 ? 'front' : n[2] === -1 ? 'back' : 'side') })),
  );
}

/** The world axes from −len to +len as square bars `w` thick, drawn with depth like the F. */
export function axesMesh(len: number, w: number): TaggedMesh {
  const r = w / 2;
  return boxes([
    { box: [-len, len, -r, r, -r, r], tag: () => 'x' },
    { box: [-r, r, -len, len, -r, r], tag: () => 'y' },
    { box: [-r, r, -r, r, -len, len], tag: () => 'z' },
  ]);
}

/** The F's outline for wireframe ghosts: the polygon of the 2D F at z = 0 and at z = 0.4, and the edges between them. */
export const F_OUTLINE = F_SHAPE;
export const F_DEPTH = 0.4;
