// The "viewing methods" model: how the two eye images reach the eyes (red–cyan anaglyph with its matrices and
// the filters' leak, polarised row interleave, shutter frames in time, an HMD, side by side to free-view);
// derive gives what the display shows and what each eye receives, the crosstalk and the shutter's timeline.
import {
  ANAGLYPH_KINDS,
  anaglyphCrosstalk,
  anaglyphMatrices,
  degToRad,
  eyeFilter,
  type Mat3Rows,
  type StereoParams,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, custom, int, num, type ParamValues } from '../../services/params';
import { texMatrix, texNum } from '../../services/tex';
import { cycle, paramsModel } from '../kit/runtime';
import { reduceStepped, type StepAction } from '../kit/stepmodel';
import { msg } from './messages';

const METHODS = ['anaglyph', 'polarised', 'shutter', 'hmd', 'parallel', 'cross'] as const;
export type Method = (typeof METHODS)[number];

/** Frames on the shutter timeline (four per eye). */
export const FRAMES = 8;

export const params = {
  method: choice(METHODS, 'anaglyph', 'method'),
  kind: choice(ANAGLYPH_KINDS, 'colour', 'kind'),
  leak: num(0, 0, 0.3, 'leak', 0.01),
  hz: int(60, 24, 120, 'hz'),
  ipd: num(63, 0, 250, 'ipd', 1),
  // The shutter frame: stepped by the stepper, so a custom parameter (no slider of its own).
  f: custom<number, 'frame'>(0, 'frame', {
    parse(text) {
      if (!/^\d{1,2}$/.test(text)) return { ok: false, reason: 'not a frame number' };
      const v = Number(text);
      return v > FRAMES - 1 ? { ok: true, value: FRAMES - 1, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isInteger(v) && v >= 0 ? Math.min(v, FRAMES - 1) : 0),
  }),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action = StepAction<State>;

export const reduce = (s: State, a: Action): State => reduceStepped(params, 'f', s, a);

/** The cameras every method shows: parallel eyes with off-axis frusta, the screen at 2 m. */
export function stereoParams(s: State): StereoParams {
  return {
    ipd: s.ipd / 1000,
    convergence: 2,
    fovY: degToRad(50),
    aspect: 16 / 9,
    near: 0.1,
    far: 50,
    mode: 'off-axis',
  };
}

export interface ShutterFrame {
  k: number;
  eye: 'left' | 'right';
  /** Start and end on the display, milliseconds. */
  t0: number;
  t1: number;
}

export interface View {
  method: Method;
  /** Anaglyph: both matrices and each eye's filter. */
  matrices: { left: Mat3Rows; right: Mat3Rows };
  filters: { left: [number, number, number]; right: [number, number, number] };
  crosstalk: { left: number; right: number };
  texMix: string;
  texFilters: string;
  /** Shutter: the frames on the display, the current one, the display's refresh rate. */
  frames: ShutterFrame[];
  frame: number;
  displayHz: number;
  /** Which eye's image is on the display now (shutter), or which one the left half shows (side by side). */
  shownEye: 'left' | 'right';
  /** The display is two images wide (HMD, side by side). */
  wide: boolean;
  /** Which image each half of a wide display shows. */
  halves: ['left' | 'right', 'left' | 'right'];
  /** Rows of a 1080-row display each eye gets (polarised: every other one). */
  rowsPerEye: number;
  explain: string;
  say: string;
}

const rowsOf = (m: Mat3Rows): number[][] => [
  [m[0], m[1], m[2]],
  [m[3], m[4], m[5]],
  [m[6], m[7], m[8]],
];

export function derive(s: State): View {
  const matrices = anaglyphMatrices(s.kind);
  const filters = { left: eyeFilter('left', s.leak), right: eyeFilter('right', s.leak) };
  const crosstalk = {
    left: anaglyphCrosstalk(s.kind, 'left', s.leak),
    right: anaglyphCrosstalk(s.kind, 'right', s.leak),
  };
  const displayHz = 2 * s.hz;
  const period = 1000 / displayHz;
  const frames: ShutterFrame[] = Array.from({ length: FRAMES }, (_, k) => ({
    k,
    eye: k % 2 === 0 ? 'left' : 'right',
    t0: k * period,
    t1: (k + 1) * period,
  }));
  const frame = Math.min(FRAMES - 1, Math.max(0, s.f));
  const shownEye: 'left' | 'right' = frame % 2 === 0 ? 'left' : 'right';
  const wide = s.method === 'hmd' || s.method === 'parallel' || s.method === 'cross';
  const halves: ['left' | 'right', 'left' | 'right'] =
    s.method === 'cross' ? ['right', 'left'] : ['left', 'right'];
  const texMix = `c_{\\text{${msg.t('display')}}} = ${texMatrix(rowsOf(matrices.left), 4)} c_{\\mathrm{L}} + ${texMatrix(rowsOf(matrices.right), 4)} c_{\\mathrm{R}}`;
  const diag = (f: readonly number[]): string =>
    `\\operatorname{diag}(${f.map((x) => texNum(x, 2)).join(',\\,')})`;
  const texFilters = `F_{\\mathrm{L}} = ${diag(filters.left)},\\quad F_{\\mathrm{R}} = ${diag(filters.right)}`;
  const pct = (x: number): string => fmt(100 * x, 1);
  const explain =
    s.method === 'anaglyph'
      ? msg.t('explainAnaglyph', { l: pct(crosstalk.left), r: pct(crosstalk.right) })
      : s.method === 'polarised'
        ? msg.t('explainPolarised')
        : s.method === 'shutter'
          ? msg.t('explainShutter', { hz: s.hz, d: displayHz, ms: fmt(period, 2) })
          : s.method === 'hmd'
            ? msg.t('explainHmd')
            : s.method === 'parallel'
              ? msg.t('explainParallel')
              : msg.t('explainCross');
  const say =
    s.method === 'anaglyph'
      ? msg.t('sayAnaglyph', {
          kind: msg.t(`kind.${s.kind}`),
          l: pct(crosstalk.left),
          r: pct(crosstalk.right),
        })
      : s.method === 'shutter'
        ? msg.t('sayShutter', {
            k: frame + 1,
            n: FRAMES,
            eye: msg.t(shownEye === 'left' ? 'leftEye' : 'rightEye'),
            t0: fmt(frames[frame]?.t0 ?? 0, 1),
            t1: fmt(frames[frame]?.t1 ?? 0, 1),
            d: displayHz,
          })
        : msg.t('sayOther', { method: msg.t(`method.${s.method}`) });
  return {
    method: s.method,
    matrices,
    filters,
    crosstalk,
    texMix,
    texFilters,
    frames,
    frame,
    displayHz,
    shownEye,
    wide,
    halves,
    rowsPerEye: s.method === 'polarised' ? 540 : 1080,
    explain,
    say,
  };
}

export const model = paramsModel<typeof params, Action, View>({
  params,
  reduce,
  derive,
  presenter: {
    // → and ← go through the methods (in the shutter view they step through its frames first).
    step: (s, d) => {
      if (s.method === 'shutter' && s.f + d >= 0 && s.f + d < FRAMES) return { type: 'seek', to: s.f + d };
      return { type: 'set', values: { method: cycle(METHODS, s.method, d), f: 0 } };
    },
    reset: () => ({ type: 'reset' }),
  },
});
