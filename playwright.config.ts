// Playwright: a real Chromium against the production build served by `vite preview` on loopback.
import { defineConfig } from '@playwright/test';
import { findChromium } from './scripts/browser-path.mjs';

const browser = findChromium();
// E2E_PORT lets several checkouts run their browser tests at once without sharing a server.
const port = Number(process.env.E2E_PORT ?? 4173);
// A system Chromium is launched by path; Playwright's own browser needs no path.
const executablePath = browser !== null && browser.source !== 'playwright' ? browser.path : undefined;

export default defineConfig({
  testDir: 'e2e',
  fullyParallel: true,
  workers: 2,
  retries: process.env.CI ? 1 : 0,
  reporter: [['list']],
  // Generous: axe on a widget page takes seconds, and CI shares two cores.
  timeout: 90_000,
  expect: { timeout: 15_000 },
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    trace: 'off',
    launchOptions: {
      executablePath,
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
      ],
    },
  },
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${port} --strictPort`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
