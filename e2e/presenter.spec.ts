// The presenter stage as a lecturer at a projector uses it: one screen, no scrolling, step 0 first, the
// black-out, the key help, the drawer, the pen (mouse and touch), large canvas text.
import { CHAPTERS } from '../src/chapters/catalog';
import { axeViolations, expect, test } from './fixtures';
import type { Page } from '@playwright/test';

const WIDGETS = CHAPTERS.filter((c) => c.id !== 'practice').flatMap((c) =>
  c.widgets.map((w) => `#/${c.id}/${w.id}`),
);

async function openPresenting(page: Page, route: string): Promise<void> {
  await page.goto(`/${route}`);
  await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
  if (!(await page.locator('html.presenter').count())) await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
}

/** The box of the first match, or null when there is none. */
async function box(page: Page, selector: string) {
  const l = page.locator(selector).first();
  return (await l.count()) === 0 ? null : l.boundingBox();
}

async function expectOnStage(page: Page, route: string, when: string): Promise<void> {
  const vw = page.viewportSize();
  for (const sel of ['.widget canvas[role="img"]:visible', '.stepper:visible', '.widget > .live']) {
    const b = await box(page, sel);
    expect(b, `${route} ${sel} ${when}`).not.toBeNull();
    if (b === null || vw === null) continue;
    expect(b.y, `${route} ${sel} top ${when}`).toBeGreaterThanOrEqual(0);
    expect(b.y + b.height, `${route} ${sel} bottom ${when}`).toBeLessThanOrEqual(vw.height + 1);
    expect(b.x + Math.min(b.width, 40), `${route} ${sel} right ${when}`).toBeLessThanOrEqual(vw.width + 1);
  }
  expect(await page.evaluate(() => window.scrollY), `${route} scrollY ${when}`).toBe(0);
}

for (const [w, h] of [
  [1024, 768],
  [1920, 1080],
] as const) {
  test(`at ${w}×${h} every stepping widget fits one screen, opens on step 0 and never scrolls`, async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await page.setViewportSize({ width: w, height: h });
    let stepping = 0;
    for (const route of WIDGETS) {
      await openPresenting(page, route);
      // A widget whose stepper shows only for one setting (the shutter timeline) is not a stepping widget.
      if ((await page.locator('.widget .stepper:visible').count()) === 0) continue;
      stepping++;
      // Step 0: the first → is the first step.
      await expect(page.locator('.stepper:visible input[type="range"]').first(), route).toHaveValue('0');
      await expectOnStage(page, route, 'at step 0');
      for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
      await page.waitForTimeout(250);
      await expectOnStage(page, route, 'after ten steps');
    }
    expect(stepping).toBeGreaterThanOrEqual(10);
  });
}

test('canvas text is at least 18 px on the stage at 1024×768', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 768 });
  // Read back what is drawn: the size of every fillText call's font.
  await page.addInitScript(() => {
    const sizes: number[] = [];
    (window as unknown as { fontSizes: number[] }).fontSizes = sizes;
    // Wrapped and called with its own `this` below.
    // eslint-disable-next-line @typescript-eslint/unbound-method
    const fill = CanvasRenderingContext2D.prototype.fillText;
    CanvasRenderingContext2D.prototype.fillText = function (this: CanvasRenderingContext2D, ...a) {
      const px = /(\d+(?:\.\d+)?)px/.exec(this.font);
      const t = this.getTransform();
      if (px !== null) sizes.push(Number(px[1]) / (t.a || 1));
      return fill.apply(this, a);
    };
  });
  for (const route of ['#/raster/bresenham', '#/raster/scanline', '#/viewing/pipeline']) {
    await openPresenting(page, route);
    await page.evaluate(() => ((window as unknown as { fontSizes: number[] }).fontSizes.length = 0));
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(300);
    const sizes = await page.evaluate(() => (window as unknown as { fontSizes: number[] }).fontSizes);
    expect(sizes.length, route).toBeGreaterThan(0);
    expect(Math.min(...sizes), route).toBeGreaterThanOrEqual(18);
  }
});

test('black-out, key help, drawer and Esc in turn; axe clean with the drawer open and closed', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openPresenting(page, '#/raster/bresenham');
  await page.keyboard.press('b');
  await expect(page.locator('.stage-blackout')).toBeVisible();
  await page.keyboard.press('b');
  await expect(page.locator('.stage-blackout')).toBeHidden();
  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: /Tasten|Keys/ });
  await expect(help).toBeVisible();
  await expect(help.locator('kbd', { hasText: 'B · .' })).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  await expect(page.locator('html')).toHaveClass(/presenter/);
  // The drawer: O closes the side panels, the picture grows; O opens them again.
  const side = page.locator('.widget-side');
  const before = (await page.locator('.widget-figure').boundingBox())?.width ?? 0;
  await page.keyboard.press('o');
  await expect(side).toBeHidden();
  await expect
    .poll(async () => (await page.locator('.widget-figure').boundingBox())?.width ?? 0)
    .toBeGreaterThan(before);
  expect(await axeViolations(page)).toEqual([]);
  await page.keyboard.press('o');
  await expect(side).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(page.locator('html')).not.toHaveClass(/presenter/);
});

test('the pen draws with the mouse and with touch, undo and clear, kept per step, Esc ends it first', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openPresenting(page, '#/raster/bresenham');
  const inked = (): Promise<number> =>
    page.locator('.pen-canvas').evaluate((c: HTMLCanvasElement) => {
      const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      if (d !== undefined) for (let i = 3; i < d.length; i += 4) if ((d[i] ?? 0) > 0) n++;
      return n;
    });
  await page.keyboard.press('d');
  await expect(page.getByRole('toolbar', { name: /Stift|Pen/ })).toBeVisible();
  await page.mouse.move(200, 300);
  await page.mouse.down();
  await page.mouse.move(400, 320, { steps: 8 });
  await page.mouse.up();
  expect(await inked()).toBeGreaterThan(100);
  // Touch: a finger's pointer events on the overlay.
  await page.locator('.pen-canvas').evaluate((c) => {
    const ev = (type: string, x: number): PointerEvent =>
      new PointerEvent(type, { pointerId: 7, pointerType: 'touch', clientX: x, clientY: 500, bubbles: true });
    c.dispatchEvent(ev('pointerdown', 300));
    for (let x = 310; x <= 500; x += 10) c.dispatchEvent(ev('pointermove', x));
    c.dispatchEvent(ev('pointerup', 500));
  });
  const two = await inked();
  await page.keyboard.press('z');
  const one = await inked();
  expect(one).toBeGreaterThan(0);
  expect(one).toBeLessThan(two);
  // The strokes belong to this step: the next step has none, the way back shows them again.
  await page.getByRole('button', { name: /Pen off|Stift aus/ }).click();
  await page.keyboard.press('ArrowRight');
  await expect.poll(inked).toBe(0);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(inked).toBe(one);
  await page.keyboard.press('d');
  await page.getByRole('button', { name: /Clear all|Alles löschen/ }).click();
  expect(await inked()).toBe(0);
  // Esc leaves drawing first, then presenter mode.
  await page.keyboard.press('Escape');
  await expect(page.getByRole('toolbar', { name: /Stift|Pen/ })).toBeHidden();
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await page.keyboard.press('Escape');
  await expect(page.locator('html')).not.toHaveClass(/presenter/);
});

test('a lecture sequence of three setups: built, exported, imported in a fresh context, stepped to its end', async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  const setups = ['#/raster/bresenham?x0=0&y0=0&x1=3&y1=1', '#/colour/pickers', '#/raster/scanline'];
  for (const s of setups) {
    await page.goto(`/${s}`);
    await expect(page.locator('.widget[data-ready="true"]')).toBeVisible();
    await page.getByRole('button', { name: /Add to sequence|Zum Ablauf hinzufügen/ }).click();
  }
  await page.goto('/#/sequence');
  await expect(page.locator('.sequence-entry')).toHaveCount(3);
  await page.getByLabel(/Note on 1|Notiz zu 1/).fill('Erst die Normalisierung');
  await page.getByLabel(/Note on 1|Notiz zu 1/).blur();
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: /Export|exportieren/ }).click();
  const file = await (await download).path();

  // A fresh browser context (another lecturer's laptop): import, with a hostile entry added to the file.
  const fs = await import('node:fs');
  const json = JSON.parse(fs.readFileSync(file, 'utf8')) as { entries: { link: string }[] };
  expect(json.entries.map((e) => e.link)).toEqual(setups);
  json.entries.splice(1, 0, { link: 'javascript:alert(1)' }, { link: '#/removed/widget' });
  const ctx = await browser.newContext();
  const p2 = await ctx.newPage();
  const errors: string[] = [];
  p2.on('pageerror', (e) => errors.push(e.message));
  await p2.goto('/#/sequence');
  await p2.locator('#seq-import').setInputFiles({
    name: 'sequence.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(json)),
  });
  await expect(p2.locator('.sequence-entry')).toHaveCount(5);
  await expect(p2.locator('.sequence-entry textarea').first()).toHaveValue('Erst die Normalisierung');
  await p2.getByRole('button', { name: /^(Present|Präsentieren)$/ }).click();
  await expect(p2.locator('html')).toHaveClass(/presenter/);
  await expect(p2).toHaveURL(/#\/raster\/bresenham/);
  await expect(p2.locator('.widget[data-ready="true"]')).toBeVisible();
  // Through Bresenham's steps, then on: the two broken entries are named and skipped.
  for (let i = 0; i < 8 && !/colour/.test(p2.url()); i++) {
    await p2.keyboard.press('PageDown');
    await p2.waitForTimeout(150);
  }
  await expect(p2).toHaveURL(/#\/colour\/pickers/);
  await expect(p2.getByRole('alert').filter({ hasText: /javascript/ })).toBeVisible();
  await expect(p2.getByRole('alert').filter({ hasText: /removed\/widget/ })).toBeVisible();
  for (let i = 0; i < 40 && !/scanline/.test(p2.url()); i++) await p2.keyboard.press('PageDown');
  await expect(p2).toHaveURL(/#\/raster\/scanline/);
  for (let i = 0; i < 40; i++) await p2.keyboard.press('PageDown');
  await expect(
    p2.getByRole('status').filter({ hasText: /End of the sequence|Ende des Ablaufs/ }),
  ).toBeVisible();
  // PageUp goes back to the previous setup.
  for (let i = 0; i < 40 && /scanline/.test(p2.url()); i++) {
    await p2.keyboard.press('PageUp');
    await p2.waitForTimeout(150);
  }
  await expect(p2).toHaveURL(/#\/colour\/pickers/);
  expect(errors).toEqual([]);
  await ctx.close();
});

test('a sequence shared as one link is offered, taken, and a broken link is refused with a notice', async ({
  page,
}) => {
  await page.goto('/#/raster/bresenham');
  await page.getByRole('button', { name: /Add to sequence|Zum Ablauf hinzufügen/ }).click();
  await page.goto('/#/sequence');
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.getByRole('button', { name: /Copy as a link|Als Link kopieren/ }).click();
  const url = await page.evaluate(() => navigator.clipboard.readText());
  expect(url).toMatch(/#\/sequence\?s=[A-Za-z0-9_-]+$/);
  await page.getByRole('button', { name: /Remove all|Alles entfernen/ }).click();
  await expect(page.locator('.sequence-entry')).toHaveCount(0);
  await page.goto(url);
  await page.getByRole('button', { name: /Use it|Übernehmen/ }).click();
  await expect(page.locator('.sequence-entry')).toHaveCount(1);
  await page.goto('/#/sequence?s=%3Cscript%3E');
  await expect(page.getByRole('alert').filter({ hasText: /broken|beschädigt/ })).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
});
