// The visibility chapter as a user meets it: the z-buffer stepped (depth cells and pixel colours, the same
// picture in both conventions), the back-face table, the alpha layers reordered (the probe's pixel), and the
// painter's failure marked against the z-buffer.
import type { Page } from '@playwright/test';
import { blendLayers, zBufferSteps } from '../src/core';
import { COLOURS } from '../src/widgets/visibility-blending/model';
import { derive as painterDerive, model as painterModel } from '../src/widgets/visibility-painter/model';
import { RANGE, triangles, model as zModel } from '../src/widgets/visibility-zbuffer/model';
import { defaults } from '../src/services/params';
import { expect, gridCellRGBA, test } from './fixtures';

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
}

/** Whether the centre of cell (x, y) is at least 0.6 cells from every edge of the outlines (drawn over it). */
function clearOfEdges(x: number, y: number, polys: ReadonlyArray<ReadonlyArray<readonly number[]>>): boolean {
  return polys.every((poly) =>
    poly.every((a, i) => {
      const b = poly[(i + 1) % poly.length]!;
      const dx = b[0]! - a[0]!;
      const dy = b[1]! - a[1]!;
      const t = Math.max(0, Math.min(1, ((x - a[0]!) * dx + (y - a[1]!) * dy) / (dx * dx + dy * dy)));
      return Math.hypot(x - a[0]! - t * dx, y - a[1]! - t * dy) >= 0.6;
    }),
  );
}

const TRI_RGB = [
  [37, 99, 235],
  [234, 88, 12],
  [22, 163, 74],
];

test.describe('The z-buffer step by step', () => {
  test('stepping shows each fragment’s test; the depth cell and the pixel follow; OpenGL’s form gives the same picture', async ({
    page,
  }) => {
    await english(page, '/#/visibility/zbuffer');
    const start = zModel.init(
      zModel.params.s.default === 0 ? defaults(zModel.params) : defaults(zModel.params),
    );
    const steps = [...zBufferSteps(triangles(start), 16, 12, 'summary', RANGE)];
    const first = steps[0]!;
    await page.getByRole('button', { name: 'Step forward' }).click();
    await expect(page).toHaveURL(/s=1/);
    await expect(page.locator('.current-pixel')).toHaveText(
      `Fragment 1 of ${steps.length}: pixel (${first.x}, ${first.y}) of triangle 1, incoming −7 against stored −∞: passed, colour and depth written.`,
    );
    // The depth buffer as a table: row y, column x.
    await page.getByText('Depth buffer as a table').click();
    const table = page.getByRole('region', { name: 'The depth buffer as numbers (row y, column x)' });
    const cell = table
      .locator('tbody tr')
      .nth(11 - first.y)
      .locator('td')
      .nth(first.x + 1);
    await expect(cell).toHaveText('−7');
    // To the end: a pixel of the near triangle over the far one, and the test that failed drawn near first.
    const last = steps.length;
    await page.goto(`/#/visibility/zbuffer?s=${last}`);
    const overlap = steps.filter(
      (s) => s.tri === 2 && s.pass && steps.some((t) => t.tri === 0 && t.x === s.x && t.y === s.y),
    )[0]!;
    expect((await gridCellRGBA(page, overlap.x, overlap.y)).slice(0, 3)).toEqual(TRI_RGB[2]);
    await page.getByLabel('Depth convention').selectOption('opengl');
    await expect(page).toHaveURL(/conv=opengl/);
    await expect(page.locator('.current-pixel')).toContainText(`Fragment ${last} of ${last}`);
    expect((await gridCellRGBA(page, overlap.x, overlap.y)).slice(0, 3)).toEqual(TRI_RGB[2]);
    await page.getByText('Depth buffer as a table').click();
    const d = Math.round((overlap.distance / 10) * 100) / 100;
    await expect(
      table
        .locator('tbody tr')
        .nth(11 - overlap.y)
        .locator('td')
        .nth(overlap.x + 1),
    ).toHaveText(String(d));
    await expect(page.locator('.zbuf-figure h3').nth(1)).toContainText('empty cells hold 1');
  });
});

test.describe('Back-face culling', () => {
  test('the near preset makes the fixed viewing direction misjudge walls; the eye moves by keyboard', async ({
    page,
  }) => {
    await english(page, '/#/visibility/backface');
    await expect(page.getByText('Here the fixed direction g is right too')).toBeVisible();
    await page.getByRole('button', { name: 'Eye near (the perspective case)' }).click();
    await expect(page).toHaveURL(/ez=3\.2/);
    await expect(page.getByText(/walls are misjudged/)).toBeVisible();
    const rows = page.getByRole('region', { name: /The tests per wall/ }).locator('tbody tr');
    await expect(rows).toHaveCount(8);
    await expect(rows.filter({ hasText: '(wrong)' })).toHaveCount(2);
    await page.getByRole('button', { name: /^Eye \(0, 3\.2\)$/ }).focus();
    await page.keyboard.press('ArrowUp');
    await expect(page).toHaveURL(/ez=3\.3/);
  });
});

test.describe('Alpha blending', () => {
  test('moving a layer forward changes the order, the numbers and the probe’s pixel', async ({ page }) => {
    await english(page, '/#/visibility/blending');
    const probePixel = async (): Promise<number[]> =>
      page.locator('.blend-figure canvas').evaluate((el) => {
        const c = el as HTMLCanvasElement;
        const d = c
          .getContext('2d')
          ?.getImageData(Math.round(0.5 * c.width), Math.round(0.43 * c.height), 1, 1).data;
        return d === undefined ? [] : [d[0] ?? 0, d[1] ?? 0, d[2] ?? 0];
      });
    const at = (order: string): number[] => {
      const c = blendLayers(
        { r: 1, g: 1, b: 1 },
        order.split('').map((n) => ({ color: COLOURS[n as 'A' | 'B' | 'C'], alpha: 0.5 })),
      );
      return [c.r, c.g, c.b].map((v) => Math.round(v * 255));
    };
    const near = (got: number[], want: number[]): void =>
      got.forEach((v, k) => expect(Math.abs(v - (want[k] ?? -99))).toBeLessThanOrEqual(3));
    near(await probePixel(), at('ABC'));
    await page.getByRole('button', { name: 'Move A forward' }).click();
    await expect(page).toHaveURL(/order=BAC/);
    near(await probePixel(), at('BAC'));
    await expect(
      page.getByRole('region', { name: 'The result at the probe for every order' }).locator('tr.current'),
    ).toContainText('BAC (current)');
    await expect(
      page.getByText('The six orders give 6 different colours here: the order matters.'),
    ).toBeVisible();
  });
});

test.describe('The painter’s algorithm', () => {
  test('cyclic overlap: the wrong pixels are counted and differ from the z-buffer; splitting puts it right', async ({
    page,
  }) => {
    const s = painterModel.init({ ...defaults(painterModel.params), s: 99 });
    const v = painterDerive(s);
    await english(page, `/#/visibility/painter?s=${s.s}`);
    await expect(page.getByText(`Wrong pixels against the z-buffer: ${v.wrong.length}.`)).toBeVisible();
    const [x, y] = v.wrong.find(([px, py]) => clearOfEdges(px, py, v.outlines))!;
    // Beside the cell's centre (the red cross runs through it), in the painting and in the reference.
    const cellRGB = (nth: number): Promise<number[]> =>
      page
        .locator('.painter-figure .grid-canvas')
        .nth(nth)
        .evaluate(
          (el, [cx, cy]) => {
            const c = el as HTMLCanvasElement;
            const d = c.dataset;
            const dpr = c.width / c.clientWidth;
            const cell = Number(d.cell);
            const px = Math.round((Number(d.left) + (cx - Number(d.x0) + 0.5 + 0.2) * cell) * dpr);
            const py = Math.round(
              (Number(d.top) + (Number(d.y0) + Number(d.rows) - 1 - cy + 0.5) * cell) * dpr,
            );
            return Array.from(c.getContext('2d')?.getImageData(px, py, 1, 1).data ?? []).slice(0, 3);
          },
          [x, y] as const,
        );
    const painted = await cellRGB(0);
    const reference = await cellRGB(1);
    const POLY = [
      [37, 99, 235],
      [234, 88, 12],
      [22, 163, 74],
    ];
    expect(painted).toEqual(POLY[v.owners[y * 24 + x]!]);
    expect(reference).toEqual(POLY[v.reference[y * 24 + x]!]);
    expect(painted).not.toEqual(reference);
    await page.getByLabel('Split polygons along the others’ planes (BSP tree)').check();
    await page.goto(page.url().replace(/s=\d+/, 's=99'));
    await expect(
      page.getByText('Wrong pixels against the z-buffer: 0 – the picture is right.'),
    ).toBeVisible();
  });
});
