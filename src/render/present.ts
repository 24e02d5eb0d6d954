// Presenting a framebuffer into a canvas: the app's only putImageData, one ImageData per size, reused every frame.
import type { Framebuffer } from './framebuffer';

const cache = new WeakMap<Framebuffer, ImageData>();

/** The ImageData that shares the framebuffer's memory (made once per framebuffer, i.e. once per size). */
function imageDataOf(fb: Framebuffer): ImageData {
  let img = cache.get(fb);
  if (img === undefined) {
    img = new ImageData(fb.bytes, fb.width, fb.height);
    cache.set(fb, img);
  }
  return img;
}

/** Copies the framebuffer 1:1 into a 2D context at (dx, dy). */
export function present(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  fb: Framebuffer,
  dx = 0,
  dy = 0,
): void {
  ctx.putImageData(imageDataOf(fb), dx, dy);
}
