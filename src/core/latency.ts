// Tracking and motion-to-photon latency: the latency sum, the angular lag ω·latency, a head turn, the two
// predictors (with ω, with ω and α) and the error over time on a display that holds each frame.
import { requireFinite } from './errors';

/** Motion-to-photon latency: tracking + rendering + display time (any one unit, e.g. seconds). */
export function motionToPhoton(tracking: number, rendering: number, display: number): number {
  requireFinite('tracking', tracking);
  requireFinite('rendering', rendering);
  requireFinite('display', display);
  if (tracking < 0 || rendering < 0 || display < 0) throw new RangeError('latencies must not be negative');
  return tracking + rendering + display;
}

/** How far the image lags a head turning at ω (rad/s) after `latency` seconds: ω · latency (radians). */
export function angularLag(omega: number, latency: number): number {
  requireFinite('omega', omega);
  requireFinite('latency', latency);
  if (latency < 0) throw new RangeError(`latency must not be negative, got ${latency}`);
  return omega * latency;
}

export const PREDICTORS = ['none', 'omega', 'omega-alpha'] as const;
export type Predictor = (typeof PREDICTORS)[number];

/**
 * The yaw expected `dt` seconds after a sample (θ, ω, α): none θ; 'omega' θ + ω·dt (exact for constant ω);
 * 'omega-alpha' θ + ω·dt + ½·α·dt² (exact for constant α).
 */
export function predictYaw(
  predictor: Predictor,
  theta: number,
  omega: number,
  alpha: number,
  dt: number,
): number {
  switch (predictor) {
    case 'none':
      return theta;
    case 'omega':
      return theta + omega * dt;
    case 'omega-alpha':
      return theta + omega * dt + 0.5 * alpha * dt * dt;
    default:
      throw new RangeError(`predictor must be one of ${PREDICTORS.join(', ')}, got ${String(predictor)}`);
  }
}

/** A head turning back and forth: yaw θ(t) = A·sin(2π f t) (radians, seconds). */
export interface HeadTurn {
  amplitude: number;
  frequency: number;
}

/** Yaw, angular velocity and angular acceleration of the head turn at time t (closed form). */
export function headYaw(m: HeadTurn, t: number): { theta: number; omega: number; alpha: number } {
  const k = 2 * Math.PI * m.frequency;
  const s = Math.sin(k * t);
  return {
    theta: m.amplitude * s,
    omega: m.amplitude * k * Math.cos(k * t),
    alpha: -m.amplitude * k * k * s,
  };
}

export interface LatencySetup {
  motion: HeadTurn;
  /** Motion-to-photon latency, seconds. */
  latency: number;
  /** Frames per second: each frame's pose is sampled at k/fps and its image held for 1/fps. */
  fps: number;
  predictor: Predictor;
}

function checkSetup(s: LatencySetup): void {
  requireFinite('amplitude', s.motion.amplitude);
  requireFinite('frequency', s.motion.frequency);
  requireFinite('latency', s.latency);
  requireFinite('fps', s.fps);
  if (s.motion.frequency < 0) throw new RangeError('frequency must not be negative');
  if (s.latency < 0) throw new RangeError(`latency must not be negative, got ${s.latency}`);
  if (!(s.fps > 0)) throw new RangeError(`fps must be positive, got ${s.fps}`);
}

/**
 * At display time t: the frame on screen is the last one whose photons have arrived, k = ⌊(t − latency)·fps⌋;
 * its pose was sampled at s = k / fps and predicted forward by `latency` (to the moment it appears). Returns
 * the head's yaw, the yaw the image was rendered for and the error θ(t) − shown (radians). The hold adds the
 * judder: the image stands still for 1/fps while the head moves on.
 */
export function shownYaw(
  s: LatencySetup,
  t: number,
): { head: number; shown: number; error: number; sample: number } {
  checkSetup(s);
  requireFinite('t', t);
  const k = Math.floor((t - s.latency) * s.fps);
  const sample = k / s.fps;
  const at = headYaw(s.motion, sample);
  const shown = predictYaw(s.predictor, at.theta, at.omega, at.alpha, s.latency);
  const head = headYaw(s.motion, t).theta;
  return { head, shown, error: head - shown, sample };
}

interface ErrorTrace {
  t: Float64Array;
  error: Float64Array;
  /** The largest |error| and when it happens. */
  peak: number;
  peakAt: number;
}

/** The error over [0, duration] at `samples` evenly spaced display times (samples ≥ 2). */
export function latencyErrorTrace(s: LatencySetup, duration: number, samples: number): ErrorTrace {
  checkSetup(s);
  requireFinite('duration', duration);
  if (!(duration > 0)) throw new RangeError(`duration must be positive, got ${duration}`);
  if (!Number.isInteger(samples) || samples < 2 || samples > 100_000)
    throw new RangeError(`samples must be an integer from 2 to 100000, got ${samples}`);
  const t = new Float64Array(samples);
  const error = new Float64Array(samples);
  let peak = 0;
  let peakAt = 0;
  for (let i = 0; i < samples; i++) {
    const ti = (duration * i) / (samples - 1);
    const e = shownYaw(s, ti).error;
    t[i] = ti;
    error[i] = e;
    if (Math.abs(e) > peak) {
      peak = Math.abs(e);
      peakAt = ti;
    }
  }
  return { t, error, peak, peakAt };
}

/**
 * An accelerometer's position, integrated twice from samples a_k every dt (velocity and position start at
 * 0; semi-implicit Euler: v += a·dt, then x += v·dt). With a constant bias b the error grows like ½·b·t²:
 * why position is not tracked by an accelerometer alone.
 */
export function integrateTwice(acc: ArrayLike<number>, dt: number): Float64Array {
  requireFinite('dt', dt);
  if (!(dt > 0)) throw new RangeError(`dt must be positive, got ${dt}`);
  const x = new Float64Array(acc.length + 1);
  let v = 0;
  let p = 0;
  for (let k = 0; k < acc.length; k++) {
    const a = acc[k] ?? 0;
    requireFinite(`acc[${k}]`, a);
    v += a * dt;
    p += v * dt;
    x[k + 1] = p;
  }
  return x;
}
