// The colour chapter's widgets (loaded lazily).
import { colourPickers } from '../widgets/colour-pickers/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = { pickers: colourPickers };
