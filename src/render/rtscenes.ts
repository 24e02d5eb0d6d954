// Preset scenes for the ray tracer and the acceleration widget: spheres, planes and a procedural torus mesh.
import { torusWithTriangles } from './soupmeshes';
import type { Material, SceneDesc, V3 } from './raytracer';

const MATERIALS: Material[] = [
  // 0 floor: a checkerboard, slightly reflective
  {
    color: [0.85, 0.85, 0.8],
    color2: [0.15, 0.2, 0.3],
    kd: 0.9,
    ks: 0.1,
    shininess: 20,
    reflect: 0.15,
    transparency: 0,
    ior: 1,
  },
  // 1 mirror
  { color: [0.9, 0.9, 0.95], kd: 0.1, ks: 0.8, shininess: 200, reflect: 0.85, transparency: 0, ior: 1 },
  // 2 glass (water-like index by default)
  { color: [0.95, 0.97, 1], kd: 0.05, ks: 0.9, shininess: 300, reflect: 0, transparency: 0.9, ior: 1.5 },
  // 3 red plastic
  { color: [0.85, 0.15, 0.1], kd: 0.85, ks: 0.4, shininess: 60, reflect: 0, transparency: 0, ior: 1 },
  // 4 mesh: gold-ish
  { color: [0.9, 0.65, 0.2], kd: 0.8, ks: 0.5, shininess: 80, reflect: 0.1, transparency: 0, ior: 1 },
  // 5 back wall
  { color: [0.55, 0.7, 0.85], kd: 0.9, ks: 0, shininess: 1, reflect: 0, transparency: 0, ior: 1 },
];

/** The ray tracer's scene: floor, back wall, a mirror, a glass and a red sphere, and a torus of `triangles` triangles. */
export function classicScene(triangles: number, areaLight: boolean, lightSize = 0.8): SceneDesc {
  return {
    spheres: [
      { c: [-1.6, 1, 0], r: 1, m: 1, name: 'mirror' },
      { c: [0.6, 0.8, 1.4], r: 0.8, m: 2, name: 'glass' },
      { c: [1.9, 0.6, -0.6], r: 0.6, m: 3, name: 'red' },
    ],
    planes: [
      { p: [0, 0, 0], n: [0, 1, 0], m: 0, name: 'floor' },
      { p: [0, 0, -4], n: [0, 0, 1], m: 5, name: 'wall' },
    ],
    mesh: triangles > 0 ? torusWithTriangles(triangles, 0.7, 0.25, 0.3, 0.25, -1.6) : null,
    meshMaterial: 4,
    materials: MATERIALS,
    lights: [{ pos: [2, 5, 3], color: [1, 1, 1], radius: areaLight ? lightSize : 0 }],
    ambient: 0.12,
    camera: { eye: [0, 2.2, 6.5], target: [0, 0.8, 0], up: [0, 1, 0], fovY: 45 },
    background: [0.7, 0.8, 0.95],
  };
}

/** The acceleration widget's scene: only a mesh (so every counter is about triangles), seen from the front. */
export function meshScene(triangles: number): SceneDesc {
  return {
    spheres: [],
    planes: [],
    mesh: torusWithTriangles(triangles, 1, 0.4),
    meshMaterial: 4,
    materials: MATERIALS,
    lights: [{ pos: [3, 5, 4], color: [1, 1, 1], radius: 0 }],
    ambient: 0.15,
    camera: { eye: [0, 2.4, 3.2] as V3, target: [0, 0, 0] as V3, up: [0, 1, 0] as V3, fovY: 45 },
    background: [0.93, 0.95, 0.98],
  };
}
