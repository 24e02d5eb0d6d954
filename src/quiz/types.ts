// The exercise engine's data: an exercise is made from a seed by a generator, with its expected answer as
// fields to check and a worked solution built from the same core trace the widgets show.

export interface Bi {
  de: string;
  en: string;
}

/** One answer blank. `step` is the index of the solution step that produces it (for "first wrong step"). */
export type Field =
  | { id: string; label: Bi; kind: 'number'; expected: number; tol: number; step: number; fraction?: boolean }
  | { id: string; label: Bi; kind: 'choice'; options: Bi[]; expected: number; step: number }
  | { id: string; label: Bi; kind: 'pixels'; expected: Array<[number, number]>; steps: number[] };

/** How the blanks are laid out: a list, a matrix (row-major field ids) or a table with column heads. */
export type Layout =
  | { kind: 'list' }
  | { kind: 'matrix'; rows: number; cols: number }
  | { kind: 'table'; columns: Bi[]; rows: string[][] };

export interface SolutionStep {
  text: Bi;
  /** Optional TeX shown with the step. */
  tex?: string;
}

/** A picture the exercise shows, described as data (the practice widget renders it with the app's renderer). */
export interface ShadingFigure {
  kind: 'shading';
  mode: 'flat' | 'gouraud' | 'phong';
  mesh: 'sphere' | 'torus';
  /** Tessellation of the mesh (stacks of the sphere, segments of the torus). */
  detail: number;
  yaw: number;
  pitch: number;
  shininess: number;
}

export interface Exercise {
  type: string;
  seed: number;
  level: Level;
  title: Bi;
  question: Bi;
  /** Optional TeX for the givens. */
  givensTex?: string;
  figure?: ShadingFigure;
  fields: Field[];
  layout: Layout;
  solution: SolutionStep[];
}

export type Level = 1 | 2 | 3;

export interface ExerciseType {
  id: string;
  /** The chapter (skill group) it practises. */
  chapter: 'colour' | 'transform' | 'raster' | 'viewing' | 'textures' | 'vr' | 'shading' | 'raytrace';
  title: Bi;
  generate(seed: number, level: Level): Exercise;
}
