// The viewing chapter as a user: move the camera, switch projections, drag the point, step through the clippers.
import { expect, test } from './fixtures';
import type { Locator } from '@playwright/test';

/** A cheap fingerprint of a canvas' pixels (sum of every 7th byte, weighted by position). */
async function fingerprint(canvas: Locator): Promise<number> {
  return canvas.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
    let s = 0;
    if (d !== undefined)
      for (let i = 0; i < d.length; i += 7) s = (s + (d[i] ?? 0) * ((i % 9973) + 1)) % 1_000_000_007;
    return s;
  });
}

/**
 * The cells of a table holding "(x, y, …)" vectors whose text takes more lines than it has vectors (a vector
 * broken after a comma), and by how many pixels the table is wider than its scrolling box.
 */
async function vectorsOnOneLine(table: Locator): Promise<{ wrapped: string[]; overflow: number }> {
  return table.evaluate((t) => {
    const wrapped: string[] = [];
    t.querySelectorAll('td').forEach((td) => {
      const text = td.textContent ?? '';
      const vectors = (text.match(/\(/g) ?? []).length;
      if (vectors === 0) return;
      const range = document.createRange();
      range.selectNodeContents(td);
      const tops = new Set([...range.getClientRects()].map((r) => Math.round(r.top)));
      if (tops.size > vectors) wrapped.push(text);
    });
    const box = t.parentElement as HTMLElement;
    return { wrapped, overflow: Math.max(0, t.scrollWidth - box.clientWidth) };
  });
}

async function english(page: import('@playwright/test').Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
}

test('camera: moving the eye changes u, v, w, the matrix and the image', async ({ page }) => {
  await english(page, '/#/viewing/camera');
  const image = page.getByRole('img', { name: 'The camera’s image' });
  await expect(image).toBeVisible();
  const u0 = await page.locator('[data-vec="u"]').textContent();
  const w0 = await page.locator('[data-vec="w"]').textContent();
  expect(u0).toBe('(0.781, 0, −0.625)');
  const img0 = await fingerprint(image);
  const eye = page.getByRole('button', { name: /^Eye e/ });
  await eye.focus();
  await page.keyboard.press('Shift+ArrowLeft');
  await page.keyboard.press('Shift+ArrowLeft');
  await page.keyboard.press('Shift+PageUp');
  await expect(eye).toHaveAccessibleName(/Eye e \(2, 3\.5, 5\)/);
  await expect(page.locator('[data-vec="u"]')).not.toHaveText(u0 ?? '');
  await expect(page.locator('[data-vec="w"]')).not.toHaveText(w0 ?? '');
  await expect(page).toHaveURL(/ex=2/);
  expect(await fingerprint(image)).not.toBe(img0);
  await expect(page.locator('.live')).toContainText('Eye (2, 3.5, 5)');
});

test('camera: the eye dragged with the mouse moves; a degenerate up vector shows a clear message', async ({
  page,
}) => {
  await english(page, '/#/viewing/camera');
  const eye = page.getByRole('button', { name: /^Eye e/ });
  const box = await eye.boundingBox();
  if (box === null) throw new Error('no eye handle');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + 60, box.y + 30, { steps: 5 });
  await page.mouse.up();
  await expect(eye).not.toHaveAccessibleName(/Eye e \(4, 2\.5, 5\)/);
  // Up parallel to g: t = (0, 0, 0).
  await page.getByRole('spinbutton', { name: 'Up t, y' }).fill('0');
  await expect(page.getByRole('alert')).toContainText('No camera possible');
  await expect(page.getByRole('alert')).toContainText('up vector t is zero or parallel to g');
  await page.getByRole('spinbutton', { name: 'Up t, y' }).fill('1');
  await expect(page.getByRole('alert')).toBeHidden();
});

test('projections: switching the projection changes the picture; the point shows clip, NDC and screen', async ({
  page,
}) => {
  await english(page, '/#/viewing/projection');
  const world = page.getByRole('img', { name: /^World view: the view volume/ });
  await expect(world).toBeVisible();
  const rows = page.getByRole('table').locator('tbody tr');
  await expect(rows.nth(1)).toContainText('1.612, 1.072');
  await expect(page.locator('[data-status]')).toHaveAttribute('data-status', 'inside');
  const before = await fingerprint(world);
  await page.getByLabel('Projection in the world view').selectOption('orthographic');
  await expect(page).toHaveURL(/proj=orthographic/);
  expect(await fingerprint(world)).not.toBe(before);
  await expect(page.locator('.formula').first()).toContainText('ortho');
  // A point behind the camera (z > 0) is never divided.
  await page.getByLabel('Projection in the world view').selectOption('perspective');
  await page.getByRole('spinbutton', { name: 'Point, z (camera)' }).fill('2');
  await expect(page.locator('[data-status]')).toHaveAttribute('data-status', 'behind');
  await expect(rows.nth(2)).toContainText('—');
  // The perspective image and the orthographic image differ.
  const pers = await fingerprint(page.getByRole('img', { name: 'The image of the perspective projection' }));
  const orth = await fingerprint(page.getByRole('img', { name: 'The image of the orthographic projection' }));
  expect(pers).not.toBe(orth);
});

test('clipping: stepping Cohen-Sutherland fills the outcode table; Sutherland-Hodgman walks the clip edges', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1366, height: 900 });
  await english(page, '/#/viewing/clipping');
  const table = page.getByRole('table').first();
  await expect(table.locator('tbody tr')).toHaveCount(3);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(table.locator('tr[aria-current="step"]')).toContainText('0001');
  await page.getByRole('button', { name: 'Step forward' }).click();
  await expect(table.locator('tr[aria-current="step"]')).toContainText('2');
  await page.getByLabel('Algorithm').selectOption('polygon');
  const sh = page.getByRole('table', { name: 'Polygon: Sutherland-Hodgman' });
  await expect(sh).toContainText('left');
  await page.getByRole('button', { name: 'Step forward' }).click();
  await expect(sh).toContainText('right');
  await page.getByLabel('Algorithm').selectOption('near');
  const near = page.getByRole('table', { name: '3D: near plane in clip space' });
  await expect(near).toContainText('outside → inside');
  expect(await vectorsOnOneLine(near)).toEqual({ wrapped: [], overflow: 0 });
});

test('pipeline: stepping through the stages fills the table and marks where lighting happens', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1366, height: 900 });
  await english(page, '/#/viewing/pipeline');
  const table = page.getByRole('table', { name: /Every vertex in every space/ });
  // One row per space, in the order of the pipeline; a column per vertex.
  const rows = table.locator('tbody tr');
  await expect(rows.locator('td:first-child')).toHaveText([
    'Model',
    'World',
    'Camera',
    'Clip',
    'NDC',
    'Screen',
  ]);
  await expect(rows.nth(1).locator('td').nth(1)).toHaveText('…');
  await expect(page.locator('[data-lighting]')).toBeHidden();
  await page.getByRole('button', { name: 'Step forward' }).click();
  await expect(rows.nth(1).locator('td').nth(1)).not.toHaveText('…');
  await expect(rows.nth(1)).toHaveAttribute('aria-current', 'step');
  await expect(page.locator('[data-lighting]')).toBeVisible();
  for (let k = 0; k < 6; k++) await page.getByRole('button', { name: 'Step forward' }).click();
  await expect(page.getByRole('heading', { name: /Stage 8/ })).toBeVisible();
  for (let r = 0; r < 6; r++)
    for (let c = 1; c <= 3; c++) await expect(rows.nth(r).locator('td').nth(c)).not.toHaveText('…');
  // At 1366 px every vector stands on one line and no column is cut off (#21.4).
  expect(await vectorsOnOneLine(table)).toEqual({ wrapped: [], overflow: 0 });
  // The rendered triangle is on the image.
  const lit = await page.getByRole('img', { name: 'Rasterisation with a depth buffer' }).evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    if (d !== undefined)
      for (let i = 0; i < d.length; i += 4) if ((d[i] ?? 0) > 150 && (d[i + 1] ?? 0) < 120) n++;
    return n;
  });
  expect(lit).toBeGreaterThan(50);
  // Pushing the triangle through the near plane clips it.
  await page.getByRole('spinbutton', { name: 'Model translation in z' }).fill('3.5');
  await expect(table).toContainText('clipped');
});

/** How many pixels of the image canvas have the colour found just off its centre (the cube's filled front face; the centre itself is on the axes). */
async function faceArea(canvas: Locator): Promise<number> {
  return canvas.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
    if (d === undefined) return -1;
    const off = Math.round(c.width * 0.03);
    const m = ((Math.floor(c.height / 2) + off) * c.width + Math.floor(c.width / 2) + off) * 4;
    let n = 0;
    for (let i = 0; i < d.length; i += 4)
      if (
        Math.abs((d[i] ?? 0) - (d[m] ?? 0)) + Math.abs((d[i + 1] ?? 0) - (d[m + 1] ?? 0)) < 12 &&
        Math.abs((d[i + 2] ?? 0) - (d[m + 2] ?? 0)) < 6
      )
        n++;
    return n;
  });
}

test('simple projections: the perspective image shrinks with depth, the orthographic one does not; p in the eye plane has no image', async ({
  page,
}) => {
  await english(page, '/#/viewing/simple');
  const ortho = page.getByRole('img', { name: /orthographic projection onto z = 0/ });
  const pers = page.getByRole('img', { name: /through the origin onto z = 1/ });
  await expect(page.locator('[data-ratio="z1"]')).toHaveText('front face : back face = 1.5 : 1');
  // Same window for both images: the front face at depth 2 covers about 1/2² of the orthographic square.
  const a0 = await faceArea(ortho);
  const r2 = a0 / (await faceArea(pers));
  expect(r2).toBeGreaterThan(2.5);
  expect(r2).toBeLessThan(6);
  await page.getByRole('spinbutton', { name: 'Depth of the cube’s front face (z)' }).fill('4');
  await expect(page.locator('[data-ratio="z1"]')).toHaveText('front face : back face = 1.25 : 1');
  expect(await faceArea(ortho)).toBe(a0);
  expect(a0 / (await faceArea(pers))).toBeGreaterThan(r2 * 2);
  // The handle by keyboard: six Shift+← move p from z = 3 to the eye's plane z = 0.
  const handle = page.getByRole('button', { name: /^Point p \(z = / });
  for (let i = 0; i < 6; i++) await handle.press('Shift+ArrowLeft');
  await expect(page.locator('[data-case]')).toHaveAttribute('data-case', 'eye');
  await expect(page.locator('[data-case]')).toContainText('has no image on z = 1');
  await expect(page).toHaveURL(/pz=0/);
});
