// Bad input and faults as a user meets them: typed fractions and clamped cells, a framed page, a new build
// deployed under an open tab (issue 22).
import { createServer, type Server } from 'node:http';
import {
  cpSync,
  existsSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  statSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import { test as plain, type Page } from '@playwright/test';
import { expect, test } from './fixtures';

test.describe('typed values', () => {
  test('an integer field refuses a fraction beside the field and keeps it out of the link', async ({
    page,
  }) => {
    await page.goto('./#/raster/triangles');
    await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
    const field = page.locator('.slider-field input[type=number]').first();
    await field.fill('0.5');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    const id = await field.getAttribute('aria-describedby');
    await expect(page.locator(`[id="${id}"]`)).toHaveText(/ganze Zahl|whole number/);
    expect(page.url()).not.toContain('0.5');
    await field.fill('3');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await expect(page).toHaveURL(/[?&]ax=3\b/);
  });

  test('the accel level and resolution take fractions without throwing, and whole numbers as before', async ({
    page,
  }) => {
    await page.goto('./#/raytrace/accel');
    await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
    const level = page.getByRole('spinbutton', { name: /Ebene im Baum|Level in the tree/ });
    await level.fill('0.5');
    await expect(level).toHaveAttribute('aria-invalid', 'true');
    const res = page.getByRole('spinbutton', { name: /Auflösung|Resolution/ });
    await res.fill('32.5');
    await expect(res).toHaveAttribute('aria-invalid', 'true');
    await level.fill('3');
    await expect(page).toHaveURL(/[?&]level=3\b/);
    expect(page.url()).not.toMatch(/=32\.5|=0\.5/);
  });

  test('a matrix cell says a clamped value, shows it on leaving, and marks an empty cell invalid', async ({
    page,
  }) => {
    await page.goto('./#/transform/homogeneous');
    await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
    const cell = page.getByRole('spinbutton', { name: /M (Zeile 1, Spalte 1|row 1, column 1)/ });
    await cell.fill('7');
    const id = await cell.getAttribute('aria-describedby');
    expect(id).not.toBeNull();
    await expect(page.locator(`[id="${id}"]`)).toHaveText(/auf 3 gesetzt|set to 3/);
    await expect(page).toHaveURL(/[?&]a11=3\b/);
    await cell.press('Tab');
    await expect(cell).toHaveValue('3');
    await cell.fill('');
    await expect(cell).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator(`[id="${id}"]`)).toHaveText(/Zahl|number/);
  });
});

test.describe('framing', () => {
  test('the server forbids framing in its headers', async ({ request }) => {
    const r = await request.get('./');
    expect(r.headers()['content-security-policy']).toContain("frame-ancestors 'none'");
    expect(r.headers()['x-frame-options']).toBe('DENY');
  });

  test('framed by a host that sends no such header, the app shows only a link to open it alone', async ({
    page,
  }) => {
    // The host of the frame and a server that forgot the headers, both played by routes.
    await page.route('**/framer.html', (route) =>
      route.fulfill({
        contentType: 'text/html',
        body: '<!doctype html><title>f</title><iframe src="./#/raster/lines"></iframe>',
      }),
    );
    await page.route(
      (url) => url.pathname === '/' || url.pathname.endsWith('/index.html'),
      async (route) => {
        const response = await route.fetch();
        const headers = { ...response.headers() };
        delete headers['content-security-policy'];
        delete headers['x-frame-options'];
        await route.fulfill({ response, headers });
      },
    );
    await page.goto('./framer.html');
    const frame = page.frameLocator('iframe');
    const link = frame.getByRole('link', { name: /eigenen Tab|tab of its own/ });
    await expect(link).toBeVisible();
    await expect(link).toHaveAttribute('target', '_blank');
    expect(await link.getAttribute('href')).toMatch(/#\/raster\/lines$/);
    await expect(frame.locator('.app-header')).toHaveCount(0);
  });
});

// --- A new build deployed under an open tab -------------------------------------------------------------

/** A build as a host serves it: unknown paths get index.html as text/html (what broke the old tabs). */
function staticServer(): { server: Server; serve(dir: string): void; origin(): string } {
  let root = '';
  const types: Record<string, string> = {
    '.html': 'text/html',
    '.js': 'text/javascript',
    '.css': 'text/css',
    '.svg': 'image/svg+xml',
    '.woff2': 'font/woff2',
    '.json': 'application/json',
  };
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(
      /^(\.\.[/\\])+/,
      '',
    );
    let file = join(root, path === '/' ? 'index.html' : path);
    if (!existsSync(file) || statSync(file).isDirectory()) file = join(root, 'index.html');
    res.writeHead(200, {
      'Content-Type': types[extname(file)] ?? 'application/octet-stream',
      'Cache-Control': 'no-cache',
    });
    res.end(readFileSync(file));
  });
  return {
    server,
    serve: (dir) => (root = dir),
    origin: () => {
      const a = server.address();
      return typeof a === 'object' && a !== null ? `http://127.0.0.1:${a.port}` : '';
    },
  };
}

/** A second build of the same app: every script renamed (new hashes) and the worker's cache renamed. */
function nextBuild(from: string, to: string): void {
  cpSync(from, to, { recursive: true });
  const assets = join(to, 'assets');
  const renamed = readdirSync(assets).filter((f) => f.endsWith('.js'));
  const texts = [join(to, 'index.html'), join(to, 'sw.js'), ...renamed.map((f) => join(assets, f))];
  for (const f of renamed) cpSync(join(assets, f), join(assets, f.replace(/\.js$/, 'n.js')));
  for (const f of renamed) rmSync(join(assets, f));
  for (const t of texts) {
    const file = existsSync(t) ? t : t.replace(/\.js$/, 'n.js');
    let s = readFileSync(file, 'utf8');
    for (const f of renamed) s = s.split(f).join(f.replace(/\.js$/, 'n.js'));
    if (file.endsWith('sw.js')) s = s.replace(/const CACHE = 'cgc-([^']+)'/, "const CACHE = 'cgc-$1n'");
    writeFileSync(file, s);
  }
}

plain.describe('a new build under an open tab', () => {
  const host = staticServer();
  const dir = mkdtempSync(join(tmpdir(), 'cgc-builds-'));
  const v1 = join(dir, 'v1');
  const v2 = join(dir, 'v2');

  plain.beforeAll(async () => {
    cpSync('dist', v1, { recursive: true });
    nextBuild(v1, v2);
    await new Promise<void>((r) => host.server.listen(0, '127.0.0.1', r));
  });
  plain.afterAll(() => {
    host.server.close();
    rmSync(dir, { recursive: true, force: true });
  });

  const errorsOf = (page: Page): string[] => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    return errors;
  };

  plain(
    'the old tab still opens a chapter it had not loaded after another tab took the new build',
    async ({ browser }) => {
      const context = await browser.newContext();
      host.serve(v1);
      const oldTab = await context.newPage();
      const oldErrors = errorsOf(oldTab);
      await oldTab.goto(`${host.origin()}/#/`);
      await oldTab.waitForFunction(() => navigator.serviceWorker.controller !== null);

      host.serve(v2);
      const newTab = await context.newPage();
      await newTab.goto(`${host.origin()}/#/`);
      const reload = newTab.getByRole('button', { name: /Neu laden|Reload/ });
      await expect(reload).toBeVisible();
      await Promise.all([newTab.waitForEvent('load'), reload.click()]);

      // The old tab now opens a chapter whose chunk only the old build has.
      await oldTab.evaluate(() => (location.hash = '#/raster/lines'));
      await expect(oldTab.locator('.widget[data-widget="raster/lines"][data-ready="true"]')).toBeVisible();
      expect(oldErrors).toEqual([]);
      await context.close();
    },
  );

  plain(
    'a chunk that is gone offers a reload to the new version instead of an error',
    async ({ browser }) => {
      const context = await browser.newContext({ serviceWorkers: 'block' });
      const page = await context.newPage();
      const errors = errorsOf(page);
      host.serve(v1);
      await page.goto(`${host.origin()}/#/`);
      host.serve(v2);
      await page.evaluate(() => (location.hash = '#/raster/lines'));
      const reload = page.locator('.widget').getByRole('button', { name: /Neu laden|Reload/ });
      await expect(reload).toBeVisible();
      await expect(page.locator('.widget')).toContainText(/neue Version|new version/);
      await Promise.all([page.waitForEvent('load'), reload.click()]);
      await expect(page.locator('.widget[data-widget="raster/lines"][data-ready="true"]')).toBeVisible();
      expect(errors).toEqual([]);
      await context.close();
    },
  );
});
