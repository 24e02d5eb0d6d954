// Depth cues as a user meets them: the motion-parallax numbers (the near ball shifts more than the farthest),
// aerial perspective read from the canvas (the farthest ball turns back from bluish to orange when the cue is
// switched off), the swing button; axe and console clean.
import { axeViolations, expect, test } from './fixtures';

const num = (s: string | null): number => Number((s ?? '').replace('−', '-'));

test('motion parallax: near shifts more than far; aerial perspective makes the far ball bluer; axe clean', async ({
  page,
}) => {
  await page.goto('/#/vr/cues?head=10');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();

  const rows = page.getByRole('region', { name: 'The balls in numbers' }).locator('tbody tr');
  const shift = async (k: number): Promise<number> =>
    num(await rows.nth(k).locator('td').nth(2).textContent());
  await expect.poll(() => shift(0)).toBeLessThan(-50);
  expect(Math.abs(await shift(0))).toBeGreaterThan(3 * Math.abs(await shift(3)));

  const canvas = page.locator('.vr-cues-picture canvas');
  await expect(canvas).toHaveAttribute('data-farthest', /^\d+,\d+$/);
  const farthest = (): Promise<number[]> =>
    canvas.evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const [x = 0, y = 0] = (c.dataset.farthest ?? '').split(',').map(Number);
      return Array.from(c.getContext('2d')?.getImageData(x, y, 1, 1).data ?? []);
    });
  // Blue minus red: the haze mixes the orange ball towards the pale blue sky.
  const blueness = async (): Promise<number> => {
    const [r = 0, , b = 0] = await farthest();
    return b - r;
  };
  const hazy = await blueness();
  expect(hazy).toBeGreaterThan(-60);
  await page.getByRole('checkbox', { name: 'Colour: aerial perspective' }).uncheck();
  await expect(page).toHaveURL(/aerial=0/);
  await expect.poll(blueness).toBeLessThan(hazy - 60);
  await expect(page.locator('.live').first()).toContainText('Off: Stereo parallax');

  await page.getByRole('button', { name: 'Swing the head' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.live').first()).toContainText('The head swings ±10 cm');
  await page.getByRole('button', { name: 'Pause' }).click();
  expect(await axeViolations(page)).toEqual([]);
});
