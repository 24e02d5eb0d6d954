// What a student meets at a laptop and on a phone: no formula cut off on the right, no page that scrolls sideways,
// and no raw "_" or "^" between letters in the text a widget shows (outside its KaTeX formulas; #21.6).
import { CHAPTERS } from '../src/chapters/catalog';
import { expect, test } from './fixtures';

const ROUTES = CHAPTERS.flatMap((c) => c.widgets.map((w) => `#/${c.id}/${w.id}`));

for (const [w, h] of [
  [1366, 900],
  [390, 844],
] as const) {
  test(`at ${w}×${h} every formula fits its box, no route scrolls sideways, no raw _ or ^ in the text`, async ({
    page,
  }) => {
    test.setTimeout(240_000);
    await page.setViewportSize({ width: w, height: h });
    const problems: string[] = [];
    for (const route of ROUTES) {
      await page.goto(`/${route}`);
      await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
      await page.waitForTimeout(200);
      const found = await page.evaluate(async () => {
        const out: string[] = [];
        const wide = (f: HTMLElement): boolean =>
          f.offsetParent !== null && f.scrollWidth > f.clientWidth + 1;
        // A formula set just now (a widget finishing its first picture) is fitted by its ResizeObserver in
        // the next frame, before that frame is painted: look again after a frame before calling it cut.
        let cut = [...document.querySelectorAll<HTMLElement>('.formula')].filter(wide);
        if (cut.length > 0) {
          await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
          cut = cut.filter(wide);
        }
        for (const f of cut)
          out.push(`formula "${(f.textContent ?? '').slice(0, 40)}" ${f.scrollWidth} > ${f.clientWidth}`);
        const widget = document.querySelector<HTMLElement>('.widget');
        if (widget !== null) {
          const copy = widget.cloneNode(true) as HTMLElement;
          for (const k of copy.querySelectorAll('.katex, script, style')) k.remove();
          // Constant names such as GL_LESS are words, not subscripts.
          const text = (copy.textContent ?? '').replace(/\b[A-Z]{2,}(_[A-Z]{2,})+\b/g, '');
          const raw = /[A-Za-z0-9)′][_^][A-Za-z0-9{(]/.exec(text);
          if (raw !== null)
            out.push(`raw "${raw[0]}" in "${text.slice(Math.max(0, raw.index - 30), raw.index + 30)}"`);
        }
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
