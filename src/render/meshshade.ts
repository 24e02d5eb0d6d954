// The shading chapter's small meshes (UV sphere, torus, icosahedron) with vertex and face normals; render/shaded.ts draws them.
import { ICOSAHEDRON_VERTICES } from './meshes';

/** An indexed triangle mesh: positions and unit vertex normals (3 floats each), 3 indices per triangle, counter-clockwise seen from outside. */
export interface Mesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
}

function checkCount(name: string, v: number, lo: number, hi: number): void {
  if (!Number.isInteger(v) || v < lo || v > hi)
    throw new RangeError(`${name} must be an integer from ${lo} to ${hi}, got ${v}`);
}

/** A UV sphere of radius 1: `stacks` bands from pole to pole, `slices` around; the normal is the position. */
export function uvSphere(stacks: number, slices: number): Mesh {
  checkCount('stacks', stacks, 2, 256);
  checkCount('slices', slices, 3, 512);
  const nv = (stacks + 1) * (slices + 1);
  const pos = new Float32Array(nv * 3);
  for (let i = 0; i <= stacks; i++) {
    const th = (i / stacks) * Math.PI;
    for (let j = 0; j <= slices; j++) {
      const ph = (j / slices) * 2 * Math.PI;
      const k = (i * (slices + 1) + j) * 3;
      pos[k] = Math.sin(th) * Math.sin(ph);
      pos[k + 1] = Math.cos(th);
      pos[k + 2] = Math.sin(th) * Math.cos(ph);
    }
  }
  const idx: number[] = [];
  for (let i = 0; i < stacks; i++) {
    for (let j = 0; j < slices; j++) {
      const a = i * (slices + 1) + j;
      const b = a + slices + 1;
      // The pole rows would make zero-area triangles: leave them out.
      if (i !== 0) idx.push(a, b, a + 1);
      if (i !== stacks - 1) idx.push(a + 1, b, b + 1);
    }
  }
  return { positions: pos, normals: pos.slice(), indices: Uint32Array.from(idx) };
}

/** A torus around the y axis: tube centre radius R, tube radius r, `major` segments around, `minor` around the tube. */
export function torus(major: number, minor: number, R = 0.7, r = 0.3): Mesh {
  checkCount('major', major, 3, 512);
  checkCount('minor', minor, 3, 256);
  const nv = (major + 1) * (minor + 1);
  const pos = new Float32Array(nv * 3);
  const nor = new Float32Array(nv * 3);
  for (let i = 0; i <= major; i++) {
    const u = (i / major) * 2 * Math.PI;
    for (let j = 0; j <= minor; j++) {
      const v = (j / minor) * 2 * Math.PI;
      const k = (i * (minor + 1) + j) * 3;
      // The normal points from the tube's centre circle to the surface point.
      const nx = Math.cos(v) * Math.sin(u);
      const ny = Math.sin(v);
      const nz = Math.cos(v) * Math.cos(u);
      nor[k] = nx;
      nor[k + 1] = ny;
      nor[k + 2] = nz;
      pos[k] = R * Math.sin(u) + r * nx;
      pos[k + 1] = r * ny;
      pos[k + 2] = R * Math.cos(u) + r * nz;
    }
  }
  const idx: number[] = [];
  for (let i = 0; i < major; i++) {
    for (let j = 0; j < minor; j++) {
      const a = i * (minor + 1) + j;
      const b = a + minor + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  return { positions: pos, normals: nor, indices: Uint32Array.from(idx) };
}

/** The icosahedron inscribed in the unit sphere (12 vertices, 20 faces); vertex normals are the positions. */
export function icosahedron(): Mesh {
  const pos = new Float32Array(36);
  ICOSAHEDRON_VERTICES.forEach(([x, y, z], i) => {
    const l = Math.hypot(x, y, z);
    pos[i * 3] = x / l;
    pos[i * 3 + 1] = y / l;
    pos[i * 3 + 2] = z / l;
  });
  const idx = [
    0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4,
    3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1,
  ];
  return { positions: pos, normals: pos.slice(), indices: Uint32Array.from(idx) };
}

/** Unit face normals (3 floats per triangle) from the counter-clockwise winding: (b − a) × (c − a) normalised. */
export function faceNormals(mesh: Mesh): Float32Array {
  const n = mesh.indices.length / 3;
  const out = new Float32Array(n * 3);
  const p = mesh.positions;
  for (let f = 0; f < n; f++) {
    const a = (mesh.indices[f * 3] ?? 0) * 3;
    const b = (mesh.indices[f * 3 + 1] ?? 0) * 3;
    const c = (mesh.indices[f * 3 + 2] ?? 0) * 3;
    const ux = (p[b] ?? 0) - (p[a] ?? 0);
    const uy = (p[b + 1] ?? 0) - (p[a + 1] ?? 0);
    const uz = (p[b + 2] ?? 0) - (p[a + 2] ?? 0);
    const vx = (p[c] ?? 0) - (p[a] ?? 0);
    const vy = (p[c + 1] ?? 0) - (p[a + 1] ?? 0);
    const vz = (p[c + 2] ?? 0) - (p[a + 2] ?? 0);
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    const l = Math.hypot(nx, ny, nz) || 1;
    out[f * 3] = nx / l;
    out[f * 3 + 1] = ny / l;
    out[f * 3 + 2] = nz / l;
  }
  return out;
}

/**
 * The mesh for flat shading: every face gets three vertices of its own whose normals are its face normal, so
 * a per-vertex (Gouraud) hook gives one colour per face. `faceN` from faceNormals(mesh).
 */
export function flatMesh(mesh: Mesh, faceN: Float32Array): Mesh {
  const nf = mesh.indices.length / 3;
  const pos = new Float32Array(nf * 9);
  const nor = new Float32Array(nf * 9);
  for (let f = 0; f < nf; f++) {
    for (let j = 0; j < 3; j++) {
      const v = (mesh.indices[f * 3 + j] ?? 0) * 3;
      const o = (f * 3 + j) * 3;
      for (let k = 0; k < 3; k++) {
        pos[o + k] = mesh.positions[v + k] ?? 0;
        nor[o + k] = faceN[f * 3 + k] ?? 0;
      }
    }
  }
  const idx = new Uint32Array(nf * 3);
  for (let i = 0; i < idx.length; i++) idx[i] = i;
  return { positions: pos, normals: nor, indices: idx };
}
