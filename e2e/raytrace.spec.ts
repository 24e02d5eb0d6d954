// The ray-tracing chapter as a user: drag the ray, compare patterns, toggle the BVH (same picture, other counters), click a pixel for its ray tree, cancel a render by changing a control.
import { expect, test } from './fixtures';
import type { Page } from '@playwright/test';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(`/#/raytrace/${route}`);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
}

/** All pixels of a canvas as one array (for "the same picture"). */
async function canvasPixels(page: Page, selector: string): Promise<number[]> {
  return page
    .locator(selector)
    .first()
    .evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const g = c.getContext('2d');
      return g === null ? [] : Array.from(g.getImageData(0, 0, c.width, c.height).data);
    });
}

test('rays and intersections: the sphere calculator follows the eye handle', async ({ page, errors }) => {
  void errors;
  await english(page, 'intersect');
  await expect(page.locator('.rt-verdict')).toHaveText('Hit at t = 2.039, point (0.079, 0.02, 0).');
  const eye = page.getByRole('button', { name: /^Eye e at/ });
  await eye.focus();
  await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.press('Shift+ArrowDown');
  await expect(eye).toHaveAccessibleName(/Eye e at \(−4, −2\)/);
  await expect(page.locator('.rt-verdict')).not.toHaveText('Hit at t = 2.039, point (0.079, 0.02, 0).');
  await page.getByLabel('Object', { exact: true }).selectOption('triangle');
  await expect(page.locator('.rt-steps')).toContainText('Inside test');
  await page.getByLabel('Object', { exact: true }).selectOption('disc');
  await expect(page.locator('.rt-steps')).toContainText('1. Hit the plane');
});

test('antialiasing: 16 jittered rays per pixel give grey edge pixels where one ray gives only black and white', async ({
  page,
  errors,
}) => {
  void errors;
  await english(page, 'sampling');
  await expect(page.getByRole('img', { name: /rendered with 16 rays per pixel/ })).toBeVisible();
  const one = await canvasPixels(page, '.rt-zoom >> nth=0');
  const many = await canvasPixels(page, '.rt-zoom >> nth=1');
  const greys = (px: number[]): number => {
    let n = 0;
    for (let k = 0; k < px.length; k += 4) if (px[k]! > 20 && px[k]! < 235 && px[k] === px[k + 1]) n++;
    return n;
  };
  expect(greys(many)).toBeGreaterThan(greys(one) + 100);
  await page.getByLabel('Sampling pattern').selectOption('poisson');
  await expect(page.getByRole('img', { name: /Poisson disc/ })).toBeVisible();
});

test('acceleration: toggling the BVH keeps the picture and changes the counters', async ({
  page,
  errors,
}) => {
  void errors;
  await english(page, 'accel?tris=1000&res=48&boxes=0');
  const status = page.locator('.rt-status');
  await expect(status).toHaveText(/BVH.*: \d+ ms/, { timeout: 60_000 });
  const tests = (): Promise<string> =>
    page.locator('.rt-facts dt:has-text("Triangle tests per ray") + dd').innerText();
  const withBvh = await canvasPixels(page, '.rt-render');
  const bvhTests = await tests();
  await page.getByLabel('Method').selectOption('brute');
  await expect(status).toHaveText(/Brute force.*: \d+ ms/, { timeout: 60_000 });
  expect(await canvasPixels(page, '.rt-render')).toEqual(withBvh);
  const bruteTests = await tests();
  // Brute force tests every triangle (about 1000) for every ray; the BVH a handful.
  expect(Number(bruteTests)).toBeGreaterThan(900);
  expect(Number(bvhTests) * 10).toBeLessThan(Number(bruteTests));
  await page.getByLabel('Method').selectOption('bvh');
  await expect(status).toHaveText(/BVH.*: \d+ ms/, { timeout: 60_000 });
  await expect(page.locator('.rt-facts')).toContainText('yes, no pixel differs');
});

test('ray tracer: clicking a pixel shows its ray tree; a control change cancels and restarts the render', async ({
  page,
  errors,
}) => {
  void errors;
  await english(page, 'tracer?res=64');
  const status = page.locator('.rt-status[role="status"]');
  await expect(status).toHaveText(/Image 1: done/, { timeout: 90_000 });
  const canvas = page.locator('.rt-render');
  const box = await canvas.boundingBox();
  if (box === null) throw new Error('no canvas');
  // The glass sphere sits right of the centre, low in the picture.
  await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.62);
  await expect(page.locator('.rt-tree')).toContainText('Primary ray');
  await expect(page.locator('.rt-tree')).toContainText('Shadow ray');
  // Start a slow render, then change a control while it runs.
  await page.getByRole('spinbutton', { name: 'Resolution (pixels per side)' }).fill('300');
  await expect(status).toHaveText(/Image 2: rendering/);
  await page.getByLabel('Rays per pixel').selectOption('4');
  await expect(page.locator('.rt-cancelled')).toContainText('Cancelled and restarted: 1');
  await expect(status).toHaveText(/Image 3: rendering/);
});
