// Finds a Chromium for the browser tests; installs Debian's when none is there and we are root.
// The path found is what playwright.config.ts uses too (scripts/browser-path.mjs).
import { execSync } from 'node:child_process';
import { findChromium } from './browser-path.mjs';

const found = findChromium();
if (found !== null) {
  console.log(`browser for e2e tests: ${found.path} (${found.source})`);
  process.exit(0);
}
const cmd = 'apt-get update && apt-get install -y --no-install-recommends chromium';
const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (!isRoot) {
  console.error(
    `No Chromium found for the browser tests. Install one with:\n  sudo sh -c '${cmd}'\nor set CHROMIUM_PATH.`,
  );
  process.exit(1);
}
console.log(`No Chromium found; installing Debian's: ${cmd}`);
execSync(cmd, {
  stdio: 'inherit',
  shell: '/bin/sh',
  env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
});
const after = findChromium();
if (after === null) {
  console.error('Installing chromium did not yield a browser at /usr/bin/chromium.');
  process.exit(1);
}
console.log(`browser for e2e tests: ${after.path} (${after.source})`);
