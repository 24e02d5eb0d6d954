// The "three terms on a sphere" widget: ambient, diffuse, specular and their sum side by side, the light draggable.
import { fmt } from '../../services/i18n';
import { renderPhongSphere, sphereToPixel, type PhongTerm } from '../../render/spheres';
import { ColourField } from '../kit/colourfield';
import { ParamControls } from '../kit/controls';
import { h, uid } from '../kit/dom';
import { DragHandle } from '../../render/surface';
import { Formula, texNum } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea, watchOut } from '../kit/message';
import { brightestPixel, SphereFigure } from '../kit/spherefigure';
import { setAttrs, svg } from '../kit/svg';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  EXTENT,
  highlightNormal,
  lightOf,
  materialOf,
  params,
  reduce,
  type Action,
  type Params,
} from './model';

const SIZE = 200;
const VIEW = { extent: EXTENT };
const TERMS: readonly PhongTerm[] = ['ambient', 'diffuse', 'specular', 'sum'];

/** The light's marker: a bulb with rays (point) or an arrow pointing at the sphere (directional). */
function lightMarker(): {
  g: SVGGElement;
  set: (kind: 'point' | 'directional', x: number, y: number, behind: boolean) => void;
} {
  const bulb = svg('circle', { r: 9, class: 'ps-bulb' });
  const rays = svg('path', { class: 'ps-rays' });
  const shaft = svg('line', { class: 'ps-ray-dir' });
  const head = svg('polygon', { class: 'ps-ray-head' });
  const g = svg('g', {}, rays, bulb, shaft, head);
  return {
    g,
    set(kind, x, y, behind) {
      g.classList.toggle('ps-behind', behind);
      const point = kind === 'point';
      bulb.classList.toggle('ps-hidden', !point);
      rays.classList.toggle('ps-hidden', !point);
      shaft.classList.toggle('ps-hidden', point);
      head.classList.toggle('ps-hidden', point);
      setAttrs(bulb, { cx: x, cy: y });
      let d = '';
      for (let k = 0; k < 8; k++) {
        const t = (k * Math.PI) / 4;
        d += `M${(x + 12 * Math.cos(t)).toFixed(1)} ${(y + 12 * Math.sin(t)).toFixed(1)}L${(x + 17 * Math.cos(t)).toFixed(1)} ${(y + 17 * Math.sin(t)).toFixed(1)}`;
      }
      setAttrs(rays, { d });
      // Directional: an arrow from the handle towards the sphere's centre.
      const cx = SIZE / 2;
      const cy = SIZE / 2;
      const dx = cx - x;
      const dy = cy - y;
      const len = Math.hypot(dx, dy);
      const ux = len > 1 ? dx / len : 0;
      const uy = len > 1 ? dy / len : 1;
      const ex = x + ux * 30;
      const ey = y + uy * 30;
      setAttrs(shaft, { x1: x, y1: y, x2: ex - ux * 8, y2: ey - uy * 8 });
      setAttrs(head, {
        points: `${ex},${ey} ${ex - ux * 10 - uy * 6},${ey - uy * 10 + ux * 6} ${ex - ux * 10 + uy * 6},${ey - uy * 10 - ux * 6}`,
      });
    },
  };
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('highlight'));
  const helpId = uid('help');

  const figures = TERMS.map((t) => new SphereFigure(SIZE, msg.t(t), msg.t(t), `ps-${t}`));
  const markers = figures.map((f) => {
    const m = lightMarker();
    f.overlay.append(m.g);
    return m;
  });
  const predicted = svg('path', { class: 'ps-predicted' });
  figures[2]?.overlay.append(predicted);
  const brightRing = svg('circle', { r: 6, class: 'ps-bright' });
  figures[3]?.overlay.append(brightRing);
  const sumFig = figures[3];
  if (sumFig === undefined) throw new Error('no sum figure');
  const handle = new DragHandle(sumFig.stage, {
    label: '',
    describedBy: helpId,
    onDrag: (fx, fy) => dispatch({ type: 'moveLight', x: (fx * 2 - 1) * EXTENT, y: (1 - fy * 2) * EXTENT }),
    onKey: (dx, dy, big) =>
      dispatch({ type: 'nudge', dx: dx * (big ? 0.25 : 0.05), dy: dy * (big ? 0.25 : 0.05) }),
  });

  const facts = { bright: h('dd'), predicted: h('dd') };
  const formula = new Formula('', true, msg.t('setup'));
  const kindNote = h('p', { class: 'note' });
  const colourFields = (['ka', 'kd', 'ks'] as const).map((k) => ({
    key: k,
    field: new ColourField(msg.t(k), p[k], (c) => dispatch({ type: 'set', p: { [k]: c } })),
  }));
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => dispatch({ type: 'set', p: { [key]: key === 'kind' ? value : Number(value) } }),
    (_k, c) => msg.t(c === 'point' ? 'k_point' : 'k_directional'),
  );
  const resetBtn = h('button', { type: 'button', class: 'secondary' }, msg.t('resetAll'));
  resetBtn.addEventListener('click', () => dispatch({ type: 'reset' }));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h('div', { class: 'sf-row' }, ...figures.map((f) => f.el)),
        h('p', { class: 'hint', id: helpId }, msg.t('handleHelp')),
        h(
          'dl',
          { class: 'facts' },
          h('dt', {}, msg.t('highlight')),
          facts.bright,
          h('dt', {}, msg.t('predicted')),
          facts.predicted,
        ),
        formula.el,
        kindNote,
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('div', { class: 'controls' }, ...colourFields.map((c) => c.field.el)),
        h('div', { class: 'button-row' }, resetBtn),
        h('p', { class: 'note' }, msg.t('setupText')),
        watchOut(msg.t('watchAmbient')),
        h('p', { class: 'note' }, msg.t('presenter')),
      ),
    ),
    message.el,
    live.el,
  );

  function dispatch(a: Action): void {
    const next = reduce(p, a);
    for (const key of Object.keys(params) as (keyof Params)[]) {
      (next as Record<string, unknown>)[key] = params[key].coerce(next[key] as never);
    }
    p = next;
    ctx.setParams(p);
    controls.set(p);
    for (const c of colourFields) c.field.set(p[c.key]);
    draw();
  }

  function draw(): void {
    const light = lightOf(p);
    const kind = msg.t(p.kind === 'point' ? 'k_point' : 'k_directional');
    const ok = message.guard(() => {
      const mat = materialOf(p);
      figures.forEach((f, i) => {
        renderPhongSphere(f.fb, VIEW, light, mat, TERMS[i] ?? 'sum', 0);
        f.present();
      });
      return true;
    });
    if (ok !== true) {
      // Nothing half-drawn stays on screen after bad input.
      for (const f of figures) {
        f.fb.clear(0);
        f.present();
      }
      return;
    }
    const fb = sumFig?.fb;
    if (fb === undefined) return;
    const [mx, my] = sphereToPixel(fb, VIEW, p.lx, p.ly);
    markers.forEach((m) => m.set(p.kind, mx + 0.5, my + 0.5, p.lz < 0));
    handle.place((mx + 0.5) / SIZE, (my + 0.5) / SIZE);
    handle.setLabel(msg.t('lightHandle', { kind, x: fmt(p.lx, 2), y: fmt(p.ly, 2) }));
    figures.forEach((f, i) =>
      f.setLabel(
        msg.t('viewLabel', {
          term: msg.t(TERMS[i] ?? 'sum'),
          kind,
          x: fmt(p.lx, 2),
          y: fmt(p.ly, 2),
          z: fmt(p.lz, 2),
        }),
      ),
    );

    const b = brightestPixel(fb);
    const s = (2 * EXTENT) / SIZE;
    const bx = (b.col + 0.5 - SIZE / 2) * s;
    const by = (SIZE / 2 - (b.row + 0.5)) * s;
    setAttrs(brightRing, { cx: b.col + 0.5, cy: b.row + 0.5 });
    facts.bright.textContent =
      b.col < 0
        ? msg.t('none')
        : msg.t('highlightAt', { col: b.col, row: b.row, x: fmt(bx, 2), y: fmt(by, 2) });

    const hn = p.kind === 'directional' ? highlightNormal(p.lx, p.ly, p.lz) : undefined;
    if (hn !== undefined) {
      const [hx, hy] = sphereToPixel(fb, VIEW, hn[0], hn[1]);
      const cx = hx + 0.5;
      const cy = hy + 0.5;
      setAttrs(predicted, { d: `M${cx - 7} ${cy}L${cx + 7} ${cy}M${cx} ${cy - 7}L${cx} ${cy + 7}` });
      facts.predicted.textContent = `h = (${fmt(hn[0], 2)}, ${fmt(hn[1], 2)}, ${fmt(hn[2], 2)})`;
    } else {
      setAttrs(predicted, { d: 'M0 0' });
      facts.predicted.textContent = msg.t('none');
    }
    kindNote.textContent = msg.t(p.kind) + (p.lz < 0 ? ` ${msg.t('behindNote')}` : '');
    formula.set(
      p.kind === 'directional'
        ? `l = \\frac{(${texNum(p.lx, 2)},\\,${texNum(p.ly, 2)},\\,${texNum(p.lz, 2)})}{\\lVert\\cdot\\rVert},\\quad L = k_a I_a + k_d I \\max(0, n\\cdot l) + k_s I \\max(0, r\\cdot v)^{${p.ns}}`
        : `l(p) = \\frac{L_{pos} - p}{\\lVert L_{pos} - p\\rVert},\\ L_{pos} = (${texNum(p.lx, 2)},\\,${texNum(p.ly, 2)},\\,${texNum(p.lz, 2)}),\\quad n_s = ${p.ns}`,
    );
    live.say(
      msg.t('say', {
        kind,
        x: fmt(p.lx, 2),
        y: fmt(p.ly, 2),
        z: fmt(p.lz, 2),
        hx: fmt(bx, 2),
        hy: fmt(by, 2),
      }),
    );
  }

  const onTheme = (): void => draw();
  window.addEventListener('cgc-theme', onTheme);
  draw();
  return {
    step: (d) => dispatch({ type: 'orbit', deg: 30 * d }),
    reset: () => dispatch({ type: 'reset' }),
    destroy: () => {
      window.removeEventListener('cgc-theme', onTheme);
      live.destroy();
    },
  };
}

export const phongSphere = defineWidget({ params, mount });
