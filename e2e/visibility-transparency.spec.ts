// The transparency widget as a user meets it: switching the strategy changes the RMS error against the exact
// reference in the lecture's order (unsorted > sorted ≥ depth peeling with enough layers ≈ 0) and the picture
// at a pixel where the strategies differ; axe and console clean in light, dark and presenter mode.
import type { Page } from '@playwright/test';
import { axeViolations, expect, test } from './fixtures';

const result = (page: Page) => page.locator('.transp-result');

/** The chosen strategy's RMS error as the widget states it (also kept in data-rms). */
async function rms(page: Page): Promise<number> {
  await expect(result(page)).toContainText('RMS error');
  return Number(await result(page).getAttribute('data-rms'));
}

/** The strategy picture's colour at a fraction of its width and height (inside the blue square and A). */
async function pixel(page: Page): Promise<number[]> {
  return page
    .locator('.transp-panel canvas')
    .first()
    .evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const d = c
        .getContext('2d')
        ?.getImageData(Math.floor(0.415 * c.width), Math.floor(0.37 * c.height), 1, 1);
      return d === undefined ? [] : Array.from(d.data);
    });
}

async function choose(page: Page, strategy: string): Promise<void> {
  await page.getByLabel('Strategy', { exact: true }).selectOption(strategy);
  await expect(page).toHaveURL(new RegExp(`strategy=${strategy}`));
}

test('the strategies against the exact reference: RMS in order, the picture differs; axe clean', async ({
  page,
}) => {
  await page.goto('/#/visibility/transparency');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  const sorted = await rms(page);
  const sortedPixel = await pixel(page);

  await choose(page, 'unsorted');
  const unsorted = await rms(page);
  expect(unsorted).toBeGreaterThan(sorted);
  const unsortedPixel = await pixel(page);
  const diff = sortedPixel.slice(0, 3).reduce((s, v, k) => s + Math.abs(v - (unsortedPixel[k] ?? 0)), 0);
  expect(diff, `${sortedPixel.join()} against ${unsortedPixel.join()}`).toBeGreaterThan(30);

  await choose(page, 'peeling');
  await page.getByRole('spinbutton', { name: 'Depth peeling layers (k)' }).fill('4');
  await expect(page).toHaveURL(/layers=4/);
  await expect(page.locator('.transp-figure .hint')).toContainText(/layers needed drawn/);
  const peeled = await rms(page);
  expect(peeled).toBeLessThan(1);
  expect(sorted).toBeGreaterThanOrEqual(peeled);
  await expect(page.getByRole('status').filter({ hasText: 'Depth peeling' }).first()).toBeAttached();
  expect(await axeViolations(page)).toEqual([]);
  await page.emulateMedia({ colorScheme: 'dark' });
  expect(await axeViolations(page)).toEqual([]);

  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/strategy=wboit/);
  expect(await axeViolations(page)).toEqual([]);
  if (process.env.SHOT !== undefined) await page.screenshot({ path: process.env.SHOT, fullPage: true });
});
