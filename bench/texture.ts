// Texture benchmark: the floor receding to the horizon at 1920×1080, textured with nearest, bilinear and
// trilinear sampling (render/texpipe.ts), against the same frame with Gouraud colours only (pipeline.ts's fill).
import { collections, report, timeInterleaved } from './harness';
import { buildMipChain, perspective } from '../src/core';
import { Framebuffer } from '../src/render/framebuffer';
import { makeCamera, render, type Mesh } from '../src/render/pipeline';
import { texturedFloor } from '../src/render/texmeshes';
import { renderTextured, type TexFilter } from '../src/render/texpipe';
import { makePattern } from '../src/render/textures';
import { mat4 } from 'gl-matrix';

const W = 1920;
const H = 1080;

export async function run(): Promise<void> {
  const floor = texturedFloor(60, 60, 8);
  // The untextured reference: the same triangles with a colour per vertex (Gouraud, the span fill).
  const colors = new Float32Array(floor.positions.length);
  for (let i = 0; i < colors.length; i += 3) {
    colors[i] = 0.3 + 0.5 * ((i / 3) % 2);
    colors[i + 1] = 0.5;
    colors[i + 2] = 0.7;
  }
  const gouraud: Mesh = { positions: floor.positions, colors, indices: floor.indices };
  const chain = buildMipChain(makePattern('checker', 64));
  const camera = makeCamera([0, 1.6, 0], [0, 1.1, -6], [0, 1, 0], perspective(Math.PI / 3, W / H, 0.1, 500));
  const model = mat4.create();
  const fb = new Framebuffer(W, H);
  let pixels = 0;
  const untextured = (): void => {
    fb.clear(0xff202020);
    pixels = render(fb, gouraud, model, camera, { cull: 'back' }).pixels;
  };
  const textured = (filter: TexFilter) => (): void => {
    fb.clear(0xff202020);
    pixels = renderTextured(fb, floor, model, camera, { chain, filter, wrap: 'repeat' }).pixels;
  };
  const filters: TexFilter[] = ['nearest', 'bilinear', 'mipmap', 'trilinear'];
  const t = timeInterleaved([untextured, ...filters.map(textured)], 9);
  const base = t[0]?.medianMs ?? NaN;
  report(
    'floor, Gouraud colours only (reference)',
    `${base.toFixed(1)} ms/frame, ${((pixels / base) * 1e-3).toFixed(1)} Mpx/s (${(pixels / 1e6).toFixed(2)} Mpx covered)`,
  );
  const targets: Partial<Record<TexFilter, number>> = { nearest: 0.7, trilinear: 0.35 };
  filters.forEach((f, k) => {
    const ms = t[k + 1]?.medianMs ?? NaN;
    const ratio = base / ms;
    const target = targets[f];
    report(
      `floor, textured ${f}`,
      `${ms.toFixed(1)} ms/frame, ${((pixels / ms) * 1e-3).toFixed(1)} Mpx/s, ${ratio.toFixed(2)}× the untextured fill`,
      target === undefined ? undefined : { ok: ratio >= target, text: `>= ${target}×` },
    );
  });
  // Allocation-free per pixel: garbage collections over 20 frames of each (none expected; a frame that
  // allocated per pixel would cause at least one per frame).
  const frames = 20;
  const gcs: string[] = [];
  for (const [name, fn] of [
    ['Gouraud', untextured],
    ...filters.map((f) => [f, textured(f)] as const),
  ] as const)
    gcs.push(`${name} ${await collections(fn, frames)}`);
  report(`garbage collections in ${frames} frames`, gcs.join(', '));
}
