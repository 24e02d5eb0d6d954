import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

// src/styles.css grows by one section per chapter; a lost closing brace silently moves every later section
// into the previous block (it happened once in a merge and hid all later chapters' styles).
describe('styles.css', () => {
  const css = readFileSync(new URL('../../src/styles.css', import.meta.url), 'utf8');

  it('has balanced braces and every section comment at the top level', () => {
    let depth = 0;
    css.split('\n').forEach((line, i) => {
      if (line.startsWith('/*')) expect(depth, `line ${i + 1}: ${line}`).toBe(0);
      depth += (line.match(/\{/g) ?? []).length - (line.match(/\}/g) ?? []).length;
      expect(depth, `line ${i + 1}`).toBeGreaterThanOrEqual(0);
    });
    expect(depth).toBe(0);
  });
});
