// The ray-tracing chapter as a user: drag the ray, compare patterns, toggle the BVH (same picture, other counters), compare the methods; the tracer at display resolution (coarse first), orbit by dragging, Cancel and Esc, a pixel's ray tree, and the tracer on a plain static host without COOP/COEP.
import { expect, test } from './fixtures';
import type { Page } from '@playwright/test';
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';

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

test('acceleration: "Compare all" warms up, takes medians, and brute force comes out slowest', async ({
  page,
  errors,
}) => {
  void errors;
  await english(page, 'accel?tris=4000&res=64&boxes=0');
  const status = page.locator('.rt-status');
  await expect(status).toHaveText(/BVH.*: \d+ ms/, { timeout: 60_000 });
  await page.getByRole('button', { name: 'Compare all' }).click();
  await expect(page.locator('.rt-compare-how')).toContainText('median');
  const table = page.getByRole('table', { name: 'Comparison on the same scene' });
  const cells = table.locator('tbody tr td:nth-child(2)');
  await expect(cells).toHaveCount(4);
  await expect(async () => {
    const texts = await cells.allInnerTexts();
    expect(texts.every((t) => /^\d[\d,.]* ms$/.test(t))).toBe(true);
  }).toPass({ timeout: 120_000 });
  const ms = (await cells.allInnerTexts()).map((t) => Number(t.replace(/[^\d.]/g, '')));
  const [brute = 0, sah = 0, , kd = 0] = ms;
  // Rows: brute force, BVH SAH, BVH median, k-d tree; the order of the times, not their values.
  expect(sah).toBeLessThan(brute);
  expect(kd).toBeLessThan(brute);
});

/** Records every data-stage the tracer's picture goes through (installed before the page loads). */
async function recordStages(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { stages: string[] };
    w.stages = [];
    new MutationObserver((list) => {
      for (const m of list) {
        const t = m.target as Element;
        if (t.classList.contains('rt-render')) w.stages.push(t.getAttribute('data-stage') ?? '');
      }
    }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-stage'] });
  });
}

/**
 * Keeps the tracer's pixels in the page (a 560 × 560 canvas is too big to ship to the test and back) and
 * returns how many pixels differ from the previous snapshot, and how many distinct colours it has.
 */
function snapshot(page: Page): Promise<{ changed: number; colours: number; pixels: number }> {
  return page.locator('.rt-render').evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const px = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? new Uint8ClampedArray(0);
    const w = window as unknown as { snap?: Uint8ClampedArray };
    const prev = w.snap;
    let changed = 0;
    const colours = new Set<number>();
    for (let k = 0; k < px.length; k += 4) {
      if (prev !== undefined && (prev[k] !== px[k] || prev[k + 1] !== px[k + 1] || prev[k + 2] !== px[k + 2]))
        changed++;
      colours.add(px[k]! * 65536 + px[k + 1]! * 256 + px[k + 2]!);
    }
    w.snap = px;
    return { changed, colours: colours.size, pixels: px.length / 4 };
  });
}

const stages = (page: Page): Promise<string[]> =>
  page.evaluate(() => (window as unknown as { stages: string[] }).stages);

test('ray tracer: display resolution, coarse image before the full one, the ray tree of a pixel', async ({
  page,
  errors,
}) => {
  void errors;
  await recordStages(page);
  await page.setViewportSize({ width: 1366, height: 900 });
  await english(page, 'tracer?tris=1000');
  const canvas = page.locator('.rt-render');
  await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
  const size = await canvas.evaluate((el) => {
    const c = el as HTMLCanvasElement;
    return { w: c.width, h: c.height, css: c.clientWidth, dpr: window.devicePixelRatio };
  });
  expect(size.w).toBe(Math.min(1024, Math.round(size.css * size.dpr)));
  expect(size.h).toBe(size.w);
  const seen = await stages(page);
  expect(seen.indexOf('coarse')).toBeGreaterThanOrEqual(0);
  expect(seen.indexOf('coarse')).toBeLessThan(seen.indexOf('done'));
  // Supersampling goes on while nothing changes.
  await expect(canvas).toHaveAttribute('data-stage', 'samples', { timeout: 60_000 });
  const box = await canvas.boundingBox();
  if (box === null) throw new Error('no canvas');
  // The glass sphere sits right of the centre, low in the picture.
  await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.62);
  await expect(page.locator('.rt-tree')).toContainText('Primary ray');
  await expect(page.locator('.rt-tree')).toContainText('Shadow ray');
  // The vectors at the clicked ray's glass hit, and no formula of the widget cut off at the right (#21.1).
  await expect(page.locator('.rt-tree')).toContainText('hits the glass sphere');
  await expect(page.locator('.rt-optics .formula')).toHaveCount(9);
  const cut = await page
    .locator('.widget-body .formula')
    .evaluateAll((els) => els.filter((e) => e.scrollWidth > e.clientWidth + 1).length);
  expect(cut).toBe(0);
});

test('ray tracer: dragging orbits the camera, and the link keeps it', async ({ page, errors }) => {
  void errors;
  await english(page, 'tracer?tris=1000');
  const canvas = page.locator('.rt-render');
  await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
  await snapshot(page);
  const box = await canvas.boundingBox();
  if (box === null) throw new Error('no canvas');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(box.x + box.width / 2 + 12 * k, box.y + box.height / 2);
  await page.mouse.up();
  await expect(page).toHaveURL(/yaw=-/);
  await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
  const after = await snapshot(page);
  expect(after.changed).toBeGreaterThan(after.pixels / 20);
  const yaw = await page
    .getByRole('spinbutton', { name: 'Camera: turn about the vertical axis (°)' })
    .inputValue();
  expect(Number(yaw)).toBeLessThan(0);
  // The link opens the same camera.
  await page.reload();
  await expect(page.getByRole('spinbutton', { name: /^(Kamera: Drehung|Camera: turn)/ })).toHaveValue(yaw);
});

test('ray tracer: Cancel and Esc stop a render and keep what is done', async ({ page, errors }) => {
  void errors;
  await english(page, 'tracer?tris=100000&accel=brute');
  const canvas = page.locator('.rt-render');
  const status = page.locator('.rt-status[role="status"]');
  await expect(canvas).toHaveAttribute('data-stage', /coarse|fine/, { timeout: 60_000 });
  await page.getByRole('button', { name: 'Cancel' }).click();
  await expect(canvas).toHaveAttribute('data-stage', 'cancelled');
  await expect(status).toContainText('cancelled, what was rendered stays');
  await expect(canvas).toHaveAttribute('aria-busy', 'false');
  // A stopped render sends nothing more: the picture stays as it was.
  await snapshot(page);
  await page.waitForTimeout(700);
  expect((await snapshot(page)).changed).toBe(0);
  // Esc does the same for the next render.
  await page.getByLabel('Rays per pixel').selectOption('4');
  await expect(canvas).toHaveAttribute('data-stage', /running|coarse|fine/);
  await page.keyboard.press('Escape');
  await expect(canvas).toHaveAttribute('data-stage', 'cancelled');
});

test('ray tracer: after brute force on 100,000 triangles, the BVH image comes within twice its cold time', async ({
  page,
  errors,
}) => {
  void errors;
  test.slow();
  const canvas = page.locator('.rt-render');
  // Cold, alone: a fresh page renders with the BVH (workers start, the tree is built).
  let t0 = Date.now();
  await english(page, 'tracer?tris=100000&accel=bvh&res=128');
  await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
  const cold = Date.now() - t0;
  await page.goto('about:blank');
  await english(page, 'tracer?tris=100000&accel=brute&res=128');
  await expect(canvas).toHaveAttribute('data-stage', /running|coarse|fine/);
  await page.waitForTimeout(500);
  t0 = Date.now();
  await page.getByLabel('Acceleration').selectOption('bvh');
  await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
  expect(Date.now() - t0).toBeLessThan(2 * cold);
});

/** A plain static server for dist/ without COOP/COEP (like a simple static host); port 0 picks a free one. */
async function plainServer(): Promise<{ server: Server; url: string }> {
  const root = join(process.cwd(), 'dist');
  const types: Record<string, string> = {
    '.html': 'text/html',
    '.js': 'text/javascript',
    '.css': 'text/css',
    '.json': 'application/json',
    '.svg': 'image/svg+xml',
    '.png': 'image/png',
    '.woff2': 'font/woff2',
    '.webmanifest': 'application/manifest+json',
  };
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0] ?? '/')).replace(
      /^(\.\.[/\\])+/,
      '',
    );
    const file = join(root, path.endsWith('/') ? `${path}index.html` : path);
    readFile(file)
      .then((body) => {
        res.writeHead(200, { 'Content-Type': types[extname(file)] ?? 'application/octet-stream' });
        res.end(body);
      })
      .catch(() => {
        res.writeHead(404);
        res.end();
      });
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const addr = server.address();
  const port = typeof addr === 'object' && addr !== null ? addr.port : 0;
  return { server, url: `http://127.0.0.1:${port}/` };
}

test('ray tracer without COOP/COEP (a plain static host): no SharedArrayBuffer, and it still renders', async ({
  page,
  errors,
}) => {
  void errors;
  const { server, url } = await plainServer();
  try {
    await page.goto(`${url}#/raytrace/tracer?tris=1000`);
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    expect(await page.evaluate(() => globalThis.crossOriginIsolated)).toBe(false);
    const canvas = page.locator('.rt-render');
    await expect(canvas).toHaveAttribute('data-stage', /done|samples/, { timeout: 60_000 });
    await expect(page.locator('.rt-status[role="status"]')).toHaveText(
      /Image \d+: (done|\d+ rays per pixel)/,
    );
    await expect(page.getByRole('alert')).toHaveCount(0);
    // Not a blank picture: many distinct colours.
    expect((await snapshot(page)).colours).toBeGreaterThan(100);
    // Cancel works without shared memory too (by message).
    await page.getByLabel('Rays per pixel').selectOption('9');
    await page.getByRole('button', { name: 'Cancel' }).click();
    await expect(canvas).toHaveAttribute('data-stage', /cancelled|done|samples/);
  } finally {
    await page.close();
    // Keep-alive connections (the page's workers, its service worker) would hold close() open.
    server.closeAllConnections();
    await new Promise((resolve) => server.close(resolve));
  }
});

test('BRDFs: the lobe narrows with the exponent, modified Phong is reciprocal, the lecture’s Phong is not', async ({
  page,
}) => {
  await english(page, 'brdf');
  const plot = page.getByRole('img', { name: /^Plane of incidence/ });
  /** How many pixels the lobe fills (the plot's pixels that differ from its top-left background). */
  const lobeArea = (): Promise<number> =>
    plot.evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
      if (d === undefined) return -1;
      // The lobe is filled in the palette's "good" ink at 30 %: count pixels where green clearly leads.
      let n = 0;
      for (let i = 0; i < d.length; i += 4)
        if ((d[i + 1] ?? 0) > (d[i] ?? 0) + 12 && (d[i + 1] ?? 0) > (d[i + 2] ?? 0) + 6) n++;
      return n;
    });
  const wide = await lobeArea();
  await page.getByRole('spinbutton', { name: 'Phong exponent ns' }).fill('200');
  await expect(page).toHaveURL(/ns=200/);
  const narrow = await lobeArea();
  expect(narrow).toBeLessThan(wide * 0.6);
  await expect(page.locator('[data-reciprocal]')).toHaveAttribute('data-reciprocal', 'true');
  await page.getByLabel('BRDF', { exact: true }).selectOption('phong');
  await page.getByRole('spinbutton', { name: /^Direction to the light/ }).fill('-70');
  await page.getByRole('spinbutton', { name: /^Direction to the viewer/ }).fill('60');
  await expect(page.locator('[data-reciprocal]')).toHaveAttribute('data-reciprocal', 'false');
  await expect(page.locator('[data-reciprocal]')).toContainText('breaks Helmholtz reciprocity');
  // The viewer's handle by keyboard changes the number read out.
  const before = await page.locator('.widget > .live').textContent();
  await page.getByRole('button', { name: /^Viewer, θᵥ = 60°/ }).press('ArrowLeft');
  await expect(page.locator('.widget > .live')).not.toHaveText(before ?? '');
});
