// The list of benchmark suites `npm run bench` runs (name them to run one: `npm run bench -- raster`).
import { run as pipeline } from './pipeline';
import { run as raster } from './raster';
import { runRaytrace } from './raytrace';
import { runWorkers } from './rtworkers';
import { runTonemap } from './tonemap';
import { runVr } from './vr';
import { run as texture } from './texture';
import { runVisibility } from './visibility';

export interface Suite {
  name: string;
  run: () => void | Promise<void>;
}

export const suites: Suite[] = [
  { name: 'raster', run: raster },
  { name: 'raytrace', run: runRaytrace },
  { name: 'pipeline', run: pipeline },
  { name: 'workers', run: runWorkers },
  { name: 'tonemap', run: runTonemap },
  { name: 'vr', run: runVr },
  { name: 'texture', run: texture },
  { name: 'visibility', run: runVisibility },
];
