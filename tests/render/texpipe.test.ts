// The textured pipeline against the core's samplers pixel by pixel: (u, v) from the lecture's perspective-correct
// interpolation of the snapped screen triangle, λ from core mipLevel over the 2×2 quad, the core's sample.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import {
  affineInterpolate,
  buildMipChain,
  createTexture,
  mipLevel,
  perspective,
  perspectiveCorrect,
  sampleBilinear,
  sampleNearest,
  sampleTrilinear,
  type Texture,
  type Wrap,
} from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import { makeCamera, type Camera } from '../../src/render/pipeline';
import { renderTextured, type TexFilter, type TexMesh } from '../../src/render/texpipe';
import { blockTable, oneColour, texLevel, uniformBlocks } from '../../src/render/texlevels';
import { makePattern } from '../../src/render/textures';
import { texturedFloor } from '../../src/render/texmeshes';

/** A floor quad y = 0 over [-s, s] × [-s, s] with (u, v) running 0…rep across it. */
function floor(s: number, rep: number): TexMesh {
  return {
    positions: Float32Array.from([-s, 0, s, s, 0, s, s, 0, -s, -s, 0, -s]),
    uvs: Float32Array.from([0, 0, rep, 0, rep, rep, 0, rep]),
    indices: Uint32Array.from([0, 1, 2, 0, 2, 3]),
  };
}

const I4 = mat4.create();

/** Screen x, y (snapped to the pipeline's 1/256 pixel) and clip w of each vertex. */
function screenVerts(mesh: TexMesh, cam: Camera, W: number, H: number): number[][] {
  // Doubles, as the pipeline computes (gl-matrix's create() would give float32).
  const pv = mat4.multiply(new Float64Array(16), cam.projection, cam.view);
  const out: number[][] = [];
  for (let i = 0; i < mesh.positions.length / 3; i++) {
    const c = vec4.transformMat4(
      new Float64Array(4),
      [mesh.positions[i * 3] ?? 0, mesh.positions[i * 3 + 1] ?? 0, mesh.positions[i * 3 + 2] ?? 0, 1],
      pv,
    );
    const w = c[3];
    const x = (c[0] / w + 1) * (W / 2) - 0.5;
    const y = (1 - c[1] / w) * (H / 2) - 0.5;
    out.push([Math.round(x * 256) / 256, Math.round(y * 256) / 256, w]);
  }
  return out;
}

/** Barycentric weights of (px, py) in the screen triangle a, b, c (any sign: the plane's, not only inside). */
function bary(a: number[], b: number[], c: number[], px: number, py: number): [number, number, number] {
  const d =
    ((b[0] ?? 0) - (a[0] ?? 0)) * ((c[1] ?? 0) - (a[1] ?? 0)) -
    ((b[1] ?? 0) - (a[1] ?? 0)) * ((c[0] ?? 0) - (a[0] ?? 0));
  const l1 =
    ((px - (a[0] ?? 0)) * ((c[1] ?? 0) - (a[1] ?? 0)) - (py - (a[1] ?? 0)) * ((c[0] ?? 0) - (a[0] ?? 0))) / d;
  const l2 =
    (((b[0] ?? 0) - (a[0] ?? 0)) * (py - (a[1] ?? 0)) - ((b[1] ?? 0) - (a[1] ?? 0)) * (px - (a[0] ?? 0))) / d;
  return [1 - l1 - l2, l1, l2];
}

interface Ref {
  uv(px: number, py: number, near?: boolean): number[];
}

/**
 * The reference (u, v) at a pixel: the floor triangle that contains it (perspective-correct, both triangles give
 * the same projective map of the planar quad; affine, each its own: that is the warp along the diagonal), and
 * for a quad pixel outside both the triangle being drawn (`near`, the triangle of the pixel that asked).
 */
function reference(mesh: TexMesh, cam: Camera, W: number, H: number, affine: boolean): Ref {
  const sv = screenVerts(mesh, cam, W, H);
  const uv = (k: number): number[] => [mesh.uvs[k * 2] ?? 0, mesh.uvs[k * 2 + 1] ?? 0];
  const tris: number[][] = [];
  for (let t = 0; t < mesh.indices.length; t += 3)
    tris.push([mesh.indices[t] ?? 0, mesh.indices[t + 1] ?? 0, mesh.indices[t + 2] ?? 0]);
  const uvIn = (t: number[], px: number, py: number): number[] => {
    const [ia = 0, ib = 0, ic = 0] = t;
    const [a = [], b = [], c = []] = [sv[ia], sv[ib], sv[ic]];
    const w = bary(a, b, c, px, py);
    const attrs: [number[], number[], number[]] = [uv(ia), uv(ib), uv(ic)];
    return affine
      ? affineInterpolate(w, attrs)
      : perspectiveCorrect(w, attrs, [a[2] ?? 1, b[2] ?? 1, c[2] ?? 1]);
  };
  const which = (px: number, py: number): number[] => {
    for (const t of tris) {
      const [ia = 0, ib = 0, ic = 0] = t;
      const w = bary(sv[ia] ?? [], sv[ib] ?? [], sv[ic] ?? [], px, py);
      if (w.every((x) => x >= 0)) return t;
    }
    return tris[0] ?? [];
  };
  let current: number[] = tris[0] ?? [];
  return {
    uv(px, py, near = false) {
      if (!near) current = which(px, py);
      return uvIn(current, px, py);
    },
  };
}

function expectedSample(
  filter: TexFilter,
  chain: Texture[],
  ref: Ref,
  px: number,
  py: number,
  wrap: Wrap,
): number[] {
  const [u = 0, v = 0] = ref.uv(px, py);
  const tex = chain[0] as Texture;
  if (filter === 'nearest') return sampleNearest(tex, u, v, wrap);
  if (filter === 'bilinear') return sampleBilinear(tex, u, v, wrap);
  const qx = px & ~1;
  const qy = py & ~1;
  const [u0 = 0, v0 = 0] = ref.uv(qx, qy, true);
  const [u1 = 0, v1 = 0] = ref.uv(qx + 1, qy, true);
  const [u2 = 0, v2 = 0] = ref.uv(qx, qy + 1, true);
  const lambda = mipLevel(u1 - u0, v1 - v0, u2 - u0, v2 - v0, tex.width, tex.height);
  const l = Math.max(0, Math.min(chain.length - 1, Number.isFinite(lambda) ? lambda : 0));
  if (filter === 'mipmap') return sampleBilinear(chain[Math.round(l)] as Texture, u, v, wrap);
  return sampleTrilinear(chain, u, v, l, wrap);
}

const to8 = (x: number): number => Math.round(Math.min(1, Math.max(0, x)) * 255);

/** Renders the floor and compares every covered pixel with the reference; returns [covered, mismatches]. */
function compare(
  filter: TexFilter,
  opts: {
    W: number;
    H: number;
    eye: [number, number, number];
    wrap: Wrap;
    affine?: boolean;
    n?: number;
    size?: number;
    tex?: Texture;
    mesh?: TexMesh;
  },
): { covered: number; off: number; worst: number } {
  const { W, H, wrap } = opts;
  const fb = new Framebuffer(W, H);
  const chain = buildMipChain(opts.tex ?? makePattern('noise', opts.n ?? 16));
  const mesh = opts.mesh ?? floor(opts.size ?? 2, 3);
  const cam = makeCamera(opts.eye, [0, 0, -1], [0, 1, 0], perspective(Math.PI / 3, W / H, 0.1, 50));
  renderTextured(fb, mesh, I4, cam, {
    chain,
    filter,
    wrap,
    interpolation: opts.affine === true ? 'affine' : 'perspective',
  });
  const ref = reference(mesh, cam, W, H, opts.affine === true);
  let covered = 0;
  let off = 0;
  let worst = 0;
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      if (fb.depth[y * W + x] === Infinity) continue;
      covered++;
      const got = unpackRGBA(fb.color[y * W + x] ?? 0);
      const want = expectedSample(filter, chain, ref, x, y, wrap).map(to8);
      const d = Math.max(...want.map((c, k) => Math.abs(c - (got[k] ?? 0))));
      if (d > 0) {
        off++;
      }
      worst = Math.max(worst, d);
    }
  }
  return { covered, off, worst };
}

describe('renderTextured against the core samplers, pixel for pixel', () => {
  const view = { W: 96, H: 64, eye: [0, 1.2, 2.5] as [number, number, number] };
  for (const filter of ['nearest', 'bilinear', 'mipmap', 'trilinear'] as const) {
    it(`${filter}: every covered pixel is the core's sample at the perspective-correct (u, v)`, () => {
      const r = compare(filter, { ...view, wrap: 'repeat' });
      expect(r.covered).toBeGreaterThan(2000);
      expect(r.off).toBe(0);
    });
  }

  it('a texture of flat blocks (where bilinear lookups take the uniform-block shortcut) too', () => {
    const n = 32;
    const data: number[] = [];
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const b = ((i >> 2) * 7 + (j >> 2) * 3) % 5;
        data.push(b / 5, 1 - b / 7, b === 1 ? 0.77 : 0.55);
      }
    const tex = createTexture(n, n, 3, data);
    expect(uniformBlocks(texLevel(tex)).filter((x) => x === 1).length).toBeGreaterThan(400);
    for (const filter of ['bilinear', 'mipmap', 'trilinear'] as const) {
      const r = compare(filter, { ...view, wrap: 'repeat', tex });
      expect(r.covered).toBeGreaterThan(2000);
      expect(r.off).toBe(0);
    }
  });

  it('a checker of single texels (levels 1… one grey: the solid tail of the chain) too', () => {
    const tex = makePattern('checker', 16);
    const chain = buildMipChain(tex);
    const grey = oneColour(texLevel(chain[1] as Texture));
    expect(grey).toBeGreaterThanOrEqual(0);
    for (const filter of ['mipmap', 'trilinear'] as const) {
      const r = compare(filter, { ...view, wrap: 'repeat', tex });
      expect(r.covered).toBeGreaterThan(2000);
      expect(r.off).toBe(0);
    }
    // The tail is drawn: far pixels are the grey itself.
    const fb = new Framebuffer(view.W, view.H);
    const cam = makeCamera(view.eye, [0, 0, -1], [0, 1, 0], perspective(Math.PI / 3, 1.5, 0.1, 50));
    renderTextured(fb, floor(2, 3), I4, cam, { chain, filter: 'trilinear' });
    expect(fb.color.filter((c) => c >>> 0 === grey).length).toBeGreaterThan(200);
  });

  it("the benchmark's floor (an 8 × 8 grid, a checker of single texels): every filter, every pixel", () => {
    // Magnified level-0 runs, blends into the grey tail, the tail itself, and runs across the grid's
    // triangles; the floor lies wholly in front of the eye (a clipped vertex re-snaps, see below).
    const mesh = texturedFloor(20, 20, 8);
    for (let k = 2; k < mesh.positions.length; k += 3) mesh.positions[k] = (mesh.positions[k] ?? 0) - 20.4;
    const tex = makePattern('checker', 64);
    for (const filter of ['nearest', 'bilinear', 'mipmap', 'trilinear'] as const) {
      const r = compare(filter, { W: 240, H: 135, eye: [0, 1.6, 0], wrap: 'repeat', tex, mesh });
      expect(r.covered).toBeGreaterThan(12000);
      expect(r.off).toBe(0);
    }
  });

  it('a level larger than a block table (512 × 512) and texels outside [0, 1] too', () => {
    // Level 0 has no block table (texlevels BLOCK_TABLE_TEXELS): its lookups take the four texels.
    const big = makePattern('noise', 512);
    expect(blockTable(texLevel(big))).toBeNull();
    const eye: [number, number, number] = [0, 0.3, 2.3];
    // 0.3 repeats: about a texel per pixel, so trilinear blends level 0 (no table) with level 1.
    const mesh = floor(2, 0.3);
    for (const filter of ['bilinear', 'trilinear'] as const) {
      const r = compare(filter, { W: 96, H: 64, eye, wrap: 'repeat', tex: big, mesh });
      expect(r.covered).toBeGreaterThan(2000);
      expect(r.off).toBe(0);
    }
    // Values from −0.5 to 1.5: the sums are clamped before their bytes, as to8 clamps the core's sample.
    const n = 16;
    const wide = createTexture(
      n,
      n,
      3,
      Array.from({ length: n * n * 3 }, (_, i) => ((i * 7919) % 101) / 50 - 0.5),
    );
    expect(texLevel(wide).unit).toBe(false);
    for (const filter of ['bilinear', 'mipmap', 'trilinear'] as const) {
      expect(compare(filter, { ...view, wrap: 'repeat', tex: wide }).off).toBe(0);
    }
  });

  it('wrap modes clamp and mirror too (bilinear, trilinear)', () => {
    for (const wrap of ['clamp', 'mirror'] as const) {
      expect(compare('bilinear', { ...view, wrap }).off).toBe(0);
      expect(compare('trilinear', { ...view, wrap }).off).toBe(0);
    }
  });

  it('affine interpolation is the screen-space mean of (u, v), and differs from perspective-correct', () => {
    const a = compare('bilinear', { ...view, wrap: 'repeat', affine: true });
    expect(a.off).toBe(0);
    // The same pixels against the perspective-correct reference: many differ (the warp).
    const fb = new Framebuffer(view.W, view.H);
    const chain = buildMipChain(makePattern('noise', 16));
    const mesh = floor(4, 3);
    const cam = makeCamera(view.eye, [0, 0, -1], [0, 1, 0], perspective(Math.PI / 3, 1.5, 0.1, 50));
    renderTextured(fb, mesh, I4, cam, { chain, filter: 'nearest', interpolation: 'affine' });
    const ref = reference(mesh, cam, view.W, view.H, false);
    let differ = 0;
    for (let y = 0; y < view.H; y++) {
      for (let x = 0; x < view.W; x++) {
        if (fb.depth[y * view.W + x] === Infinity) continue;
        const want = expectedSample('nearest', chain, ref, x, y, 'repeat').map(to8);
        const got = unpackRGBA(fb.color[y * view.W + x] ?? 0);
        if (want.some((c, k) => c !== got[k])) differ++;
      }
    }
    expect(differ).toBeGreaterThan(500);
  });

  it('property: random eye heights and texture sizes keep trilinear equal to the core', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        fc.constantFrom(4, 8, 32),
        (h, n) => compare('trilinear', { W: 40, H: 30, eye: [0.3, h, 3.5], wrap: 'repeat', n }).off === 0,
      ),
      { seed: 14, numRuns: 25 },
    );
  });

  it('a floor cut by the near plane and the guard band: equal up to the re-snapped clip vertices', () => {
    // The clipped polygon's new vertices snap to 1/256 pixel like every vertex; their attributes do not move
    // with them, and near the far edge (small 1/w) that shifts (u, v) by up to ~1e-4: a few 8-bit steps.
    const r = compare('bilinear', { ...view, wrap: 'repeat', size: 4 });
    expect(r.covered).toBeGreaterThan(3000);
    expect(r.off / r.covered).toBeLessThan(0.05);
    expect(r.worst).toBeLessThanOrEqual(2);
  });

  it('λ grows towards the horizon: a far pixel reads a higher level than a near one', () => {
    const W = 64;
    const H = 64;
    const mesh = floor(20, 40);
    const cam = makeCamera([0, 1, 0], [0, 0.6, -5], [0, 1, 0], perspective(Math.PI / 2.5, 1, 0.1, 100));
    const ref = reference(mesh, cam, W, H, false);
    const lam = (y: number): number => {
      const [u0 = 0, v0 = 0] = ref.uv(32, y);
      const [u1 = 0, v1 = 0] = ref.uv(33, y);
      const [u2 = 0, v2 = 0] = ref.uv(32, y + 1);
      return mipLevel(u1 - u0, v1 - v0, u2 - u0, v2 - v0, 64, 64);
    };
    expect(lam(36)).toBeGreaterThan(lam(62) + 2);
  });

  it('bad input is a RangeError, a non-finite vertex draws nothing', () => {
    const fb = new Framebuffer(8, 8);
    const cam = makeCamera([0, 1, 2], [0, 0, 0], [0, 1, 0], perspective(1, 1, 0.1, 10));
    const chain = [makePattern('checker', 4)];
    const bad = { ...floor(1, 1), uvs: new Float32Array(3) };
    expect(() => renderTextured(fb, bad, I4, cam, { chain, filter: 'nearest' })).toThrow(RangeError);
    expect(() => renderTextured(fb, floor(1, 1), I4, cam, { chain: [], filter: 'nearest' })).toThrow(
      RangeError,
    );
    const nan = floor(1, 1);
    nan.positions.fill(NaN);
    const s = renderTextured(fb, nan, I4, cam, { chain, filter: 'trilinear', cull: 'none' });
    expect(s.rasterized).toBe(0);
    expect(fb.depth.every((d) => d === Infinity)).toBe(true);
  });

  it('clips against the near plane: a floor reaching behind the camera draws its visible part only', () => {
    const W = 48;
    const H = 32;
    const fb = new Framebuffer(W, H);
    const cam = makeCamera([0, 0.5, 0], [0, 0.3, -1], [0, 1, 0], perspective(1, 1.5, 0.1, 100));
    const s = renderTextured(fb, floor(30, 10), I4, cam, {
      chain: buildMipChain(makePattern('checker', 8)),
      filter: 'trilinear',
    });
    expect(s.clipped).toBeGreaterThan(0);
    // The lower half of the picture is floor, every pixel of it.
    for (let y = H - 8; y < H; y++) for (let x = 0; x < W; x++) expect(fb.depth[y * W + x]).toBeLessThan(1);
  });
});
