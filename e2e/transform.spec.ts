// The transformations chapter as a user: build and reorder a stack, read the product's cells and the drawn F.
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';

/** The world-to-pixel map of the nth scene canvas (its data attributes) and where the canvas sits on the page. */
async function canvasMap(page: Page, nth: number) {
  return page
    .locator('canvas.scene-canvas')
    .nth(nth)
    .evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const r = c.getBoundingClientRect();
      const d = c.dataset;
      return {
        ox: Number(d.ox),
        oy: Number(d.oy),
        scale: Number(d.scale),
        left: r.left,
        top: r.top,
        k: r.width / c.width,
      };
    });
}

/** The RGBA values of the (2r + 1)² device pixels around world point (x, y) of the nth scene canvas, row by row. */
async function pixelsAt(page: Page, x: number, y: number, r: number, nth: number): Promise<number[]> {
  const m = await canvasMap(page, nth);
  const px = Math.round(m.ox + x * m.scale);
  const py = Math.round(m.oy - y * m.scale);
  return page
    .locator('canvas.scene-canvas')
    .nth(nth)
    .evaluate(
      (el, [cx, cy, rr]) =>
        Array.from(
          (el as HTMLCanvasElement).getContext('2d')?.getImageData(cx - rr, cy - rr, 2 * rr + 1, 2 * rr + 1)
            .data ?? [],
        ),
      [px, py, r] as const,
    );
}

/** The RGBA at world point (x, y) of the nth scene canvas. */
async function worldRGBA(page: Page, x: number, y: number, nth = 0): Promise<number[]> {
  return pixelsAt(page, x, y, 0, nth);
}

/** The darkest RGBA within r device pixels of world point (x, y) of the nth scene canvas (a thin line's pixels). */
async function darkestNear(page: Page, x: number, y: number, r = 2, nth = 0): Promise<number[]> {
  const data = await pixelsAt(page, x, y, r, nth);
  let best = 0;
  for (let i = 0; i < data.length; i += 4) {
    const sum = (j: number): number => (data[j] ?? 0) + (data[j + 1] ?? 0) + (data[j + 2] ?? 0);
    if (sum(i) < sum(best)) best = i;
  }
  return data.slice(best, best + 4);
}

/** The page position (CSS px) of world point (x, y) on the nth scene canvas. */
async function worldToPage(page: Page, x: number, y: number, nth = 0): Promise<{ x: number; y: number }> {
  const m = await canvasMap(page, nth);
  return { x: m.left + (m.ox + x * m.scale) * m.k, y: m.top + (m.oy - y * m.scale) * m.k };
}

/** Formula boxes whose content is wider than the box (it would scroll, hiding a column). */
async function overflowingFormulas(page: Page): Promise<string[]> {
  await expect(page.locator('.widget .katex').first()).toBeVisible();
  return page
    .locator('.widget .formula')
    .evaluateAll((els) =>
      els
        .filter((e) => e.getClientRects().length > 0 && e.scrollWidth > e.clientWidth + 1)
        .map((e) => `${e.getAttribute('aria-label') ?? ''}: ${e.scrollWidth} > ${e.clientWidth}`),
    );
}

/** A CSS colour variable as [r, g, b, 255]. */
async function cssRGBA(page: Page, name: string): Promise<number[]> {
  const hex = await page.evaluate(
    (n) => getComputedStyle(document.documentElement).getPropertyValue(n).trim(),
    name,
  );
  // The palette's colours are registered as <color>: they come back resolved, as rgb().
  const rgb = /^rgb\((\d+), (\d+), (\d+)\)$/.exec(hex);
  if (rgb !== null) return [Number(rgb[1]), Number(rgb[2]), Number(rgb[3]), 255];
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex);
  if (m === null) throw new Error(`unexpected colour ${hex}`);
  return [parseInt(m[1] ?? '0', 16), parseInt(m[2] ?? '0', 16), parseInt(m[3] ?? '0', 16), 255];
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
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('canvas.scene-canvas').first()).toBeVisible({ timeout: 15_000 });
}

// Waits out the step animation (320 ms) before reading pixels.
async function settle(page: Page): Promise<void> {
  await page.waitForTimeout(450);
}

test.describe('composition in 2D', () => {
  // Many steps on a shared, loaded machine: give the long walk-through room.
  test.describe.configure({ timeout: 60_000 });
  test('build a stack, reorder it: the product cells and the drawn F follow the maths', async ({ page }) => {
    await english(page, '/#/transform/compose2d?stack=');
    await expect(page.getByText('No operations: M is the identity.')).toBeVisible();
    const accent = await cssRGBA(page, '--accent');

    await page.getByLabel('New operation').selectOption({ label: 'Translation' });
    await page.getByRole('button', { name: 'Add', exact: true }).click();
    await page.getByRole('spinbutton', { name: 'tx of M1' }).fill('3');
    await page.getByRole('spinbutton', { name: 'ty of M1' }).fill('0');
    await page.getByLabel('New operation').selectOption({ label: 'Rotation' });
    await page.getByRole('button', { name: 'Add', exact: true }).click();
    // The rotation went on the left: M = R(φ)·T(3, 0).
    await page.getByRole('spinbutton', { name: 'Angle φ (degrees) of M1' }).fill('90');
    await expect(page).toHaveURL(/stack=R%2890%29%3BT%283%2C0%29/);
    // R(90°)·T(3, 0): translate first, then rotate.
    expect(await cells(page)).toEqual([
      ['0', '−1', '0'],
      ['1', '0', '3'],
      ['0', '0', '1'],
    ]);
    await settle(page);
    // A point of the F's stem, (0.2, 1), goes to (3.2, 1) and then to (−1, 3.2).
    expect(await worldRGBA(page, -1, 3.2)).toEqual(accent);
    expect(await worldRGBA(page, 2, 0.2)).not.toEqual(accent);

    // Reorder with the button: T(3, 0)·R(90°) rotates first: (0.2, 1) → (−1, 0.2) → (2, 0.2).
    await page.getByRole('button', { name: 'Move M2 left in the product' }).click();
    expect(await cells(page)).toEqual([
      ['0', '−1', '3'],
      ['1', '0', '0'],
      ['0', '0', '1'],
    ]);
    await settle(page);
    expect(await worldRGBA(page, 2, 0.2)).toEqual(accent);
    expect(await worldRGBA(page, -1, 3.2)).not.toEqual(accent);
    await expect(page.locator('.live')).toContainText('top (0, 2) at (1, 0)');

    // Reorder with the keyboard: Alt+Arrow down on M1 swaps back.
    await page.getByRole('listitem', { name: /^M1 = Translation/ }).focus();
    await page.keyboard.press('Alt+ArrowDown');
    await expect(page.getByRole('listitem', { name: /^M2 = Translation/ })).toBeFocused();
    expect((await cells(page))[1]).toEqual(['1', '0', '3']);

    // Reorder by dragging the grip of M2 above M1.
    const grip = page.locator('.op-item').nth(1).locator('.op-grip');
    const target = await page.locator('.op-item').nth(0).boundingBox();
    const g = await grip.boundingBox();
    if (target === null || g === null) throw new Error('no layout');
    await page.mouse.move(g.x + g.width / 2, g.y + g.height / 2);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++)
      await page.mouse.move(g.x + g.width / 2, g.y + ((target.y + 5 - g.y) * k) / 8);
    await page.mouse.up();
    expect((await cells(page))[0]).toEqual(['0', '−1', '3']);

    // The link reproduces the stack in a fresh page.
    const url = page.url();
    expect(url).toContain('stack=T%283%2C0%29%3BR%2890%29');
    const other = await page.context().newPage();
    await other.goto(url);
    await expect(other.getByTestId('product-cells')).toBeVisible({ timeout: 15_000 });
    expect(await cells(other)).toEqual([
      ['0', '−1', '3'],
      ['1', '0', '0'],
      ['0', '0', '1'],
    ]);
    await other.close();
  });

  test('stepping applies the factors right to left; the axes reading ends in the same picture', async ({
    page,
  }) => {
    await english(page, '/#/transform/compose2d?stack=T(3,0);R(90)');
    const accent = await cssRGBA(page, '--accent');
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await settle(page);
    expect(await worldRGBA(page, 0.2, 1)).toEqual(accent);
    await expect(page.locator('.step-text')).toHaveText(/^No factor yet/);
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    // R(90°) acts first: (0.2, 1) → (−1, 0.2).
    await expect(page.locator('.step-text')).toContainText('M2 = Rotation 90° acts');
    await settle(page);
    expect(await worldRGBA(page, -1, 0.2)).toEqual(accent);
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await settle(page);
    expect(await worldRGBA(page, 2, 0.2)).toEqual(accent);

    await page.getByLabel('Reading of the product').selectOption('axes');
    await expect(page).toHaveURL(/read=axes/);
    await settle(page);
    expect(await worldRGBA(page, 2, 0.2)).toEqual(accent);
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    // Moving axes: T(3, 0) moves the frame first, the F sits at (3.2, 1) in it.
    await expect(page.locator('.step-text')).toContainText('M1 = Translation (3, 0) moves the axes');
    await settle(page);
    expect(await worldRGBA(page, 3.2, 1)).toEqual(accent);
  });

  test('a preset loads a product, and a hostile stack falls back with a notice', async ({ page }) => {
    await english(page, '/#/transform/compose2d');
    await page.getByLabel('Preset').selectOption('pivot');
    await page.getByRole('button', { name: 'Load preset' }).click();
    await expect(page).toHaveURL(/stack=T%282%2C1%29%3BR%2860%29%3BT%28-2%2C-1%29/);
    await expect(page.locator('.op-item')).toHaveCount(3);
    await page.goto('/#/transform/compose2d?stack=T(1,1);alert(1)');
    await expect(page.getByText(/stack/).first()).toBeVisible();
    await expect(page.locator('.op-item')).toHaveCount(3);
    await expect(page.getByRole('listitem', { name: /^M1 = Translation \(3, 1\)/ })).toBeVisible();
  });
  test('a link opens on step 0, so → applies the first factor (it used to open on the last step)', async ({
    page,
  }) => {
    await english(page, '/#/transform/compose2d?stack=T(3,0);R(90)');
    await expect(page.locator('.step-text')).toHaveText(/^No factor yet/);
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await expect(page.locator('.step-text')).toContainText('M2 = Rotation 90° acts');
    // The shear's watch-out stands beside the stack, whose product shows the 3×3 shear.
    await page.getByLabel('Preset').selectOption({ label: 'Lecture example: shear in x by 0.5' });
    await page.getByRole('button', { name: 'Load preset' }).click();
    await expect(page).toHaveURL(/stack=Hx%280\.5%29/);
    expect((await cells(page))[0]).toEqual(['1', '0.5', '0']);
    await expect(page.locator('.watch-out').filter({ hasText: '2×3 matrix' })).toBeVisible();
  });
});

test.describe('homogeneous coordinates', () => {
  test('the matrix acts on (x, y, 1): editing t moves the image, the keyboard moves p', async ({ page }) => {
    await english(page, '/#/transform/homogeneous');
    const good = await cssRGBA(page, '--good');
    await expect(page.locator('.live')).toHaveText(
      'p = (1.5, 1) goes to p′ = (4, 2); the origin goes to t = (2, 1).',
    );
    expect(await worldRGBA(page, 4, 2)).toEqual(good);
    await page.getByRole('spinbutton', { name: 'M row 1, column 3' }).fill('-1');
    await expect(page.locator('.live')).toContainText('p′ = (1, 2)');
    await expect(page).toHaveURL(/t1=-1/);
    expect(await worldRGBA(page, 1, 2)).toEqual(good);
    const handle = page.getByRole('button', { name: /^Point p at/ });
    await handle.focus();
    await page.keyboard.press('Shift+ArrowUp');
    await expect(handle).toHaveAccessibleName(/Point p at \(1\.5, 2\)/);
    // (1.5, 2) → (1.5 + 0.5·2 − 1, 2 + 1) = (1.5, 3).
    await expect(page.locator('.live')).toContainText('p′ = (1.5, 3)');
  });

  test('(x², y²) fails: the only candidate matrix is the identity and misses f(p)', async ({ page }) => {
    await english(page, '/#/transform/homogeneous?px=2&py=1.5');
    await page.getByLabel('Map', { exact: true }).selectOption('square');
    await expect(page.locator('.live')).toHaveText(
      'f(p) = (4, 2.25), the only fitting matrix would give (2, 1.5): (x², y²) is no matrix.',
    );
    await expect(page.getByText('Linearity fails: f(2p) = (16, 9), but 2·f(p) = (8, 4.5).')).toBeVisible();
    expect(await worldRGBA(page, 4, 2.25)).toEqual(await cssRGBA(page, '--good'));
    await expect(page.getByRole('group', { name: 'Matrix M (the last row stays 0 0 1)' })).toBeHidden();
  });
  test('(x², y²) bends the diagonals: a point of the bent image of y = x + 2 is drawn', async ({ page }) => {
    await english(page, '/#/transform/homogeneous?px=2&py=1.5&map=square');
    await expect(page.locator('.live')).toContainText('(x², y²) is no matrix');
    // y = x + 2 at x = −1.35 goes to (1.8225, 0.4225): off every grid line's image and off the straight originals.
    const bg = await cssRGBA(page, '--grid-bg');
    const px = await darkestNear(page, 1.8225, 0.4225);
    expect(px).not.toEqual(bg);
    expect((px[0] ?? 255) + (px[1] ?? 255) + (px[2] ?? 255)).toBeLessThan(450);
    await expect(page.getByText(/the diagonals \(dark; grey dashes before\) become curves/)).toBeVisible();
  });

  test('the lecture’s examples load as 3×3 matrices; the shear’s watch-out names the 2×3 slip', async ({
    page,
  }) => {
    await english(page, '/#/transform/homogeneous');
    await page.getByLabel('Example from the lecture').selectOption({ label: 'Shear in x by 0.5' });
    await page.getByRole('button', { name: 'Load example' }).click();
    await expect(page).toHaveURL(/t1=0/);
    await expect(page.getByRole('spinbutton', { name: 'M row 1, column 2' })).toHaveValue('0.5');
    // (1.5, 1) → (1.5 + 0.5·1, 1) = (2, 1).
    await expect(page.locator('.live')).toContainText('p′ = (2, 1)');
    await expect(page.locator('.watch-out.emphasis')).toContainText('2×3 matrix (1 n 0; 0 1 0)');
    await page.getByLabel('Example from the lecture').selectOption({ label: 'Translation by (2, 0)' });
    await page.getByRole('button', { name: 'Load example' }).click();
    await expect(page.locator('.live')).toContainText('the origin goes to t = (2, 0)');
  });

  test('a press on the canvas puts p there (the figure surface captures the pointer)', async ({ page }) => {
    await english(page, '/#/transform/homogeneous');
    const at = await worldToPage(page, -1, 2);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    const to = await worldToPage(page, -2, 3);
    await page.mouse.move(to.x, to.y, { steps: 4 });
    await page.mouse.up();
    await expect(page.getByRole('button', { name: /^Point p at/ })).toHaveAccessibleName(/\(−?2, 3\)/);
    await expect(page).toHaveURL(/px=-2&py=3/);
  });
});

test.describe('rotations', () => {
  test('gimbal lock: β = 90° lines the rings up and α, γ only count as α + γ', async ({ page }) => {
    await english(page, '/#/transform/rotations');
    await expect(page.locator('.gimbal-state')).toHaveText(/^No gimbal lock/);
    const before = await page
      .locator('canvas.scene-canvas')
      .first()
      .evaluate((c) => (c as HTMLCanvasElement).toDataURL());
    await page.getByRole('button', { name: 'Show gimbal lock (β = 90°)' }).click();
    await expect(page.locator('.gimbal-state')).toContainText('Only α + γ = 40° counts');
    await expect(page).toHaveURL(/be=90/);
    const after = await page
      .locator('canvas.scene-canvas')
      .first()
      .evaluate((c) => (c as HTMLCanvasElement).toDataURL());
    expect(after).not.toEqual(before);
    // Turning α up and γ down by the same amount changes nothing in the picture.
    await page.getByRole('spinbutton', { name: 'α about x (degrees)' }).fill('50');
    await page.getByRole('spinbutton', { name: 'γ about z (degrees)' }).fill('-10');
    await expect(page.locator('.gimbal-state')).toContainText('Only α + γ = 40° counts');
    // R = Rx(40°)·Ry(90°) by hand: rows (0, 0, 1), (sin 40°, cos 40°, 0), (−cos 40°, sin 40°, 0).
    const formula = page.getByRole('group', { name: 'Euler angles' });
    await expect(formula).toContainText('0.643');
    await expect(formula).toContainText('0.766');
  });

  test('axis and angle: the quaternion in the lecture’s and in gl-matrix’s order', async ({ page }) => {
    await english(page, '/#/transform/rotations?nx=0&ny=0&nz=1&th=90');
    await expect(page.getByTestId('quat-lecture')).toHaveText('(0.7071; 0, 0, 0.7071)');
    await expect(page.getByTestId('quat-glm')).toHaveText('[0, 0, 0.7071, 0.7071]');
    await page.getByRole('spinbutton', { name: 'Angle α (degrees)' }).fill('180');
    await expect(page.getByTestId('quat-lecture')).toHaveText('(0; 0, 0, 1)');
    await expect(page.getByText(/R from Rodrigues and R from the quaternion agree/)).toBeVisible();
    // A zero axis is caught and explained, nothing throws.
    await page.getByRole('spinbutton', { name: 'Axis nz' }).fill('0');
    await expect(page.locator('.message')).toContainText('axis');
  });
  for (const [w, hgt] of [
    [1366, 900],
    [390, 844],
  ] as const) {
    test(`at ${w}×${hgt} no formula is cut off: the Euler matrix's last column shows`, async ({ page }) => {
      await page.setViewportSize({ width: w, height: hgt });
      await english(page, '/#/transform/rotations?al=-120&be=-35&ga=-150&nx=-0.35&ny=0.85&nz=-0.4&th=-135');
      await expect(page.getByRole('group', { name: 'Euler angles' })).toContainText('R');
      expect(await overflowingFormulas(page)).toEqual([]);
    });
  }

  test('the axis fields are labelled n with real subscripts x, y, z (no raw n_y)', async ({ page }) => {
    await english(page, '/#/transform/rotations');
    for (const c of ['x', 'y', 'z']) {
      const field = page.getByRole('spinbutton', { name: `Axis n${c}`, exact: true });
      await expect(field).toBeVisible();
      const label = page
        .locator('label', { has: page.locator('sub', { hasText: c }) })
        .filter({ hasText: 'Axis n' });
      await expect(label).toHaveCount(1);
    }
    expect(await page.locator('.widget').innerText()).not.toMatch(/\p{L}_\p{L}/u);
  });
});

test.describe('interpolating rotations', () => {
  test('stepping t: slerp turns evenly, lerp of the Euler angles does not', async ({ page }) => {
    await english(page, '/#/transform/interpolate');
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await expect(page.getByTestId('turned-slerp')).toHaveText('Turned from the start orientation: 0°');
    for (let k = 0; k < 5; k++) await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await expect(page).toHaveURL(/t=0\.25/);
    await expect(page.locator('.live')).toContainText('t = 0.25');
    const slerpText = await page.getByTestId('turned-slerp').textContent();
    const lerpText = await page.getByTestId('turned-lerp').textContent();
    const total = Number(/of ([\d.]+)°/.exec((await page.locator('.live').textContent()) ?? '')?.[1]);
    const s = Number(/([\d.]+)°/.exec(slerpText ?? '')?.[1]);
    const l = Number(/([\d.]+)°/.exec(lerpText ?? '')?.[1]);
    expect(Math.abs(s - total / 4)).toBeLessThan(0.1);
    expect(Math.abs(l - total / 4)).toBeGreaterThan(5);
  });
  test('at 1366×900 the two views stand side by side with the stepper and t under both, all on screen', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1366, height: 900 });
    await english(page, '/#/transform/interpolate');
    const box = async (loc: ReturnType<Page['locator']>) => {
      const b = await loc.boundingBox();
      if (b === null) throw new Error('not laid out');
      return b;
    };
    const [a, b] = [
      await box(page.locator('canvas.scene-canvas').nth(0)),
      await box(page.locator('canvas.scene-canvas').nth(1)),
    ];
    expect(Math.abs(a.y - b.y)).toBeLessThan(2);
    expect(b.x).toBeGreaterThan(a.x + a.width - 1);
    const slider = await box(page.getByRole('spinbutton', { name: 'Fraction t' }).locator('xpath=..'));
    const stepper = await box(page.getByRole('button', { name: 'Step forward', exact: true }));
    for (const under of [slider, stepper])
      expect(under.y).toBeGreaterThan(Math.max(a.y + a.height, b.y + b.height));
    // Under both: the slider's row spans both pictures; and everything fits the window without scrolling.
    expect(slider.x).toBeLessThanOrEqual(a.x + 1);
    expect(slider.x + slider.width).toBeGreaterThanOrEqual(b.x + b.width - 1);
    expect(slider.y + slider.height).toBeLessThanOrEqual(900);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
  });

  test('slerp: q_A·q_B < 0 flips q_B as its own step; θ and the rotation angle 2θ are both shown', async ({
    page,
  }) => {
    await english(page, '/#/transform/interpolate?a1=170&b1=0&c1=0&a2=-170&b2=0&c2=0&t=0.5');
    await expect(page.getByTestId('slerp-flip')).toContainText(
      'Step 1: qA·qB = −0.985 < 0, so qB → −qB: the shorter arc',
    );
    await expect(page.getByTestId('slerp-angles')).toContainText(
      '= 10° is the angle between the quaternions',
    );
    await expect(page.getByTestId('slerp-angles')).toContainText('2θ = 20°');
    await expect(page.getByRole('group', { name: 'Slerp of the quaternions' })).toContainText('shorter arc');
    // Slerp turns 10° of the 20° at t = 0.5: the short way round, through α = 180°.
    await expect(page.getByTestId('turned-slerp')).toHaveText('Turned from the start orientation: 10°');
  });
});

test.describe('transformation hierarchy', () => {
  test('select a node to see its chain; turning the parent moves the children', async ({ page }) => {
    await english(page, '/#/transform/hierarchy?bx=0&th1=0&th2=0&th3=0');
    await page.getByRole('button', { name: 'Hand', exact: true }).click();
    await expect(page.getByRole('button', { name: 'Hand', exact: true })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(page).toHaveURL(/sel=hand/);
    // Straight arm: the wrist at (3 + 2.4, 0.6).
    await expect(page.locator('.live')).toContainText(
      'Hand: its origin is at (5.4, 0.6) in world coordinates. W = M Base·M Upper arm·M Forearm·M Hand. Moves with it: Left finger, Right finger.',
    );
    const accent = await cssRGBA(page, '--accent');
    expect(await worldRGBA(page, 5.7, 0.85)).toEqual(accent);
    await page.getByRole('spinbutton', { name: 'Shoulder θ₁ (degrees)' }).fill('90');
    await expect(page.locator('.live')).toContainText('at (0, 6) in world coordinates');
    await page.waitForTimeout(100);
    // The palm now points up: its local point (0.3, 0.25) is at (−0.25, 6.3).
    expect(await worldRGBA(page, -0.25, 6.3)).toEqual(accent);
    expect(await worldRGBA(page, 5.7, 0.85)).not.toEqual(accent);
  });
});
