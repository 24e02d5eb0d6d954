// The rasterisation chapter's widgets (loaded lazily).
import { rasterImages } from '../widgets/raster-images/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = { images: rasterImages };
