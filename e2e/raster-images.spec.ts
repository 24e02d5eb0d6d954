// The "Raster images" widget as a user: paint with mouse and keyboard, read the canvas, read the ImageData index.
import { expect, gridCellPoint, gridCellRGBA, test } from './fixtures';

test.beforeEach(async ({ page }) => {
  await page.goto('/#/raster/images');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.grid-canvas')).toBeVisible();
});

test('clicking a cell paints it: the canvas pixel there turns the ink colour', async ({ page }) => {
  const before = await gridCellRGBA(page, 3, 2);
  const p = await gridCellPoint(page, 3, 2);
  await page.mouse.click(p.x, p.y);
  const after = await gridCellRGBA(page, 3, 2);
  expect(after).not.toEqual(before);
  expect(after).toEqual([220, 38, 38, 255]); // red, the default ink
  await expect(page).toHaveURL(/cells=/);
  // The info panel names the ImageData place of (3, 2) in a 16×12 image: row 12 − 1 − 2 = 9.
  await expect(page.locator('.facts')).toContainText('4 · (9 · 16 + 3) = 588');
  await expect(page.locator('.live')).toContainText('Cell (3, 2): red');
});

test('dragging paints a run of cells', async ({ page }) => {
  await page.getByLabel('Paint colour').selectOption('green');
  const a = await gridCellPoint(page, 1, 5);
  const b = await gridCellPoint(page, 6, 5);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(a.x + ((b.x - a.x) * k) / 10, a.y);
  await page.mouse.up();
  for (let x = 1; x <= 6; x++) expect(await gridCellRGBA(page, x, 5)).toEqual([22, 163, 74, 255]);
  expect(await gridCellRGBA(page, 7, 5)).not.toEqual([22, 163, 74, 255]);
  await expect(page.locator('.painted')).toHaveText('6 of 192 cells painted.');
});

test('the keyboard moves the brush and paints', async ({ page }) => {
  const brush = page.getByRole('button', { name: /^Brush on cell/ });
  await brush.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  await expect(brush).toHaveAccessibleName(/Brush on cell \(2, 1\)/);
  await expect(brush).toBeFocused();
  await page.keyboard.press('Enter');
  expect(await gridCellRGBA(page, 2, 1)).toEqual([220, 38, 38, 255]);
  await page.keyboard.press('Shift+ArrowRight');
  await expect(brush).toHaveAccessibleName(/Brush on cell \(7, 1\)/);
});

test('stepping walks memory order: step 1 is the top-left pixel, byte 0', async ({ page }) => {
  await expect(page.locator('.facts')).toContainText('(0, 0)');
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(page.locator('.facts')).toContainText('(0, 11)');
  await expect(page.locator('.facts')).toContainText('4 · (0 · 16 + 0) = 0');
  await page.getByRole('button', { name: 'Step forward' }).click();
  await expect(page.locator('.facts')).toContainText('(1, 11)');
  await expect(page.locator('.facts')).toContainText('= 4');
});

test('resizing keeps painted cells where they were and updates the preview', async ({ page }) => {
  const p = await gridCellPoint(page, 2, 2);
  await page.mouse.click(p.x, p.y);
  await page.getByRole('spinbutton', { name: 'Width (pixels)' }).fill('24');
  await expect(page.locator('.step-label')).toHaveText(/of 288/);
  expect(await gridCellRGBA(page, 2, 2)).toEqual([220, 38, 38, 255]);
  const preview = await page.locator('canvas.preview').evaluate((el) => {
    const c = el as HTMLCanvasElement;
    return {
      w: c.width,
      h: c.height,
      px: Array.from(c.getContext('2d')?.getImageData(2, 12 - 1 - 2, 1, 1).data ?? []),
    };
  });
  expect(preview).toEqual({ w: 24, h: 12, px: [220, 38, 38, 255] });
});

test('a bad number in a field is marked and does not change the image', async ({ page }) => {
  const field = page.getByRole('spinbutton', { name: 'Width (pixels)' });
  await field.fill('999');
  await expect(page.getByText('Allowed are values from 8 to 64.')).toBeVisible();
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('.step-label')).toHaveText(/of 192/);
});
