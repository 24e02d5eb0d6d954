import { runRaytrace } from './raytrace';

// The list of benchmark suites `npm run bench` runs (name them to run one: `npm run bench -- raster`).
export interface Suite {
  name: string;
  run: () => void | Promise<void>;
}

export const suites: Suite[] = [{ name: 'raytrace', run: runRaytrace }];
