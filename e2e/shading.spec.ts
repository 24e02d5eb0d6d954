// The lighting and shading chapter as a user: turn l and v, move the light over the sphere, change roughness; read the canvases.
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.widget-body')).toBeVisible();
}

/** The brightest pixel (by luma) of a canvas, and how many distinct opaque colours it has. */
async function canvasStats(
  page: Page,
  selector: string,
): Promise<{ col: number; row: number; luma: number; colours: number; w: number; half: number }> {
  return page
    .locator(selector)
    .first()
    .evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? new Uint8ClampedArray();
      let best = -1;
      let at = 0;
      const seen = new Set<number>();
      for (let i = 0; i < d.length; i += 4) {
        if ((d[i + 3] ?? 0) === 0) continue;
        const r = d[i] ?? 0;
        const g = d[i + 1] ?? 0;
        const b = d[i + 2] ?? 0;
        seen.add((r << 16) | (g << 8) | b);
        const y = 0.299 * r + 0.587 * g + 0.114 * b;
        if (y > best) {
          best = y;
          at = i / 4;
        }
      }
      // How many pixels are at least half as bright as the brightest: the highlight's size.
      let half = 0;
      for (let i = 0; i < d.length; i += 4) {
        if ((d[i + 3] ?? 0) === 0) continue;
        if (0.299 * (d[i] ?? 0) + 0.587 * (d[i + 1] ?? 0) + 0.114 * (d[i + 2] ?? 0) >= best / 2) half++;
      }
      return {
        col: at % c.width,
        row: Math.floor(at / c.width),
        luma: best,
        colours: seen.size,
        w: c.width,
        half,
      };
    }, undefined);
}

test.describe('Phong at one point', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/shading/phong'));

  test('the arrow keys turn the light; the link and the numbers follow', async ({ page }) => {
    const l = page.getByRole('button', { name: /^Light direction l: 40°/ });
    await l.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    await expect(page.getByRole('button', { name: /^Light direction l: 51°/ })).toBeFocused();
    await expect(page).toHaveURL(/light=51/);
    await expect(
      page.getByRole('spinbutton', { name: 'Direction to the light l (degrees from the normal)' }),
    ).toHaveValue('51');
  });

  test('moving the viewer changes the specular term, not the diffuse one', async ({ page }) => {
    const vals = page.locator('.ph-swatch-val');
    const diffuse = await vals.nth(1).textContent();
    const specular = await vals.nth(2).textContent();
    await page
      .getByRole('spinbutton', { name: 'Direction to the viewer v (degrees from the normal)' })
      .fill('10');
    await expect(vals.nth(2)).not.toHaveText(specular ?? '');
    await expect(vals.nth(1)).toHaveText(diffuse ?? '');
    // Viewer in the mirror direction of l (−40°): the specular factor is 1.
    await page
      .getByRole('spinbutton', { name: 'Direction to the viewer v (degrees from the normal)' })
      .fill('-40');
    await expect(vals.nth(2)).toHaveText('(1, 1, 1)');
  });

  test('a light from behind clamps diffuse and specular to 0 and says so', async ({ page }) => {
    await page
      .getByRole('spinbutton', { name: 'Direction to the light l (degrees from the normal)' })
      .fill('120');
    const vals = page.locator('.ph-swatch-val');
    await expect(vals.nth(1)).toHaveText('(0, 0, 0)');
    await expect(vals.nth(2)).toHaveText('(0, 0, 0)');
    await expect(page.locator('.live')).toContainText('behind the surface');
    await expect(page.locator('.watch-out').first()).toContainText('kambient · Iambient');
    await expect(page.locator('.watch-out').first().locator('sub').first()).toHaveText('ambient');
    await expect(page.locator('.watch-out').nth(1)).toContainText('r = 2(n·l)n − l');
  });

  test('labels show real subscripts: no raw _ or ^ between letters outside the formulas', async ({
    page,
  }) => {
    const text = await page.locator('.widget-body').evaluate((el) => {
      const c = el.cloneNode(true) as HTMLElement;
      for (const k of c.querySelectorAll('.katex')) k.remove();
      return c.textContent ?? '';
    });
    expect(text).not.toMatch(/[A-Za-z)][_^][A-Za-z]/);
    await expect(page.getByText('Shininess').locator('sub')).toHaveText('s');
    await expect(page.getByRole('spinbutton', { name: 'Shininess ns' })).toHaveValue('20');
    await expect(page.locator('.ph-plot-s-text .ph-script')).toHaveText(['n', 's']);
  });

  test('dragging the viewer handle with the mouse turns v', async ({ page }) => {
    const v = page.getByRole('button', { name: /^Viewer direction v/ });
    const stage = await page.locator('.ph-stage').boundingBox();
    const box = await v.boundingBox();
    if (stage === null || box === null) throw new Error('no layout');
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    // Straight up from the surface point: 0°.
    const ox = stage.x + (stage.width * 200) / 400;
    await page.mouse.move(ox, stage.y + stage.height * 0.1, { steps: 5 });
    await page.mouse.up();
    await expect(v).toHaveAccessibleName(/Viewer direction v: 0°/);
  });
});

test.describe('The three terms on a sphere', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/shading/terms'));

  test('moving the light moves the brightest pixel of the sum with it', async ({ page }) => {
    const before = await canvasStats(page, '.ps-sum canvas');
    // The default light is upper right: so is the highlight.
    expect(before.col).toBeGreaterThan(before.w / 2);
    expect(before.row).toBeLessThan(before.w / 2);
    const light = page.getByRole('button', { name: /^point light at/ });
    await light.focus();
    for (let k = 0; k < 7; k++) await page.keyboard.press('Shift+ArrowLeft');
    for (let k = 0; k < 7; k++) await page.keyboard.press('Shift+ArrowDown');
    await expect(page).toHaveURL(/lx=-0\.85/);
    const after = await canvasStats(page, '.ps-sum canvas');
    expect(after.col).toBeLessThan(after.w / 2);
    expect(after.row).toBeGreaterThan(after.w / 2);
    await expect(page.locator('.facts')).toContainText(`column ${after.col}, row ${after.row}`);
  });

  test('dragging the light with the mouse', async ({ page }) => {
    const stage = await page.locator('.ps-sum .sf-stage').boundingBox();
    const light = await page.getByRole('button', { name: /^point light at/ }).boundingBox();
    if (stage === null || light === null) throw new Error('no layout');
    await page.mouse.move(light.x + light.width / 2, light.y + light.height / 2);
    await page.mouse.down();
    await page.mouse.move(stage.x + stage.width * 0.2, stage.y + stage.height * 0.5, { steps: 6 });
    await page.mouse.up();
    const s = await canvasStats(page, '.ps-sum canvas');
    expect(s.col).toBeLessThan(s.w / 2);
    expect(Math.abs(s.row - s.w / 2)).toBeLessThan(s.w / 8);
  });

  test('the ambient watch-out gives a reason that tells the product from the sum; labels have real subscripts', async ({
    page,
  }) => {
    const watch = page.locator('.watch-out', { hasText: 'kambient · Iambient' });
    await expect(watch).toContainText('the sum can exceed 1');
    await expect(watch).toContainText('half as bright');
    const text = await page.locator('.widget-body').evaluate((el) => {
      const c = el.cloneNode(true) as HTMLElement;
      for (const k of c.querySelectorAll('.katex')) k.remove();
      return c.textContent ?? '';
    });
    expect(text).not.toMatch(/[A-Za-z)][_^][A-Za-z]/);
    // The reason holds on screen: half the ambient light, half the ambient sphere's colour.
    const ambient = async (): Promise<number> => (await canvasStats(page, '.ps-ambient canvas')).luma;
    const before = await ambient();
    await page.getByRole('spinbutton', { name: 'Ambient light Iambient' }).fill('0.1');
    await expect.poll(ambient).toBeLessThan(before);
  });

  test('ambient is one flat colour, diffuse is shaded; a directional light predicts the highlight at h', async ({
    page,
  }) => {
    expect((await canvasStats(page, '.ps-ambient canvas')).colours).toBe(1);
    expect((await canvasStats(page, '.ps-diffuse canvas')).colours).toBeGreaterThan(50);
    await page.getByLabel('Light type').selectOption('directional');
    await expect(page).toHaveURL(/kind=directional/);
    await expect(page.locator('.facts')).toContainText('h = (');
    await expect(page.getByRole('button', { name: /^directional light at/ })).toBeVisible();
  });
});

test.describe('Torrance-Sparrow', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/shading/torrance'));

  test('F at normal incidence is ((n − 1)/(n + 1))²; a rougher surface has a dimmer, wider highlight', async ({
    page,
  }) => {
    await expect(page.getByText('At normal incidence F(0°) = ((n − 1)/(n + 1))² = 0.04.')).toBeVisible();
    await page.getByRole('spinbutton', { name: 'Index of refraction n' }).fill('3');
    await expect(page.getByText('= 0.25.')).toBeVisible();
    await page.getByLabel('show the specular term only').check();
    await page.getByRole('spinbutton', { name: /^Roughness m/ }).fill('0.1');
    const smooth = await canvasStats(page, '.ts-ct canvas');
    await page.getByRole('spinbutton', { name: /^Roughness m/ }).fill('0.5');
    await expect(page).toHaveURL(/m=0\.5/);
    const rough = await canvasStats(page, '.ts-ct canvas');
    expect(rough.luma).toBeLessThan(smooth.luma);
    expect(rough.half).toBeGreaterThan(smooth.half);
    // The matched Phong sphere's caption names n<sub>s</sub> = (2/m² − 2)/4 = 1.5 (its text: "ns = 1.5").
    await expect(page.locator('.ts-phong figcaption')).toContainText('ns = 1.5');
  });
});

test.describe('Flat vs Gouraud vs Phong shading', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/shading/interp'));

  test('flat has one colour per visible face; Gouraud smooths; Phong keeps the lost highlight', async ({
    page,
  }) => {
    const flat = await canvasStats(page, '.is-flat canvas');
    const gouraud = await canvasStats(page, '.is-gouraud canvas');
    const label = (await page.locator('.is-flat canvas').getAttribute('aria-label')) ?? '';
    const faces = Number(/(\d+) visible triangles/.exec(label)?.[1] ?? '0');
    expect(faces).toBeGreaterThan(20);
    expect(flat.colours).toBeLessThanOrEqual(faces);
    expect(gouraud.colours).toBeGreaterThan(faces);

    await page.getByRole('button', { name: 'Example: the lost highlight' }).click();
    await expect(page).toHaveURL(/mesh=ico/);
    await expect(page).toHaveURL(/diff=gouraud-phong/);
    const g = await canvasStats(page, '.is-gouraud canvas');
    const p = await canvasStats(page, '.is-phong canvas');
    expect(p.luma).toBeGreaterThan(240);
    expect(g.luma).toBeLessThan(p.luma - 60);
    // The highlight sits in the middle of the view, on the face that looks at the camera.
    expect(Math.abs(p.col - p.w / 2)).toBeLessThan(p.w / 10);
    expect(Math.abs(p.row - p.w / 2)).toBeLessThan(p.w / 10);
    // The difference image is shown and is brightest where the highlight was lost.
    await expect(page.locator('.is-diff canvas')).toBeVisible();
    const d = await canvasStats(page, '.is-diff canvas');
    expect(Math.abs(d.col - p.col)).toBeLessThan(6);
    expect(Math.abs(d.row - p.row)).toBeLessThan(6);
    await expect(page.locator('.live')).toContainText('Difference Gouraud − Phong');
  });

  test('more tessellation brings Gouraud close to Phong; dragging orbits the camera', async ({ page }) => {
    await page.getByRole('combobox', { name: 'Difference image' }).selectOption('gouraud-phong');
    const stats = page.locator('.is-figure > p.hint').first();
    const coarse = Number(/difference (\d+)/.exec((await stats.textContent()) ?? '')?.[1] ?? '0');
    await page.getByRole('spinbutton', { name: /^Tessellation/ }).fill('40');
    await expect(page).toHaveURL(/tess=40/);
    const fine = Number(/difference (\d+)/.exec((await stats.textContent()) ?? '')?.[1] ?? '0');
    expect(fine).toBeLessThan(coarse);
    const box = await page.locator('.is-phong .sf-stage').boundingBox();
    if (box === null) throw new Error('no layout');
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 50, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect(page.getByRole('spinbutton', { name: /^Camera: turn/ })).not.toHaveValue('25');
  });
});

/** How many pixels of a canvas are pure white. */
async function whitePixels(page: Page, name: RegExp): Promise<number> {
  return page.getByRole('img', { name }).evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    if (d !== undefined)
      for (let i = 0; i < d.length; i += 4) if (d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255) n++;
    return n;
  });
}

test('light meeting matter: presets set the shares, too much light is refused, raw vectors clip the sphere, local differs from global', async ({
  page,
}) => {
  await english(page, '/#/shading/matter');
  const live = page.locator('.widget > .live');
  await page.getByRole('button', { name: 'clear glass' }).click();
  await expect(page.getByRole('button', { name: 'clear glass' })).toHaveAttribute('aria-pressed', 'true');
  await expect(live).toContainText('92 % refracted (θₜ = 22.5°) and transmitted, 4 % absorbed');
  await expect(page).toHaveURL(/trans=0\.92/);
  // Normalised nothing exceeds 1; with the raw vectors (r = 2, the light 5 away) part of the sphere is clipped white.
  expect(await whitePixels(page, /normalised vectors/)).toBe(0);
  expect(await whitePixels(page, /raw vectors/)).toBeGreaterThan(500);
  await expect(page.locator('[data-clipped]')).toContainText('% of the sphere’s area above 1');
  // A small sphere near the light: the raw factor stays below 1 (and the sphere too dark instead).
  await page.getByRole('spinbutton', { name: /^Sphere radius r/ }).fill('0.25');
  await page.getByRole('spinbutton', { name: /^Distance of the light/ }).fill('1.5');
  await expect(page.locator('[data-clipped]')).toHaveText(
    '0 % of the sphere’s area above 1 (clipped, white)',
  );
  // Local and global illumination are different pictures of the same scene.
  const pixels = (name: RegExp): Promise<string> =>
    page.getByRole('img', { name }).evaluate((el) => {
      const c = el as HTMLCanvasElement;
      return c.toDataURL();
    });
  expect(await pixels(/^Local illumination/)).not.toBe(await pixels(/^Global illumination/));
  // 60 % + 60 % reflected and scattered is more than all of the light: a message, the page stays.
  await page.getByRole('spinbutton', { name: /^reflected/ }).fill('0.6');
  await page.getByRole('spinbutton', { name: /^scattered/ }).fill('0.6');
  await expect(page.locator('.message').first()).toContainText('more than all of the light');
  await page.getByRole('button', { name: 'chalk' }).click();
  await expect(page.locator('.message').first()).toBeHidden();
});
