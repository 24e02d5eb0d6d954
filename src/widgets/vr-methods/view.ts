// The "viewing methods" widget: the two rendered eye images, what the display shows with each method (an
// anaglyph mixed in software, interleaved rows, the shutter's current frame, two screens, side by side) and
// what each eye receives through its glass, with the ghost per eye and the shutter's timeline.
import { Framebuffer, packRGBA } from '../../render/framebuffer';
import { present } from '../../render/present';
import {
  anaglyphInto,
  eyeRowsInto,
  filterInto,
  interleaveRowsInto,
  mixInto,
  renderEyePair,
} from '../../render/stereo';
import { canvasFont, SOFTWARE_FRAME, type Frame } from '../../render/surface';
import { fmt } from '../../services/i18n';
import { twoColumns } from '../kit/columns';
import { h } from '../kit/dom';
import { Formula } from '../kit/formula';
import { defineModelWidget, type ViewIO, type WidgetView } from '../kit/runtime';
import { Stepper } from '../kit/stepper';
import { DataTable } from '../kit/table';
import { controlsWithReset, pictureSurface, panel } from '../kit/vr';
import { msg } from './messages';
import {
  FRAMES,
  model,
  params,
  stereoParams,
  type Action,
  type ShutterFrame,
  type State,
  type View,
} from './model';
import '../kit/vr.css';
import './style.css';

type IO = ViewIO<State, Action>;
type Key = Parameters<typeof msg.t>[0];

const GAP = 8;
const LABEL = 20;
const ASPECT = 16 / 9;
const BLACK = packRGBA(0, 0, 0);

/** The framebuffers of one layout size (made again only when the canvas size changes). */
class Buffers {
  readonly L: Framebuffer;
  readonly R: Framebuffer;
  readonly D: Framebuffer;
  readonly EL: Framebuffer;
  readonly ER: Framebuffer;
  readonly GL: Framebuffer;
  readonly GR: Framebuffer;
  constructor(
    readonly w: number,
    readonly h: number,
  ) {
    const make = (): Framebuffer => new Framebuffer(w, h);
    this.L = make();
    this.R = make();
    this.D = make();
    this.EL = make();
    this.ER = make();
    this.GL = make();
    this.GR = make();
  }
}

const dark = (fb: Framebuffer): void => fb.clear(BLACK);

function label(f: Frame, text: string, x: number, y: number): void {
  f.ctx.fillStyle = f.palette.fg;
  f.ctx.font = canvasFont(f.palette, 13, '600');
  f.ctx.textBaseline = 'bottom';
  f.ctx.fillText(text, x, y - 4);
}

function timeline(f: Frame, v: View, y: number, cssW: number): void {
  const g = f.ctx;
  const w = cssW / FRAMES;
  const rows: Array<['left' | 'right', string]> = [
    ['left', msg.t('leftEye')],
    ['right', msg.t('rightEye')],
  ];
  g.font = canvasFont(f.palette, 12);
  g.textBaseline = 'middle';
  v.frames.forEach((fr: ShutterFrame, k) => {
    const x = k * w;
    g.fillStyle = fr.eye === 'left' ? '#b3261e' : '#0b57d0';
    g.fillRect(x + 1, y, w - 2, 22);
    g.fillStyle = '#ffffff';
    g.fillText(`${k + 1}: ${fr.eye === 'left' ? 'L' : 'R'}`, x + 6, y + 11);
    rows.forEach(([eye], r) => {
      const open = fr.eye === eye;
      g.fillStyle = open ? f.palette.bg : '#202020';
      g.strokeStyle = f.palette.border;
      g.fillRect(x + 1, y + 26 + r * 22, w - 2, 20);
      g.strokeRect(x + 1, y + 26 + r * 22, w - 2, 20);
      g.fillStyle = open ? f.palette.fg : '#e0e0e0';
      g.fillText(
        `${eye === 'left' ? 'L' : 'R'}: ${open ? msg.t('open') : msg.t('closed')}`,
        x + 6,
        y + 36 + r * 22,
      );
    });
    g.fillStyle = f.palette.muted;
    g.fillText(`${fmt(fr.t0, 1)} ms`, x + 4, y + 80);
    if (k === v.frame) {
      g.strokeStyle = f.palette.accent;
      g.lineWidth = 3;
      g.strokeRect(x + 1, y - 2, w - 2, 72);
      g.lineWidth = 1;
    }
  });
}

/** What the display shows with the method (into D) and what each eye receives (EL, ER; the ghosts for an anaglyph). */
function compose(b: Buffers, v: View): void {
  const eyeImage = (eye: 'left' | 'right'): Framebuffer => (eye === 'left' ? b.L : b.R);
  switch (v.method) {
    case 'anaglyph':
      anaglyphInto(b.D, b.L, b.R, v.matrices);
      filterInto(b.EL, b.D, v.filters.left);
      filterInto(b.ER, b.D, v.filters.right);
      // The ghost: what of the other eye's image passes this eye's filter (F · M_other · other), × 4.
      mixInto(b.GL, b.R, v.matrices.right, null, null, v.filters.left, { gain: 4 });
      mixInto(b.GR, b.L, v.matrices.left, null, null, v.filters.right, { gain: 4 });
      break;
    case 'polarised':
      interleaveRowsInto(b.D, b.L, b.R);
      eyeRowsInto(b.EL, b.D, 'left');
      eyeRowsInto(b.ER, b.D, 'right');
      break;
    case 'shutter': {
      const open = v.shownEye;
      b.D.color.set(eyeImage(open).color);
      if (open === 'left') {
        b.EL.color.set(b.L.color);
        dark(b.ER);
      } else {
        b.ER.color.set(b.R.color);
        dark(b.EL);
      }
      break;
    }
    default:
      // Two screens (HMD) or two halves (side by side): each eye looks at the half with its own image.
      b.EL.color.set(b.L.color);
      b.ER.color.set(b.R.color);
  }
}

function figure(io: IO) {
  let shown: { v: View; s: State } | null = null;
  let bufs: Buffers | null = null;
  /** The eye pair is rendered again only when the cameras change. */
  let renderedIpd = Number.NaN;
  const surface = pictureSurface(
    msg.t('figureLabel', { method: '' }),
    'vr-methods',
    'stereo-methods.png',
    () => draw(),
  );
  const stepper = new Stepper(FRAMES, (k) => io.dispatch({ type: 'seek', to: k }));
  const steps = h('div', {}, stepper.el);
  const el = h('div', { class: 'widget-figure vr-figure' }, surface.el, steps);

  function draw(): void {
    if (shown === null) return;
    const { v, s } = shown;
    const cssW = Math.max(280, surface.width(480));
    const col = (cssW - GAP) / 2;
    const ih = Math.round(col / ASPECT);
    const extra = v.method === 'anaglyph' ? LABEL + ih + GAP : v.method === 'shutter' ? LABEL + 92 : 0;
    const cssH = 3 * (LABEL + ih + GAP) + extra;
    const f = surface.frame(cssW, cssH, { ...SOFTWARE_FRAME, style: 'none' });
    if (f === null) return;
    const sx = f.fit.sx;
    const sy = f.fit.sy;
    const W = Math.max(1, Math.floor(col * sx));
    const H = Math.max(1, Math.floor(ih * sy));
    if (bufs === null || bufs.w !== W || bufs.h !== H) {
      bufs = new Buffers(W, H);
      renderedIpd = Number.NaN;
    }
    const b = bufs;
    if (renderedIpd !== s.ipd) {
      renderEyePair(b.L, b.R, stereoParams(s));
      renderedIpd = s.ipd;
    }
    const g = f.ctx;
    g.clearRect(0, 0, cssW, cssH);
    const xRight = col + GAP;
    const xMid = (cssW - col) / 2;
    const row = (k: number): number => k * (LABEL + ih + GAP) + LABEL;
    const put = (fb: Framebuffer, x: number, y: number): string => {
      const dx = Math.round(x * sx);
      const dy = Math.round(y * sy);
      present(g, fb, dx, dy);
      return `${dx},${dy},${fb.width},${fb.height}`;
    };
    // Row 1: the renders.
    label(f, msg.t('sources'), 0, row(0));
    const regions: Record<string, string> = {};
    regions.left = put(b.L, 0, row(0));
    regions.right = put(b.R, xRight, row(0));
    // Row 2: the display; row 3: what each eye receives.
    label(f, msg.t('displayShows'), 0, row(1));
    const eyeImage = (eye: 'left' | 'right'): Framebuffer => (eye === 'left' ? b.L : b.R);
    compose(b, v);
    if (v.wide) {
      regions.display = put(eyeImage(v.halves[0]), 0, row(1));
      regions.display2 = put(eyeImage(v.halves[1]), xRight, row(1));
    } else regions.display = put(b.D, xMid, row(1));
    label(f, msg.t('receives'), 0, row(2));
    regions.eyeLeft = put(b.EL, 0, row(2));
    regions.eyeRight = put(b.ER, xRight, row(2));
    if (v.method === 'anaglyph') {
      label(f, msg.t('ghosts'), 0, row(3));
      put(b.GL, 0, row(3));
      put(b.GR, xRight, row(3));
    } else if (v.method === 'shutter') {
      label(f, msg.t('timeline'), 0, row(3));
      timeline(f, v, row(3), cssW);
    }
    // Where each picture is, in device pixels (what the e2e tests read back).
    const d = surface.canvas.dataset;
    for (const [k, r] of Object.entries(regions)) d[k] = r;
    if (!v.wide) delete d.display2;
  }

  return {
    el,
    render(v: View, s: State) {
      shown = { v, s };
      surface.canvas.setAttribute(
        'aria-label',
        msg.t('figureLabel', { method: msg.t(`method.${s.method}`) }),
      );
      steps.hidden = s.method !== 'shutter';
      stepper.setCount(FRAMES, v.frame);
      draw();
    },
    fail() {
      shown = null;
    },
    destroy() {
      stepper.destroy();
      surface.destroy();
    },
  };
}

function side(io: IO) {
  const { controls, el: controlsEl } = controlsWithReset(params, io, (k) => msg.t(k as Key), 'keyed');
  const explain = h('p', { class: 'vr-explain' });
  const mix = new Formula('', true, msg.t('mixTitle'));
  const filt = new Formula('', true, msg.t('filtersTitle'));
  const cross = h('p', {});
  const dubois = h('p', { class: 'hint' }, msg.t('duboisNote'));
  const anaglyphPanel = panel(
    msg.t('mixTitle'),
    mix.el,
    h('h3', {}, msg.t('filtersTitle')),
    filt.el,
    cross,
    dubois,
  );
  const frames = new DataTable<ShutterFrame>(
    [
      { header: () => msg.t('frameCol'), cell: (r) => String(r.k + 1), numeric: true },
      { header: () => msg.t('eyeCol'), cell: (r) => msg.t(r.eye === 'left' ? 'leftEye' : 'rightEye') },
      { header: () => msg.t('fromCol'), cell: (r) => fmt(r.t0, 2), numeric: true },
      { header: () => msg.t('toCol'), cell: (r) => fmt(r.t1, 2), numeric: true },
    ],
    msg.t('framesTitle'),
  );
  const shutterPanel = panel(msg.t('framesTitle'), frames.el);
  const el = h(
    'div',
    { class: 'widget-side' },
    controlsEl,
    explain,
    anaglyphPanel,
    shutterPanel,
    h('p', { class: 'note' }, msg.t('lecture')),
  );
  return {
    el,
    render(v: View, s: State) {
      controls.set(s);
      explain.textContent = v.explain;
      anaglyphPanel.hidden = v.method !== 'anaglyph';
      shutterPanel.hidden = v.method !== 'shutter';
      mix.set(v.texMix);
      filt.set(v.texFilters);
      cross.textContent = msg.t('crosstalk', {
        l: fmt(100 * v.crosstalk.left, 1),
        r: fmt(100 * v.crosstalk.right, 1),
      });
      dubois.hidden = s.kind !== 'dubois';
      frames.render(v.frames, v.frame);
    },
    fail(s: State) {
      controls.set(s);
    },
  };
}

function view(host: HTMLElement, io: IO): WidgetView<State, View> {
  return twoColumns(host, figure(io), side(io), (v) => v.say);
}

export const vrMethods = defineModelWidget({ model, liveLabel: () => msg.t('displayShows'), view });
