// Degrees and radians: the one conversion between the UI's degrees and the API's radians.

/** Degrees to radians: deg·π/180 (in this order, so that whole degrees give the values the app always had). */
export function degToRad(deg: number): number {
  return (deg * Math.PI) / 180;
}

/** Radians to degrees: rad·180/π. */
export function radToDeg(rad: number): number {
  return (rad * 180) / Math.PI;
}
