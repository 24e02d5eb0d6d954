// The viewing chapter's widgets (loaded lazily): camera, simple projections, projections, clipping, the pipeline stage by stage.
import { viewingCamera } from '../widgets/viewing-camera/view';
import { viewingSimple } from '../widgets/viewing-simple/view';
import { viewingProjection } from '../widgets/viewing-projection/view';
import { viewingClipping } from '../widgets/viewing-clipping/view';
import { viewingPipeline } from '../widgets/viewing-pipeline/view';
import type { WidgetDef } from '../widgets/types';

export const widgets: Readonly<Record<string, WidgetDef>> = {
  camera: viewingCamera,
  simple: viewingSimple,
  projection: viewingProjection,
  clipping: viewingClipping,
  pipeline: viewingPipeline,
};
