// The "Rotations compared" model: Euler angles (with gimbal lock), axis and angle (Rodrigues), and its quaternion.
import type { mat4 } from 'gl-matrix';
import { compose3, degToRad, eulerXYZ, gimbalCombined, isGimbalLock, rotate3 } from '../../core';
import { defaults, num, type ParamValues } from '../../services/params';

export const params = {
  al: num(30, -180, 180, 'al', 1),
  be: num(20, -90, 90, 'be', 1),
  ga: num(10, -180, 180, 'ga', 1),
  nx: num(1, -1, 1, 'nx', 0.05),
  ny: num(1, -1, 1, 'ny', 0.05),
  nz: num(0, -1, 1, 'nz', 0.05),
  th: num(60, -360, 360, 'th', 1),
} as const;

export type Params = ParamValues<typeof params>;
export type Key = keyof Params;
export interface State {
  p: Params;
}

export type Action =
  { type: 'set'; key: Key; value: number } | { type: 'gimbal'; sign: 1 | -1 } | { type: 'resetEuler' };

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set':
      return { p: { ...s.p, [a.key]: params[a.key].coerce(a.value) } };
    case 'gimbal':
      return { p: { ...s.p, be: 90 * a.sign } };
    case 'resetEuler':
      return { p: { ...s.p, al: 0, be: 0, ga: 0 } };
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

export function eulerOf(p: Params): mat4 {
  return eulerXYZ(degToRad(p.al), degToRad(p.be), degToRad(p.ga));
}

/**
 * The three gimbal axes in world coordinates: R = Rx(α)·Ry(β)·Rz(γ) turns about x (outer ring), then about
 * Rx(α)·y (middle ring), then about Rx(α)·Ry(β)·z (inner ring). At β = ±90° the inner axis equals ±x.
 */
export function gimbalAxes(p: Params): Array<[number, number, number]> {
  const rx = rotate3('x', degToRad(p.al));
  const rxy = compose3(rx, rotate3('y', degToRad(p.be)));
  return [
    [1, 0, 0],
    [rx[4] ?? 0, rx[5] ?? 0, rx[6] ?? 0],
    [rxy[8] ?? 0, rxy[9] ?? 0, rxy[10] ?? 0],
  ];
}

/** Gimbal lock at the slider's resolution (β within 0.01° of ±90°), and the one angle that still counts. */
export function gimbalState(p: Params): { locked: boolean; combined: number | null } {
  const tol = Math.sin(degToRad(0.01));
  return {
    locked: isGimbalLock(degToRad(p.be), tol),
    combined: gimbalCombined(p.al, degToRad(p.be), p.ga, tol),
  };
}
