// The "Matrix composition in 3D" widget: the kit's composition shell with mat4, the F drawn by the software renderer
// after each partial product, read right to left (the object moves) or left to right (the axes move).
import '../kit/transform.css';
import './style.css';
import { vec3, type mat4, type ReadonlyMat4 } from 'gl-matrix';
import { projectPoint, render, type Camera } from '../../render/pipeline';
import { drawLineDepth } from '../../render/lines';
import { packColor, type Framebuffer } from '../../render/framebuffer';
import { h } from '../kit/dom';
import { rich } from '../kit/richtext';
import { SliderField } from '../kit/controls';
import { coordSliders, defineComposeWidget, type ComposeFigure, type FieldIO } from '../kit/compose-view';
import { watchOut, type MessageArea } from '../kit/message';
import { View3D, type Overlay, type V3 } from '../kit/view3d';
import { msg } from './messages';
import { axesMesh, F_DEPTH, F_OUTLINE, fMesh, type FaceTag, type TaggedMesh } from './mesh';
import { LIMITS, shearTargets, shell, type Op, type View } from './model';

/** The orbit camera's start (the e2e spec projects world points with the same numbers). */
const CAMERA = { yaw: 0.6, pitch: 0.4, dist: 9.5, center: [1.2, 1.2, 0.5] as V3 };
const AXIS_LEN = 4;

// Scratch of one frame (nothing allocated per frame but the overlay's own calls).
const NO = F_OUTLINE.length;
const ghostFront: V3[] = F_OUTLINE.map(() => [0, 0, 0]);
const ghostBack: V3[] = F_OUTLINE.map(() => [0, 0, 0]);
const p0: V3 = [0, 0, 0];
const p1: V3 = [0, 0, 0];
const p2: V3 = [0, 0, 0];
const p3: V3 = [0, 0, 0];
const identity = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const LIGHT = ((): V3 => {
  const v: V3 = [0.35, 0.85, 0.55];
  const n = Math.hypot(...v);
  return [v[0] / n, v[1] / n, v[2] / n];
})();

/** The image of (x, y, z) under m, into out (gl-matrix; w is 1 for the affine matrices here). */
function applyInto(m: ReadonlyMat4, x: number, y: number, z: number, out: V3): V3 {
  vec3.transformMat4(out, vec3.set(out, x, y, z), m);
  return out;
}

/** A CSS colour variable as r, g, b in [0, 1] (hex only, #rgb or #rrggbb; the themes define hex colours). */
function cssRGB(name: string, fallback: V3): V3 {
  const raw = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  // The minifier writes #aabbcc as #abc: expand it.
  const v = /^#[0-9a-f]{3}$/i.test(raw) ? `#${[...raw.slice(1)].map((c) => c + c).join('')}` : raw;
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(v);
  if (m === null) return fallback;
  return [parseInt(m[1] ?? '0', 16) / 255, parseInt(m[2] ?? '0', 16) / 255, parseInt(m[3] ?? '0', 16) / 255];
}

/** Repaints a tagged mesh's vertex colours from the theme (in place). */
function paint(tm: TaggedMesh, colours: Record<FaceTag, V3>): void {
  const c = tm.mesh.colors;
  tm.tags.forEach((t, i) => {
    const rgb = colours[t];
    c[i * 3] = rgb[0];
    c[i * 3 + 1] = rgb[1];
    c[i * 3 + 2] = rgb[2];
  });
}

/** Two-sided diffuse light plus ambient: a mirrored F keeps its faces lit. */
function shade(_p: Float32Array, n: Float32Array, c: Float32Array): void {
  let d = (n[0] ?? 0) * LIGHT[0] + (n[1] ?? 0) * LIGHT[1] + (n[2] ?? 0) * LIGHT[2];
  if (!Number.isFinite(d)) d = 1;
  const k = 0.55 + 0.45 * Math.abs(d);
  c[0] = (c[0] ?? 0) * k;
  c[1] = (c[1] ?? 0) * k;
  c[2] = (c[2] ?? 0) * k;
}

/**
 * A previous state of the F as a dashed outline drawn into the framebuffer with the depth test, so that
 * it hides behind the current F and the axes like a real object (an overlay line would show through).
 */
function ghost(fb: Framebuffer, cam: Camera, m: ReadonlyMat4, rgba: number, width: number): void {
  for (let i = 0; i < NO; i++) {
    const q = F_OUTLINE[i];
    applyInto(m, q?.[0] ?? 0, q?.[1] ?? 0, F_DEPTH, ghostFront[i] ?? p0);
    applyInto(m, q?.[0] ?? 0, q?.[1] ?? 0, 0, ghostBack[i] ?? p0);
  }
  for (let i = 0; i < NO; i++) {
    const j = (i + 1) % NO;
    const fi = ghostFront[i],
      fj = ghostFront[j],
      bi = ghostBack[i],
      bj = ghostBack[j];
    if (fi === undefined || fj === undefined || bi === undefined || bj === undefined) continue;
    ghostEdge(fb, cam, fi, fj, rgba, width);
    ghostEdge(fb, cam, bi, bj, rgba, width);
    ghostEdge(fb, cam, fi, bi, rgba, width);
  }
}

function ghostEdge(fb: Framebuffer, cam: Camera, a: V3, b: V3, rgba: number, width: number): void {
  // An edge with an end behind the camera is left out (the fitted view keeps every state in front).
  const pa = projectPoint(cam, a, fb.width, fb.height);
  const pb = projectPoint(cam, b, fb.width, fb.height);
  if (pa === null || pb === null) return;
  drawLineDepth(fb, pa[0], pa[1], pa[2], pb[0], pb[1], pb[2], rgba, width, 4 * width);
}

function frameArrows(o: Overlay, m: ReadonlyMat4, current: boolean): void {
  applyInto(m, 0, 0, 0, p0);
  applyInto(m, 1.5, 0, 0, p1);
  applyInto(m, 0, 1.5, 0, p2);
  applyInto(m, 0, 0, 1.5, p3);
  if (current) {
    o.arrow(p0, p1, 'u', 'x′');
    o.arrow(p0, p2, 'v', 'y′');
    o.arrow(p0, p3, 'w', 'z′');
  } else {
    o.line(p0, p1, 'u', true, 1);
    o.line(p0, p2, 'v', true, 1);
    o.line(p0, p3, 'w', true, 1);
  }
}

/** The sliders of one operation. */
function fields(op: Op, { edit, label: l, patch }: FieldIO<Op>): HTMLElement[] {
  switch (op.k) {
    case 'T':
    case 'S': {
      const keys = op.k === 'T' ? (['f_tx', 'f_ty', 'f_tz'] as const) : (['f_sx', 'f_sy', 'f_sz'] as const);
      return coordSliders(['x', 'y', 'z'] as const, keys.map(l), LIMITS[op.k], op, patch);
    }
    case 'R': {
      const axis = op.axis;
      return [new SliderField(l('f_deg'), ...LIMITS.R, 1, op.deg, (v) => edit({ k: 'R', axis, deg: v })).el];
    }
    case 'H': {
      const [u, w] = shearTargets(op.axis);
      // The shear's two numbers a, b are n for its two target axes (x, y, z order).
      return [
        new SliderField(l(`f_n${u}`), ...LIMITS.H, 0.1, op.a, (a) => patch({ a })).el,
        new SliderField(l(`f_n${w}`), ...LIMITS.H, 0.1, op.b, (b) => patch({ b })).el,
      ];
    }
    case 'M':
      return [];
  }
}

/** Every state's F corners lie inside the picture of this camera. */
function allInView(cam: Camera, vm: View): boolean {
  for (const st of vm.steps) {
    for (let c = 0; c < 8; c++) {
      applyInto(st.product, c & 1 ? 1.2 : 0, c & 2 ? 2 : 0, c & 4 ? F_DEPTH : 0, p0);
      // On a 2×2 "screen" the picture spans -0.5 … 1.5 in both directions.
      const q = projectPoint(cam, p0, 2, 2);
      if (q === null || q[0] < -0.5 || q[0] > 1.5 || q[1] < -0.5 || q[1] > 1.5) return false;
    }
  }
  return true;
}

/**
 * Moves the camera back (never nearer: the user's zoom stays) until every state of the F lies inside the
 * picture: far translations and big scalings would otherwise leave it.
 */
function fitView(view: View3D, vm: View): void {
  for (let tries = 0; tries < 16 && !allInView(view.orbitCamera(), vm); tries++) {
    const before = view.distance;
    view.setDistance(before * 1.15, false);
    if (view.distance === before) break; // as far as the zoom goes
  }
}

/** The face and axis colours of the theme. */
function themeColours(): Record<FaceTag, V3> {
  return {
    front: cssRGB('--f-front', [0.89, 0.45, 0]),
    back: cssRGB('--f-back', [0.48, 0.12, 0.64]),
    side: cssRGB('--f-side', [0.75, 0.75, 0.75]),
    x: cssRGB('--axis-u', [0.78, 0.16, 0.16]),
    y: cssRGB('--axis-v', [0.18, 0.49, 0.2]),
    z: cssRGB('--axis-w', [0.08, 0.4, 0.75]),
  };
}

function legend(): HTMLElement {
  const key = (cls: string, text: string): HTMLElement =>
    h('span', { class: 'tf3d-key' }, h('span', { class: `tf3d-swatch ${cls}`, 'aria-hidden': 'true' }), text);
  return h(
    'p',
    { class: 'tf3d-legend' },
    key('tf3d-front', msg.t('legendFront')),
    key('tf3d-back', msg.t('legendBack')),
    h('span', {}, msg.t('legendNote')),
  );
}

/** The orbit view with the axes, the current F shaded and the earlier states as dashed ghosts. */
function figure(current: () => mat4, message: MessageArea): ComposeFigure<View> {
  const fm = fMesh();
  const am = axesMesh(AXIS_LEN, 0.06);
  let vm: View | null = null;
  const view = new View3D({
    label: msg.t('canvasLabel'),
    handleHelp: '',
    png: () => 'composition-3d.png',
    ...CAMERA,
  });
  view.draw = (fb, cam, o) => {
    const colours = themeColours();
    paint(fm, colours);
    paint(am, colours);
    message.guard(() => render(fb, am.mesh, identity, cam, { cull: 'none' }));
    o.arrow([AXIS_LEN - 0.6, 0, 0], [AXIS_LEN + 0.2, 0, 0], 'u', 'x');
    o.arrow([0, AXIS_LEN - 0.6, 0], [0, AXIS_LEN + 0.2, 0], 'v', 'y');
    o.arrow([0, 0, AXIS_LEN - 0.6], [0, 0, AXIS_LEN + 0.2], 'w', 'z');
    if (vm === null) return;
    const cur = vm.cur;
    const axes = vm.read === 'axes';
    const m = current();
    message.guard(() => render(fb, fm.mesh, m, cam, { cull: 'none', shade }));
    const ghostInk = cssRGB('--fg-muted', [0.25, 0.25, 0.28]);
    const ghostRGBA = packColor(ghostInk[0], ghostInk[1], ghostInk[2]);
    // About 1.5 CSS pixels wide whatever the device's pixel ratio.
    const ghostWidth = Math.max(
      1,
      Math.round((1.5 * fb.width) / Math.max(1, view.canvas.clientWidth || fb.width)),
    );
    for (let i = 0; i < cur; i++) {
      const s = vm.steps[i];
      if (s === undefined) continue;
      ghost(fb, cam, s.product, ghostRGBA, ghostWidth);
      if (axes) frameArrows(o, s.product, false);
    }
    if (axes) frameArrows(o, m, true);
    // The number of factors of each shown state, beside the F's top; the current one first so a ghost there gives way.
    for (let i = cur; i >= 0; i--) {
      const s = vm.steps[i];
      if (s === undefined) continue;
      const at = applyInto(i === cur ? m : s.product, -0.25, 2.3, F_DEPTH, p0);
      o.label(at, String(s.count), i === cur ? 'fg' : 'muted');
    }
  };
  return {
    nodes: [view.el, legend(), h('p', { class: 'hint' }, msg.t('viewHint'))],
    canvas: view.canvas,
    show(v) {
      vm = v;
      fitView(view, v);
    },
    draw: () => view.redraw(),
    destroy: () => view.destroy(),
  };
}

export const transformCompose3d = defineComposeWidget({
  shell,
  bodyClass: 'widget-body tf-widget tf3d',
  fields,
  stackNotes: () => [h('p', { class: 'hint' }, ...rich(msg.t('shearHint'))), watchOut(msg.t('watchRy'))],
  figure,
});
