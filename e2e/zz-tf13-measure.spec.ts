import { test } from '@playwright/test';
test('m', async ({ page }) => {
  await page.setViewportSize({ width: 1366, height: 900 });
  await page.goto('/#/transform/interpolate');
  await page.locator('.katex').first().waitFor();
  await page.waitForTimeout(500);
  const r = await page.evaluate(() => {
    const q = (s: string) => Array.from(document.querySelectorAll(s)).map((e) => { const b = e.getBoundingClientRect(); return `${s} x${Math.round(b.x)} y${Math.round(b.y)} w${Math.round(b.width)} h${Math.round(b.height)}`; });
    return [...q('.compare-row'), ...q('.compare-row > figure'), ...q('canvas.scene-canvas'), ...q('.stepper'), ...q('.widget .slider-field'), ...q('main')];
  });
  console.log(r.join('\n'));
  await page.screenshot({ path: '/tmp/tf13-interp.png' });
});
