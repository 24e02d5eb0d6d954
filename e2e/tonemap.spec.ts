// The tone-mapping chapter as a user meets it: the probe's numbers against the ramp's closed form, the clipped
// share moving with the exposure, a .hdr and an .exr file written here and loaded through the file input (and a
// broken one refused), the operators' pictures read back pixel by pixel.
import type { Page } from '@playwright/test';
import { srgbEncode, writeRGBE } from '../src/core';
import { COMPRESSION, HALF, writeEXR } from '../tests/exr-writer';
import { expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.hdr-figure canvas').first()).toBeVisible();
}

/** RGB of a picture figure's canvas at (fx, fy): fractions of its width and height from the top left. */
async function canvasRGB(page: Page, figure: number, fx: number, fy: number): Promise<number[]> {
  return page
    .locator('.hdr-figure canvas')
    .nth(figure)
    .evaluate(
      (el, [a, b]) => {
        const c = el as HTMLCanvasElement;
        const d = c
          .getContext('2d')
          ?.getImageData(Math.floor(a * c.width), Math.floor(b * c.height), 1, 1).data;
        return d === undefined ? [] : [d[0] ?? 0, d[1] ?? 0, d[2] ?? 0];
      },
      [fx, fy] as const,
    );
}

const clippedShare = (page: Page) =>
  page.locator('dt', { hasText: /^clipped/ }).locator('xpath=following-sibling::dd[1]');

test.describe('The problem: dynamic range', () => {
  test('the probe on the ramp shows L = 10^(−3 + 6(x + ½)/384) and its display byte', async ({ page }) => {
    await english(page, '/#/tonemap/problem?source=ramp&pu=0.75&pv=0.9');
    const x = Math.floor(0.75 * 384);
    const L = Math.pow(10, -3 + (6 * (x + 0.5)) / 384);
    const byte = Math.round(255 * srgbEncode(Math.min(1, L)));
    await expect(page.locator('.current-pixel')).toContainText(`Probe at (${x}, 9)`);
    await expect(page.locator('.current-pixel')).toContainText(`(byte ${byte})`);
    await expect(page.locator('dd', { hasText: /^R, G, B = / }).first()).toContainText(
      L.toPrecision(3).replace(/\.?0+$/, ''),
    );
  });

  test('more exposure clips more of the ramp; the picture goes white on the right and stays dark on the left', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/problem?source=ramp');
    await expect(clippedShare(page)).toHaveText('50 %');
    const ev = page.getByRole('spinbutton', { name: 'Exposure EV (factor k = 2EV)' });
    await ev.fill('5');
    // The ramp's columns with 2^5 · L ≥ 1, counted here.
    let cols = 0;
    for (let x = 0; x < 384; x++) if (32 * Math.pow(10, -3 + (6 * (x + 0.5)) / 384) >= 1) cols++;
    const pct = String(Number(((100 * cols) / 384).toFixed(1)));
    await expect(clippedShare(page)).toHaveText(`${pct} %`);
    await expect(page).toHaveURL(/ev=5/);
    const right = await canvasRGB(page, 0, 0.95, 0.25);
    const left = await canvasRGB(page, 0, 0.05, 0.25);
    expect(right).toEqual([255, 255, 255]);
    expect(left[0]).toBeLessThan(128);
  });

  test('loads a .hdr file written by the test, refuses a broken one keeping the picture, then loads an .exr', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/problem');
    const w = 16;
    const h = 8;
    const data = new Float32Array(w * h * 3);
    for (let i = 0; i < w * h; i++) data.fill(i % w < 8 ? 0.01 : 4, 3 * i, 3 * i + 3);
    const file = writeRGBE({ width: w, height: h, data });
    const input = page.getByLabel('Load your own .hdr or .exr file');
    await input.setInputFiles({
      name: 'steps.hdr',
      mimeType: 'application/octet-stream',
      buffer: Buffer.from(file),
    });
    await expect(page.getByRole('status').filter({ hasText: 'steps.hdr' })).toHaveText(
      '“steps.hdr” loaded: 16 × 8 pixels.',
    );
    await expect(page.getByRole('combobox', { name: 'HDR image' })).toHaveValue('file');
    // Right half 4 (clipped white), left half 0.01 (sRGB byte 25).
    expect(await canvasRGB(page, 0, 0.9, 0.5)).toEqual([255, 255, 255]);
    await input.setInputFiles({
      name: 'broken.hdr',
      mimeType: 'application/octet-stream',
      buffer: Buffer.from(file.subarray(0, 70)),
    });
    await expect(page.getByRole('status').filter({ hasText: 'broken.hdr' })).toContainText(
      'could not be read',
    );
    await expect(page.locator('.current-pixel')).toContainText('Probe at (8, 5)');
    expect(await canvasRGB(page, 0, 0.9, 0.5)).toEqual([255, 255, 255]);
    // An OpenEXR file (HALF, ZIP): the left half 4 (0x4400), the right half about 0.01 (0x211f), dark now.
    const v = Array.from({ length: 12 * 6 }, (_, i) => (i % 12 < 6 ? 0x4400 : 0x211f));
    const exr = writeEXR({
      width: 12,
      height: 6,
      channels: { R: v, G: v, B: v },
      type: HALF,
      compression: COMPRESSION.ZIP,
    });
    await input.setInputFiles({ name: 'steps.exr', mimeType: 'image/x-exr', buffer: Buffer.from(exr) });
    await expect(page.getByRole('status').filter({ hasText: 'steps.exr' })).toHaveText(
      '“steps.exr” loaded: 12 × 6 pixels.',
    );
    expect((await canvasRGB(page, 0, 0.9, 0.5))[0]).toBeLessThan(64);
    expect(await canvasRGB(page, 0, 0.1, 0.5)).toEqual([255, 255, 255]);
  });
});

test.describe('Global operators and their curves', () => {
  test('Reinhard is walked through with numbers; switching the operator changes the curve and the link', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/global?source=ramp');
    await expect(page.getByRole('group', { name: 'The probe through the formula' })).toContainText('L_m');
    await page.getByRole('combobox', { name: 'Operator' }).selectOption('aces');
    await expect(page).toHaveURL(/op=aces/);
    await expect(page.getByRole('group', { name: 'The probe through the formula' })).toContainText('2.51');
    await expect(page.locator('.current-pixel')).toContainText('Filmic curve (ACES fit)');
  });

  test('per channel the bright orange turns yellower than on luminance (the pictures read back)', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/global?source=ramp&op=reinhard');
    // The lower half of the ramp is orange; at 80 % of the width it is bright.
    const lum = await canvasRGB(page, 1, 0.8, 0.75);
    const chan = await canvasRGB(page, 2, 0.8, 0.75);
    const gOverR = (c: number[]): number => (c[1] ?? 0) / Math.max(1, c[0] ?? 0);
    expect(gOverR(chan)).toBeGreaterThan(gOverR(lum) + 0.05);
  });
});

test.describe('Local operators', () => {
  test('the Gaussian base makes a halo beside the lamp that the bilateral base does not', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/local?source=card&pu=0.67&pv=0.58');
    await expect(page.locator('.current-pixel')).toContainText('With a Gaussian base: detail');
    // Just left of the lamp: the Gaussian result is darker there (its base took in the lamp) than the bilateral one.
    const bil = await canvasRGB(page, 0, 0.66, 0.42);
    const gau = await canvasRGB(page, 1, 0.66, 0.42);
    expect((gau[0] ?? 0) + 8).toBeLessThan(bil[0] ?? 0);
    await page.getByRole('combobox', { name: 'Method' }).selectOption('dodge');
    await expect(page.getByText('Chosen scale sm per pixel (dark: small, bright: large)')).toBeVisible();
    await expect(page).toHaveURL(/method=dodge/);
  });
});

test.describe('Global against local', () => {
  test('the table gives the local contrast of input, global and local output and the times', async ({
    page,
  }) => {
    await english(page, '/#/tonemap/compare?source=ramp');
    const rows = page.getByRole('region', { name: 'Local contrast and time' }).locator('tbody tr');
    await expect(rows).toHaveCount(3);
    await expect(rows.nth(1).locator('td').nth(2)).toHaveText(/^\d+ %$/);
    await expect(rows.nth(2).locator('td').nth(3)).toHaveText(/^\d+$/);
  });
});
