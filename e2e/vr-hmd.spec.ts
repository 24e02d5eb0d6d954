// HMD and AR as a user meets it: canting the eyes outwards shrinks the overlap read out (2·(FOV/2 − κ)); the AR
// picture mixes the room and the rendered layer (canvas pixels differ from the HMD pair); axe clean, also in
// presenter mode.
import { axeViolations, expect, test } from './fixtures';

test('canting shrinks the overlap and widens the total; AR shows the mix; axe clean, presenter mode too', async ({
  page,
}) => {
  await page.goto('/#/vr/hmd');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
  const table = page.getByRole('region', { name: 'Fields of view from above' }).locator('tbody tr');
  const value = async (name: string): Promise<string> =>
    (await table.filter({ hasText: name }).locator('td').nth(1).textContent()) ?? '';
  await expect.poll(() => value('Binocular overlap')).toBe('100°');
  await page.getByRole('spinbutton', { name: 'Canting κ of each eye outwards (°)' }).fill('10');
  await expect(page).toHaveURL(/cant=10/);
  await expect.poll(() => value('Binocular overlap')).toBe('80°');
  expect(await value('Total field of view')).toBe('120°');
  await expect(page.locator('.live').first()).toContainText('overlap 80°, total 120°');
  expect(await axeViolations(page)).toEqual([]);

  await page.getByLabel('Display', { exact: true }).selectOption('ar');
  await expect(page).toHaveURL(/mode=ar/);
  await expect(page.getByRole('spinbutton', { name: 'Transmission T of the display' })).toBeVisible();
  // The mix, outside the display's frame: the room through the glass, T·B (never black at T = 0.7, black at 0).
  const canvas = page.locator('.vr-hmd-pictures canvas');
  await expect(canvas).toHaveAttribute('aria-label', /^AR:/);
  await expect(canvas).toHaveAttribute('data-mix', /\d+,\d+,\d+,\d+/);
  const corner = (): Promise<number[]> =>
    canvas.evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const [x = 0, y = 0, w = 0, hh = 0] = (c.dataset.mix ?? '').split(',').map(Number);
      const d = c
        .getContext('2d')
        ?.getImageData(x + Math.round(w * 0.03), y + Math.round(hh * 0.9), 1, 1).data;
      return Array.from(d ?? []);
    });
  const lit = await corner();
  expect(lit[3]).toBe(255);
  expect(Math.max(lit[0] ?? 0, lit[1] ?? 0, lit[2] ?? 0)).toBeGreaterThan(40);
  await page.getByRole('spinbutton', { name: 'Transmission T of the display' }).fill('0');
  await expect(page).toHaveURL(/trans=0/);
  await expect.poll(corner).toEqual([0, 0, 0, 255]);
  expect(await axeViolations(page)).toEqual([]);

  // The presenter key from the page, not from the field just typed into.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  expect(await axeViolations(page)).toEqual([]);
});
