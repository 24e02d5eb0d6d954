// The VR chapter as a user meets it: the IPD and the parallax read-out, toe-in's vertical parallax against
// off-axis (from the numbers), the anaglyph's red channel (canvas pixels), the parallax formula for a moved
// object, and the latency plot's peak falling with prediction.
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
}

const num = (s: string | null): number => Number((s ?? '').replace('−', '-'));

test.describe('Stereo rendering: two cameras', () => {
  test('a larger IPD gives more parallax; toe-in has vertical parallax at the corners, off-axis none', async ({
    page,
  }) => {
    await english(page, '/#/vr/stereo');
    const objects = page
      .getByRole('region', { name: "The objects' horizontal parallax" })
      .locator('tbody tr');
    const nearPx = async (): Promise<number> => num(await objects.first().locator('td').nth(1).textContent());
    const before = await nearPx();
    expect(before).toBeLessThan(0); // the near cube is in front of the screen
    await page.getByRole('spinbutton', { name: 'Interocular distance IPD (mm)' }).fill('126');
    await expect(page).toHaveURL(/ipd=126/);
    await expect.poll(nearPx).toBeLessThan(before * 1.8);
    const corners = page
      .getByRole('region', { name: "Vertical parallax at the window's corners" })
      .locator('tbody tr');
    const dy = async (): Promise<number[]> =>
      Promise.all(
        [0, 1, 2, 3].map(async (k) => num(await corners.nth(k).locator('td').nth(3).textContent())),
      );
    (await dy()).forEach((v) => expect(Math.abs(v)).toBeGreaterThan(20));
    await page.getByLabel('Convergence', { exact: true }).selectOption('off-axis');
    await expect(page).toHaveURL(/mode=off-axis/);
    await expect.poll(async () => (await dy()).map((v) => Math.abs(v))).toEqual([0, 0, 0, 0]);
    // Off-axis, the measured parallax is the formula's.
    const row = objects.nth(2).locator('td');
    expect(
      Math.abs(num(await row.nth(1).textContent()) - num(await row.nth(3).textContent())),
    ).toBeLessThanOrEqual(0.11);
  });
});

test.describe('3D glasses and other methods', () => {
  test("the colour anaglyph's red channel is the left image, green and blue the right (canvas pixels)", async ({
    page,
  }) => {
    await english(page, '/#/vr/methods');
    const canvas = page.locator('.vr-methods canvas');
    await expect(canvas).toHaveAttribute('data-display', /\d+,\d+,\d+,\d+/);
    const px = await canvas.evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const g = c.getContext('2d');
      const box = (k: string): number[] => (c.dataset[k] ?? '').split(',').map(Number);
      const [lx = 0, ly = 0, w = 0, hh = 0] = box('left');
      const [rx = 0, ry = 0] = box('right');
      const [dx = 0, dy = 0] = box('display');
      const out: number[][] = [];
      for (const [fx, fy] of [
        [0.2, 0.6],
        [0.5, 0.5],
        [0.7, 0.3],
        [0.35, 0.8],
      ] as const) {
        const x = Math.round(fx * w);
        const y = Math.round(fy * hh);
        const read = (ox: number, oy: number): number[] =>
          Array.from(g?.getImageData(ox + x, oy + y, 1, 1).data ?? []);
        out.push([...read(lx, ly), ...read(rx, ry), ...read(dx, dy)]);
      }
      return out;
    });
    for (const p of px) {
      expect(p[8]).toBe(p[0]); // display red = left red
      expect(p[9]).toBe(p[5]); // display green = right green
      expect(p[10]).toBe(p[6]); // display blue = right blue
    }
    await page.getByLabel('Method', { exact: true }).selectOption('shutter');
    await expect(
      page.getByText('For 60 Hz per eye the display must show 120 Hz', { exact: false }),
    ).toBeVisible();
    await page.getByRole('button', { name: 'Step forward' }).click();
    await expect(page).toHaveURL(/f=1/);
    await expect(page.locator('.live').first()).toContainText('Shutter frame 2 of 8: right eye open');
  });
});

test.describe('Parallax and the screen', () => {
  test('moving the object by keyboard updates p = IPD·(1 − D_s/D_o) and its sign', async ({ page }) => {
    await english(page, '/#/vr/parallax');
    await expect(
      page.getByText('The parallax is negative (in front of the screen, crossed): p = −63 mm.'),
    ).toBeVisible();
    const handle = page.getByRole('button', { name: /^Object at 1 m/ }).first();
    await handle.focus();
    await page.keyboard.press('Shift+ArrowRight'); // +0.5 m
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    await expect(page).toHaveURL(/dobj=2\.5/);
    const p = 63 * (1 - 2 / 2.5);
    await expect(
      page.getByText(`The parallax is positive (behind the screen): p = ${p.toFixed(1)} mm.`),
    ).toBeVisible();
  });
});

test.describe('Tracking and latency', () => {
  test('the peak error falls with prediction; the lag is ω·latency', async ({ page }) => {
    await english(page, '/#/vr/latency?fps=240');
    await expect(page.getByText('(ω = 94.2 °/s) the image lags by 3.11°')).toBeVisible();
    const rows = page.getByRole('region', { name: 'Peak errors' }).locator('tbody tr');
    await expect(rows).toHaveCount(3);
    const peaks = await Promise.all(
      [0, 1, 2].map(async (k) => num(await rows.nth(k).locator('td').nth(1).textContent())),
    );
    expect(peaks[0]).toBeGreaterThan(3);
    expect(peaks[1]).toBeLessThan(peaks[0]! / 2);
    expect(peaks[2]).toBeLessThan(peaks[1]!);
    await page.getByLabel('Prediction', { exact: true }).selectOption('omega');
    await expect(page).toHaveURL(/pred=omega/);
    await expect(page.locator('.vr-legend')).toContainText(`with ω: ${peaks[1]}°`);
  });
});
