// Triangle soups for the ray tracer (Float32Array, 9 floats per triangle): a torus of a chosen size and face normals.

/**
 * A torus around the y axis (major radius R, tube radius r) centred at (cx, cy, cz), nu × nv quads split
 * into 2·nu·nv triangles.
 */
function torusMesh(R: number, r: number, nu: number, nv: number, cx = 0, cy = 0, cz = 0): Float32Array {
  const out = new Float32Array(nu * nv * 18);
  const pt = (i: number, j: number, o: number): void => {
    const u = (2 * Math.PI * (i % nu)) / nu;
    const v = (2 * Math.PI * (j % nv)) / nv;
    const w = R + r * Math.cos(v);
    out[o] = cx + w * Math.cos(u);
    out[o + 1] = cy + r * Math.sin(v);
    out[o + 2] = cz + w * Math.sin(u);
  };
  let o = 0;
  for (let i = 0; i < nu; i++) {
    for (let j = 0; j < nv; j++) {
      pt(i, j, o);
      pt(i + 1, j, o + 3);
      pt(i + 1, j + 1, o + 6);
      pt(i, j, o + 9);
      pt(i + 1, j + 1, o + 12);
      pt(i, j + 1, o + 15);
      o += 18;
    }
  }
  return out;
}

/** A torus with about `triangles` triangles (the tube gets a third of the segments of the ring). */
export function torusWithTriangles(
  triangles: number,
  R: number,
  r: number,
  cx = 0,
  cy = 0,
  cz = 0,
): Float32Array {
  const quads = Math.max(8, Math.round(triangles / 2));
  const nv = Math.max(3, Math.round(Math.sqrt(quads / 3)));
  const nu = Math.max(3, Math.round(quads / nv));
  return torusMesh(R, r, nu, nv, cx, cy, cz);
}

/** Face normals (unit, 3 floats per triangle) of a soup, (B − A) × (C − A). */
export function faceNormals(positions: Float32Array): Float32Array {
  const n = positions.length / 9;
  const out = new Float32Array(n * 3);
  for (let t = 0; t < n; t++) {
    const p = t * 9;
    const e1x = positions[p + 3]! - positions[p]!;
    const e1y = positions[p + 4]! - positions[p + 1]!;
    const e1z = positions[p + 5]! - positions[p + 2]!;
    const e2x = positions[p + 6]! - positions[p]!;
    const e2y = positions[p + 7]! - positions[p + 1]!;
    const e2z = positions[p + 8]! - positions[p + 2]!;
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    const l = Math.hypot(nx, ny, nz) || 1;
    out[t * 3] = nx / l;
    out[t * 3 + 1] = ny / l;
    out[t * 3 + 2] = nz / l;
  }
  return out;
}
