// The small scene the viewing widgets look at (a cube, a sphere, a torus on a floor), rendered with the pipeline.
import { mat4 } from 'gl-matrix';
import type { Framebuffer } from './framebuffer';
import { cube, icosphere, plane, torus } from './meshes';
import { render, type Camera, type Mesh, type ShadeHook } from './pipeline';

interface Item {
  mesh: Mesh;
  model: mat4;
  color: [number, number, number];
  twoSided?: boolean;
}

let items: Item[] | null = null;

function scene(): Item[] {
  if (items !== null) return items;
  const t = (x: number, y: number, z: number, s = 1): mat4 =>
    mat4.scale(mat4.create(), mat4.fromTranslation(mat4.create(), [x, y, z]), [s, s, s]);
  items = [
    { mesh: plane(3, 6, 6), model: t(0, -1, 0), color: [0.75, 0.75, 0.72], twoSided: true },
    { mesh: cube(0.8), model: t(0, -0.2, 0), color: [0.9, 0.5, 0.2] },
    { mesh: icosphere(0.7, 2), model: t(1.9, -0.3, -1.2), color: [0.25, 0.55, 0.9] },
    {
      mesh: torus(0.6, 0.2, 32, 12),
      model: mat4.rotateX(mat4.create(), t(-1.8, -0.2, 1), Math.PI / 2.5),
      color: [0.3, 0.75, 0.4],
    },
  ];
  return items;
}

/** A light from above right, with a little ambient: Lambert per vertex (colour × (0.3 + 0.7 n·l)). */
const LIGHT: [number, number, number] = [0.42, 0.82, 0.38];
const lambert: ShadeHook = (_p, n, c) => {
  const d = Math.max(0, LIGHT[0] * (n[0] ?? 0) + LIGHT[1] * (n[1] ?? 0) + LIGHT[2] * (n[2] ?? 0));
  const k = 0.3 + 0.7 * d;
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
};

/**
 * Renders the scene. `inside`, when given, greys out every pixel whose world point it rejects (per pixel,
 * perspective-correct world positions from the pipeline).
 */
export function drawScene(
  fb: Framebuffer,
  camera: Camera,
  inside?: (x: number, y: number, z: number) => boolean,
): number {
  let pixels = 0;
  for (const it of scene()) {
    const shadePixel: ShadeHook | undefined =
      inside === undefined
        ? undefined
        : (p, n, c) => {
            lambert(p, n, c);
            if (!inside(p[0] ?? 0, p[1] ?? 0, p[2] ?? 0)) {
              const g = 0.55 + 0.25 * (((c[0] ?? 0) + (c[1] ?? 0) + (c[2] ?? 0)) / 3);
              c[0] = c[1] = c[2] = g;
            }
          };
    const s = render(fb, it.mesh, it.model, camera, {
      color: it.color,
      cull: it.twoSided === true ? 'none' : 'back',
      ...(shadePixel !== undefined ? { shadePixel } : { shade: lambert }),
    });
    pixels += s.pixels;
  }
  return pixels;
}
