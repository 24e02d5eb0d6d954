// The transformations chapter's widgets (loaded lazily).
import { transformCompose } from '../widgets/transform-compose/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  compose2d: transformCompose,
};
