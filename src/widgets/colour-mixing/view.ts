// The "Additive vs subtractive mixing" widget: three light discs beside three ink discs, every overlap region read out.
import { fmt } from '../../services/i18n';
import { Framebuffer, packColor, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import { cssPixel } from '../../render/colourpics';
import { h } from '../kit/dom';
import { ParamControls } from '../kit/controls';
import { Formula } from '../kit/formula';
import { LiveRegion } from '../kit/live';
import { MessageArea } from '../kit/message';
import { savePngButton } from '../kit/savepng';
import { DataTable } from '../kit/table';
import { defineWidget, type WidgetContext, type WidgetInstance } from '../types';
import { msg } from './messages';
import {
  discLayout,
  maskAt,
  params,
  regionColour,
  regionPoints,
  regions,
  type Mode,
  type Params,
  type Region,
} from './model';

const SIZE = 300;
// One palette entry per mask (0 = background), rebuilt on every change; the pixel loop only looks up.
const palette = new Uint32Array(8);

const CORNER_NAMES = ['black', 'red', 'green', 'yellow', 'blue', 'magenta', 'cyan', 'white'] as const;

function resultName(r: Region): string {
  const [a, b, c] = r.rgb8;
  const corner = [a, b, c].every((v) => v === 0 || v === 255);
  if (!corner) return msg.t('n_mixed');
  const idx = (a === 255 ? 1 : 0) + (b === 255 ? 2 : 0) + (c === 255 ? 4 : 0);
  return msg.t(`n_${CORNER_NAMES[idx] ?? 'black'}`);
}

function regionName(mode: Mode, mask: number): string {
  const k = `${mode === 'additive' ? 'r' : 's'}${mask}` as Parameters<typeof msg.t>[0];
  return msg.t(k);
}

function mount(host: HTMLElement, ctx: WidgetContext<typeof params>): WidgetInstance {
  let p: Params = { ...ctx.values };
  const message = new MessageArea();
  const live = new LiveRegion(msg.t('colName'));
  const fbs = { additive: new Framebuffer(SIZE, SIZE), subtractive: new Framebuffer(SIZE, SIZE) };
  const canvases = {
    additive: h('canvas', {
      class: 'colour-canvas mix-canvas',
      width: SIZE,
      height: SIZE,
      role: 'img',
      'aria-label': msg.t('addLabel'),
      'data-mode': 'additive',
    }),
    subtractive: h('canvas', {
      class: 'colour-canvas mix-canvas',
      width: SIZE,
      height: SIZE,
      role: 'img',
      'aria-label': msg.t('subLabel'),
      'data-mode': 'subtractive',
    }),
  };
  const under = h('p', { class: 'live mix-under', 'aria-live': 'polite' });

  const set = (patch: Partial<Params>): void => {
    const next: Params = { ...p, ...patch };
    for (const k of Object.keys(params) as (keyof Params)[]) next[k] = params[k].coerce(next[k]);
    p = next;
    ctx.setParams(p);
    controls.set(p);
    draw();
  };
  const controls = new ParamControls(
    params,
    (k) => msg.t(k as Parameters<typeof msg.t>[0]),
    p,
    (key, value) => set({ [key]: Number(value) }),
  );
  const full = h('button', { type: 'button', class: 'secondary' }, msg.t('presetFull'));
  full.addEventListener('click', () => set({ lr: 1, lg: 1, lb: 1, ic: 1, im: 1, iy: 1 }));
  const half = h('button', { type: 'button', class: 'secondary' }, msg.t('presetHalf'));
  half.addEventListener('click', () => set({ lr: 0.5, lg: 0.5, lb: 0.5, ic: 0.5, im: 0.5, iy: 0.5 }));

  const makeTable = (mode: Mode): DataTable<Region> =>
    new DataTable<Region>(
      [
        { header: () => msg.t('colRegion'), cell: (r) => regionName(mode, r.mask) },
        { header: () => msg.t('colRgb'), cell: (r) => `(${r.rgb8.join(', ')})`, numeric: true },
        { header: () => msg.t('colHex'), cell: (r) => r.hex },
        { header: () => msg.t('colName'), cell: (r) => resultName(r) },
      ],
      msg.t(mode === 'additive' ? 'tableAdd' : 'tableSub'),
    );
  const tables = { additive: makeTable('additive'), subtractive: makeTable('subtractive') };
  const fAdd = new Formula('', true, msg.t('additive'));
  const fSub = new Formula('', true, msg.t('subtractive'));

  host.append(
    h(
      'div',
      { class: 'widget-body' },
      h(
        'div',
        { class: 'widget-figure' },
        h(
          'div',
          { class: 'colour-figure-grid' },
          h(
            'figure',
            {},
            canvases.additive,
            h('figcaption', {}, msg.t('additive')),
            savePngButton(canvases.additive, () => 'additive-mixing.png'),
          ),
          h('figure', {}, canvases.subtractive, h('figcaption', {}, msg.t('subtractive'))),
        ),
        under,
        h('p', { class: 'hint' }, msg.t('dragHelp')),
        h(
          'div',
          { class: 'colour-figure-grid' },
          h('div', {}, fAdd.el, h('p', { class: 'note' }, msg.t('explainAdd'))),
          h('div', {}, fSub.el, h('p', { class: 'note' }, msg.t('explainSub'))),
        ),
        h(
          'div',
          { class: 'button-row' },
          savePngButton(canvases.subtractive, () => 'subtractive-mixing.png'),
        ),
      ),
      h(
        'div',
        { class: 'widget-side' },
        controls.el,
        h('div', { class: 'button-row' }, full, half),
        tables.additive.el,
        tables.subtractive.el,
      ),
    ),
    message.el,
    live.el,
  );

  function drawMode(mode: Mode, bg: number): void {
    palette[0] = mode === 'additive' ? packRGBA(0, 0, 0) : packRGBA(255, 255, 255);
    for (let m = 1; m < 8; m++) {
      const c = regionColour(p, mode, m);
      palette[m] = packColor(c.r, c.g, c.b);
    }
    const fb = fbs[mode];
    const l = discLayout(SIZE, p.spread);
    const { color } = fb;
    // A thin frame in the page colour around the black/white ground keeps the picture's edge visible in both themes.
    for (let row = 0; row < SIZE; row++) {
      for (let x = 0; x < SIZE; x++) {
        const edge = row < 2 || x < 2 || row >= SIZE - 2 || x >= SIZE - 2;
        color[row * SIZE + x] = edge ? bg : (palette[maskAt(l, x + 0.5, row + 0.5)] ?? 0);
      }
    }
    const cv = canvases[mode];
    const c2d = cv.getContext('2d');
    if (c2d === null) return;
    present(c2d, fb);
    // Thin labels on the regions (text only; the picture itself is the framebuffer's).
    const pts = regionPoints(SIZE, p.spread);
    c2d.font = '600 13px system-ui, sans-serif';
    c2d.textAlign = 'center';
    c2d.textBaseline = 'middle';
    for (const [m, [x, y]] of pts) {
      const c = regionColour(p, mode, m);
      const lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
      c2d.fillStyle = lum > 0.5 ? '#000' : '#fff';
      // Above the region's point, so the pixel at the point itself stays the region's colour.
      c2d.fillText(regionName(mode, m), x, y - 10);
      cv.dataset[`p${m}`] = `${Math.round(x)},${Math.round(y)}`;
    }
  }

  function draw(): void {
    const bg = cssPixel('--border', packRGBA(128, 128, 128));
    message.guard(() => {
      drawMode('additive', bg);
      drawMode('subtractive', bg);
      const ra = regions(p, 'additive');
      const rs = regions(p, 'subtractive');
      tables.additive.render(ra);
      tables.subtractive.render(rs);
      const n = (v: number): string => fmt(v, 2);
      fAdd.set(
        `\\text{RGB}_{R+G+B}=(${n(p.lr)},\\,0,\\,0)+(0,\\,${n(p.lg)},\\,0)+(0,\\,0,\\,${n(p.lb)})=(${n(p.lr)},\\,${n(p.lg)},\\,${n(p.lb)})`,
      );
      fSub.set(
        `\\text{RGB}_{C+M+Y}=(1,1,1)-(${n(p.ic)},\\,${n(p.im)},\\,${n(p.iy)})=(${n(1 - p.ic)},\\,${n(1 - p.im)},\\,${n(1 - p.iy)})`,
      );
      const all = (r: Region[]): string => {
        const last = r[r.length - 1];
        return last === undefined ? '' : `${resultName(last)} (${last.rgb8.join(', ')})`;
      };
      live.say(msg.t('say', { add: all(ra), sub: all(rs) }));
    });
  }

  // Pointer: a drag changes the spread by the pointer's distance from the centre; any move reads the colour.
  for (const mode of ['additive', 'subtractive'] as const) {
    const cv = canvases[mode];
    let dragging = false;
    const at = (e: PointerEvent): [number, number] => {
      const r = cv.getBoundingClientRect();
      return [((e.clientX - r.left) * SIZE) / r.width, ((e.clientY - r.top) * SIZE) / r.height];
    };
    const read = (x: number, y: number): void => {
      const m = maskAt(discLayout(SIZE, p.spread), x, y);
      const c =
        m === 0
          ? mode === 'additive'
            ? { r: 0, g: 0, b: 0 }
            : { r: 1, g: 1, b: 1 }
          : regionColour(p, mode, m);
      const reg = regions(p, mode).find((r) => r.mask === m);
      const rgb8 = reg?.rgb8 ?? [Math.round(c.r * 255), Math.round(c.g * 255), Math.round(c.b * 255)];
      under.textContent = msg.t('under', {
        mode: msg.t(mode === 'additive' ? 'modeAdd' : 'modeSub'),
        region: m === 0 ? msg.t('none') : regionName(mode, m),
        r: rgb8[0],
        g: rgb8[1],
        b: rgb8[2],
        hex: reg?.hex ?? (mode === 'additive' ? '#000000' : '#ffffff'),
      });
    };
    cv.addEventListener('pointerdown', (e) => {
      dragging = true;
      cv.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    cv.addEventListener('pointermove', (e) => {
      const [x, y] = at(e);
      if (dragging) {
        const l = discLayout(SIZE, p.spread);
        const d = Math.hypot(x - SIZE / 2, y - SIZE / 2);
        set({ spread: Math.round((d / l.r) * 100) / 100 });
      }
      read(x, y);
    });
    const end = (): void => {
      dragging = false;
    };
    cv.addEventListener('pointerup', end);
    cv.addEventListener('pointercancel', end);
  }

  const onTheme = (): void => draw();
  window.addEventListener('cgc-theme', onTheme);
  draw();
  // Presenter steps: the discs move apart and together in tenths.
  return {
    step: (d) => set({ spread: Math.round((p.spread + d * 0.1) * 100) / 100 }),
    reset: () => set({ spread: params.spread.default }),
    destroy: () => {
      window.removeEventListener('cgc-theme', onTheme);
      live.destroy();
    },
  };
}

export const colourMixing = defineWidget({ params, mount });
