// The parametrisation widget's meshes: the five primitives of core texmap tessellated along their own charts,
// as a triangle soup for the textured pipeline whose (u, v) come from the chosen mapping, with the seam and
// pole triangles optionally repaired (u + 1 across the seam, the pole's u the mean of its neighbours).
import {
  AXIS_EPS,
  chartPoint,
  mapPoint,
  shapeNormal,
  type Mapping,
  type Shape,
  type Vec3Tuple,
} from '../core';
import type { TexMesh } from './texpipe';

export interface MappedMesh extends TexMesh {
  colors: Float32Array;
  /** Object-space unit normals, 3 floats per corner (for the shading in `shadeMesh`). */
  normals: Float32Array;
}

type Corner = { p: Vec3Tuple; own: [number, number] };

/**
 * A grid of (nu × nv) quads over chart `chart`'s (u, v) square, two triangles each; a chart that goes round
 * (`offset`) starts half a column late, so that one column of triangles straddles the mappings' seam at the
 * back (as a mesh made without regard to the mapping would) and the repair has something to do.
 */
function chartGrid(
  shape: Shape,
  chart: number,
  nu: number,
  nv: number,
  out: Corner[][],
  offset = false,
): void {
  const u0 = offset ? 0.5 / nu : 0;
  const at = (i: number, j: number): Corner | null => {
    const u = u0 + i / nu;
    const v = j / nv;
    const p = chartPoint(shape, chart, u, v);
    return p === null ? null : { p, own: [u, v] };
  };
  for (let j = 0; j < nv; j++) {
    for (let i = 0; i < nu; i++) {
      const a = at(i, j);
      const b = at(i + 1, j);
      const c = at(i + 1, j + 1);
      const d = at(i, j + 1);
      if (a === null || b === null || c === null || d === null) continue;
      out.push([a, b, c], [a, c, d]);
    }
  }
}

/** A cylinder cap (y = ±1) as rings × slices around its centre; its own (u, v) is the cap chart's. */
function cap(y: number, rings: number, slices: number, out: Corner[][]): void {
  const corner = (r: number, k: number): Corner => {
    const phi = (2 * Math.PI * k) / slices;
    const x = r * Math.sin(phi);
    const z = r * Math.cos(phi);
    return { p: [x, y, z], own: [(x + 1) / 2, y > 0 ? (1 - z) / 2 : (z + 1) / 2] };
  };
  for (let ring = 0; ring < rings; ring++) {
    const r0 = ring / rings;
    const r1 = (ring + 1) / rings;
    for (let k = 0; k < slices; k++) {
      const a = corner(r0, k);
      const b = corner(r1, k);
      const c = corner(r1, k + 1);
      const d = corner(r0, k + 1);
      if (ring === 0) out.push([a, b, c]);
      else out.push([a, b, c], [a, c, d]);
    }
  }
}

function triangles(shape: Shape): Corner[][] {
  const out: Corner[][] = [];
  switch (shape) {
    case 'plane':
      chartGrid(shape, 0, 16, 16, out);
      break;
    case 'cube':
      for (let f = 0; f < 6; f++) chartGrid(shape, f, 8, 8, out);
      break;
    case 'cylinder':
      chartGrid(shape, 0, 48, 8, out, true);
      cap(1, 6, 48, out);
      cap(-1, 6, 48, out);
      break;
    case 'sphere':
    case 'torus':
      chartGrid(shape, 0, 48, 24, out, true);
      break;
  }
  return out;
}

const onAxis = (p: Vec3Tuple): boolean => Math.hypot(p[0], p[2]) < AXIS_EPS;

/**
 * The (u, v) of a triangle's three corners under the mapping (own: the chart's grid coordinates). With
 * `repair`, for the cylindrical and spherical maps: a triangle that spans the seam (its u range over ½) gets
 * 1 added to its small u (the repeat wrap samples the same texels), and a corner on the axis (the pole,
 * where u is undefined) takes the mean u of the other two.
 */
export function cornerUVs(shape: Shape, mapping: Mapping, tri: readonly Corner[], repair: boolean): number[] {
  const uv = tri.map((c) => (mapping === 'own' ? c.own : mapPoint(shape, mapping, c.p)));
  if (repair && (mapping === 'cylindrical' || mapping === 'spherical')) {
    const us = tri.map((c, k) => (onAxis(c.p) ? null : (uv[k]?.[0] ?? 0)));
    const known = us.filter((u): u is number => u !== null);
    if (known.length > 0 && Math.max(...known) - Math.min(...known) > 0.5)
      us.forEach((u, k) => {
        if (u !== null && u < 0.5) us[k] = u + 1;
      });
    const fixed = us.filter((u): u is number => u !== null);
    const mean = fixed.reduce((s, u) => s + u, 0) / Math.max(1, fixed.length);
    us.forEach((u, k) => {
      const c = uv[k];
      if (c !== undefined) c[0] = u ?? mean;
    });
  }
  return uv.flat();
}

/** The shape as a soup (3 corners per triangle, indices 0, 1, 2, …) textured by the mapping. */
export function mappedMesh(shape: Shape, mapping: Mapping, repair: boolean): MappedMesh {
  const tris = triangles(shape);
  const n = tris.length * 3;
  const positions = new Float32Array(n * 3);
  const normals = new Float32Array(n * 3);
  const uvs = new Float32Array(n * 2);
  const indices = new Uint32Array(n);
  tris.forEach((tri, t) => {
    const uv = cornerUVs(shape, mapping, tri, repair);
    tri.forEach((c, k) => {
      const i = t * 3 + k;
      positions.set(c.p, i * 3);
      normals.set(shapeNormal(shape, c.p), i * 3);
      uvs[i * 2] = uv[k * 2] ?? 0;
      uvs[i * 2 + 1] = uv[k * 2 + 1] ?? 0;
      indices[i] = i;
    });
  });
  return { positions, normals, uvs, indices, colors: new Float32Array(n * 3).fill(1) };
}

/**
 * Writes a simple two-sided diffuse factor per corner into `mesh.colors` (it multiplies the texture sample):
 * 0.45 + 0.55 |n · l| with l the light direction in object space (unit length).
 */
export function shadeMesh(mesh: MappedMesh, lx: number, ly: number, lz: number): void {
  const N = mesh.normals;
  const C = mesh.colors;
  for (let i = 0; i < N.length; i += 3) {
    const d = Math.abs((N[i] ?? 0) * lx + (N[i + 1] ?? 0) * ly + (N[i + 2] ?? 0) * lz);
    const f = 0.45 + 0.55 * d;
    C[i] = C[i + 1] = C[i + 2] = f;
  }
}
