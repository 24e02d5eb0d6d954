// The "depth cues" model: which cues are on (stereo parallax, motion parallax, aerial perspective, shading,
// relative size, shadows, focus), the head's sideways position (dragged, or swinging), the haze and the focus;
// derive gives the cameras (one, or both eyes), each ball's motion-parallax shift, haze share and blur, and the
// formulas with numbers.
import { mat4 } from 'gl-matrix';
import {
  aerialFactor,
  aerialPerspective,
  circleOfConfusion,
  cocAngle,
  degToRad,
  motionParallaxShift,
  stereoCamera,
  type StereoParams,
} from '../../core';
import { CUE_BALL, CUE_OBJECTS, CUE_SKY, type CueObjectId } from '../../render/cues';
import type { Camera } from '../../render/pipeline';
import { fmt } from '../../services/i18n';
import { bool, defaults, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  stereo: bool(false, 'stereo'),
  motion: bool(true, 'motion'),
  aerial: bool(true, 'aerial'),
  shading: bool(true, 'shading'),
  size: bool(true, 'size'),
  shadows: bool(true, 'shadows'),
  focus: bool(false, 'focus'),
  head: num(5, -20, 20, 'head', 0.5),
  beta: num(0.12, 0.01, 0.5, 'beta', 0.01),
  fd: num(3, 1, 12, 'fd', 0.1),
  aperture: num(60, 2, 150, 'aperture', 1),
} as const;

export type Params = ParamValues<typeof params>;
/** The link's values, whether the head swings, and where the swing has it now (cm). */
export type State = Params & { playing: boolean; osc: number };

export type Action =
  | { type: 'set'; values: Partial<Params> }
  /** The head dragged or moved by a key (cm). */
  | { type: 'head'; cm: number }
  | { type: 'play'; on: boolean }
  /** An animation frame of the swing, at time t (s). */
  | { type: 'tick'; t: number }
  | { type: 'reset' };

/** The cue switches in the order the summary lists them. */
export const CUES = ['stereo', 'motion', 'aerial', 'shading', 'size', 'shadows', 'focus'] as const;
export type Cue = (typeof CUES)[number];

export const FOV_Y = degToRad(50);
export const ASPECT = 16 / 9;
export const NEAR = 0.1;
export const FAR = 60;
/** The reference image the pixel numbers refer to: 1080 rows, focal length in pixels f = 540 / tan(25°). */
const IMAGE_H = 1080;
export const FOCAL_PX = IMAGE_H / 2 / Math.tan(FOV_Y / 2);
/** The swing: ±SWING_CM at SWING_HZ. */
export const SWING_CM = 10;
const SWING_HZ = 0.5;
const IPD = 0.063;
const SCREEN = 3;
/** An eye's pupil and focal length for the circle on the retina (metres). */
const PUPIL = 0.004;
const EYE_F = 0.017;

const coerce = (p: Params): Params => coerceParams(params, p);
const halfCm = (v: number): number => Math.round(v * 2) / 2;

function paramsOf(s: State): Params {
  const { playing: _playing, osc: _osc, ...p } = s;
  return p;
}

function same(a: State, b: State): boolean {
  return a.playing === b.playing && a.osc === b.osc && sameParams(params, paramsOf(a), paramsOf(b));
}

export function init(values: Params): State {
  return { ...coerce(values), playing: false, osc: 0 };
}

function next(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const p = coerce({ ...paramsOf(s), ...a.values });
      return { ...p, playing: s.playing && p.motion, osc: s.osc };
    }
    case 'head':
      // Taking hold of the head stops the swing.
      return { ...s, ...coerce({ ...paramsOf(s), head: halfCm(a.cm), motion: true }), playing: false };
    case 'play':
      // Pausing keeps the head where the swing had it (the link records that).
      return a.on
        ? { ...s, motion: true, playing: true }
        : { ...s, ...(s.playing ? coerce({ ...paramsOf(s), head: halfCm(s.osc) }) : {}), playing: false };
    case 'tick':
      if (!s.playing) return s;
      return { ...s, osc: Math.round(SWING_CM * Math.sin(2 * Math.PI * SWING_HZ * a.t) * 10) / 10 };
    case 'reset':
      return init(defaults(params));
  }
}

export function reduce(s: State, a: Action): State {
  const n = next(s, a);
  return same(n, s) ? s : n;
}

/** The head's sideways position the picture is rendered for (cm): 0 without motion parallax. */
export function headCm(s: State): number {
  if (!s.motion) return 0;
  return s.playing ? s.osc : s.head;
}

export interface BallRow {
  id: CueObjectId;
  distance: number;
  /** Motion-parallax shift against the head at h = 0 (px of the reference image). */
  shift: number;
  /** The share of sky colour (0 with the cue off). */
  haze: number;
  /** Blur diameter (px of the reference image), null with the focus cue off. */
  coc: number | null;
}

export interface View {
  cameras: Camera[];
  head: number;
  balls: BallRow[];
  /** Where the farthest ball's centre is in the world (for the picture's read-out). */
  texMotion: string;
  texAerial: string;
  texCoc: string;
  /** The thin-lens circle on the retina of an eye (pupil 4 mm) for the near ball. */
  texRetina: string;
  on: Cue[];
  say: string;
}

function cameras(s: State, h: number): Camera[] {
  const p: StereoParams = {
    ipd: s.stereo ? IPD : 0,
    convergence: SCREEN,
    fovY: FOV_Y,
    aspect: ASPECT,
    near: NEAR,
    far: FAR,
    mode: 'off-axis',
  };
  const move = mat4.fromTranslation(mat4.create(), [-h, 0, 0]);
  return (s.stereo ? (['left', 'right'] as const) : (['left'] as const)).map((eye) => {
    const c = stereoCamera(eye, p);
    return { view: mat4.multiply(c.view, c.view, move), projection: c.projection };
  });
}

const rgb = (c: readonly number[]): string => `(${c.map((v) => texNum(Math.round(v), 0)).join(',\\,')})`;

function formulas(s: State, h: number, near: BallRow, far: BallRow) {
  const f = texNum(FOCAL_PX, 0);
  const dx = (b: BallRow): string =>
    `\\Delta x_{\\text{${msg.t(b.id)}}} = -\\frac{${f}\\cdot ${texNum(h / 100, 3)}}{${texNum(b.distance, 0)}} = ${texNum(b.shift, 1)}\\,\\text{px}`;
  const texMotion = `\\begin{aligned} \\Delta x &= -\\frac{f\\,h}{Z} \\\\ ${dx(near).replace('=', '&=')} \\\\ ${dx(far).replace('=', '&=')} \\end{aligned}`;
  const t = aerialFactor(s.beta, far.distance);
  const mixed = aerialPerspective(CUE_BALL, CUE_SKY, s.beta, far.distance);
  const texAerial =
    `\\begin{aligned} t &= 1 - e^{-\\beta d} = 1 - e^{-${texNum(s.beta, 2)}\\cdot ${texNum(far.distance, 0)}} = ${texNum(t, 2)} \\\\ ` +
    `c' &= (1 - t)\\,c + t\\,c_{\\text{sky}} \\\\ ` +
    `&= ${texNum(1 - t, 2)}\\cdot ${rgb(CUE_BALL)} + ${texNum(t, 2)}\\cdot ${rgb(CUE_SKY)} \\\\ ` +
    `&= ${rgb(mixed)} \\end{aligned}`;
  const A = s.aperture / 1000;
  const cNear = FOCAL_PX * cocAngle(A, s.fd, near.distance);
  const texCoc = `c = f\\,A\\,\\Big|\\frac{1}{d} - \\frac{1}{d_f}\\Big| = ${f}\\cdot ${texNum(A, 3)}\\cdot\\Big|\\frac{1}{${texNum(near.distance, 0)}} - \\frac{1}{${texNum(s.fd, 1)}}\\Big| = ${texNum(cNear, 1)}\\,\\text{px}`;
  const retina = circleOfConfusion(PUPIL, EYE_F, s.fd, near.distance);
  const texRetina = `c_{\\text{retina}} = \\frac{A\\,f\\,|d - d_f|}{d\\,(d_f - f)} = \\frac{${texNum(PUPIL, 3)}\\cdot ${texNum(EYE_F, 3)}\\cdot ${texNum(Math.abs(near.distance - s.fd), 1)}}{${texNum(near.distance, 0)}\\cdot ${texNum(s.fd - EYE_F, 3)}} = ${texNum(retina * 1e6, 1)}\\,\\mu\\text{m}`;
  return { texMotion, texAerial, texCoc, texRetina };
}

function sayOf(s: State, v: Omit<View, 'say'>, near: BallRow, far: BallRow): string {
  const name = (c: Cue): string => msg.t(c);
  const off = CUES.filter((c) => !s[c]);
  const parts = [msg.t('cueList', { on: v.on.length === 0 ? msg.t('noCue') : v.on.map(name).join(', ') })];
  if (off.length > 0) parts.push(msg.t('cueListOff', { off: off.map(name).join(', ') }));
  if (s.motion && s.playing) {
    const amp = (b: BallRow): string =>
      fmt(Math.abs(motionParallaxShift(SWING_CM / 100, b.distance, FOCAL_PX)), 0);
    parts.push(msg.t('sayPlaying', { a: SWING_CM, n: amp(near), f: amp(far) }));
  } else if (s.motion) {
    parts.push(msg.t('sayMotion', { h: fmt(v.head, 1), n: fmt(near.shift, 1), f: fmt(far.shift, 1) }));
  }
  if (s.aerial) parts.push(msg.t('sayAerial', { t: fmt(100 * far.haze, 0) }));
  if (!s.size) parts.push(msg.t('saySize'));
  if (s.focus)
    parts.push(msg.t('sayFocus', { d: fmt(s.fd, 1), n: fmt(near.coc ?? 0, 1), f: fmt(far.coc ?? 0, 1) }));
  if (s.stereo) parts.push(msg.t('sayStereo'));
  return parts.join(' ');
}

export function derive(s: State): View {
  const head = headCm(s);
  const h = head / 100;
  const balls: BallRow[] = CUE_OBJECTS.map((o) => {
    const d = -o.z;
    return {
      id: o.id,
      distance: d,
      shift: motionParallaxShift(h, d, FOCAL_PX),
      haze: s.aerial ? aerialFactor(s.beta, d) : 0,
      coc: s.focus ? FOCAL_PX * cocAngle(s.aperture / 1000, s.fd, d) : null,
    };
  });
  const near = balls[0];
  const far = balls[balls.length - 1];
  if (near === undefined || far === undefined) throw new RangeError('the scene has no balls');
  const v = {
    cameras: cameras(s, h),
    head,
    balls,
    ...formulas(s, head, near, far),
    on: CUES.filter((c) => s[c]),
  };
  return { ...v, say: sayOf(s, v, near, far) };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init,
  reduce,
  toParams: paramsOf,
  derive,
  presenter: {
    // → switches the next cue of the summary's list on (off when all are on), ← the previous one off.
    step: (s, d) => {
      const c = d > 0 ? CUES.find((k) => !s[k]) : [...CUES].reverse().find((k) => s[k]);
      return c === undefined ? { type: 'reset' } : { type: 'set', values: { [c]: d > 0 } };
    },
    reset: () => ({ type: 'reset' }),
  },
};
