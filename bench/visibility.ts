// Visibility benchmark: the ~100k-triangle torus at 1920×1080 drawn by the z-buffer (any order) against the
// painter's algorithm (the triangles sorted back to front by their centroid's depth each frame, then painted), and
// with back-face culling against without, interleaved in one run and reported as ratios; and the transparency
// strategies (render/transparency) on the widget's scene against its opaque z-buffer render.
import { compose3, perspective, rotate3, translate3 } from '../src/core';
import { Framebuffer } from '../src/render/framebuffer';
import { torus } from '../src/render/meshes';
import { makeCamera, render, type Mesh } from '../src/render/pipeline';
import {
  sceneShade,
  STRATEGIES,
  TransparencyRenderer,
  transparencyCamera,
  transparencyScene,
  transparentIndex,
  type StrategyOptions,
} from '../src/render/transparency';
import { lambert, report, timeInterleaved } from './harness';

const W = 1920;
const H = 1080;

export function runVisibility(): void {
  const mesh = torus(1, 0.4, 400, 125);
  const tris = mesh.indices.length / 3;
  const fb = new Framebuffer(W, H);
  const eye: [number, number, number] = [0, 0, 3.2];
  const camera = makeCamera(eye, [0, 0, 0], [0, 1, 0], perspective(Math.PI / 3, W / H, 0.1, 100));
  const model = compose3(translate3(0, 0, 0), rotate3('y', 0.4), rotate3('x', 0.3));
  const pos = mesh.positions;
  // The painter's scratch: one depth key per triangle, the order, and the index buffer in that order.
  const key = new Float64Array(tris);
  const order = new Uint32Array(tris);
  const sorted: Mesh = { ...mesh, indices: new Uint32Array(mesh.indices.length) };
  const byDepth = (a: number, b: number): number => (key[a] ?? 0) - (key[b] ?? 0);

  const zbuffer = (cull: 'back' | 'none') => (): void => {
    fb.clear(0xff202020);
    render(fb, mesh, model, camera, { cull, shade: lambert });
  };
  const painter = (): void => {
    // The key: the squared distance of the world-space centroid from the eye, negated so the farthest comes first.
    const m = model;
    const idx = mesh.indices;
    for (let t = 0; t < tris; t++) {
      let cx = 0;
      let cy = 0;
      let cz = 0;
      for (let k = 0; k < 3; k++) {
        const i = (idx[t * 3 + k] ?? 0) * 3;
        const x = pos[i] ?? 0;
        const y = pos[i + 1] ?? 0;
        const z = pos[i + 2] ?? 0;
        cx += (m[0] ?? 0) * x + (m[4] ?? 0) * y + (m[8] ?? 0) * z + (m[12] ?? 0);
        cy += (m[1] ?? 0) * x + (m[5] ?? 0) * y + (m[9] ?? 0) * z + (m[13] ?? 0);
        cz += (m[2] ?? 0) * x + (m[6] ?? 0) * y + (m[10] ?? 0) * z + (m[14] ?? 0);
      }
      const dx = cx / 3 - eye[0];
      const dy = cy / 3 - eye[1];
      const dz = cz / 3 - eye[2];
      key[t] = -(dx * dx + dy * dy + dz * dz);
      order[t] = t;
    }
    order.sort(byDepth);
    const out = sorted.indices;
    for (let k = 0; k < tris; k++) {
      const t = order[k] ?? 0;
      out[k * 3] = idx[t * 3] ?? 0;
      out[k * 3 + 1] = idx[t * 3 + 1] ?? 0;
      out[k * 3 + 2] = idx[t * 3 + 2] ?? 0;
    }
    fb.clear(0xff202020);
    // The pipeline keeps its depth test; in back-to-front order it passes, so what the painter adds is the sort.
    render(fb, sorted, model, camera, { cull: 'none', shade: lambert });
  };

  const [zb, zbNone, paint] = timeInterleaved([zbuffer('back'), zbuffer('none'), painter], 7);
  if (zb === undefined || zbNone === undefined || paint === undefined) return;
  report(
    `z-buffer against painter's, torus ${(tris / 1000).toFixed(0)}k tris, no culling, 1920×1080`,
    `z-buffer ${zbNone.medianMs.toFixed(1)} ms, painter's (sort + paint) ${paint.medianMs.toFixed(1)} ms: ` +
      `painter's ${(paint.medianMs / zbNone.medianMs).toFixed(2)}× the z-buffer's time`,
  );
  report(
    `back-face culling, torus ${(tris / 1000).toFixed(0)}k tris, 1920×1080`,
    `culled ${zb.medianMs.toFixed(1)} ms against unculled ${zbNone.medianMs.toFixed(1)} ms: ` +
      `${(zb.medianMs / zbNone.medianMs).toFixed(2)}× the time`,
  );
  runTransparency();
}

/** The transparency scene's strategies against the opaque z-buffer render of the same scene, in one run. */
function runTransparency(): void {
  const TW = 960;
  const TH = 540;
  const objects = transparencyScene('pierce', 0.5);
  const { camera, eye } = transparencyCamera('front', TW, TH);
  const opts: StrategyOptions = {
    background: [0.95, 0.95, 0.97],
    order: [transparentIndex(0), transparentIndex(1), transparentIndex(2)],
    layers: 4,
    eye,
    shade: sceneShade,
  };
  const tr = new TransparencyRenderer(TW, TH);
  const fb = new Framebuffer(TW, TH);
  const opaque = (): void => {
    fb.clear(0xff202020);
    for (const ob of objects)
      render(fb, ob.mesh, ob.model, camera, { cull: ob.cull, color: ob.color, shade: sceneShade });
  };
  const fns = [opaque, ...STRATEGIES.map((s) => () => tr.render(fb, s, objects, camera, opts))];
  fns.push(() => tr.reference(fb, objects, camera, opts));
  const times = timeInterleaved(fns, 7);
  const base = times[0]?.medianMs ?? NaN;
  const tris = objects.reduce((n, o) => n + o.mesh.indices.length / 3, 0);
  const parts = [...STRATEGIES, 'exact reference'].map((name, k) => {
    const t = times[k + 1]?.medianMs ?? NaN;
    return `${name} ${t.toFixed(1)} ms (${(t / base).toFixed(2)}×)`;
  });
  report(
    `transparency, ${objects.length} objects, ${tris} tris, ${TW}×${TH}`,
    `opaque z-buffer ${base.toFixed(1)} ms; ${parts.join(', ')} (peeling ${opts.layers} layers)`,
  );
}
