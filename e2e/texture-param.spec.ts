// The parametrisation widget as a user meets it: a point clicked in the texture square is marked on the sphere,
// its numbers checked against the spherical inverse written out here; axe, console and presenter mode.
import type { Page } from '@playwright/test';
import { axeViolations, expect, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.param-square canvas')).toBeVisible();
}

/** (x, y, z) on the unit sphere for (u, v): φ = 2π(u − ½), θ = π(v − ½), (cos θ sin φ, sin θ, cos θ cos φ). */
function onSphere(u: number, v: number): number[] {
  const phi = 2 * Math.PI * (u - 0.5);
  const th = Math.PI * (v - 0.5);
  return [Math.cos(th) * Math.sin(phi), Math.sin(th), Math.cos(th) * Math.cos(phi)];
}

const num = (x: number): string => String(Number(x.toFixed(3))).replace('-', '−');

test('sphere, spherical: a texture point clicked is marked on the sphere with the right numbers', async ({
  page,
}) => {
  await english(page, '/#/texture/param?shape=sphere&map=spherical');
  const square = page.locator('.param-square canvas');
  const box = await square.boundingBox();
  if (box === null) throw new Error('no texture square');
  // A quarter from the left, two thirds up.
  await square.click({ position: { x: box.width * 0.25, y: box.height / 3 } });
  const say = page.locator('.current-pixel');
  await expect(say).toContainText('→ 1 point(s) on the Sphere');
  const text = (await say.textContent()) ?? '';
  const m = /\(u, v\) = \(([\d.]+), ([\d.]+)\)/.exec(text);
  expect(m).not.toBeNull();
  const u = Number(m?.[1]);
  const v = Number(m?.[2]);
  expect(u).toBeCloseTo(0.25, 1);
  expect(v).toBeCloseTo(2 / 3, 1);
  await expect(page).toHaveURL(new RegExp(`u=${u}`));
  const p = onSphere(u, v).map(num);
  expect(text).toContain(`(${p.join(', ')})`);
  // The marker on the object is a handle named by the same point.
  await expect(
    page.getByRole('button', {
      name: `Point on the object (${onSphere(u, v)
        .map((c) => String(Number(c.toFixed(2))).replace('-', '−'))
        .join(', ')})`,
    }),
  ).toBeVisible();
  // The stretch grows towards the pole: the north pole itself has σ₁ = ∞.
  await page.getByRole('spinbutton', { name: 'v (texture point)' }).fill('1');
  await page.getByRole('spinbutton', { name: 'v (texture point)' }).press('Enter');
  await expect(page.locator('.param-stretch')).toContainText('σ₁ = ∞');
  expect(await axeViolations(page)).toEqual([]);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.locator('body').press('p');
  await expect(page.locator('html')).toHaveClass(/presenter/);
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/map=own/);
  await page.screenshot({ path: 'test-results/param-presenter.png' });
});
