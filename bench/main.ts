// `npm run bench`: every benchmark suite in one process, printed as rates and as ratios against references.
import { suites } from './suites';
import { isBenchWorker, rtWorkerMain } from './rtworkers';

async function main(): Promise<void> {
  const only = process.argv[2];
  for (const s of suites) {
    if (only !== undefined && s.name !== only) continue;
    process.stdout.write(`\n== ${s.name} ==\n`);
    await s.run();
  }
}

// The same bundle is the ray-tracing worker thread's script (see rtworkers.ts).
if (isBenchWorker) rtWorkerMain();
else void main();
