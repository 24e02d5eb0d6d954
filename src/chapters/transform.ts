// The transformations chapter's widgets (loaded lazily).
import { transformHomogeneous } from '../widgets/transform-homogeneous/view';
import { transformRotations } from '../widgets/transform-rotations/view';
import { transformInterpolate } from '../widgets/transform-interpolate/view';
import { transformHierarchy } from '../widgets/transform-hierarchy/view';
import { transformCompose } from '../widgets/transform-compose/view';
import { transformCompose3d } from '../widgets/transform-compose3d/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  homogeneous: transformHomogeneous,
  compose2d: transformCompose,
  compose3d: transformCompose3d,
  hierarchy: transformHierarchy,
  rotations: transformRotations,
  interpolate: transformInterpolate,
};
