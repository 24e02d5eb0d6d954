// The "tracking and latency" model: a head turning back and forth, the motion-to-photon latency as the sum of
// tracking, rendering and display time, the image lagging by ω·latency, the hold of each frame (judder) and
// the two predictors; derive gives the error over time for all three with their peaks, and the sensors' facts.
import {
  angularLag,
  degToRad,
  headYaw,
  integrateTwice,
  latencyErrorTrace,
  motionToPhoton,
  predictYaw,
  PREDICTORS,
  radToDeg,
  shownYaw,
  type LatencySetup,
  type Predictor,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, custom, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { paramsModel } from '../kit/runtime';
import { reduceStepped, type StepAction } from '../kit/stepmodel';
import { msg } from './messages';

/** The time cursor: STEPS steps of STEP_MS over the plotted window. */
const STEP_MS = 25;
export const STEPS = 80;
export const DURATION = (STEPS * STEP_MS) / 1000;
const SAMPLES = 801;

export const params = {
  track: num(5, 0, 60, 'track', 1),
  render: num(17, 0, 60, 'render', 1),
  display: num(11, 0, 60, 'display', 1),
  amp: num(30, 5, 90, 'amp', 1),
  freq: num(0.5, 0.1, 2, 'freq', 0.05),
  fps: int(90, 10, 240, 'fps'),
  pred: choice(PREDICTORS, 'none', 'pred'),
  bias: num(0.05, 0, 0.5, 'bias', 0.01),
  k: custom<number, 'time'>(10, 'time', {
    parse(text) {
      if (!/^\d{1,3}$/.test(text)) return { ok: false, reason: 'not a step number' };
      const v = Number(text);
      return v > STEPS ? { ok: true, value: STEPS, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isInteger(v) && v >= 0 ? Math.min(v, STEPS) : 0),
  }),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action = StepAction<State>;

export const reduce = (s: State, a: Action): State => reduceStepped(params, 'k', s, a);

export interface Trace {
  predictor: Predictor;
  t: Float64Array;
  /** Error in degrees. */
  error: Float64Array;
  peak: number;
  peakAt: number;
}

export interface View {
  latencyMs: number;
  omegaPeak: number;
  /** ω_max · latency in degrees: the lag at the fastest moment of the turn. */
  lagPeak: number;
  traces: Trace[];
  /** The chosen predictor's trace. */
  chosen: Trace;
  /** At the cursor: time (s), head yaw, shown yaw, error (degrees), the sample the frame was rendered from. */
  now: {
    t: number;
    head: number;
    shown: number;
    error: number;
    sample: number;
    omega: number;
    alpha: number;
  };
  /** The accelerometer: position drift after 10 s from a constant bias, integrated and in closed form. */
  drift: { integrated: number; closed: number };
  texLatency: string;
  texLag: string;
  texPredict: string;
  say: string;
}

function setupOf(s: State, predictor: Predictor): LatencySetup {
  return {
    motion: { amplitude: degToRad(s.amp), frequency: s.freq },
    latency: motionToPhoton(s.track, s.render, s.display) / 1000,
    fps: s.fps,
    predictor,
  };
}

export function derive(s: State): View {
  const latencyMs = motionToPhoton(s.track, s.render, s.display);
  const L = latencyMs / 1000;
  const omegaPeak = s.amp * 2 * Math.PI * s.freq;
  const lagPeak = angularLag(omegaPeak, L);
  const traces: Trace[] = PREDICTORS.map((predictor) => {
    const tr = latencyErrorTrace(setupOf(s, predictor), DURATION, SAMPLES);
    return { predictor, t: tr.t, error: tr.error.map(radToDeg), peak: radToDeg(tr.peak), peakAt: tr.peakAt };
  });
  const chosen = traces.find((x) => x.predictor === s.pred) ?? traces[0];
  if (chosen === undefined) throw new RangeError('no predictor');
  const tNow = (s.k * STEP_MS) / 1000;
  const setup = setupOf(s, s.pred);
  const at = shownYaw(setup, tNow);
  const sampleState = headYaw(setup.motion, at.sample);
  const deg = (r: number, d = 2): string => texNum(radToDeg(r), d);
  const dt = texNum(L, 3);
  const texPredict =
    s.pred === 'none'
      ? `\\hat\\theta = \\theta(t_s) = ${deg(sampleState.theta)}^\\circ`
      : s.pred === 'omega'
        ? `\\hat\\theta = \\theta + \\omega\\,\\Delta t = ${deg(sampleState.theta)}^\\circ + ${deg(sampleState.omega)}\\,\\tfrac{{}^\\circ}{\\text{s}} \\cdot ${dt}\\,\\text{s} = ${deg(at.shown)}^\\circ`
        : `\\hat\\theta = \\theta + \\omega\\,\\Delta t + \\tfrac12\\alpha\\,\\Delta t^2 = ${deg(sampleState.theta)}^\\circ + ${deg(sampleState.omega)}\\cdot ${dt} + \\tfrac12\\,(${deg(sampleState.alpha, 1)})\\cdot ${dt}^2 = ${deg(at.shown)}^\\circ`;
  // The accelerometer at rest with a bias: 1000 samples of 10 ms.
  const x = integrateTwice(new Float64Array(1000).fill(s.bias), 0.01);
  const drift = { integrated: x[1000] ?? 0, closed: 0.5 * s.bias * 100 };
  // Check the predictor formula against the core (the view shows the same number).
  const check = predictYaw(s.pred, sampleState.theta, sampleState.omega, sampleState.alpha, L);
  if (Math.abs(check - at.shown) > 1e-9) throw new RangeError('prediction mismatch');
  return {
    latencyMs,
    omegaPeak,
    lagPeak,
    traces,
    chosen,
    now: {
      t: tNow,
      head: radToDeg(at.head),
      shown: radToDeg(at.shown),
      error: radToDeg(at.error),
      sample: at.sample,
      omega: radToDeg(sampleState.omega),
      alpha: radToDeg(sampleState.alpha),
    },
    drift,
    texLatency: `t_{\\text{m2p}} = t_{\\text{Tracking}} + t_{\\text{Rendering}} + t_{\\text{Display}} = ${texNum(s.track, 1)} + ${texNum(s.render, 1)} + ${texNum(s.display, 1)} = ${texNum(latencyMs, 1)}\\,\\text{ms}`,
    texLag: `\\Delta\\theta = \\omega\\cdot t_{\\text{m2p}} = ${texNum(omegaPeak, 1)}\\,\\tfrac{{}^\\circ}{\\text{s}} \\cdot ${texNum(L, 3)}\\,\\text{s} = ${texNum(lagPeak, 2)}^\\circ`,
    texPredict,
    say: msg.t('say', {
      t: fmt(tNow, 3),
      e: fmt(radToDeg(at.error), 2),
      pred: msg.t(`pred.${s.pred}`),
      peak: fmt(chosen.peak, 2),
      ms: fmt(latencyMs, 1),
    }),
  };
}

export const model = paramsModel<typeof params, Action, View>({
  params,
  reduce,
  derive,
  presenter: {
    step: (s, d) => ({ type: 'seek', to: s.k + d }),
    reset: () => ({ type: 'reset' }),
    start: () => ({ type: 'seek', to: 0 }),
  },
});
