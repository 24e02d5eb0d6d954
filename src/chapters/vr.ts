// The virtual reality chapter's widgets (loaded lazily).
import { vrCues } from '../widgets/vr-cues/view';
import { vrHmd } from '../widgets/vr-hmd/view';
import { vrLatency } from '../widgets/vr-latency/view';
import { vrMethods } from '../widgets/vr-methods/view';
import { vrParallax } from '../widgets/vr-parallax/view';
import { vrStereo } from '../widgets/vr-stereo/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  stereo: vrStereo,
  methods: vrMethods,
  hmd: vrHmd,
  parallax: vrParallax,
  cues: vrCues,
  latency: vrLatency,
};
