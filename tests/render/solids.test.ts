// The colour solids' ray caster: every cube pixel is its own position's colour, the cone's faces hold the right HSV colours.
import { describe, expect, it } from 'vitest';
import { hsvToRgb, rgbToHsv } from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import {
  hexNorm,
  hsvToConePoint,
  OrbitCamera,
  project,
  renderCone,
  renderCube,
} from '../../src/render/solids';

const BG = 0x12345678;
const EDGE = 0;

describe('OrbitCamera', () => {
  it('builds an orthonormal right-handed basis u, v, w for any yaw and pitch', () => {
    for (const [yaw, pitch] of [
      [0, 0],
      [35, 28],
      [-120, 80],
      [180, -10],
    ] as const) {
      const c = new OrbitCamera(yaw, pitch);
      const dot = (a: Float64Array, b: Float64Array): number =>
        (a[0] ?? 0) * (b[0] ?? 0) + (a[1] ?? 0) * (b[1] ?? 0) + (a[2] ?? 0) * (b[2] ?? 0);
      expect(dot(c.u, c.u)).toBeCloseTo(1, 12);
      expect(dot(c.v, c.v)).toBeCloseTo(1, 12);
      expect(dot(c.w, c.w)).toBeCloseTo(1, 12);
      expect(dot(c.u, c.v)).toBeCloseTo(0, 12);
      expect(dot(c.u, c.w)).toBeCloseTo(0, 12);
      // u × v = w (right-handed, as lookAt's u, v, w).
      const cx = (c.u[1] ?? 0) * (c.v[2] ?? 0) - (c.u[2] ?? 0) * (c.v[1] ?? 0);
      expect(cx).toBeCloseTo(c.w[0] ?? 0, 12);
      // Up stays up on screen: v has a non-negative z part for pitches below 90°.
      expect(c.v[2] ?? 0).toBeGreaterThan(0);
    }
  });
});

describe('renderCube', () => {
  it('each hit pixel shows the colour of its surface point: the pixel at a projected face point is that colour', () => {
    const fb = new Framebuffer(200, 200);
    const cam = new OrbitCamera(35, 28);
    cam.span = 2.2;
    renderCube(fb, cam, 1, BG, EDGE);
    // The top face (b = 1) faces the camera: sample points on it.
    const out = new Float64Array(3);
    for (const [r, g] of [
      [0.3, 0.6],
      [0.7, 0.2],
      [0.5, 0.5],
    ] as const) {
      project(out, cam, 0.5, 0.5, 0.5, r, g, 1, 200, 200);
      const [pr, pg, pb] = unpackRGBA(fb.get(Math.floor(out[0] ?? 0), Math.floor(out[1] ?? 0)));
      expect(Math.abs(pr - r * 255)).toBeLessThanOrEqual(4);
      expect(Math.abs(pg - g * 255)).toBeLessThanOrEqual(4);
      expect(pb).toBeGreaterThanOrEqual(252);
    }
    expect(fb.get(0, 0)).toBe(BG);
  });

  it('cut to [0, v]³, a colour with max channel v lies on the visible surface (the depth there is the mark’s)', () => {
    const cam = new OrbitCamera(35, 28);
    cam.span = 2.2;
    const fb = new Framebuffer(160, 160);
    const c = { r: 0.3, g: 0.5, b: 0.7 }; // max = b: on the top face of the cut cube
    renderCube(fb, cam, 0.7, BG, EDGE);
    const out = new Float64Array(3);
    project(out, cam, 0.5, 0.5, 0.5, c.r, c.g, c.b, 160, 160);
    const i = Math.floor(out[1] ?? 0) * 160 + Math.floor(out[0] ?? 0);
    expect(Math.abs((fb.depth[i] ?? 0) - (4 - (out[2] ?? 0)))).toBeLessThan(0.03);
  });
});

describe('renderCone', () => {
  it('hsvToConePoint puts pure hues on the side faces (hex norm = height) and greys on the axis', () => {
    const p = new Float64Array(3);
    for (let h = 0; h < 360; h += 15) {
      hsvToConePoint(p, h, 1, 0.8);
      expect(hexNorm(p[0] ?? 0, p[1] ?? 0)).toBeCloseTo(0.8, 12);
      expect(p[2]).toBe(0.8);
    }
    hsvToConePoint(p, 123, 0, 0.4);
    expect(Math.hypot(p[0] ?? 1, p[1] ?? 1)).toBe(0);
    expect(p[2]).toBe(0.4);
  });

  it('seen from above, the top face shows each colour’s hue and saturation at its place (value = the cut)', () => {
    const cam = new OrbitCamera(-90, 89.9);
    cam.span = 2.8;
    const fb = new Framebuffer(240, 240);
    renderCone(fb, cam, 1, BG, EDGE);
    const out = new Float64Array(3);
    const pt = new Float64Array(3);
    for (const [h, s] of [
      [0, 0.5],
      [100, 0.8],
      [210, 0.3],
      [300, 0.9],
    ] as const) {
      hsvToConePoint(pt, h, s, 1);
      project(out, cam, 0, 0, 0.5, pt[0] ?? 0, pt[1] ?? 0, pt[2] ?? 0, 240, 240);
      const [r, g, b] = unpackRGBA(fb.get(Math.floor(out[0] ?? 0), Math.floor(out[1] ?? 0)));
      const ref = hsvToRgb({ h, s, v: 1 });
      const got = rgbToHsv({ r: r / 255, g: g / 255, b: b / 255 });
      expect(
        Math.abs(r - ref.r * 255) + Math.abs(g - ref.g * 255) + Math.abs(b - ref.b * 255),
      ).toBeLessThanOrEqual(24);
      expect(got.v).toBeGreaterThan(0.98);
    }
    // Outside the hexagon: background.
    expect(fb.get(2, 2)).toBe(BG);
  });
});
