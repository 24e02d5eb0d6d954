// The tone-mapping chapter's widgets (loaded lazily).
import { tonemapProblem } from '../widgets/tonemap-problem/view';
import { tonemapGlobal } from '../widgets/tonemap-global/view';
import { tonemapLocal } from '../widgets/tonemap-local/view';
import { tonemapCompare } from '../widgets/tonemap-compare/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  problem: tonemapProblem,
  global: tonemapGlobal,
  local: tonemapLocal,
  compare: tonemapCompare,
};
