// Shared Playwright fixtures: every page fails its test on a console error, a page error or a CSP violation.
import { test as base, expect, type Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';

export const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];

export const test = base.extend<{ errors: string[] }>({
  errors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (msg) => {
      if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
    });
    page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => {
        console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
      });
    });
    await use(errors);
    expect(errors, 'no console errors, page errors or CSP violations').toEqual([]);
  },
});

export { expect };

/** axe with the WCAG 2.2 AA tag set; returns the violations as "id: target" lines for a readable diff. */
export async function axeViolations(page: Page): Promise<string[]> {
  const result = await new AxeBuilder({ page }).withTags(WCAG_TAGS).analyze();
  return result.violations.flatMap((v) =>
    v.nodes.map((n) => `${v.id}: ${n.target.join(' ')} (${n.failureSummary ?? ''})`),
  );
}

/** The RGBA of the pixel grid canvas at the centre of lecture cell (x, y), read back with getImageData. */
export async function gridCellRGBA(
  page: Page,
  x: number,
  y: number,
  selector = '.grid-canvas',
): Promise<number[]> {
  return page
    .locator(selector)
    .first()
    .evaluate(
      (el, [cx, cy]) => {
        const c = el as HTMLCanvasElement;
        const d = c.dataset;
        const cell = Number(d.cell);
        const left = Number(d.left);
        const top = Number(d.top);
        const x0 = Number(d.x0);
        const y0 = Number(d.y0);
        const rows = Number(d.rows);
        const dpr = c.width / c.clientWidth;
        const px = Math.round((left + (cx - x0 + 0.5) * cell) * dpr);
        const py = Math.round((top + (y0 + rows - 1 - cy + 0.5) * cell) * dpr);
        const ctx = c.getContext('2d');
        if (ctx === null) return [];
        return Array.from(ctx.getImageData(px, py, 1, 1).data);
      },
      [x, y] as const,
    );
}

/** Client coordinates of the centre of lecture cell (x, y) of the grid canvas. */
export async function gridCellPoint(
  page: Page,
  x: number,
  y: number,
  selector = '.grid-canvas',
): Promise<{ x: number; y: number }> {
  return page
    .locator(selector)
    .first()
    .evaluate(
      (el, [cx, cy]) => {
        const c = el as HTMLCanvasElement;
        const d = c.dataset;
        const r = c.getBoundingClientRect();
        const cell = Number(d.cell);
        return {
          x: r.left + Number(d.left) + (cx - Number(d.x0) + 0.5) * cell,
          y: r.top + Number(d.top) + (Number(d.y0) + Number(d.rows) - 1 - cy + 0.5) * cell,
        };
      },
      [x, y] as const,
    );
}
