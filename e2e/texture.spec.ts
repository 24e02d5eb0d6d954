// The textures chapter as a user meets it: the probe's numbers against independently computed ones, the
// keyboard, the wrap modes, and the pictures' pixels.
import type { Page } from '@playwright/test';
import {
  buildMipChain,
  perspectiveCorrect,
  sampleBilinear,
  sampleNearest,
  sampleTrilinear,
  texel,
} from '../src/core';
import { encodePng } from '../src/render/png';
import { makePattern } from '../src/render/textures';
import { expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.tex-figure canvas').nth(1)).toBeVisible();
}

/** RGB of the figure's canvas at texture coordinates (u, v) of its window [u0, u1]². */
async function figureRGB(
  page: Page,
  figure: number,
  u: number,
  v: number,
  u0 = 0,
  u1 = 1,
): Promise<number[]> {
  return page
    .locator('.tex-figure canvas')
    .nth(figure)
    .evaluate(
      (el, [pu, pv, a, b]) => {
        const c = el as HTMLCanvasElement;
        const x = Math.round(((pu - a) / (b - a)) * c.width);
        const y = Math.round(((b - pv) / (b - a)) * c.height);
        const d = c.getContext('2d')?.getImageData(x, y, 1, 1).data;
        return d === undefined ? [] : [d[0] ?? 0, d[1] ?? 0, d[2] ?? 0];
      },
      [u, v, u0, u1] as const,
    );
}

const to8 = (x: number): number => Math.round(Math.min(1, Math.max(0, x)) * 255);

test.describe('Magnification: nearest vs bilinear', () => {
  test("opens on the lecture's example: four weights of ¼ and the core's bilinear sum", async ({ page }) => {
    await english(page, '/#/texture/magnify');
    const rows = page
      .getByRole('region', { name: 'The four texels of the bilinear interpolation' })
      .locator('tbody tr');
    await expect(rows).toHaveCount(5);
    for (let k = 0; k < 4; k++) await expect(rows.nth(k).locator('td').nth(3)).toHaveText('0.25');
    await expect(page.getByText("All four weights are ¼, as in the lecture's example.")).toBeVisible();
    const ref = sampleBilinear(makePattern('noise', 4), 0.5, 0.5, 'repeat');
    await expect(rows.nth(4).locator('td').nth(4)).toHaveText(
      ref.map((x) => String(Number(x.toFixed(2)))).join(', '),
    );
  });

  test('the probe moves by keyboard; numbers and link follow; the pictures show the samplers', async ({
    page,
  }) => {
    await english(page, '/#/texture/magnify?n=8&pattern=gradient');
    const probe = page.getByRole('button', { name: /^Probe \(0\.5, 0\.5\)$/ }).first();
    await probe.focus();
    for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowRight');
    await expect(page).toHaveURL(/pu=0\.56/);
    const tex = makePattern('gradient', 8);
    const w = sampleBilinear(tex, 0.56, 0.5, 'repeat');
    const rows = page
      .getByRole('region', { name: 'The four texels of the bilinear interpolation' })
      .locator('tbody tr');
    await expect(rows.nth(4).locator('td').nth(4)).toHaveText(
      w.map((x) => String(Number(x.toFixed(2)))).join(', '),
    );
    // Pixels: nearest shows texel (1, 6) flat at its centre; bilinear at a texel centre shows that texel too,
    // and between two centres the mean of both.
    const t16 = sampleNearest(tex, 1.5 / 8, 6.5 / 8);
    expect(await figureRGB(page, 0, 1.5 / 8, 6.5 / 8)).toEqual(t16.map(to8));
    const mid = sampleBilinear(tex, 2 / 8, 6.5 / 8, 'repeat').map(to8);
    const got = await figureRGB(page, 1, 2 / 8, 6.5 / 8);
    got.forEach((c, k) => expect(Math.abs(c - (mid[k] ?? -99))).toBeLessThanOrEqual(3));
  });

  test('outside [0, 1] the wrap mode decides: mirror reads the edge texel again', async ({ page }) => {
    await english(page, '/#/texture/magnify?view=wide&wrap=mirror&pu=1.1&pv=0.1&pattern=uvgrid&n=4');
    await expect(page.getByText(/Nearest neighbour: texel \(3, 0\)/).first()).toBeVisible();
    await page.getByLabel('Wrap mode').selectOption('repeat');
    await expect(page.getByText(/Nearest neighbour: texel \(0, 0\)/).first()).toBeVisible();
    await expect(page).not.toHaveURL(/wrap=/); // repeat is the default
    // The pixel at u = 1.1 in the nearest picture is texel (0, 0) of the UV grid.
    const t00 = sampleNearest(makePattern('uvgrid', 4), 0.1, 0.1).map(to8);
    expect(await figureRGB(page, 0, 1.1, 0.1, -0.5, 1.5)).toEqual(t00);
  });
});

test.describe('The mip-map pyramid', () => {
  test('stepping builds level 1 texel by texel with the ¼-sum; the trilinear numbers are the core’s', async ({
    page,
  }) => {
    await page.goto('/#/texture/mipmap');
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    const chain = buildMipChain(makePattern('noise', 4));
    const t00 = texel(chain[1]!, 0, 0);
    await page.getByRole('button', { name: 'Step forward' }).click();
    await expect(page).toHaveURL(/s=1/);
    const say = page.locator('.current-pixel');
    await expect(say).toContainText(
      'Step 2 of 6: texel (0, 0) of level 1 is ¼ of the sum of the 2×2 block below it on level 0:',
    );
    const shown = /\(([\d.]+), ([\d.]+), ([\d.]+)\)\.$/.exec((await say.textContent()) ?? '');
    expect(shown).not.toBeNull();
    t00.forEach((x, k) => expect(Math.abs(Number(shown?.[k + 1]) - x)).toBeLessThanOrEqual(0.0011));
    const tri = sampleTrilinear(chain, 0.3, 0.6, 0.5).map((x) => Number(x.toFixed(3)));
    await expect(page.getByText(`Equal to the core's trilinear sampler: (${tri.join(', ')}).`)).toBeVisible();
    // The probe moves by keyboard and the link follows.
    await page.getByRole('button', { name: /^Probe \(0\.3, 0\.6\) on level 0$/ }).focus();
    await page.keyboard.press('ArrowUp');
    await expect(page).toHaveURL(/pv=0\.61/);
  });
});

test.describe('Perspective-correct vs affine', () => {
  test("steps through the lecture's example with every intermediate row; the watch-out is there", async ({
    page,
  }) => {
    await page.goto('/#/texture/perspective');
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    await expect(page.getByText('Farbwerte homogenisieren', { exact: false })).toBeVisible();
    const rows = page.getByRole('region', { name: 'Vertices and homogenised vertices' }).locator('tbody tr');
    await expect(rows).toHaveCount(3);
    const fwd = page.getByRole('button', { name: 'Step forward' });
    await fwd.click();
    await expect(page).toHaveURL(/s=1/);
    const h = (r: number) => rows.nth(r).locator('td').nth(4);
    await expect(h(0)).toHaveText('(0, 0, 1)');
    await expect(h(1)).toHaveText('(0, 1/2, 1/2)');
    await expect(h(2)).toHaveText('(1/2, 0, 1/2)');
    await fwd.click();
    await expect(rows.nth(0).locator('td').nth(5)).toHaveText('1/3');
    await fwd.click();
    await expect(rows).toHaveCount(4);
    await expect(h(3)).toHaveText('(1/6, 1/6, 2/3)');
    await fwd.click();
    await expect(page.getByText('Perspective-correct: (u, v) = (1/4, 1/4).', { exact: false })).toBeVisible();
    await expect(page.locator('.current-pixel')).toContainText(
      '(u, v) = (1/4, 1/4); affine it would be (1/3, 1/3)',
    );
  });

  test('editing a depth changes the result to the core’s; a head-on quad has no warp, a tilted one has', async ({
    page,
  }) => {
    await page.goto('/#/texture/perspective?s=4&tilt=0');
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    await expect(page.getByText(/^0 of \d+ pixels \(0 %\) differ/)).toBeVisible();
    const zb = page.getByRole('spinbutton', { name: 'B: depth z' });
    await zb.fill('4');
    await zb.press('Enter');
    await expect(page).toHaveURL(/zb=4/);
    const want = perspectiveCorrect(
      [1 / 3, 1 / 3, 1 / 3],
      [
        [0, 0],
        [0, 1],
        [1, 0],
      ],
      [1, 4, 2],
    );
    // (0, 1/4 · 1/3 …): 2/7 and 1/7 for z = (1, 4, 2).
    expect(want.map((x) => x.toFixed(6))).toEqual([(2 / 7).toFixed(6), (1 / 7).toFixed(6)]);
    await expect(page.getByText('Perspective-correct: (u, v) = (2/7, 1/7).', { exact: false })).toBeVisible();
    await page.getByRole('spinbutton', { name: 'Tilt of the quad (degrees)' }).fill('70');
    await page.getByRole('spinbutton', { name: 'Tilt of the quad (degrees)' }).press('Enter');
    const diff = page.locator('.persp-diff');
    await expect(diff).not.toHaveText(/^0 of/);
    // The difference image has bright pixels; the two pictures differ in their pixels.
    const lit = await page
      .locator('.persp-quad canvas')
      .nth(2)
      .evaluate((el) => {
        const c = el as HTMLCanvasElement;
        const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; d !== undefined && i < d.length; i += 4) if ((d[i] ?? 0) > 60) n++;
        return n;
      });
    expect(lit).toBeGreaterThan(200);
  });
});

test.describe('Minification: aliasing and the pixel footprint', () => {
  const lambdaOf = async (page: Page): Promise<number> => {
    const text = ((await page.locator('.current-pixel').textContent()) ?? '').replace(/−/g, '-');
    return Number(/λ = (-?[\d.]+)/.exec(text)?.[1] ?? NaN);
  };

  test('λ of a pixel near the horizon is larger than near the camera; a click picks a pixel', async ({
    page,
  }) => {
    await page.goto('/#/texture/minify?py=98');
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    await expect(page.locator('.current-pixel')).toContainText('Pixel (80, 98) sees');
    const near = await lambdaOf(page);
    await page.getByRole('spinbutton', { name: 'Pixel y' }).fill('56');
    await expect(page.locator('.current-pixel')).toContainText('Pixel (80, 56) sees');
    const far = await lambdaOf(page);
    expect(far).toBeGreaterThan(near + 1);
    await expect(page.getByRole('region', { name: 'Which level each method reads' })).toContainText(
      'Trilinear',
    );
    // Clicking the reference picture at its pixel (20, 90) (2× enlarged) picks that pixel.
    const canvas = page.locator('.minify-image canvas').first();
    const box = await canvas.boundingBox();
    if (box === null) throw new Error('no canvas');
    await page.mouse.click(box.x + 20 * 2 + 1, box.y + 90 * 2 + 1);
    await expect(page).toHaveURL(/px=20/);
    await expect(page).toHaveURL(/py=90/);
    // The pixel button moves by keyboard: up is the row above.
    await page.getByRole('button', { name: 'Pixel (20, 90)' }).focus();
    await page.keyboard.press('ArrowUp');
    await expect(page).toHaveURL(/py=89/);
  });

  test('every method has an RMS against the reference; trilinear is closer than nearest', async ({
    page,
  }) => {
    await page.goto('/#/texture/minify?repeat=80');
    await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
    const rms = page.locator('.minify-figure .minify-rms');
    await expect(rms.nth(1)).toContainText('RMS error');
    const values = (await rms.allTextContents())
      .filter((t) => t !== '')
      .map((t) => Number(/RMS error ([\d.]+)/.exec(t)?.[1] ?? NaN));
    // Methods in order nearest, bilinear, mip-map, trilinear (pictures, then error images).
    expect(values).toHaveLength(8);
    expect(values[3]).toBeLessThan(values[0]!);
    // The sky above the horizon: a pixel there has no footprint.
    await page.getByRole('spinbutton', { name: 'Pixel y' }).fill('2');
    await expect(page.getByText('This pixel shows the sky')).toBeVisible();
  });
});

test.describe('Your own image', () => {
  test('a PNG becomes the texture (scaled down with a message); a non-image is refused and the texture stays', async ({
    page,
  }) => {
    await english(page, '/#/texture/magnify?pattern=checker&n=4');
    // A 2048×4 PNG, all red: scaled down to 1024×2, then box-filtered to the widget's 4×4.
    const w = 2048;
    const h = 4;
    const rgba = new Uint8Array(w * h * 4);
    for (let i = 0; i < w * h; i++) rgba.set([255, 0, 0, 255], i * 4);
    const png = Buffer.from(encodePng(w, h, rgba));
    const input = page.getByLabel(/^Your own image/);
    await input.setInputFiles({ name: 'red.png', mimeType: 'image/png', buffer: png });
    await expect(page.getByRole('status').filter({ hasText: 'red.png' })).toContainText(
      'scaled down from 2048×4 to 1024×2',
    );
    await expect.poll(() => figureRGB(page, 0, 0.6, 0.6)).toEqual([255, 0, 0]);
    // Not an image: a message, and the red texture stays.
    await input.setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await expect(
      page.getByText('“notes.txt” is not an image (PNG, JPEG or WebP): the previous texture stays.'),
    ).toBeVisible();
    expect(await figureRGB(page, 0, 0.6, 0.6)).toEqual([255, 0, 0]);
    // A file that claims to be a PNG but is not one fails to decode, with its own message.
    await input.setInputFiles({
      name: 'broken.png',
      mimeType: 'image/png',
      buffer: Buffer.from('not a png'),
    });
    await expect(page.getByText('“broken.png” could not be read as an image')).toBeVisible();
    // Dropped on the figures: the same path.
    const dt = await page.evaluateHandle(
      (bytes) => {
        const d = new DataTransfer();
        d.items.add(new File([new Uint8Array(bytes)], 'dropped.png', { type: 'image/png' }));
        return d;
      },
      Array.from(encodePng(2, 2, new Uint8Array(16).fill(255))),
    );
    await page.locator('.widget-figure').dispatchEvent('drop', { dataTransfer: dt });
    await expect(page.getByRole('status').filter({ hasText: 'dropped.png' })).toContainText('loaded (2×2)');
    await expect.poll(() => figureRGB(page, 0, 0.6, 0.6)).toEqual([255, 255, 255]);
    // Back to the pattern.
    await page.getByRole('button', { name: 'Use the pattern again' }).click();
    await expect.poll(() => figureRGB(page, 0, 0.6, 0.6)).not.toEqual([255, 255, 255]);
  });
});
