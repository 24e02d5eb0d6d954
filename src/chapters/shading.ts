// The lighting and shading chapter's widgets (loaded lazily).
import { shadingMatter } from '../widgets/shading-matter/view';
import { phongPoint } from '../widgets/phong-point/view';
import { phongSphere } from '../widgets/phong-sphere/view';
import { torrance } from '../widgets/torrance/view';
import { interp } from '../widgets/interp/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  matter: shadingMatter,
  phong: phongPoint,
  terms: phongSphere,
  interp,
  torrance,
};
