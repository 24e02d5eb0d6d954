// The colour chapter as a user: type a hex value, drag on the hue wheel, read the pictures' pixels back.
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.widget canvas').first()).toBeVisible();
}

/** RGBA of canvas pixel (x, row) in backing-store pixels. */
async function pixel(page: Page, selector: string, x: number, row: number): Promise<number[]> {
  return page
    .locator(selector)
    .first()
    .evaluate(
      (el: Element, [px, py]: readonly [number, number]) =>
        Array.from((el as HTMLCanvasElement).getContext('2d')?.getImageData(px, py, 1, 1).data ?? []),
      [x, row] as const,
    );
}

test.describe('linked pickers', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/colour/pickers'));

  test('typing a hex value updates every picker', async ({ page }) => {
    await page.getByRole('textbox', { name: 'Hex (#rrggbb)' }).fill('#336699');
    await expect(page.getByRole('spinbutton', { name: 'R (0–255)' })).toHaveValue('51');
    await expect(page.getByRole('spinbutton', { name: 'G (0–255)' })).toHaveValue('102');
    await expect(page.getByRole('spinbutton', { name: 'B (0–255)' })).toHaveValue('153');
    await expect(page.getByRole('spinbutton', { name: 'g (0–1)' })).toHaveValue('0.4');
    // C = 1 − 0.2, K = min(0.8, 0.6, 0.4) = 0.4; h = 210°, s = 66.7 %, v = 60 %.
    await expect(page.getByRole('spinbutton', { name: 'C', exact: true })).toHaveValue('0.8');
    await expect(page.getByRole('spinbutton', { name: 'K = min(C, M, Y)' })).toHaveValue('0.4');
    await expect(page.getByRole('spinbutton', { name: 'C − K' })).toHaveValue('0.4');
    await expect(page.getByRole('spinbutton', { name: 'H (degrees)' })).toHaveValue('210');
    await expect(page.getByRole('spinbutton', { name: 'S (%)' })).toHaveValue('66.7');
    await expect(page.getByRole('spinbutton', { name: 'V (%)' })).toHaveValue('60');
    await expect(page.locator('.facts')).toContainText('0.667');
    await expect(page).toHaveURL(/c=336699/);
    await expect(page.locator('.live')).toContainText('Colour #336699: RGB (51, 102, 153), HSV (210°');
  });

  test('a bad hex value is marked and changes nothing', async ({ page }) => {
    const hex = page.getByRole('textbox', { name: 'Hex (#rrggbb)' });
    await hex.fill('#12zz');
    await hex.press('Enter');
    await expect(hex).toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByText('Please enter #rrggbb')).toBeVisible();
    await expect(page.getByRole('spinbutton', { name: 'R (0–255)' })).toHaveValue('255');
  });

  test('dragging on the hue wheel changes the hue only', async ({ page }) => {
    await page.getByRole('textbox', { name: 'Hex (#rrggbb)' }).fill('#cc6666');
    await expect(page.getByRole('spinbutton', { name: 'S (%)' })).toHaveValue('50');
    const box = await page.locator('.wheel-canvas').boundingBox();
    if (box === null) throw new Error('no wheel');
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    const r = box.width * 0.44;
    // From the right (hue 0) up to the top (90°) and on to the left (180°), along the ring.
    await page.mouse.move(cx + r, cy);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) {
      const a = (k / 12) * Math.PI;
      await page.mouse.move(cx + r * Math.cos(a), cy - r * Math.sin(a));
    }
    await page.mouse.up();
    const hue = Number(await page.getByRole('spinbutton', { name: 'H (degrees)' }).inputValue());
    expect(Math.abs(hue - 180)).toBeLessThan(1.5);
    await expect(page.getByRole('spinbutton', { name: 'S (%)' })).toHaveValue('50');
    await expect(page.getByRole('spinbutton', { name: 'V (%)' })).toHaveValue('80');
    // Hue 180 with s = 0.5, v = 0.8 is (0.4, 0.8, 0.8): cyan-ish, the swatch hex says so.
    await expect(page.getByRole('spinbutton', { name: 'R (0–255)' })).toHaveValue('102');
    await expect(page.getByRole('spinbutton', { name: 'G (0–255)' })).toHaveValue('204');
  });

  test('the hue handle turns with the arrow keys; the lecture examples are one click away', async ({
    page,
  }) => {
    const handle = page.getByRole('button', { name: /^Hue 0°/ });
    await handle.focus();
    await page.keyboard.press('Shift+ArrowRight');
    await expect(page.getByRole('spinbutton', { name: 'H (degrees)' })).toHaveValue('10');
    await page.getByRole('button', { name: 'Green 120°' }).click();
    await expect(page.getByRole('textbox', { name: 'Hex (#rrggbb)' })).toHaveValue('#00ff00');
    await page.getByRole('button', { name: 'Black (x, 0 %, 0 %)' }).click();
    await expect(page.getByRole('textbox', { name: 'Hex (#rrggbb)' })).toHaveValue('#000000');
    // Hue undefined for greys: explained, and the wheel keeps 120°.
    await expect(page.locator('.grey-note')).toContainText('the hue is undefined');
    await expect(page.locator('.grey-note')).toContainText('120°');
    await expect(page.getByRole('spinbutton', { name: 'H (degrees)' })).toHaveValue('120');
    // The ring pixel at 120° is pure green in the picture.
    const px = await page.locator('.wheel-canvas').evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const r = (c.width / 2 - 2) * 0.89;
      const x = Math.floor(c.width / 2 + r * Math.cos((2 * Math.PI) / 3));
      const y = Math.floor(c.height / 2 - r * Math.sin((2 * Math.PI) / 3));
      return Array.from(c.getContext('2d')?.getImageData(x, y, 1, 1).data ?? []);
    });
    expect(px[1]).toBe(255);
    expect(Math.max(px[0] ?? 0, px[2] ?? 0)).toBeLessThan(15);
  });
});

test.describe('interpolation', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/colour/interpolation'));

  test('the gradients’ midpoint pixels read from the canvas match the core’s numbers in the table', async ({
    page,
  }) => {
    await page.getByRole('textbox', { name: 'Start colour a', exact: true }).fill('#ff0000');
    await page.getByRole('textbox', { name: 'End colour b', exact: true }).fill('#0000ff');
    const rows = page.locator('table.data tbody tr');
    await expect(rows).toHaveCount(3);
    for (const [i, space] of (['rgb', 'cmy', 'hsv'] as const).entries()) {
      const text = (await rows.nth(i).locator('td').nth(2).textContent()) ?? '';
      const expected = text
        .replace(/[()]/g, '')
        .split(',')
        .map((v) => Number(v.trim()));
      // Column 200 of 401 is t = 0.5 exactly; row 20 is clear of the probe notches.
      const px = await pixel(page, `canvas[data-space="${space}"]`, 200, 20);
      expect(px).toEqual([...expected, 255]);
    }
    // The lecture's warning: RGB (and CMY) give dark purple, HSV full magenta.
    expect(await pixel(page, 'canvas[data-space="rgb"]', 200, 20)).toEqual([128, 0, 128, 255]);
    expect(await pixel(page, 'canvas[data-space="hsv"]', 200, 20)).toEqual([255, 0, 255, 255]);
  });

  test('new end colours and a new position redraw the strips and the link', async ({ page }) => {
    await page.getByRole('button', { name: 'Blue → yellow' }).click();
    await page.getByRole('spinbutton', { name: 'Position t' }).fill('0.25');
    await expect(page).toHaveURL(/a=0000ff/);
    await expect(page).toHaveURL(/t=0.25/);
    const rgbText =
      (await page.locator('table.data tbody tr').first().locator('td').nth(2).textContent()) ?? '';
    expect(rgbText).toBe('(64, 64, 191)');
    // Column 100 of 401 is t = 0.25.
    expect(await pixel(page, 'canvas[data-space="rgb"]', 100, 20)).toEqual([64, 64, 191, 255]);
    expect(await pixel(page, 'canvas[data-space="cmy"]', 100, 20)).toEqual([64, 64, 191, 255]);
    await page.getByRole('button', { name: 'Step forward' }).click();
    await expect(page.locator('table.data caption')).toHaveText(/t = 0.3/);
  });
});

test.describe('mixing', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/colour/mixing'));

  /** The pixel at the point the widget publishes for region `mask` (data-p<mask> = "x,y"). */
  async function region(page: Page, mode: string, mask: number): Promise<number[]> {
    const sel = `canvas[data-mode="${mode}"]`;
    const at = (await page.locator(sel).getAttribute(`data-p${mask}`)) ?? '0,0';
    const [x, y] = at.split(',').map(Number);
    return pixel(page, sel, x ?? 0, y ?? 0);
  }

  test('every overlap region in the pictures has the colour the table reads out', async ({ page }) => {
    const tables = page.locator('table.data');
    for (const [t, mode] of (['additive', 'subtractive'] as const).entries()) {
      const rows = tables.nth(t).locator('tbody tr');
      await expect(rows).toHaveCount(7);
      const masks = [1, 2, 4, 3, 5, 6, 7];
      for (const [i, mask] of masks.entries()) {
        const text = (await rows.nth(i).locator('td').nth(1).textContent()) ?? '';
        const expected = text
          .replace(/[()]/g, '')
          .split(',')
          .map((v) => Number(v.trim()));
        expect(await region(page, mode, mask)).toEqual([...expected, 255]);
      }
    }
    expect(await region(page, 'additive', 7)).toEqual([255, 255, 255, 255]);
    expect(await region(page, 'subtractive', 7)).toEqual([0, 0, 0, 255]);
    expect(await region(page, 'subtractive', 3)).toEqual([0, 0, 255, 255]);
  });

  test('half-strength ink: the triple overlap is mid grey and the table says so', async ({ page }) => {
    await page.getByRole('spinbutton', { name: 'Ink cyan' }).fill('0.5');
    await page.getByRole('spinbutton', { name: 'Ink magenta' }).fill('0.5');
    await page.getByRole('spinbutton', { name: 'Ink yellow' }).fill('0.5');
    await expect(page).toHaveURL(/ic=0.5/);
    expect(await region(page, 'subtractive', 7)).toEqual([128, 128, 128, 255]);
    await expect(page.locator('table.data').nth(1).locator('tbody tr').last()).toContainText(
      '(128, 128, 128)',
    );
  });
});

test.describe('solids', () => {
  test.beforeEach(async ({ page }) => english(page, '/#/colour/solids'));

  /** The surface pixel at the centre of the mark (the ring leaves its middle untouched), and whether it is in front. */
  async function markPixel(page: Page, solid: string): Promise<{ px: number[]; visible: boolean }> {
    const sel = `canvas[data-solid="${solid}"]`;
    await expect(page.locator(sel)).toHaveAttribute('data-mark', /,/);
    const [x, y, vis] = ((await page.locator(sel).getAttribute('data-mark')) ?? '0,0,0')
      .split(',')
      .map(Number);
    return { px: await pixel(page, sel, x ?? 0, y ?? 0), visible: vis === 1 };
  }

  test('cut open at its value, the colour is on the surface of both solids: the marked pixel is that colour', async ({
    page,
  }) => {
    await page.getByRole('textbox', { name: 'Colour', exact: true }).fill('#3366cc');
    await page.getByRole('button', { name: 'From above', exact: true }).click();
    await expect(page).toHaveURL(/c=3366cc/);
    for (const solid of ['cube', 'cone']) {
      // The link is written at once, the picture (with its mark and its label) on the next frame: wait for
      // the drawing of this colour from above, or the mark of the previous drawing is read (issue 22, 7).
      await expect(page.locator(`canvas[data-solid="${solid}"]`)).toHaveAttribute(
        'aria-label',
        /turned by −90° and tilted by 85°, the colour #3366cc marked/,
      );
      const { px, visible } = await markPixel(page, solid);
      expect(visible).toBe(true);
      // Pixel-centre sampling moves the surface point by under a pixel: allow a few units per channel.
      for (const [i, want] of [0x33, 0x66, 0xcc].entries())
        expect(Math.abs((px[i] ?? 0) - want)).toBeLessThanOrEqual(6);
    }
  });

  test('dragging turns both solids; the arrow keys do too; without the cut the colour is inside', async ({
    page,
  }) => {
    const yaw = page.getByRole('spinbutton', { name: 'Turn about the vertical axis (degrees)' });
    await expect(yaw).toHaveValue('35');
    const box = await page.locator('canvas[data-solid="cone"]').boundingBox();
    if (box === null) throw new Error('no cone');
    const before = await page
      .locator('canvas[data-solid="cube"]')
      .evaluate((el) => (el as HTMLCanvasElement).toDataURL());
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++)
      await page.mouse.move(box.x + box.width / 2 - 10 * k, box.y + box.height / 2);
    await page.mouse.up();
    await expect(yaw).toHaveValue('65');
    await expect
      .poll(() =>
        page.locator('canvas[data-solid="cube"]').evaluate((el) => (el as HTMLCanvasElement).toDataURL()),
      )
      .not.toBe(before);
    await page.locator('canvas[data-solid="cube"]').focus();
    await page.keyboard.press('Shift+ArrowLeft');
    await expect(yaw).toHaveValue('80');
    await page.getByRole('checkbox', { name: 'Cut open at the colour’s value' }).uncheck();
    await expect(page).toHaveURL(/cut=0/);
    expect((await markPixel(page, 'cube')).visible).toBe(false);
    await expect(page.locator('canvas[data-solid="cube"]')).toHaveAttribute('aria-label', /far side/);
  });
});
