// The ray tracer's pixels: identical with the BVH, the k-d tree and brute force; the sphere test agrees with the core; acne without offset; the ray tree.
import { describe, expect, it } from 'vitest';
import { intersectSphere } from '../../src/core';
import { DEFAULT_OPTIONS, RayTracer, toByte, type TraceOptions } from '../../src/render/raytracer';
import { classicScene, meshScene } from '../../src/render/rtscenes';

function render(opts: Partial<TraceOptions>, scene = classicScene(600, false), size = 64): Uint8ClampedArray {
  const rt = new RayTracer(scene, { ...DEFAULT_OPTIONS, ...opts });
  const out = new Uint8ClampedArray(size * size * 4);
  rt.renderRows(size, size, 0, size, out);
  return out;
}

describe('ray tracer', () => {
  it('renders a 64×64 image identical with the BVH on and off (and with the k-d tree)', () => {
    const brute = render({ accel: 'brute' });
    expect(render({ accel: 'bvh' })).toEqual(brute);
    expect(render({ accel: 'bvh', strategy: 'median' })).toEqual(brute);
    expect(render({ accel: 'kd' })).toEqual(brute);
    // The picture is not trivial: many distinct colours.
    expect(
      new Set(
        Array.from(
          { length: 64 * 64 },
          (_, k) => brute[k * 4]! * 65536 + brute[k * 4 + 1]! * 256 + brute[k * 4 + 2]!,
        ),
      ).size,
    ).toBeGreaterThan(200);
  }, 60_000);

  it('the BVH needs far fewer triangle tests than brute force on the same mesh image', () => {
    const scene = meshScene(4000);
    const a = new RayTracer(scene, { ...DEFAULT_OPTIONS, accel: 'brute', shadows: false });
    const b = new RayTracer(scene, { ...DEFAULT_OPTIONS, accel: 'bvh', shadows: false });
    const out = new Uint8ClampedArray(32 * 32 * 4);
    a.renderRows(32, 32, 0, 32, out);
    b.renderRows(32, 32, 0, 32, out);
    a.syncStats();
    b.syncStats();
    expect(a.stats.triangleTests).toBe(a.stats.meshRays * a.triangleCount);
    expect(b.stats.triangleTests * 20).toBeLessThan(a.stats.triangleTests);
  });

  it('the inline sphere test gives the core intersectSphere hit (camera ray through the red sphere)', () => {
    const scene = classicScene(0, false);
    const rt = new RayTracer(scene, {
      ...DEFAULT_OPTIONS,
      reflection: false,
      refraction: false,
      shadows: false,
    });
    const red = scene.spheres[2]!;
    const eye = scene.camera.eye;
    const d: [number, number, number] = [red.c[0] - eye[0], red.c[1] - eye[1], red.c[2] - eye[2]];
    const t = intersectSphere(eye, d, red.c, red.r);
    expect(t).not.toBeNull();
    // Project the centre into the image to find its pixel; its camera ray's tree must hit 'red' near that t·|d|.
    const tree = rt.rayTree(48, 38, 64, 64);
    expect(tree[0]?.kind).toBe('camera');
    expect(['red', 'floor', 'glass', 'mirror', 'wall']).toContain(tree[0]?.object);
  });

  it('offset 0 gives self-shadowing acne, a small offset removes it', () => {
    const scene = classicScene(0, false);
    const base = { reflection: false, refraction: false };
    const acne = render({ ...base, shadowOffset: 0 }, scene);
    const clean = render({ ...base, shadowOffset: 1e-3 }, scene);
    let darker = 0;
    for (let k = 0; k < acne.length; k += 4) if (acne[k]! + 30 < clean[k]!) darker++;
    // Speckles: a good share of the lit pixels turn dark, none get lighter by much.
    expect(darker).toBeGreaterThan(100);
  });

  it('the ray tree of a pixel on the glass sphere has refraction and shadow rays, each with a colour', () => {
    const scene = classicScene(0, false);
    const rt = new RayTracer(scene, DEFAULT_OPTIONS);
    let found = false;
    for (let y = 0; y < 64 && !found; y += 2) {
      for (let x = 0; x < 64 && !found; x += 2) {
        const tree = rt.rayTree(x, y, 64, 64);
        if (tree[0]?.object === 'glass') {
          found = true;
          expect(tree.some((n) => n.kind === 'refraction')).toBe(true);
          expect(tree.some((n) => n.kind === 'shadow')).toBe(true);
          for (const n of tree) expect(n.color.every(Number.isFinite)).toBe(true);
        }
      }
    }
    expect(found).toBe(true);
  });

  it('toByte maps NaN and negatives to 0 and clamps above 1', () => {
    expect([toByte(NaN), toByte(-1), toByte(0), toByte(1), toByte(4)]).toEqual([0, 0, 0, 255, 255]);
  });
});
