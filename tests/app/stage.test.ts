import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { StrokeBook, type Stroke } from '../../src/app/pen';
import { presenterCommand } from '../../src/app/presenter';
import { contrastRatio, liftToContrast, relativeLuminance } from '../../src/render/contrast';
import { unpackRGBA } from '../../src/render/framebuffer';

const none = { ctrl: false, alt: false, meta: false };
const stroke = (x: number, y: number): Stroke => ({
  tool: 'pen',
  colour: '#fff',
  points: [x, y, 1, x + 0.1, y, 1],
});

describe('the stage keys', () => {
  it('B and . black out, ? helps, O the drawer, D the pen, Z undo — in presenter mode only', () => {
    expect(presenterCommand('b', true, 'other', none)).toBe('blackout');
    expect(presenterCommand('.', true, 'other', none)).toBe('blackout');
    expect(presenterCommand('?', true, 'other', none)).toBe('help');
    expect(presenterCommand('o', true, 'other', none)).toBe('drawer');
    expect(presenterCommand('D', true, 'other', none)).toBe('draw');
    expect(presenterCommand('z', true, 'other', none)).toBe('undo');
    for (const k of ['b', '?', 'o', 'd', 'z']) expect(presenterCommand(k, false, 'other', none)).toBeNull();
    expect(presenterCommand('b', true, 'field', none)).toBeNull();
    expect(presenterCommand('z', true, 'other', { ...none, ctrl: true })).toBeNull();
  });
});

describe('the pen strokes', () => {
  it('are kept per page; undo takes back add, erase and clear in turn', () => {
    const book = new StrokeBook();
    const a = stroke(0.1, 0.1);
    const b = stroke(0.5, 0.5);
    book.add('w#0', a);
    book.add('w#0', b);
    book.add('w#1', stroke(0.9, 0.9));
    expect(book.strokes('w#0')).toEqual([a, b]);
    expect(book.strokes('w#1')).toHaveLength(1);
    // The eraser takes whole strokes it touches, nothing else.
    expect(book.erase('w#0', 0.12, 0.1, 0.02)).toBe(true);
    expect(book.strokes('w#0')).toEqual([b]);
    expect(book.erase('w#0', 0.3, 0.9, 0.02)).toBe(false);
    book.clear('w#0');
    expect(book.strokes('w#0')).toEqual([]);
    expect(book.undo('w#0')).toBe(true);
    expect(book.strokes('w#0')).toEqual([b]);
    expect(book.undo('w#0')).toBe(true);
    expect(book.strokes('w#0')).toEqual([a, b]); // back in its place
    expect(book.undo('w#0')).toBe(true);
    expect(book.undo('w#0')).toBe(true);
    expect(book.strokes('w#0')).toEqual([]);
    expect(book.undo('w#0')).toBe(false);
    expect(book.strokes('w#1')).toHaveLength(1);
  });
});

describe('contrast', () => {
  it('matches WCAG 2 reference values', () => {
    expect(contrastRatio(relativeLuminance(255, 255, 255), relativeLuminance(0, 0, 0))).toBeCloseTo(21, 6);
    // #767676 on white is the classic just-passing grey (4.54:1).
    expect(contrastRatio(relativeLuminance(0x76, 0x76, 0x76), 1)).toBeCloseTo(4.54, 2);
  });

  it('lifts any cell colour to the minimum and keeps the order of contrasts', () => {
    const black: [number, number, number] = [0, 0, 0];
    const c = (p: number): number => {
      const [r, g, b] = unpackRGBA(p);
      return contrastRatio(relativeLuminance(r, g, b), 0);
    };
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 1, max: 255 }),
        fc.integer({ min: 1, max: 255 }),
        (r, g, b, a1, a2) => {
          const lo = Math.min(a1, a2);
          const hi = Math.max(a1, a2);
          const faint = c(liftToContrast(r, g, b, lo, black, 4.5));
          const solid = c(liftToContrast(r, g, b, hi, black, 4.5));
          expect(faint).toBeGreaterThanOrEqual(4.49);
          expect(solid + 0.05).toBeGreaterThanOrEqual(faint);
        },
      ),
    );
    // Transparent stays the ground.
    expect(unpackRGBA(liftToContrast(37, 99, 235, 0, black, 4.5))).toEqual([0, 0, 0, 255]);
  });
});

describe('the projection theme', () => {
  const css = readFileSync(new URL('../../src/styles/palette.css', import.meta.url), 'utf8');
  const block = css.slice(
    css.indexOf(':root.presenter {'),
    css.indexOf('}', css.indexOf(':root.presenter {')),
  );
  const hex = (name: string): [number, number, number] => {
    const m = new RegExp(`${name}: #([0-9a-f]{6});`).exec(block);
    expect(m, name).not.toBeNull();
    const v = parseInt(m?.[1] ?? '0', 16);
    return [v >> 16, (v >> 8) & 255, v & 255];
  };
  const lum = (c: [number, number, number]): number => relativeLuminance(...c);

  it('every ink the canvases draw with has at least 4.5:1 against the grid ground and the page', () => {
    const inks = ['--fg', '--fg-muted', '--accent', '--accent-2', '--good', '--bad', '--grid-line'];
    inks.push('--axis-u', '--axis-v', '--axis-w', '--border');
    for (const ground of ['--grid-bg', '--bg', '--bg-2'])
      for (const ink of inks)
        expect(contrastRatio(lum(hex(ink)), lum(hex(ground))), `${ink} on ${ground}`).toBeGreaterThanOrEqual(
          4.5,
        );
  });

  it('scales canvas text to at least 18 px for the 12.5–13 px desk labels and lifts faint cells', () => {
    const scale = Number(/--canvas-font-scale: ([0-9.]+);/.exec(block)?.[1]);
    expect(12.5 * scale).toBeGreaterThanOrEqual(18);
    expect(Number(/--cell-min-contrast: ([0-9.]+);/.exec(block)?.[1])).toBeGreaterThanOrEqual(4.5);
  });
});
