// Where the e2e tests' Chromium is: CHROMIUM_PATH, Debian's /usr/bin/chromium, or Playwright's managed one.
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

/** @returns {{ path: string, source: string } | null} */
export function findChromium() {
  const env = process.env.CHROMIUM_PATH;
  if (env && existsSync(env)) return { path: env, source: 'CHROMIUM_PATH' };
  for (const p of ['/usr/bin/chromium', '/usr/bin/chromium-browser']) {
    if (existsSync(p)) return { path: p, source: 'system' };
  }
  try {
    const managed = chromium.executablePath();
    if (managed && existsSync(managed)) return { path: managed, source: 'playwright' };
  } catch {
    // Playwright has no managed browser here.
  }
  return null;
}
