// Self-study: the generated exercises and the progress overview (loaded lazily).
import { exerciseWidget } from '../widgets/practice/exercise';
import { overviewWidget } from '../widgets/practice/overview';
import { examWidget } from '../widgets/practice/exam';
import { setsWidget } from '../widgets/practice/sets';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  exercise: exerciseWidget,
  overview: overviewWidget,
  exam: examWidget,
  sets: setsWidget,
};
