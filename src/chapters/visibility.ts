// The visibility and transparency chapter's widgets (loaded lazily).
import { visibilityBlending } from '../widgets/visibility-blending/view';
import { visibilityBackface } from '../widgets/visibility-backface/view';
import { visibilityDepth } from '../widgets/visibility-depth/view';
import { visibilityPainter } from '../widgets/visibility-painter/view';
import { visibilityTransparency } from '../widgets/visibility-transparency/view';
import { visibilityZbuffer } from '../widgets/visibility-zbuffer/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  painter: visibilityPainter,
  zbuffer: visibilityZbuffer,
  depth: visibilityDepth,
  backface: visibilityBackface,
  blending: visibilityBlending,
  transparency: visibilityTransparency,
};
