import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const read = (path: string): string => readFileSync(new URL(`../../src/${path}`, import.meta.url), 'utf8');
const FILES = ['styles/palette.css', 'styles/base.css', 'styles.css'];

// The styles grow by one section per chapter; a lost closing brace silently moves every later section
// into the previous block (it happened once in a merge and hid all later chapters' styles).
describe('the style sheets', () => {
  for (const file of FILES) {
    it(`${file} has balanced braces and every section comment at the top level`, () => {
      let depth = 0;
      read(file)
        .split('\n')
        .forEach((line, i) => {
          if (line.startsWith('/*')) expect(depth, `line ${i + 1}: ${line}`).toBe(0);
          depth += (line.match(/\{/g) ?? []).length - (line.match(/\}/g) ?? []).length;
          expect(depth, `line ${i + 1}`).toBeGreaterThanOrEqual(0);
        });
      expect(depth).toBe(0);
    });
  }
});

describe('the palette', () => {
  const palette = read('styles/palette.css');
  const block = (selector: string): string => {
    const at = palette.indexOf(`${selector} {`);
    expect(at, selector).toBeGreaterThanOrEqual(0);
    return palette.slice(at, palette.indexOf('}', at));
  };
  const names = (css: string): string[] => [...css.matchAll(/^\s*(--[a-z0-9-]+):/gm)].map((m) => m[1] ?? '');
  const registered = [...palette.matchAll(/@property (--[a-z0-9-]+)/g)].map((m) => m[1] ?? '');

  it('gives every colour once as a light-dark() pair and once for the projection theme', () => {
    const root = block(':root');
    const colours = [...root.matchAll(/^\s*(--[a-z0-9-]+): light-dark\(#[0-9a-f]{6}, #[0-9a-f]{6}\);/gm)].map(
      (m) => m[1] ?? '',
    );
    expect(colours.length).toBeGreaterThanOrEqual(15);
    expect(new Set(names(root)).size).toBe(names(root).length);
    // The projection theme sets the same colours (and only the palette's names).
    const presenter = names(block(':root.presenter'));
    for (const c of colours) expect(presenter, c).toContain(c);
    // The figures read them through getComputedStyle: registered as <color>, they come back resolved.
    expect([...registered].sort()).toEqual([...colours].sort());
  });

  it('the themes choose with color-scheme only: no other style sheet sets a palette colour', () => {
    expect(block(":root[data-theme='dark']")).not.toMatch(/--/);
    expect(block(":root[data-theme='light']")).not.toMatch(/--/);
    for (const file of ['styles/base.css', 'styles.css']) {
      const css = read(file);
      for (const c of registered) expect(css, `${file} sets ${c}`).not.toMatch(new RegExp(`${c}:`));
    }
  });
});
