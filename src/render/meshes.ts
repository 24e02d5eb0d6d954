// Procedural meshes for the 3D pipeline (cube, UV sphere, icosphere, torus, plane) and a small indexed text mesh format.
import type { Mesh } from './pipeline';

/** Counter-clockwise (seen from outside) triangles, smooth normals where the surface is smooth. */

function mesh(pos: number[], nrm: number[], idx: number[], col?: number[]): Mesh {
  return {
    positions: Float32Array.from(pos),
    normals: Float32Array.from(nrm),
    indices: Uint32Array.from(idx),
    ...(col !== undefined ? { colors: Float32Array.from(col) } : {}),
  };
}

function requireCount(name: string, v: number, min: number, max: number): number {
  if (!Number.isInteger(v) || v < min || v > max)
    throw new RangeError(`${name} must be an integer from ${min} to ${max}, got ${String(v)}`);
  return v;
}

/** The cube [-s, s]^3 with flat faces (4 vertices per face, face normals) and one colour per face. */
export function cube(s = 1): Mesh {
  const pos: number[] = [];
  const nrm: number[] = [];
  const col: number[] = [];
  const idx: number[] = [];
  // Each face: normal n, and two in-plane axes a, b with a × b = n so that the quad is counter-clockwise.
  const faces: [number[], number[], number[], number[]][] = [
    [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [0.85, 0.3, 0.3],
    ],
    [
      [-1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
      [0.3, 0.75, 0.75],
    ],
    [
      [0, 1, 0],
      [0, 0, 1],
      [1, 0, 0],
      [0.3, 0.75, 0.35],
    ],
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
      [0.75, 0.35, 0.75],
    ],
    [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
      [0.3, 0.45, 0.9],
    ],
    [
      [0, 0, -1],
      [0, 1, 0],
      [1, 0, 0],
      [0.9, 0.8, 0.3],
    ],
  ];
  for (const [n, a, b, c] of faces) {
    const base = pos.length / 3;
    for (const [sa, sb] of [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ] as const) {
      for (let k = 0; k < 3; k++) pos.push(s * ((n[k] ?? 0) + sa * (a[k] ?? 0) + sb * (b[k] ?? 0)));
      nrm.push(...n);
      col.push(...c);
    }
    idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return mesh(pos, nrm, idx, col);
}

/** A UV sphere of radius r: `stacks` rings from pole to pole, `slices` around the y axis. */
export function uvSphere(r = 1, stacks = 16, slices = 32): Mesh {
  requireCount('stacks', stacks, 2, 2048);
  requireCount('slices', slices, 3, 4096);
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  for (let i = 0; i <= stacks; i++) {
    const th = (Math.PI * i) / stacks;
    for (let j = 0; j <= slices; j++) {
      const ph = (2 * Math.PI * j) / slices;
      const x = Math.sin(th) * Math.sin(ph);
      const y = Math.cos(th);
      const z = Math.sin(th) * Math.cos(ph);
      pos.push(r * x, r * y, r * z);
      nrm.push(x, y, z);
    }
  }
  const row = slices + 1;
  for (let i = 0; i < stacks; i++) {
    for (let j = 0; j < slices; j++) {
      const a = i * row + j;
      const b = a + row;
      // Skip the degenerate triangles at the poles.
      if (i > 0) idx.push(a, b, a + 1);
      if (i < stacks - 1) idx.push(a + 1, b, b + 1);
    }
  }
  return mesh(pos, nrm, idx);
}

const PHI = (1 + Math.sqrt(5)) / 2;

/** The icosahedron's 12 vertices, (0, ±1, ±φ) and its cyclic permutations, not normalised (φ the golden ratio). */
export const ICOSAHEDRON_VERTICES: ReadonlyArray<readonly [number, number, number]> = [
  [-1, PHI, 0],
  [1, PHI, 0],
  [-1, -PHI, 0],
  [1, -PHI, 0],
  [0, -1, PHI],
  [0, 1, PHI],
  [0, -1, -PHI],
  [0, 1, -PHI],
  [PHI, 0, -1],
  [PHI, 0, 1],
  [-PHI, 0, -1],
  [-PHI, 0, 1],
];

/** An icosphere of radius r: the icosahedron with each triangle split into 4, `subdivisions` times. */
export function icosphere(r = 1, subdivisions = 2): Mesh {
  requireCount('subdivisions', subdivisions, 0, 7);
  const verts: number[][] = ICOSAHEDRON_VERTICES.map(([x, y, z]) => {
    const l = Math.hypot(x, y, z);
    return [x / l, y / l, z / l];
  });
  let faces: number[][] = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  for (let s = 0; s < subdivisions; s++) {
    const mid = new Map<number, number>();
    const midpoint = (a: number, b: number): number => {
      const key = Math.min(a, b) * 1_000_003 + Math.max(a, b);
      const hit = mid.get(key);
      if (hit !== undefined) return hit;
      const pa = verts[a] ?? [0, 0, 0];
      const pb = verts[b] ?? [0, 0, 0];
      const m = [0, 1, 2].map((k) => ((pa[k] ?? 0) + (pb[k] ?? 0)) / 2);
      const l = Math.hypot(m[0] ?? 0, m[1] ?? 0, m[2] ?? 0);
      verts.push(m.map((c) => c / l));
      mid.set(key, verts.length - 1);
      return verts.length - 1;
    };
    const next: number[][] = [];
    for (const [a = 0, b = 0, c = 0] of faces) {
      const ab = midpoint(a, b);
      const bc = midpoint(b, c);
      const ca = midpoint(c, a);
      next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    faces = next;
  }
  return mesh(
    verts.flatMap((v) => v.map((c) => c * r)),
    verts.flat(),
    faces.flat(),
  );
}

/** A torus around the y axis: ring radius R, tube radius r, `segments` around the ring, `sides` around the tube. */
export function torus(R = 1, r = 0.35, segments = 48, sides = 24): Mesh {
  requireCount('segments', segments, 3, 4096);
  requireCount('sides', sides, 3, 4096);
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  for (let i = 0; i <= segments; i++) {
    const u = (2 * Math.PI * i) / segments;
    for (let j = 0; j <= sides; j++) {
      const v = (2 * Math.PI * j) / sides;
      const nx = Math.cos(v) * Math.cos(u);
      const ny = Math.sin(v);
      const nz = -Math.cos(v) * Math.sin(u);
      pos.push(R * Math.cos(u) + r * nx, r * ny, -R * Math.sin(u) + r * nz);
      nrm.push(nx, ny, nz);
    }
  }
  const row = sides + 1;
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < sides; j++) {
      const a = i * row + j;
      const b = a + row;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  return mesh(pos, nrm, idx);
}

/** The plane y = 0 over [-s, s]^2, facing +y, split into nx × nz quads. */
export function plane(s = 1, nx = 1, nz = 1): Mesh {
  requireCount('nx', nx, 1, 4096);
  requireCount('nz', nz, 1, 4096);
  const pos: number[] = [];
  const nrm: number[] = [];
  const idx: number[] = [];
  for (let j = 0; j <= nz; j++) {
    for (let i = 0; i <= nx; i++) {
      pos.push(-s + (2 * s * i) / nx, 0, -s + (2 * s * j) / nz);
      nrm.push(0, 1, 0);
    }
  }
  for (let j = 0; j < nz; j++) {
    for (let i = 0; i < nx; i++) {
      const a = j * (nx + 1) + i;
      const b = a + nx + 1;
      // Seen from +y, going +x then +z is clockwise, so the order a, b, a+1 is counter-clockwise.
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  return mesh(pos, nrm, idx);
}

/** Smooth vertex normals: the area-weighted sum of the face normals around each vertex. */
function computeNormals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const n = new Float32Array(positions.length);
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const a = (indices[t] ?? 0) * 3;
    const b = (indices[t + 1] ?? 0) * 3;
    const c = (indices[t + 2] ?? 0) * 3;
    const ux = (positions[b] ?? 0) - (positions[a] ?? 0);
    const uy = (positions[b + 1] ?? 0) - (positions[a + 1] ?? 0);
    const uz = (positions[b + 2] ?? 0) - (positions[a + 2] ?? 0);
    const vx = (positions[c] ?? 0) - (positions[a] ?? 0);
    const vy = (positions[c + 1] ?? 0) - (positions[a + 1] ?? 0);
    const vz = (positions[c + 2] ?? 0) - (positions[a + 2] ?? 0);
    const fx = uy * vz - uz * vy;
    const fy = uz * vx - ux * vz;
    const fz = ux * vy - uy * vx;
    for (const o of [a, b, c]) {
      n[o] = (n[o] ?? 0) + fx;
      n[o + 1] = (n[o + 1] ?? 0) + fy;
      n[o + 2] = (n[o + 2] ?? 0) + fz;
    }
  }
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.hypot(n[i] ?? 0, n[i + 1] ?? 0, n[i + 2] ?? 0) || 1;
    n[i] = (n[i] ?? 0) / l;
    n[i + 1] = (n[i + 1] ?? 0) / l;
    n[i + 2] = (n[i + 2] ?? 0) / l;
  }
  return n;
}

/**
 * The app's small indexed mesh format (a subset of Wavefront OBJ): lines `v x y z` (a vertex),
 * `f i j k …` (a polygon of 1-based vertex indices, negative ones count from the end, `i/t/n` forms take i;
 * triangulated as a fan), `#` comments and blank lines. Normals are computed. Anything else, an index out
 * of range or more than `maxVertices` vertices is a RangeError naming the line.
 */
export function parseMesh(text: string, maxVertices = 200_000): Mesh {
  const pos: number[] = [];
  const idx: number[] = [];
  const lines = text.split(/\r?\n/);
  lines.forEach((raw, ln) => {
    const line = raw.trim();
    if (line === '' || line.startsWith('#')) return;
    const parts = line.split(/\s+/);
    const where = `line ${ln + 1}`;
    if (parts[0] === 'v') {
      if (parts.length < 4) throw new RangeError(`${where}: a vertex needs x y z`);
      for (let k = 1; k <= 3; k++) {
        const v = Number(parts[k]);
        if (!Number.isFinite(v) || !/^[-+0-9.eE]+$/.test(parts[k] ?? ''))
          throw new RangeError(`${where}: "${parts[k] ?? ''}" is not a number`);
        pos.push(v);
      }
      if (pos.length / 3 > maxVertices) throw new RangeError(`more than ${maxVertices} vertices`);
    } else if (parts[0] === 'f') {
      const vs = parts.slice(1).map((p) => {
        const s = p.split('/')[0] ?? '';
        const i = /^-?[0-9]+$/.test(s) ? Number(s) : NaN;
        const nv = pos.length / 3;
        const j = i < 0 ? nv + i : i - 1;
        if (!Number.isInteger(j) || j < 0 || j >= nv)
          throw new RangeError(`${where}: vertex index "${p}" out of range`);
        return j;
      });
      if (vs.length < 3) throw new RangeError(`${where}: a face needs at least 3 vertices`);
      for (let k = 1; k + 1 < vs.length; k++) idx.push(vs[0] ?? 0, vs[k] ?? 0, vs[k + 1] ?? 0);
    } else throw new RangeError(`${where}: unknown record "${parts[0] ?? ''}" (only v, f and # are allowed)`);
  });
  if (idx.length === 0) throw new RangeError('the mesh has no faces');
  const positions = Float32Array.from(pos);
  const indices = Uint32Array.from(idx);
  return { positions, indices, normals: computeNormals(positions, indices) };
}
