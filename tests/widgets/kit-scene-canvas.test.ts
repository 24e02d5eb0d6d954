import { describe, expect, it } from 'vitest';
import { View2D } from '../../src/render/scene2d';
import { axisLabels, type ScenePalette } from '../../src/widgets/kit/scene-canvas';

const C = { r: 0, g: 0, b: 0, a: 1 };
const PAL: ScenePalette = {
  bg: C,
  line: C,
  fg: C,
  muted: C,
  accent: C,
  accent2: C,
  good: C,
  bad: C,
  fontScale: 1,
  css: { fg: '#000', muted: '#333', accent: '#00f', accent2: '#f00', good: '#0f0', bg: '#fff' },
};

interface Drawn {
  text: string;
  left: number;
  right: number;
  top: number;
  bottom: number;
}

/** A 2D context that records where each number lands, with a text width of 7 px per character at dpr 1. */
function recorder(): { ctx: CanvasRenderingContext2D; drawn: Drawn[] } {
  const drawn: Drawn[] = [];
  const state = { textAlign: 'left', textBaseline: 'alphabetic', font: '11px x', fillStyle: '' };
  const size = (): number => Number(/(\d+)px/.exec(state.font)?.[1] ?? 11);
  const ctx = {
    ...{ save() {}, restore() {} },
    measureText: (t: string) => ({ width: t.length * 0.64 * size() }),
    fillText(t: string, x: number, y: number) {
      const w = t.length * 0.64 * size();
      const left = state.textAlign === 'center' ? x - w / 2 : state.textAlign === 'right' ? x - w : x;
      const top =
        state.textBaseline === 'top' ? y : state.textBaseline === 'middle' ? y - size() / 2 : y - size();
      drawn.push({ text: t, left, right: left + w, top, bottom: top + size() });
    },
  };
  return { ctx: Object.assign(state, ctx) as unknown as CanvasRenderingContext2D, drawn };
}

describe('scene axis labels', () => {
  it('a tick number at the edge is moved inside the canvas whole (−4 is not cut to "4")', () => {
    for (const dpr of [1, 2]) {
      // A square canvas: the window −4 … 6 fills its width, so x = −4 falls on the left edge.
      const view = new View2D(400 * dpr, 400 * dpr);
      view.fit(-4, 6, -3.5, 5);
      expect(view.px(-4)).toBeCloseTo(0, 6);
      const { ctx, drawn } = recorder();
      axisLabels(ctx, view, PAL, dpr, 2);
      expect(drawn.map((d) => d.text)).toContain('−4');
      for (const d of drawn) {
        expect(d.left).toBeGreaterThanOrEqual(0);
        expect(d.right).toBeLessThanOrEqual(400 * dpr);
        expect(d.top).toBeGreaterThanOrEqual(0);
        expect(d.bottom).toBeLessThanOrEqual(400 * dpr);
      }
    }
  });

  it('numbers away from the edges stay under their ticks', () => {
    const view = new View2D(600, 400);
    view.fit(-6, 6, -4, 4);
    const { ctx, drawn } = recorder();
    axisLabels(ctx, view, PAL, 1, 2);
    const two = drawn.find((d) => d.text === '2' && d.top > view.py(0));
    expect(two).toBeDefined();
    expect(((two?.left ?? 0) + (two?.right ?? 0)) / 2).toBeCloseTo(view.px(2), 6);
  });
});
