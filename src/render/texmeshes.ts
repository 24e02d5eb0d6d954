// Meshes with texture coordinates for the textured pipeline (texpipe.ts): the floor that recedes to the
// horizon (the minification scene and the texture benchmark) and the tilted quad of the perspective widget.
import type { TexMesh } from './texpipe';

/**
 * The floor y = 0 over [−half, half]², facing +y, as n × n quads, with (u, v) running from 0 to `repeat`
 * across it (u along +x, v along −z): with a repeating texture, `repeat` tiles per side.
 */
export function texturedFloor(half: number, repeat: number, n = 1): TexMesh {
  if (!(half > 0) || !Number.isFinite(half)) throw new RangeError('the floor needs a finite half size > 0');
  if (!Number.isFinite(repeat)) throw new RangeError('repeat must be finite');
  if (!Number.isInteger(n) || n < 1 || n > 1024) throw new RangeError('n must be an integer in 1…1024');
  const row = n + 1;
  const positions = new Float32Array(row * row * 3);
  const uvs = new Float32Array(row * row * 2);
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const k = j * row + i;
      positions[k * 3] = -half + (2 * half * i) / n;
      positions[k * 3 + 2] = half - (2 * half * j) / n;
      uvs[k * 2] = (repeat * i) / n;
      uvs[k * 2 + 1] = (repeat * j) / n;
    }
  }
  const indices = new Uint32Array(n * n * 6);
  let o = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * row + i;
      const b = a + row;
      // Seen from +y: a (near left), a + 1 (near right), b + 1 (far right) run counter-clockwise.
      indices.set([a, a + 1, b + 1, a, b + 1, b], o);
      o += 6;
    }
  }
  return { positions, uvs, indices };
}
