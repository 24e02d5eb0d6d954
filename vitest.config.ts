// Vitest: unit and property tests under tests/ only (never the Playwright specs in e2e/).
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
  },
});
