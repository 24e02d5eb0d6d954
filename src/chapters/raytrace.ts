// The ray-tracing chapter's widgets (loaded lazily).
import { rtIntersect } from '../widgets/rt-intersect/view';
import { rtSampling } from '../widgets/rt-sampling/view';
import { rtAccel } from '../widgets/rt-accel/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = { intersect: rtIntersect, sampling: rtSampling, accel: rtAccel };
