// 3D pipeline benchmark: a ~100k-triangle mesh at 1920×1080 with depth test and Gouraud, as triangles/s and pixels/s.
import { lambert, rate, report, time } from './harness';
import { perspective, rotate3, compose3, translate3 } from '../src/core';
import { Framebuffer } from '../src/render/framebuffer';
import { uvSphere, torus } from '../src/render/meshes';
import { makeCamera, render, type Mesh } from '../src/render/pipeline';

const W = 1920;
const H = 1080;

function scene(name: string, mesh: Mesh, cull: 'back' | 'none'): void {
  const fb = new Framebuffer(W, H);
  const camera = makeCamera([0, 0, 3.2], [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, W / H, 0.1, 100));
  const model = compose3(translate3(0, 0, 0), rotate3('y', 0.4), rotate3('x', 0.3));
  const tris = mesh.indices.length / 3;
  let pixels = 0;
  let drawn = 0;
  const frame = (): void => {
    fb.clear(0xff202020);
    const s = render(fb, mesh, model, camera, { cull, shade: lambert });
    pixels = s.pixels;
    drawn = s.rasterized;
  };
  const t = time(frame, 9);
  report(
    `${name}, ${(tris / 1000).toFixed(0)}k tris, cull ${cull}`,
    `${t.medianMs.toFixed(1)} ms/frame, ${rate(tris, t.medianMs, 'tri')}, ${rate(pixels, t.medianMs, 'px')} (${drawn} rasterised, ${(pixels / 1e6).toFixed(2)} Mpx)`,
    { ok: t.medianMs < 100, text: '< 100 ms/frame' },
  );
}

export function run(): void {
  scene('UV sphere', uvSphere(1, 160, 320), 'back');
  scene('UV sphere', uvSphere(1, 160, 320), 'none');
  scene('torus', torus(1, 0.4, 400, 125), 'back');
}
