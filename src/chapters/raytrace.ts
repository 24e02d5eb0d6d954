// The ray-tracing chapter's widgets (loaded lazily).
import { rtIntersect } from '../widgets/rt-intersect/view';
import { rtSampling } from '../widgets/rt-sampling/view';
import { rtAccel } from '../widgets/rt-accel/view';
import { rtTracer } from '../widgets/rt-tracer/view';
import { rtBrdf } from '../widgets/rt-brdf/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  intersect: rtIntersect,
  tracer: rtTracer,
  brdf: rtBrdf,
  sampling: rtSampling,
  accel: rtAccel,
};
