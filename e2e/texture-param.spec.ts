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
  // The other way: the pointer over the middle of the object gives that point's (u, v), the spherical map
  // of the point the live text names, written out here: u = ½ + atan2(x, z)/(2π), v = ½ + asin(y)/π.
  const view = page.locator('.param-view canvas');
  const vb = await view.boundingBox();
  if (vb === null) throw new Error('no 3D view');
  await page.mouse.move(vb.x + vb.width / 2, vb.y + vb.height / 2);
  await expect(say).toContainText('on the Sphere → (u, v)');
  const hover = (await say.textContent()) ?? '';
  const hm = /Point \((\S+), (\S+), (\S+)\) on the Sphere → \(u, v\) = \((\S+), (\S+)\)/.exec(hover);
  expect(hm).not.toBeNull();
  const [x, y, z, hu, hv] = (hm?.slice(1) ?? []).map((t) => Number(t.replace('−', '-')));
  expect(hu).toBeCloseTo(0.5 + Math.atan2(x ?? 0, z ?? 0) / (2 * Math.PI), 2);
  expect(hv).toBeCloseTo(0.5 + Math.asin(y ?? 0) / Math.PI, 2);
  await expect(page).toHaveURL(/from=object/);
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
