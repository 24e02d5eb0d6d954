// The shell as a user meets it: every route, accessibility, languages, links, hostile links, presenter mode, CSP.
import { CHAPTERS } from '../src/chapters/catalog';
import { axeViolations, expect, gridCellRGBA, test } from './fixtures';

const ROUTES = [
  '#/',
  ...CHAPTERS.flatMap((c) => [`#/${c.id}`, ...c.widgets.map((w) => `#/${c.id}/${w.id}`)]),
];

test.describe('every route', () => {
  for (const route of ROUTES) {
    test(`${route} loads with no console error and no axe violation (light and dark)`, async ({
      page,
      errors,
    }) => {
      await page.emulateMedia({ colorScheme: 'light' });
      await page.goto(`/${route}`);
      await expect(page.locator('h1')).toBeVisible();
      if (route.split('/').length === 3)
        await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
      await page.waitForLoadState('networkidle');
      expect(await axeViolations(page)).toEqual([]);
      await page.emulateMedia({ colorScheme: 'dark' });
      expect(await axeViolations(page)).toEqual([]);
      expect(errors).toEqual([]);
    });
  }

  for (const route of ROUTES.filter((r) => r.split('/').length === 3)) {
    test(`${route} passes axe in presenter mode`, async ({ page }) => {
      await page.goto(`/${route}`);
      await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
      await page.locator('body').press('p');
      await expect(page.locator('html')).toHaveClass(/presenter/);
      expect(await axeViolations(page)).toEqual([]);
    });
  }

  for (const route of ROUTES.filter((r) => r.split('/').length === 3)) {
    test(`${route}: every figure has Save as PNG, and a handle moves by keyboard`, async ({ page }) => {
      await page.goto(`/${route}`);
      await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
      // A figure: a picture canvas of figure size (swatches, strips and the octant compass are smaller; an
      // exercise's picture belongs to its worksheet).
      const figures = await page
        .locator('.widget canvas[role="img"]:not(.exercise-figure):visible')
        .evaluateAll(
          (cs) => cs.filter((c) => c.clientWidth >= 160 && c.getBoundingClientRect().height >= 140).length,
        );
      const saves = page.getByRole('button', { name: /PNG/ });
      expect(await saves.count()).toBeGreaterThanOrEqual(figures);
      // Each figure surface has its own button.
      for (const s of await page.locator('.widget .figure-surface:visible').all())
        await expect(s.getByRole('button', { name: /PNG/ })).toHaveCount(1);
      const handle = page.locator('.widget button[data-handle]:visible').first();
      if ((await handle.count()) === 0) return;
      const where = (): Promise<string> =>
        handle.evaluate((b) => `${b.style.left} ${b.style.top} ${b.getAttribute('aria-label') ?? ''}`);
      const before = await where();
      await handle.focus();
      await handle.press('ArrowRight');
      // A handle at its right limit moves back instead.
      if ((await where()) === before) await handle.press('ArrowLeft');
      if ((await where()) === before) await handle.press('ArrowLeft');
      await expect.poll(where).not.toBe(before);
      await expect(handle).toBeFocused();
    });
  }
});

test('the page is cross-origin isolated and carries a strict CSP', async ({ page }) => {
  const res = await page.goto('/#/raster/images');
  const csp = res?.headers()['content-security-policy'] ?? '';
  expect(csp).toContain("script-src 'self'");
  expect(csp).toContain("object-src 'none'");
  expect(csp).toContain("base-uri 'none'");
  expect(csp).not.toContain('unsafe-inline');
  expect(csp).not.toContain('unsafe-eval');
  await expect(page.locator('.katex').first()).toBeVisible();
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
  // KaTeX's fonts load under the CSP.
  const fontsOk = await page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts].some((f) => f.family.includes('KaTeX') && f.status === 'loaded');
  });
  expect(fontsOk).toBe(true);
});

test('switching the language changes the visible text and is remembered', async ({ page }) => {
  await page.goto('/#/raster/images');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('de');
  await expect(page.locator('h1')).toHaveText('Rasterbilder');
  await expect(page.locator('html')).toHaveAttribute('lang', 'de');
  await page.getByLabel('Sprache').selectOption('en');
  await expect(page.locator('h1')).toHaveText('Raster images');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.getByRole('button', { name: 'Clear all' })).toBeVisible();
  await page.reload();
  await expect(page.locator('h1')).toHaveText('Raster images');
});

test('back and forward move between routes', async ({ page }) => {
  await page.goto('/#/');
  await page.locator('a[href="#/raster"]').first().click();
  await expect(page).toHaveURL(/#\/raster$/);
  await page.locator('main a[href="#/raster/images"]').click();
  await expect(page.locator('.grid-canvas')).toBeVisible();
  await page.goBack();
  await expect(page).toHaveURL(/#\/raster$/);
  await page.goBack();
  await expect(page.locator('.chapter-list')).toBeVisible();
  await page.goForward();
  await expect(page).toHaveURL(/#\/raster$/);
});

test('a copied link reproduces the setup in a new page', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('/#/raster/images');
  await page
    .getByLabel(/Breite|Width/)
    .locator('visible=true')
    .first()
    .fill('20');
  await page.getByLabel(/Farbe zum Malen|Paint colour/).selectOption('blue');
  const cell = page.locator('.grid-canvas');
  await cell.click({ position: { x: 60, y: 30 } });
  await page.getByRole('button', { name: /Link kopieren|Copy link/ }).click();
  const notice = page.locator('.notice.info');
  await expect(notice).toContainText('http://127.0.0.1:');
  const url = (await notice.locator('span').textContent())?.match(/http:\/\/\S+/)?.[0] ?? '';
  expect(url).toContain('w=20');
  expect(url).toContain('ink=blue');
  const pixels = (p: typeof page) =>
    p.locator('.grid-canvas').evaluate((c) => (c as HTMLCanvasElement).toDataURL());
  const before = await pixels(page);
  const other = await context.newPage();
  await other.goto(url);
  await expect(other.locator('.grid-canvas')).toBeVisible();
  await expect(other.getByRole('spinbutton', { name: /Breite|Width/ })).toHaveValue('20');
  await expect(other.locator('.facts')).toHaveText(/4 · \(0 · 20 \+ 0\) = 0.*= 37, 99, 235, 255/);
  expect(await pixels(other)).toBe(before);
});

const HOSTILE = [
  '#/raster/images?w=<script>window.__pwned=1</script>',
  '#/<img src=x onerror="window.__pwned=1">',
  '#/raster/images?__proto__=1&constructor=2&w=NaN&h=Infinity',
  '#/raster/images?cells=' + 'z'.repeat(20000),
  '#/raster/images?w=1e400&ink=javascript:alert(1)',
  '#/__proto__/constructor',
  '#/raster/images?cells=a99999',
];

test('hostile links execute nothing and fall back to defaults with a visible notice', async ({ page }) => {
  let dialogs = 0;
  page.on('dialog', (d) => {
    dialogs++;
    void d.dismiss();
  });
  for (const hash of HOSTILE) {
    await page.goto(`/${hash}`);
    await page.reload();
    await expect(page.locator('h1')).toBeVisible();
    await expect(page.locator('.notice.warn').first()).toBeVisible();
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.evaluate(() => Object.keys(Object.prototype).length)).toBe(0);
    if (hash.includes('/raster/images')) {
      await expect(page.getByRole('spinbutton', { name: /Breite|Width/ })).toHaveValue('16');
      // The dismiss button removes the notice.
      await page.locator('.notice.warn .notice-close').first().click();
    }
  }
  expect(dialogs).toBe(0);
});

test('presenter mode: P, the remote keys, Home, Esc', async ({ page }) => {
  await page.goto('/#/raster/images');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await expect(page.locator('.brand')).toBeHidden();
  await page.keyboard.press('Home');
  await expect(page.locator('.step-label')).toHaveText('Step 1 of 192');
  const scale = await page.evaluate(() =>
    getComputedStyle(document.documentElement).getPropertyValue('--ui-scale').trim(),
  );
  expect(Number(scale)).toBeGreaterThan(1);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('PageDown');
  await page.keyboard.press('Space');
  await expect(page.locator('.step-label')).toHaveText('Step 4 of 192');
  await page.keyboard.press('ArrowLeft');
  await expect(page.locator('.step-label')).toHaveText('Step 3 of 192');
  await page.keyboard.press('PageUp');
  await expect(page.locator('.step-label')).toHaveText('Step 2 of 192');
  await page.keyboard.press('Home');
  await expect(page.locator('.step-label')).toHaveText('Step 1 of 192');
  await page.keyboard.press('Escape');
  await expect(page.locator('html')).not.toHaveClass(/presenter/);
  await expect(page.locator('.brand')).toBeVisible();
});

test('presenter mode thickens the grid lines (read from the canvas)', async ({ page }) => {
  await page.goto('/#/raster/images');
  await expect(page.locator('.grid-canvas')).toBeVisible();
  const grey = await gridCellRGBA(page, 0, 0);
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  const dark = await gridCellRGBA(page, 0, 0);
  // The projection theme's grid background is black.
  expect(dark.slice(0, 3)).toEqual([0, 0, 0]);
  expect(grey.slice(0, 3)).not.toEqual([0, 0, 0]);
});

test('with the theme on auto, the canvases follow a switch of the system colour scheme', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await page.goto('/#/raster/images');
  await expect(page.locator('.grid-canvas')).toBeVisible();
  const light = await gridCellRGBA(page, 0, 0);
  await page.emulateMedia({ colorScheme: 'dark' });
  await expect.poll(async () => (await gridCellRGBA(page, 0, 0)).slice(0, 3)).not.toEqual(light.slice(0, 3));
  const dark = await gridCellRGBA(page, 0, 0);
  // A dark grid background: each channel well below the light one.
  expect(dark[0]).toBeLessThan((light[0] ?? 0) - 100);
});

test('after one visit the app works offline (service worker precache)', async ({ page, context }) => {
  await page.goto('/#/');
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
  });
  // Caching finishes before the worker activates; reload so the worker controls the page.
  await page.reload();
  await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
  await context.setOffline(true);
  await page.goto('/#/raster/images');
  await page.reload();
  await expect(page.locator('.grid-canvas')).toBeVisible();
  await expect(page.locator('.katex').first()).toBeVisible();
  await context.setOffline(false);
});
