// The depth-precision widget as a user meets it: the fighting count grows when near is made tiny and with a
// 16-bit buffer, reversed-Z float has none; the picture shows the wall through the poster; axe clean, also
// in presenter mode.
import type { Page } from '@playwright/test';
import { axeViolations, expect, test } from './fixtures';

/** The number of fighting pixels the widget states ("1234 of 5678 pixels …"). */
async function fights(page: Page): Promise<number> {
  const text = (await page.locator('.depth-count').textContent()) ?? '';
  const m = /^(\d+) of (\d+)/.exec(text);
  expect(m, `count text: ${text}`).not.toBeNull();
  return Number(m?.[1]);
}

/** How many of the picture's device pixels are wall red (the stripes where the poster loses). */
async function redShare(page: Page): Promise<number> {
  return page.locator('.depth-image canvas').evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
    if (d === undefined) return -1;
    let red = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] === 200 && d[i + 1] === 36 && d[i + 2] === 36) red++;
    return red / (d.length / 4);
  });
}

test('z-fighting grows with a tiny near and 16 bits, vanishes with reversed-Z; axe clean', async ({
  page,
}) => {
  await page.goto('/#/visibility/depth');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.depth-count')).toContainText('pixels where wall and poster overlap fight');
  const base = await fights(page);
  const baseRed = await redShare(page);

  await page.getByRole('spinbutton', { name: 'Near plane n' }).fill('0.001');
  await expect(page).toHaveURL(/near=0\.001/);
  const tiny = await fights(page);
  expect(tiny).toBeGreaterThan(base);
  expect(await redShare(page)).toBeGreaterThan(baseRed);

  await page.getByRole('spinbutton', { name: 'Near plane n' }).fill('0.1');
  await page.getByLabel('Depth format').selectOption('unorm16');
  await expect(page).toHaveURL(/format=unorm16/);
  expect(await fights(page)).toBeGreaterThan(base);
  await expect(page.locator('.depth-verdict')).toContainText('they fight');

  await page.getByLabel('Depth format').selectOption('float32rev');
  await expect(page.locator('.depth-count')).toContainText(/^0 of/);
  await expect(page.getByRole('status').filter({ hasText: 'reversed-Z' }).first()).toBeAttached();
  expect(await axeViolations(page)).toEqual([]);

  // Far not beyond near: a message instead of a picture, no throw.
  const near = page.getByRole('spinbutton', { name: 'Near plane n' });
  const far = page.getByRole('spinbutton', { name: 'Far plane f' });
  await near.fill('10');
  await far.fill('5');
  await expect(page.locator('.message').first()).toContainText('must be greater than near');
  await far.fill('1000');
  await near.fill('0.1');
  await expect(page.locator('.depth-count')).toContainText(/^0 of/);

  // Presenter mode: → steps to the next format; still clean.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/format=unorm16/);
  expect(await axeViolations(page)).toEqual([]);
  if (process.env.SHOT !== undefined) await page.screenshot({ path: process.env.SHOT, fullPage: true });
});
