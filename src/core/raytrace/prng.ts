// A small seeded pseudo-random generator (mulberry32) so that sampling patterns and random scenes are reproducible.
import { requireInt } from '../errors';

/**
 * mulberry32: a 32-bit state generator, fast and good enough for sample patterns (not for cryptography).
 * The seed is any integer (taken modulo 2^32); returns a function giving floats in [0, 1).
 */
export function mulberry32(seed: number): () => number {
  requireInt('seed', seed);
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) | 0;
    let t = Math.imul(s ^ (s >>> 15), 1 | s);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
