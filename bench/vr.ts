// VR benchmark: a 1920×1080 anaglyph frame of the ~100k-triangle scene (two eye renders plus the software
// mix) against one mono frame in the same run; the ratio should be close to 2, since the mix costs little.
import { ANAGLYPH, perspective, stereoCamera, type StereoParams } from '../src/core';
import { Framebuffer } from '../src/render/framebuffer';
import { uvSphere } from '../src/render/meshes';
import { render, type Camera } from '../src/render/pipeline';
import { anaglyphInto } from '../src/render/stereo';
import { mat4 } from 'gl-matrix';
import { lambert, report, timeInterleaved } from './harness';

const W = 1920;
const H = 1080;

export function runVr(): void {
  const mesh = uvSphere(1, 160, 320);
  const tris = mesh.indices.length / 3;
  // The sphere 3.2 m in front of the head, the screen plane through its centre.
  const model = mat4.fromTranslation(mat4.create(), [0, 0, -3.2]);
  const p: StereoParams = {
    ipd: 0.063,
    convergence: 3.2,
    fovY: Math.PI / 3,
    aspect: W / H,
    near: 0.1,
    far: 100,
    mode: 'off-axis',
  };
  const mono: Camera = { view: mat4.create(), projection: perspective(Math.PI / 3, W / H, 0.1, 100) };
  const left = stereoCamera('left', p);
  const right = stereoCamera('right', p);
  const fbM = new Framebuffer(W, H);
  const fbL = new Framebuffer(W, H);
  const fbR = new Framebuffer(W, H);
  const out = new Framebuffer(W, H);
  const frame = (fb: Framebuffer, cam: Camera): void => {
    fb.clear(0xff202020);
    render(fb, mesh, model, cam, { shade: lambert });
  };
  const monoFrame = (): void => frame(fbM, mono);
  const mixOnly = (): void => anaglyphInto(out, fbL, fbR, ANAGLYPH.dubois);
  const anaglyphFrame = (): void => {
    frame(fbL, left);
    frame(fbR, right);
    anaglyphInto(out, fbL, fbR, ANAGLYPH.dubois);
  };
  const [m, a, x] = timeInterleaved([monoFrame, anaglyphFrame, mixOnly], 7);
  if (m === undefined || a === undefined || x === undefined) return;
  const ratio = a.medianMs / m.medianMs;
  report(`mono frame, ${(tris / 1000).toFixed(0)}k tris, ${W}×${H}`, `${m.medianMs.toFixed(1)} ms/frame`);
  report(
    'anaglyph frame (2 renders + Dubois mix)',
    `${a.medianMs.toFixed(1)} ms/frame, ${ratio.toFixed(2)}× mono`,
    {
      ok: ratio < 2.3,
      text: '< 2.3× mono',
    },
  );
  report(
    'the mix alone',
    `${x.medianMs.toFixed(1)} ms (${((100 * x.medianMs) / a.medianMs).toFixed(1)} % of the anaglyph frame)`,
  );
}
