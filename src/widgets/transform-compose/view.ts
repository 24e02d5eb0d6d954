// The "Matrix composition in 2D" widget: the kit's composition shell with mat3, the F drawn in the plane after each
// partial product, read right to left (the object moves) or left to right (the axes move).
import { vec2, type mat3, type ReadonlyMat3 } from 'gl-matrix';
import { F_SHAPE } from '../kit/fshape';
import { withAlpha, type View2D } from '../../render/scene2d';
import { SliderField } from '../kit/controls';
import { watchOut } from '../kit/message';
import { coordSliders, defineComposeWidget, type ComposeFigure, type FieldIO } from '../kit/compose-view';
import { axisLabels, niceStep, SceneCanvas, type ScenePalette } from '../kit/scene-canvas';
import '../kit/transform.css';
import { msg } from './messages';
import { LIMITS, shell, type Op, type View } from './model';

// Scratch of one frame (one frame allocates nothing).
const NF = F_SHAPE.length;
const fx = new Float64Array(NF);
const fy = new Float64Array(NF);
const q = vec2.create();
const q2 = vec2.create();
const q3 = vec2.create();

/** The image of (x, y) under m, into out. */
function at(out: vec2, m: ReadonlyMat3, x: number, y: number): vec2 {
  return vec2.transformMat3(out, vec2.set(out, x, y), m);
}

function transformF(m: ReadonlyMat3): void {
  for (let i = 0; i < NF; i++) {
    const p = F_SHAPE[i];
    at(q, m, p?.[0] ?? 0, p?.[1] ?? 0);
    fx[i] = q[0];
    fy[i] = q[1];
  }
}

/** The moved frame (x′ and y′ as arrows), with the moved grid for the current state. */
function drawFrame(view: View2D, m: ReadonlyMat3, pal: ScenePalette, alpha: number, gridToo: boolean): void {
  if (gridToo) {
    const g = withAlpha(pal.accent, 0.25);
    for (let c = -8; c <= 8; c++) {
      at(q, m, c, -8);
      at(q2, m, c, 8);
      view.line(q[0], q[1], q2[0], q2[1], g, 1);
      at(q, m, -8, c);
      at(q2, m, 8, c);
      view.line(q[0], q[1], q2[0], q2[1], g, 1);
    }
  }
  at(q, m, 0, 0);
  at(q2, m, 1, 0);
  at(q3, m, 0, 1);
  view.arrow(q[0], q[1], q2[0], q2[1], withAlpha(pal.accent2, alpha), 3, 12);
  view.arrow(q[0], q[1], q3[0], q3[1], withAlpha(pal.good, alpha), 3, 12);
}

/** The plane with the F after every step up to the current one (earlier ones as faint ghosts). */
function figure(current: () => mat3): ComposeFigure<View> {
  let vm: View | null = null;
  const drawScene = (view: View2D, pal: ScenePalette): void => {
    const b = vm?.fig ?? { xmin: -5, xmax: 5, ymin: -4, ymax: 4 };
    view.fit(b.xmin, b.xmax, b.ymin, b.ymax);
    view.clear(pal.bg);
    view.grid(1, withAlpha(pal.line, 0.6), pal.muted, 1);
    if (vm === null) return;
    const axes = vm.read === 'axes';
    for (let i = 0; i <= vm.cur; i++) {
      const s = vm.steps[i];
      if (s === undefined) continue;
      const now = i === vm.cur;
      const m = now ? current() : s.product;
      if (axes) drawFrame(view, m, pal, now ? 1 : 0.35, now);
      transformF(m);
      if (now) {
        view.fillPolygon(fx, fy, NF, pal.accent);
        view.outline(fx, fy, NF, pal.fg, 2);
      } else {
        view.fillPolygon(fx, fy, NF, withAlpha(pal.muted, 0.15));
        view.outline(fx, fy, NF, withAlpha(pal.muted, 0.6), 1.5);
      }
    }
  };
  /** The number of factors of each shown state, beside the image of the F's top-left corner. */
  const ghostLabels = (c: CanvasRenderingContext2D, view: View2D, pal: ScenePalette, dpr: number): void => {
    if (vm === null) return;
    c.save();
    c.font = `bold ${Math.round(13 * dpr * pal.fontScale)}px system-ui, sans-serif`;
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    const placed: Array<[number, number]> = [];
    // The current state first, so a ghost at the same place gives way to it.
    for (let i = vm.cur; i >= 0; i--) {
      const s = vm.steps[i];
      if (s === undefined) continue;
      at(q, s.product, -0.25, 2.25);
      const px = view.px(q[0]);
      const py = view.py(q[1]);
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      if (placed.some(([qx, qy]) => Math.hypot(qx - px, qy - py) < 16 * dpr)) continue;
      placed.push([px, py]);
      c.fillStyle = i === vm.cur ? pal.css.accent : pal.css.muted;
      c.fillText(String(s.count), px, py);
    }
    c.restore();
  };
  const scene = new SceneCanvas(msg.t('canvasLabel'), drawScene, {
    labels: (c, v, pal, dpr) => {
      axisLabels(c, v, pal, dpr, niceStep(v.scale, dpr));
      ghostLabels(c, v, pal, dpr);
    },
    png: () => 'composition-2d.png',
  });
  return {
    nodes: [scene.el],
    canvas: scene.canvas,
    show: (v) => (vm = v),
    draw: () => scene.render(),
    attach: () => scene.attach(),
    destroy: () => scene.destroy(),
  };
}

/** The sliders of one operation. */
function fields(op: Op, { edit, label: l, patch }: FieldIO<Op>): HTMLElement[] {
  switch (op.k) {
    case 'T':
    case 'S': {
      const keys = op.k === 'T' ? (['f_tx', 'f_ty'] as const) : (['f_sx', 'f_sy'] as const);
      return coordSliders(['x', 'y'] as const, keys.map(l), LIMITS[op.k], op, patch);
    }
    case 'R':
      return [new SliderField(l('f_deg'), ...LIMITS.R, 1, op.deg, (v) => edit({ k: 'R', deg: v })).el];
    case 'H': {
      const dir = op.dir;
      return [new SliderField(l('f_n'), ...LIMITS.H, 0.1, op.n, (v) => edit({ k: 'H', dir, n: v })).el];
    }
    case 'M':
      return [];
  }
}

export const transformCompose = defineComposeWidget({
  shell,
  bodyClass: 'widget-body tf-widget',
  fields,
  // The summary's 2×3 shear: the product panel shows the full 3×3 matrix of Hx and Hy.
  stackNotes: () => [watchOut(msg.t('shearWatch'))],
  figure,
});
