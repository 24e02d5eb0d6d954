// Raster images in memory: where pixel (x, y) of a y-up lecture grid sits in a y-down RGBA byte array (ImageData).
import { requireInt } from './errors';

export interface PixelAddress {
  /** Row in the byte array: row 0 is the top row of the picture. */
  row: number;
  /** Index of the pixel among all pixels: row · width + x. */
  pixel: number;
  /** Offset of its red byte: 4 · (row · width + x); green, blue and alpha follow. */
  byte: number;
}

/**
 * The address of pixel (x, y) in an RGBA byte array of `width`×`height` pixels stored row by row from
 * the top (canvas ImageData). With `yUp` (the lecture's figures) y = 0 is the bottom row, so row = height − 1 − y;
 * otherwise row = y. Throws a RangeError for non-integers or a pixel outside the image.
 */
export function pixelAddress(x: number, y: number, width: number, height: number, yUp = true): PixelAddress {
  requireInt('width', width);
  requireInt('height', height);
  requireInt('x', x);
  requireInt('y', y);
  if (width < 1 || height < 1)
    throw new RangeError(`the image needs at least 1×1 pixels, got ${width}×${height}`);
  if (x < 0 || x >= width || y < 0 || y >= height) {
    throw new RangeError(
      `pixel (${x}, ${y}) is outside the image: x must be 0…${width - 1}, y 0…${height - 1}`,
    );
  }
  const row = yUp ? height - 1 - y : y;
  const pixel = row * width + x;
  return { row, pixel, byte: 4 * pixel };
}

/** The inverse of pixelAddress: the pixel (x, y) whose red byte is at `byte` (a multiple of 4 inside the array). */
export function pixelAtByte(byte: number, width: number, height: number, yUp = true): [x: number, y: number] {
  requireInt('byte', byte);
  requireInt('width', width);
  requireInt('height', height);
  if (byte < 0 || byte % 4 !== 0 || byte >= 4 * width * height) {
    throw new RangeError(
      `byte offset must be a multiple of 4 from 0 to ${4 * width * height - 4}, got ${byte}`,
    );
  }
  const pixel = byte / 4;
  const row = Math.floor(pixel / width);
  const x = pixel - row * width;
  return [x, yUp ? height - 1 - row : row];
}
