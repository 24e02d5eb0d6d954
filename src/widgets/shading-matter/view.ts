// The "light meeting matter" widget: a ray hitting a slab and what becomes of it, the same scene lit locally
// (Phong) and globally (ray tracing), and one sphere shaded with normalised and with raw vectors.
import { fmt } from '../../services/i18n';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { Plot2D } from '../kit/plot2d';
import { SphereFigure } from '../kit/spherefigure';
import { twoColumns } from '../kit/columns';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { DEFAULT_OPTIONS, RayTracer } from '../../render/raytracer';
import { classicScene } from '../../render/rtscenes';
import { renderNormaliseSphere } from '../../render/spheres';
import '../kit/shading.css';
import { msg } from './messages';
import { model, params, PRESET_NAMES, presetOf, type Action, type Params, type View } from './model';

type IO = ViewIO<Params, Action>;
type Key = Parameters<typeof msg.t>[0];
type P2 = [number, number];

const SLAB = 2;
const RAY = 3.2;
const IMG = 200;
const SPHERE = 150;
const ALBEDO = { r: 0.9, g: 0.5, b: 0.2 };

const width = (share: number): number => 1 + 7 * share;
const pct = (x: number): string => `${fmt(x * 100, 0)} %`;

/** The cross-section: surface, slab, the incoming ray and each share as a ray (width ∝ share) with its label. */
function drawCross(pl: Plot2D, v: View): void {
  pl.polygon(
    [
      [-4.5, 0],
      [4.5, 0],
      [4.5, -SLAB],
      [-4.5, -SLAB],
    ],
    'muted',
    true,
  );
  pl.line([0, 0], [0, 1.4], 'muted', 1, true);
  pl.text([0, 1.3], 'n', 'fg');
  const [ix, iy] = v.incoming;
  const from: P2 = [-ix * RAY, -iy * RAY];
  pl.line(from, [0, 0], 'accent2', width(1));
  const { reflected, scattered, transmitted, absorbed } = v.shares;
  if (reflected > 0) {
    const to: P2 = [v.reflectedDir[0] * RAY, v.reflectedDir[1] * RAY];
    pl.line([0, 0], to, 'accent', width(reflected));
    pl.text(to, msg.t('lReflected', { p: pct(reflected) }), 'fg');
  }
  if (scattered > 0) {
    // Lambert's lobe: the radiant intensity falls with cos φ from the normal.
    for (let deg = -80; deg <= 80; deg += 20) {
      const a = (deg * Math.PI) / 180;
      const len = 2.4 * Math.cos(a);
      pl.line([0, 0], [Math.sin(a) * len, Math.cos(a) * len], 'good', width(scattered / 3));
    }
    // Just above the surface on the side away from the light, where no other ray runs.
    pl.text([v.incoming[0] >= 0 ? 1.6 : -4.4, 0.15], msg.t('lScattered', { p: pct(scattered) }), 'fg');
  }
  const t = v.refractedDir;
  if (transmitted > 0 && t !== null) {
    // Refracted at the top, straight through the slab, out at the bottom parallel to the incoming ray.
    const k = SLAB / Math.max(1e-6, -t[1]);
    const exit: P2 = [t[0] * k, -SLAB];
    pl.line([0, 0], exit, 'accent2', width(transmitted));
    const out: P2 = [exit[0] + ix * 0.9, exit[1] + iy * 0.9];
    pl.line(exit, out, 'accent2', width(transmitted));
    // Inside the slab beside the exit point (below it the canvas ends).
    pl.text([exit[0] + 0.1, -SLAB + 0.3], msg.t('lTransmitted', { p: pct(transmitted) }), 'fg');
  }
  // On the side away from the exit point.
  pl.text([ix >= 0 ? -4.3 : 1.6, -SLAB + 0.3], msg.t('lAbsorbed', { p: pct(absorbed) }), 'fg');
}

/** The same scene traced locally and globally, once (the pictures do not depend on the parameters). */
function traceBoth(local: SphereFigure, global: SphereFigure): void {
  const scene = classicScene(0, false);
  const base = { ...DEFAULT_OPTIONS, accel: 'brute' as const, packets: false };
  const opts = [
    { ...base, shadows: false, reflection: false, refraction: false, maxDepth: 0 },
    { ...base, maxDepth: 4 },
  ];
  [local, global].forEach((f, i) => {
    const rt = new RayTracer(scene, opts[i] ?? base);
    rt.renderRows(IMG, IMG, 0, IMG, f.fb.bytes);
    f.present();
  });
}

/** The cross-section with the light's handle, and the local/global pair: the figure column. */
function figure(io: IO) {
  const cross = new Plot2D(
    msg.t('crossLabel'),
    msg.t('handleHelp'),
    -4.5,
    4.5,
    -2.6,
    3.4,
    'light-matter.png',
  );
  cross.onHandleMove = (_id, x, y) => io.dispatch({ type: 'light', x, y });
  const local = new SphereFigure(IMG, msg.t('localLabel'), msg.t('local'), 'sm-image', 'local.png');
  const global = new SphereFigure(IMG, msg.t('globalLabel'), msg.t('global'), 'sm-image', 'global.png');
  const note = h('p', { class: 'note', hidden: true }, msg.t('noImage'));
  try {
    traceBoth(local, global);
  } catch {
    note.hidden = false;
  }
  const el = h(
    'div',
    { class: 'widget-figure' },
    h('figure', { class: 'view3d-figure' }, cross.el, h('figcaption', {}, msg.t('cross'))),
    h('p', { class: 'hint' }, msg.t('handleHelp')),
    h('div', { class: 'sf-row' }, local.el, global.el),
    note,
    h('p', { class: 'note' }, msg.t('localText')),
    h('p', { class: 'note' }, msg.t('globalText')),
  );
  function handle(s: Params): void {
    const a = (s.angle * Math.PI) / 180;
    const label = msg.t('handle', { a: s.angle });
    cross.setHandles([
      { id: 'light', x: -Math.sin(a) * RAY, y: Math.cos(a) * RAY, label, ink: 'accent2', step: 0.1 },
    ]);
  }
  function render(v: View, s: Params): void {
    handle(s);
    cross.draw = (pl) => drawCross(pl, v);
    cross.redraw();
  }
  function fail(s: Params): void {
    handle(s);
    cross.draw = () => {};
    cross.redraw();
  }
  return { el, render, fail, destroy: () => cross.destroy() };
}

const pick = <K extends keyof typeof params>(...keys: K[]): Pick<typeof params, K> =>
  Object.fromEntries(keys.map((k) => [k, params[k]])) as Pick<typeof params, K>;

/** The shares' fields and presets with their formulas, then the normalise panel: the side column. */
function side(io: IO) {
  const set = (key: string, value: unknown): void =>
    io.dispatch({ type: 'set', key: key as keyof Params, value: Number(value) });
  const matter = new ParamControls(
    pick('angle', 'refl', 'scat', 'trans', 'ior'),
    (k) => msg.t(k as Key),
    io.state(),
    set,
  );
  const scale = new ParamControls(pick('radius', 'dist'), (k) => msg.t(k as Key), io.state(), set);
  const buttons = PRESET_NAMES.map((name) =>
    h('button', { type: 'button', 'data-preset': name, 'aria-pressed': 'false' }, msg.t(name)),
  );
  buttons.forEach((b, i) =>
    b.addEventListener('click', () => io.dispatch({ type: 'preset', name: PRESET_NAMES[i] ?? 'mirror' })),
  );
  const energy = new Formula('', true, msg.t('energy'));
  const snell = new Formula('', true, msg.t('snell'));
  const norm = new Formula('', true, msg.t('normalise'));
  const ok = new SphereFigure(SPHERE, msg.t('okLabel'), msg.t('ok'), 'sm-sphere', 'normalised.png');
  const raw = new SphereFigure(SPHERE, msg.t('rawLabel'), msg.t('raw'), 'sm-sphere', 'raw.png');
  const clipped = h('p', { class: 'status', 'data-clipped': '' });
  const panel = (title: Key, ...body: (HTMLElement | string)[]): HTMLElement =>
    h('section', { class: 'panel', 'aria-label': msg.t(title) }, h('h3', {}, msg.t(title)), ...body);
  const el = h(
    'div',
    { class: 'widget-side' },
    h('div', { class: 'button-row', role: 'group', 'aria-label': msg.t('presets') }, ...buttons),
    matter.el,
    panel('energy', energy.el),
    panel('snell', snell.el),
    panel(
      'normalise',
      scale.el,
      h('div', { class: 'sf-row' }, ok.el, raw.el),
      clipped,
      norm.el,
      h('p', { class: 'note' }, msg.t('normaliseText')),
    ),
  );
  function render(v: View, s: Params): void {
    matter.set(s);
    scale.set(s);
    const current = presetOf(s);
    buttons.forEach((b, i) => b.setAttribute('aria-pressed', String(PRESET_NAMES[i] === current)));
    energy.set(v.texEnergy);
    snell.set(v.texSnell);
    norm.set(v.texNormalise);
    renderNormaliseSphere(ok.fb, s.radius, v.light, true, ALBEDO);
    ok.present();
    const over = renderNormaliseSphere(raw.fb, s.radius, v.light, false, ALBEDO);
    raw.present();
    clipped.textContent = msg.t('clipped', { p: pct(over) });
  }
  function fail(s: Params): void {
    matter.set(s);
    scale.set(s);
  }
  return { el, render, fail };
}

function view(host: HTMLElement, io: IO): WidgetView<Params, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const shadingMatter = defineModelWidget({ model, liveLabel: () => msg.t('crossLabel'), view });
