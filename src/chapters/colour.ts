// The colour chapter's widgets (loaded lazily).
import { colourInterpolation } from '../widgets/colour-interpolation/view';
import { colourMixing } from '../widgets/colour-mixing/view';
import { colourSolids } from '../widgets/colour-solids/view';
import { colourPickers } from '../widgets/colour-pickers/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  pickers: colourPickers,
  mixing: colourMixing,
  solids: colourSolids,
  interpolation: colourInterpolation,
};
