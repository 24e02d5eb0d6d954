// Matrix composition in 3D as a user: build and reorder a stack, read the product's cells, step, and find the F's faces in the rendered image.
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

// The view's start camera (src/widgets/transform-compose3d/view.ts CAMERA, kit/view3d.ts: 45° field of view, aspect 4:3).
const CAM = { yaw: 0.6, pitch: 0.4, dist: 9.5, center: [1.2, 1.2, 0.5] };

type Kind = 'front' | 'back' | 'side' | 'bg' | 'other';

/**
 * What the canvas shows around world point p: the pixels of a 5×5 patch around its projection, each classified as the
 * F's front (orange), back (purple), grey side, background or other. The projection is worked out here, independently
 * of the widget: lookAt from the orbit camera, then the perspective divide.
 */
async function seen(page: Page, p: [number, number, number]): Promise<Record<Kind, number>> {
  const pixels = await page.locator('.tf3d .view3d canvas').evaluate(
    (el, [q, cam]) => {
      const c = el as HTMLCanvasElement;
      const sub = (a: number[], b: number[]): number[] => a.map((v, i) => v - (b[i] ?? 0));
      const dot = (a: number[], b: number[]): number => a.reduce((s, v, i) => s + v * (b[i] ?? 0), 0);
      const cross = (a: number[], b: number[]): number[] => [
        (a[1] ?? 0) * (b[2] ?? 0) - (a[2] ?? 0) * (b[1] ?? 0),
        (a[2] ?? 0) * (b[0] ?? 0) - (a[0] ?? 0) * (b[2] ?? 0),
        (a[0] ?? 0) * (b[1] ?? 0) - (a[1] ?? 0) * (b[0] ?? 0),
      ];
      const norm = (a: number[]): number[] => a.map((v) => v / Math.hypot(...a));
      const cp = Math.cos(cam.pitch);
      const eye = [
        (cam.center[0] ?? 0) + cam.dist * cp * Math.sin(cam.yaw),
        (cam.center[1] ?? 0) + cam.dist * Math.sin(cam.pitch),
        (cam.center[2] ?? 0) + cam.dist * cp * Math.cos(cam.yaw),
      ];
      const w = norm(sub(eye, cam.center));
      const u = norm(cross([0, 1, 0], w));
      const v = cross(w, u);
      const d = sub(q, eye);
      const f = 1 / Math.tan(Math.PI / 8);
      const depth = -dot(w, d);
      const nx = ((f / (4 / 3)) * dot(u, d)) / depth;
      const ny = (f * dot(v, d)) / depth;
      const px = Math.round(((nx + 1) / 2) * c.width);
      const py = Math.round(((1 - ny) / 2) * c.height);
      const data = c.getContext('2d')?.getImageData(px - 2, py - 2, 5, 5).data ?? new Uint8ClampedArray();
      const out: number[][] = [];
      for (let i = 0; i < data.length; i += 4) out.push([data[i] ?? 0, data[i + 1] ?? 0, data[i + 2] ?? 0]);
      return out;
    },
    [p, CAM] as const,
  );
  const count: Record<Kind, number> = { front: 0, back: 0, side: 0, bg: 0, other: 0 };
  for (const [r = 0, g = 0, b = 0] of pixels) {
    // Light theme: front #e37400, back #7b1fa2, sides #c4c4c8, all shaded by 0.55 … 1; background #f3f4f6.
    if (Math.abs(r - 243) < 5 && Math.abs(g - 244) < 5 && Math.abs(b - 246) < 5) count.bg++;
    else if (r > 90 && r > 1.5 * g && b < 40) count.front++;
    else if (b > g + 50 && r > g + 30) count.back++;
    else if (Math.abs(r - g) < 12 && Math.abs(g - b) < 12 && r > 90) count.side++;
    else count.other++;
  }
  return count;
}

/** The patch around p is mostly (≥ 15 of 25 pixels) of this kind. */
async function expectSeen(page: Page, p: [number, number, number], kind: Kind): Promise<void> {
  await expect
    .poll(async () => (await seen(page, p))[kind], { message: `${kind} at (${p.join(', ')})` })
    .toBeGreaterThanOrEqual(15);
}

/** Hardly a pixel of this kind around p (ghost lines and axes may pass there, the F itself is gone). */
async function expectAbsent(page: Page, p: [number, number, number], kind: Kind): Promise<void> {
  await expect
    .poll(async () => (await seen(page, p))[kind], { message: `no ${kind} at (${p.join(', ')})` })
    .toBeLessThanOrEqual(2);
}

async function cells(page: Page): Promise<string[][]> {
  return page
    .getByTestId('product-cells')
    .locator('tr')
    .evaluateAll((trs) =>
      trs.map((tr) => Array.from(tr.querySelectorAll('td')).map((td) => td.textContent ?? '')),
    );
}

async function english(page: Page, route: string): Promise<void> {
  await page.emulateMedia({ colorScheme: 'light', reducedMotion: 'reduce' });
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.tf3d .view3d canvas')).toBeVisible({ timeout: 15_000 });
}

const RT = [
  ['0', '−1', '0', '0'],
  ['1', '0', '0', '3'],
  ['0', '0', '1', '0'],
  ['0', '0', '0', '1'],
];
const TR = [
  ['0', '−1', '0', '3'],
  ['1', '0', '0', '0'],
  ['0', '0', '1', '0'],
  ['0', '0', '0', '1'],
];

test.describe('composition in 3D', () => {
  test.describe.configure({ timeout: 60_000 });

  test('build a stack, reorder it: the product cells and the rendered F follow the maths; the link reproduces it', async ({
    page,
  }) => {
    await english(page, '/#/transform/compose3d?stack=');
    await expect(page.getByText('No operations: M is the identity.')).toBeVisible();
    // The F in its start pose: the front face of the stem, (0.2, 1, 0.4).
    await expectSeen(page, [0.2, 1, 0.4], 'front');

    await page.getByLabel('New operation').selectOption({ label: 'Translation' });
    await page.getByRole('button', { name: 'Add', exact: true }).click();
    await page.getByRole('spinbutton', { name: 'tx of M1' }).fill('3');
    await page.getByRole('spinbutton', { name: 'tz of M1' }).fill('0');
    await page.getByLabel('New operation').selectOption({ label: 'Rotation about the z-axis' });
    await page.getByRole('button', { name: 'Add', exact: true }).click();
    await page.getByRole('spinbutton', { name: 'Angle φ (degrees) of M1' }).fill('90');
    // The rotation went on the left: M = Rz(90°)·T(3, 0, 0), translate first, then rotate.
    await expect(page).toHaveURL(/stack=Rz%2890%29%3BT%283%2C0%2C0%29/);
    expect(await cells(page)).toEqual(RT);
    // The top arm's front, (1, 1.8, 0.4) → (4, 1.8, 0.4) → (−1.8, 4, 0.4); where T·R would put it stays empty.
    await expectSeen(page, [-1.8, 4, 0.4], 'front');
    await expectAbsent(page, [1.2, 1, 0.4], 'front');

    // Reorder with the button: T(3, 0, 0)·Rz(90°) rotates first: (1, 1.8, 0.4) → (−1.8, 1, 0.4) → (1.2, 1, 0.4).
    await page.getByRole('button', { name: 'Move M2 left in the product' }).click();
    expect(await cells(page)).toEqual(TR);
    await expectSeen(page, [1.2, 1, 0.4], 'front');
    await expectAbsent(page, [-1.8, 4, 0.4], 'front');
    await expect(page.locator('.live')).toContainText('top (0, 2, 0) at (1, 0, 0)');

    // Reorder with the keyboard: Alt+Arrow down on M1 swaps back.
    await page.getByRole('listitem', { name: /^M1 = Translation/ }).focus();
    await page.keyboard.press('Alt+ArrowDown');
    await expect(page.getByRole('listitem', { name: /^M2 = Translation/ })).toBeFocused();
    expect(await cells(page)).toEqual(RT);
    await expectSeen(page, [-1.8, 4, 0.4], 'front');
    await page.keyboard.press('Alt+ArrowUp');
    await expect(page.getByRole('listitem', { name: /^M1 = Translation/ })).toBeFocused();
    expect(await cells(page)).toEqual(TR);

    // Reorder by dragging the grip of M2 above M1: back to Rz(90°)·T(3, 0, 0).
    const grip = page.locator('.op-item').nth(1).locator('.op-grip');
    const target = await page.locator('.op-item').nth(0).boundingBox();
    const g = await grip.boundingBox();
    if (target === null || g === null) throw new Error('no layout');
    await page.mouse.move(g.x + g.width / 2, g.y + g.height / 2);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++)
      await page.mouse.move(g.x + g.width / 2, g.y + ((target.y + 5 - g.y) * k) / 8);
    await page.mouse.up();
    expect(await cells(page)).toEqual(RT);
    await page.getByRole('button', { name: 'Move M2 left in the product' }).click();
    expect(await cells(page)).toEqual(TR);

    // The link reproduces the stack in a fresh page.
    const url = page.url();
    expect(url).toContain('stack=T%283%2C0%2C0%29%3BRz%2890%29');
    const other = await page.context().newPage();
    await other.emulateMedia({ colorScheme: 'light', reducedMotion: 'reduce' });
    await other.goto(url);
    await expect(other.getByTestId('product-cells')).toBeVisible({ timeout: 15_000 });
    expect(await cells(other)).toEqual(TR);
    await expectSeen(other, [1.2, 1, 0.4], 'front');
    await other.close();
  });

  test('stepping applies the factors right to left; the axes reading ends in the same picture', async ({
    page,
  }) => {
    await english(page, '/#/transform/compose3d?stack=T(3,0,0);Rz(90)');
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await expect(page.locator('.step-text')).toHaveText(/^No factor yet/);
    await expectSeen(page, [0.2, 1, 0.4], 'front');
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    // Rz(90°) acts first: (0.2, 1, 0.4) → (−1, 0.2, 0.4).
    await expect(page.locator('.step-text')).toContainText('M2 = Rotation about the z-axis 90° acts');
    await expectSeen(page, [-1, 0.2, 0.4], 'front');
    await expectAbsent(page, [0.2, 1, 0.4], 'front');
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await expectSeen(page, [2, 0.2, 0.4], 'front');

    await page.getByLabel('Reading of the product').selectOption('axes');
    await expect(page).toHaveURL(/read=axes/);
    await expectSeen(page, [2, 0.2, 0.4], 'front');
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    // Moving axes: T(3, 0, 0) moves the frame first; the F sits in it, its stem at (3.2, 1, 0.4).
    await expect(page.locator('.step-text')).toContainText('M1 = Translation (3, 0, 0) moves the axes');
    await expectSeen(page, [3.2, 1.2, 0.4], 'front');
  });

  test('a reflection shows the back of the F; a shear fills the lecture’s column; the view turns', async ({
    page,
  }) => {
    await english(page, '/#/transform/compose3d?stack=Mxy');
    expect((await cells(page))[2]).toEqual(['0', '0', '−1', '0']);
    await expect(page.getByText('det M = −1')).toBeVisible();
    // Mirrored in the xy-plane, the front (now at z = −0.4) faces away; the camera sees the back at z = 0.
    await expectSeen(page, [0.2, 1, 0], 'back');

    await page.getByRole('button', { name: 'Remove all' }).click();
    await page.getByLabel('New operation').selectOption({ label: 'Shear of the x-axis' });
    await page.getByRole('button', { name: 'Add', exact: true }).click();
    await page.getByRole('spinbutton', { name: 'nz of M1' }).fill('1');
    // Hx(n_y, n_z): the first column becomes (1, n_y, n_z).
    expect((await cells(page)).map((r) => r[0])).toEqual(['1', '0.5', '1', '0']);

    const canvas = page.locator('.tf3d .view3d canvas');
    const before = await canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
    await canvas.focus();
    await page.keyboard.press('Shift+ArrowLeft');
    const after = await canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
    expect(after).not.toBe(before);
  });

  test('a preset loads a product, and a hostile stack falls back with a notice', async ({ page }) => {
    await english(page, '/#/transform/compose3d');
    await page.getByLabel('Preset').selectOption('plane');
    await page.getByRole('button', { name: 'Load preset' }).click();
    await expect(page).toHaveURL(/stack=Rz%2845%29%3BMxz%3BRz%28-45%29/);
    await expect(page.locator('.op-item')).toHaveCount(3);
    // Reflection across x = y swaps x and y.
    expect((await cells(page)).slice(0, 3)).toEqual([
      ['0', '1', '0', '0'],
      ['1', '0', '0', '0'],
      ['0', '0', '1', '0'],
    ]);
    await page.goto('/#/transform/compose3d?stack=T(1,1,1);alert(1)');
    await expect(page.getByText(/stack/).first()).toBeVisible();
    await expect(page.locator('.op-item')).toHaveCount(3);
    await expect(page.getByRole('listitem', { name: /^M1 = Translation \(2, 0, 1\)/ })).toBeVisible();
  });
});

test('presenter mode redraws the 3D view on the projection theme’s dark background; → and Home step', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'light', reducedMotion: 'reduce' });
  await page.goto('/#/transform/compose3d?stack=T(3,0,0);Rz(90)');
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  const canvas = page.locator('.tf3d .view3d canvas');
  await expect(canvas).toBeVisible({ timeout: 15_000 });
  const corner = (): Promise<number[]> =>
    canvas.evaluate((c) =>
      Array.from((c as HTMLCanvasElement).getContext('2d')?.getImageData(3, 3, 1, 1).data ?? []),
    );
  expect(await corner()).toEqual([243, 244, 246, 255]);
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await expect.poll(corner).toEqual([17, 17, 17, 255]);
  await page.keyboard.press('Home');
  await expect(page.locator('.step-text')).toHaveText(/^No factor yet/);
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.step-text')).toContainText('M2 = Rotation about the z-axis 90° acts');
});

/** Pixels of the F's front colour in the whole 3D view. */
async function frontPixels(page: Page): Promise<number> {
  return page.locator('.tf3d .view3d canvas').evaluate((el) => {
    const c = el as HTMLCanvasElement;
    const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? new Uint8ClampedArray();
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i] ?? 0;
      const g = d[i + 1] ?? 0;
      const b = d[i + 2] ?? 0;
      if (r > 90 && r > 1.5 * g && b < 40) n++;
    }
    return n;
  });
}

test('a far translation stays in the picture (the camera backs off); + and − zoom the focused view', async ({
  page,
}) => {
  await english(page, '/#/transform/compose3d?stack=T(10,0,0)');
  // Without moving back only a sliver of the F at x = 10 shows (about 90 front pixels, fitted about 1800).
  await expect.poll(() => frontPixels(page)).toBeGreaterThan(800);
  const fitted = await frontPixels(page);
  // Zoom out: the F shrinks; zoom back in: it grows again (the camera looks at the fixed centre, so the
  // fitted F near the edge of the picture is the most that zooming in keeps in view).
  const canvas = page.locator('.tf3d .view3d canvas');
  await canvas.focus();
  for (let i = 0; i < 3; i++) await canvas.press('-');
  await expect.poll(() => frontPixels(page)).toBeLessThan(fitted * 0.8);
  const small = await frontPixels(page);
  for (let i = 0; i < 3; i++) await canvas.press('+');
  await expect.poll(() => frontPixels(page)).toBeGreaterThan(small * 1.2);
});

test('two fingers pinch the 3D view: spreading them zooms in', async ({ page }) => {
  await english(page, '/#/transform/compose3d?stack=');
  await expect.poll(() => frontPixels(page)).toBeGreaterThan(500);
  const before = await frontPixels(page);
  // Two touch pointers 40 px apart around the F, then spread to 120 px (pointer events as a touch screen sends them).
  await page.locator('.tf3d .view3d canvas').evaluate((el) => {
    const r = el.getBoundingClientRect();
    const cx = r.left + r.width * 0.45;
    const cy = r.top + r.height * 0.5;
    const send = (type: string, id: number, x: number): void => {
      el.dispatchEvent(
        new PointerEvent(type, {
          pointerId: id,
          pointerType: 'touch',
          clientX: x,
          clientY: cy,
          bubbles: true,
          cancelable: true,
        }),
      );
    };
    send('pointerdown', 11, cx - 20);
    send('pointerdown', 12, cx + 20);
    for (let k = 1; k <= 4; k++) {
      send('pointermove', 11, cx - 20 - 10 * k);
      send('pointermove', 12, cx + 20 + 10 * k);
    }
    send('pointerup', 11, cx - 60);
    send('pointerup', 12, cx + 60);
  });
  await expect.poll(() => frontPixels(page)).toBeGreaterThan(before * 1.5);
});
