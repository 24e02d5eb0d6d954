// What a student meets at a laptop and on a phone: no formula cut off on the right, no page that scrolls sideways.
import { CHAPTERS } from '../src/chapters/catalog';
import { expect, test } from './fixtures';

const ROUTES = CHAPTERS.flatMap((c) => c.widgets.map((w) => `#/${c.id}/${w.id}`));

for (const [w, h] of [
  [1366, 900],
  [390, 844],
] as const) {
  test(`at ${w}×${h} every formula fits its box and no route scrolls sideways`, async ({ page }) => {
    test.setTimeout(240_000);
    await page.setViewportSize({ width: w, height: h });
    const problems: string[] = [];
    for (const route of ROUTES) {
      await page.goto(`/${route}`);
      await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
      await page.waitForTimeout(200);
      const found = await page.evaluate(() => {
        const out: string[] = [];
        document.querySelectorAll<HTMLElement>('.formula').forEach((f) => {
          if (f.offsetParent !== null && f.scrollWidth > f.clientWidth + 1)
            out.push(`formula "${(f.textContent ?? '').slice(0, 40)}" ${f.scrollWidth} > ${f.clientWidth}`);
        });
        const doc = document.documentElement;
        if (doc.scrollWidth > window.innerWidth + 1)
          out.push(`page ${doc.scrollWidth} > ${window.innerWidth}`);
        return out;
      });
      problems.push(...found.map((p) => `${route}: ${p}`));
    }
    expect(problems).toEqual([]);
  });
}
