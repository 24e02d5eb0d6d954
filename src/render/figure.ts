// An exercise's shading picture drawn by the shading widgets' renderer, for the practice page and for exports.
import { degToRad } from '../core/angles';
import { Framebuffer, packRGBA } from './framebuffer';
import { torus, uvSphere } from './meshshade';
import { renderShaded, shadedMesh } from './shaded';

/** What "which shading method?" shows (the quiz's ShadingFigure has this shape). */
interface ShadingPicture {
  mode: 'flat' | 'gouraud' | 'phong';
  mesh: 'sphere' | 'torus';
  detail: number;
  yaw: number;
  pitch: number;
  shininess: number;
}

/** Renders the picture into a new size × size framebuffer. */
export function renderShadingPicture(f: ShadingPicture, size: number): Framebuffer {
  const fb = new Framebuffer(size, size);
  const mesh =
    f.mesh === 'torus'
      ? torus(f.detail, Math.max(4, Math.round(f.detail / 2)))
      : uvSphere(f.detail, 2 * f.detail);
  const blue = { r: 0.15, g: 0.35, b: 0.8 };
  renderShaded(
    fb,
    shadedMesh(mesh),
    {
      yaw: degToRad(f.yaw),
      pitch: degToRad(f.pitch),
      extent: f.mesh === 'torus' ? 1.15 : 1.2,
    },
    { x: 0.4, y: 0.5, z: 1 },
    { ka: blue, kd: blue, ks: { r: 1, g: 1, b: 1 }, shininess: f.shininess, ia: 0.25, il: 1 },
    f.mode,
    packRGBA(255, 255, 255, 255),
  );
  return fb;
}
