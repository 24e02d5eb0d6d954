// The letter F used by the transformation widgets: its orientation shows reflections and rotations.
/** The letter F (its orientation shows reflections and rotations), as a polygon in world units. */
export const F_SHAPE: ReadonlyArray<readonly [number, number]> = [
  [0, 0],
  [0.4, 0],
  [0.4, 0.8],
  [0.9, 0.8],
  [0.9, 1.2],
  [0.4, 1.2],
  [0.4, 1.6],
  [1.2, 1.6],
  [1.2, 2],
  [0, 2],
];
