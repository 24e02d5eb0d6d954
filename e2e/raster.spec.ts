// The rasterisation widgets as a user meets them: drag and key the handles, step the traces, read tables and canvas pixels.
import type { Page } from '@playwright/test';
import { bresenhamLine, gouraudSteps, rasterizeTriangle, scanlineFill } from '../src/core';
import { expect, gridCellPoint, test } from './fixtures';

const SET = [37, 99, 235, 255];

/**
 * The colour of every cell of a grid canvas, as the majority of five sample points inside the cell (thin
 * overlay lines and frames can cover one or two of them, never three). Keyed "x,y" in lecture coordinates.
 */
async function cellColours(page: Page, selector = '.grid-canvas'): Promise<Map<string, number[]>> {
  const list = await page
    .locator(selector)
    .first()
    .evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const d = c.dataset;
      const cell = Number(d.cell);
      const left = Number(d.left);
      const top = Number(d.top);
      const x0 = Number(d.x0);
      const y0 = Number(d.y0);
      const rows = Number(d.rows);
      const cols = Math.round((c.clientWidth - left - 8) / cell);
      const dpr = c.width / c.clientWidth;
      const ctx = c.getContext('2d');
      const out: [string, number[]][] = [];
      if (ctx === null) return out;
      const img = ctx.getImageData(0, 0, c.width, c.height).data;
      const offs = [
        [0.3, 0.1],
        [-0.1, 0.3],
        [-0.3, -0.1],
        [0.1, -0.3],
        [0.2, -0.2],
      ];
      for (let y = y0; y < y0 + rows; y++) {
        for (let x = x0; x < x0 + cols; x++) {
          const counts = new Map<string, number>();
          for (const [ox, oy] of offs) {
            const px = Math.round((left + (x - x0 + 0.5 + (ox ?? 0)) * cell) * dpr);
            const py = Math.round((top + (y0 + rows - 1 - y + 0.5 + (oy ?? 0)) * cell) * dpr);
            const i = 4 * (py * c.width + px);
            const k = `${img[i]},${img[i + 1]},${img[i + 2]},${img[i + 3]}`;
            counts.set(k, (counts.get(k) ?? 0) + 1);
          }
          let best = '';
          let n = 0;
          for (const [k, v] of counts) if (v > n) [best, n] = [k, v];
          out.push([`${x},${y}`, best.split(',').map(Number)]);
        }
      }
      return out;
    }, undefined);
  return new Map(list);
}

async function english(page: Page, route: string): Promise<void> {
  await page.goto(route);
  await page.getByLabel(/^(Sprache|Language)$/).selectOption('en');
  await expect(page.locator('.grid-canvas').first()).toBeVisible();
}

test.describe('Bresenham step by step', () => {
  test('dragging the end point with the mouse changes the line, its octant and the link', async ({
    page,
  }) => {
    await english(page, '/#/raster/bresenham');
    const end = page.getByRole('button', { name: /^End point/ });
    const box = await end.boundingBox();
    if (box === null) throw new Error('no end handle');
    const to = await gridCellPoint(page, 2, 7);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) {
      await page.mouse.move(
        box.x + box.width / 2 + ((to.x - box.x - box.width / 2) * k) / 8,
        box.y + box.height / 2 + ((to.y - box.y - box.height / 2) * k) / 8,
      );
    }
    await page.mouse.up();
    await expect(end).toHaveAccessibleName('End point (2, 7)');
    await expect(page).toHaveURL(/x1=2&y1=7/);
    await expect(page.locator('#bres-oct')).toHaveText('Octant 2');
    await expect(page.locator('.norm-list li.applied').filter({ hasText: '|m| > 1' })).toHaveCount(1);
    await expect(page.locator('.pixel-count')).toContainText('max(5, 9) + 1 = 10');
  });

  test('one count: the stepper and the step text number the steps alike (vertical line, 4 pixels)', async ({
    page,
  }) => {
    await english(page, '/#/raster/bresenham?x0=-3&y0=-2&x1=-3&y1=-5');
    const label = page.locator('.widget .step-label');
    await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await expect(label).toHaveText('Step 1 of 4');
    for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Step forward', exact: true }).click();
    await expect(label).toHaveText('Step 4 of 4');
    await expect(page.locator('.widget')).toContainText(/Step 4 of 4: pixel \(−3, −2\) set/);
  });

  test('dragging a handle: the time from a pointer move to the next painted frame (reported, not asserted)', async ({
    page,
  }, info) => {
    await english(page, '/#/raster/bresenham?x0=0&y0=0&x1=5&y1=2');
    const end = page.getByRole('button', { name: /^End point/ });
    const b = await end.boundingBox();
    if (b === null) throw new Error('no handle');
    // Each move's time to the frame after it: the pointermove listener starts a clock, two frames later it stops.
    await page.evaluate(() => {
      const w = window as unknown as { moveTimes: number[] };
      w.moveTimes = [];
      document.addEventListener(
        'pointermove',
        () => {
          const t0 = performance.now();
          requestAnimationFrame(() => requestAnimationFrame(() => w.moveTimes.push(performance.now() - t0)));
        },
        { capture: true },
      );
    });
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 30; i++)
      await page.mouse.move(b.x + b.width / 2 - i * 6, b.y + b.height / 2 - i * 3);
    await page.mouse.up();
    await expect(end).not.toHaveAccessibleName('End point (5, 2)');
    const times = await page.evaluate(() => (window as unknown as { moveTimes: number[] }).moveTimes);
    const sorted = [...times].sort((x, y) => x - y);
    const median = sorted[Math.floor(sorted.length / 2)] ?? NaN;
    info.annotations.push({ type: 'drag ms per move (median of 30)', description: median.toFixed(1) });
  });

  test('the keyboard moves the start point into another octant', async ({ page }) => {
    await english(page, '/#/raster/bresenham?x0=0&y0=0&x1=5&y1=2');
    const start = page.getByRole('button', { name: /^Start point/ });
    await start.focus();
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('ArrowUp');
    await expect(start).toHaveAccessibleName('Start point (9, 1)');
    await expect(start).toBeFocused();
    // From (9, 1) to (5, 2): direction (−4, 1), octant 4, end points swapped.
    await expect(page.locator('#bres-oct')).toHaveText('Octant 4');
    await expect(page.locator('.norm-list li.applied').filter({ hasText: 'x0 > x1' })).toHaveCount(1);
  });

  test('stepping fills the table row by row and highlights the current pixel', async ({ page }) => {
    await english(page, '/#/raster/bresenham?x0=-3&y0=-2&x1=6&y1=2');
    const line = bresenhamLine(-3, -2, 6, 2);
    const fwd = page.getByRole('button', { name: 'Step forward' });
    for (let k = 0; k < 3; k++) await fwd.click();
    await expect(page).toHaveURL(/s=3/);
    const row = page.locator('table.data tr[aria-current="step"]');
    const [px, py] = line[2] ?? [0, 0];
    await expect(row.locator('td').nth(0)).toHaveText('3');
    await expect(row.locator('td').nth(1)).toHaveText(String(px).replace('-', '−'));
    await expect(row.locator('td').nth(2)).toHaveText(String(py).replace('-', '−'));
    await expect(page.locator('.current-pixel')).toContainText(`pixel (${px}, ${py})`.replace(/-/g, '−'));
    await expect(page.locator('.code-listing li.current')).toHaveCount(1);
    // The red frame of the current pixel, read where its stroke runs (left edge, half-way up).
    const frame = await page.locator('.grid-canvas').evaluate(
      (el, [cx, cy]) => {
        const c = el as HTMLCanvasElement;
        const d = c.dataset;
        const cell = Number(d.cell);
        const lw = Math.max(2, cell * 0.12);
        const dpr = c.width / c.clientWidth;
        const x = (Number(d.left) + (cx - Number(d.x0)) * cell + lw / 2 + 1) * dpr;
        const y = (Number(d.top) + (Number(d.y0) + Number(d.rows) - 1 - cy + 0.35) * cell) * dpr;
        return Array.from(c.getContext('2d')?.getImageData(Math.round(x), Math.round(y), 1, 1).data ?? []);
      },
      [px, py] as const,
    );
    expect(frame).toEqual([179, 38, 30, 255]);
    // Three pixels are set (solid), the rest of the line is faint, nothing else is painted.
    const cells = await cellColours(page);
    const onLine = new Set(line.map(([x, y]) => `${x},${y}`));
    for (const [i, [x, y]] of line.entries()) {
      const c = cells.get(`${x},${y}`);
      if (i < 3) expect(c, `set pixel ${x},${y}`).toEqual(SET);
      else expect(c, `future pixel ${x},${y}`).not.toEqual(SET);
    }
    const bg = cells.get('9,-9');
    for (const [k, c] of cells) if (!onLine.has(k)) expect(c, `cell ${k}`).toEqual(bg);
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect(page.locator('.current-pixel')).toContainText('Normalisation: octant 1');
  });

  test('a zero-length line is one pixel and says so', async ({ page }) => {
    await english(page, '/#/raster/bresenham?x0=2&y0=2&x1=2&y1=2');
    await expect(page.getByText('a line of length 0 is exactly one pixel')).toBeVisible();
    await expect(page.locator('.pixel-count')).toContainText('= 1');
  });

  test('NaN typed into a field is refused with a message', async ({ page }) => {
    await english(page, '/#/raster/bresenham');
    const f = page.getByRole('spinbutton', { name: 'End x1' });
    await f.fill('');
    await expect(page.getByText('Please enter a number.')).toBeVisible();
    await expect(f).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.pixel-count')).toContainText('= 10');
  });
});

test.describe('Scanline fill with ET and AET', () => {
  test("the lecture's polygon at y = 3: AET rows DA and BC, pixels 1 … 5", async ({ page }) => {
    await english(page, '/#/raster/scanline');
    const fwd = page.getByRole('button', { name: 'Step forward' });
    await fwd.click();
    await fwd.click();
    await expect(page.getByRole('region', { name: /AET\) at y = 3/ })).toBeVisible();
    const rows = page.getByRole('region', { name: /AET\) at y = 3/ }).locator('tbody tr');
    await expect(rows).toHaveCount(2);
    await expect(rows.nth(0).locator('td')).toHaveText(['DA', '1', '5', '−0.5', 'BC']);
    await expect(rows.nth(1).locator('td')).toHaveText(['BC', '5.5', '6', '−0.5', 'NULL']);
    await expect(page.locator('.scan-spans')).toContainText('pixels ⌈1⌉ … ⌈5.5⌉ − 1 = 1 … 5');
    const et = page.getByRole('region', { name: /Edge table/ }).locator('tbody tr');
    await expect(et.filter({ hasText: 'AB' }).locator('td')).toHaveText([
      'AB',
      '5',
      '0',
      '6',
      '4',
      'NULL',
      'still in the ET',
    ]);
  });

  test('build a polygon: type it, add a vertex on an edge, delete one, and the canvas matches the core', async ({
    page,
  }) => {
    await english(page, '/#/raster/scanline');
    await page.getByRole('textbox', { name: /Vertices/ }).fill('1,1;12,1;12,9;1,9');
    await page.getByRole('button', { name: 'Apply' }).click();
    await expect(page).toHaveURL(/poly=1%2C1%3B12%2C1%3B12%2C9%3B1%2C9/);
    await expect(page.getByText(/Horizontal edges .*AB \(y = 1\)/)).toBeVisible();
    // Click on edge CD (the top, y = 9) at x = 6: a new vertex D there; then drag it down to (6, 4).
    const p = await gridCellPoint(page, 6, 9);
    await page.mouse.click(p.x, p.y);
    const d = page.getByRole('button', { name: 'Vertex D (6, 9)' });
    await expect(d).toBeFocused();
    for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowDown');
    await expect(page.getByRole('button', { name: 'Vertex D (6, 4)' })).toBeFocused();
    await expect(page).toHaveURL(/poly=1%2C1%3B12%2C1%3B12%2C9%3B6%2C4%3B1%2C9/);
    // Step to y = 6 (index 5): four intersections, two spans.
    const scrub = page.getByRole('slider', { name: 'Step' });
    await scrub.fill('5');
    const aet = page.getByRole('region', { name: /AET\) at y = 6/ }).locator('tbody tr');
    await expect(aet).toHaveCount(4);
    await expect(aet.locator('td:first-child')).toHaveText(['EA', 'DE', 'CD', 'BC']);
    // Every cell: solid where the core fills at or below y = 6, faint above, empty outside.
    const poly: [number, number][] = [
      [1, 1],
      [12, 1],
      [12, 9],
      [6, 4],
      [1, 9],
    ];
    const filled = new Map<string, number>(
      scanlineFill(poly).flatMap((s) =>
        Array.from({ length: s.x1 - s.x0 + 1 }, (_v, i) => [`${s.x0 + i},${s.y}`, s.y] as [string, number]),
      ),
    );
    const cells = await cellColours(page);
    const bg = cells.get('15,11');
    for (const [k, c] of cells) {
      const y = filled.get(k);
      if (y === undefined) expect(c, `cell ${k}`).toEqual(bg);
      else if (y <= 6) expect(c, `cell ${k}`).toEqual(SET);
      else expect(c, `cell ${k}`).not.toEqual(bg);
    }
    // Delete the new vertex with the key: the rectangle again.
    await page.getByRole('button', { name: 'Vertex D (6, 4)' }).focus();
    await page.keyboard.press('Delete');
    await expect(page).toHaveURL(/poly=1%2C1%3B12%2C1%3B12%2C9%3B1%2C9/);
  });

  test('at y = 3 the AET-order watch-out is marked; every formula fits its box at 1366 and 390 px', async ({
    page,
  }) => {
    await english(page, '/#/raster/scanline');
    const watch = page.locator('.watch-out', { hasText: 'BC before DA' });
    await expect(watch).toBeVisible();
    await expect(watch).not.toHaveClass(/current/);
    const fwd = page.getByRole('button', { name: 'Step forward' });
    await fwd.click();
    await fwd.click();
    await expect(watch).toHaveClass(/current/);
    await expect(watch).toContainText('DA (xinters = 1) comes before BC');
    await expect(watch.locator('sub').first()).toHaveText('inters');
    for (const width of [1366, 390]) {
      await page.setViewportSize({ width, height: 900 });
      const over = await page
        .locator('.formula')
        .evaluateAll((els) =>
          els.filter((e) => e.scrollWidth > e.clientWidth + 1).map((e) => e.getAttribute('aria-label')),
        );
      expect(over, `formulas wider than their box at ${width} px`).toEqual([]);
    }
  });

  test('bad input: a malformed list is refused, a collapsed polygon says so', async ({ page }) => {
    await english(page, '/#/raster/scanline');
    const field = page.getByRole('textbox', { name: /Vertices/ });
    await field.fill('1,1;NaN,2;3,3');
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByText('"NaN,2" is not a vertex')).toBeVisible();
    await field.fill('1,1;3,3;5,5');
    await field.press('Enter');
    await expect(page.locator('.message')).toContainText('collapsed');
    await page.goto('/#/raster/scanline?poly=1,1;2');
    await expect(page.getByText(/link parameter “poly” is invalid/)).toBeVisible();
  });
});

test.describe('Lines: brute force and Bresenham', () => {
  test('both grids show the core pixels; ties rounded up differ exactly at the ties and are marked', async ({
    page,
  }) => {
    await english(page, '/#/raster/lines');
    await expect(page.locator('.current-pixel')).toHaveText('Both lines set the same 13 pixels.');
    const line = new Set(bresenhamLine(-6, -3, 6, 3).map(([x, y]) => `${x},${y}`));
    for (const sel of ['.pixel-grid >> nth=0 >> .grid-canvas', '.pixel-grid >> nth=1 >> .grid-canvas']) {
      const cells = await cellColours(page, sel);
      for (const [k, c] of cells) {
        if (line.has(k)) expect(c, `${sel} ${k}`).toEqual(SET);
        else expect(c, `${sel} ${k}`).not.toEqual(SET);
      }
    }
    await page.getByLabel(/Rounding of a tie/).selectOption('halfUp');
    await expect(page).toHaveURL(/rounding=halfUp/);
    await expect(page.locator('.current-pixel')).toContainText('6 pixels differ');
    await expect(page.locator('table.data tbody tr').filter({ hasText: 'tie' })).toHaveCount(6);
  });

  test('the keyboard moves an end point in either grid and both follow', async ({ page }) => {
    await english(page, '/#/raster/lines');
    const end = page.getByRole('button', { name: /^End point .* Bresenham grid$/ });
    await end.focus();
    await page.keyboard.press('ArrowUp');
    await expect(
      page.getByRole('button', { name: 'End point (6, 4) in the Brute force grid' }),
    ).toBeVisible();
    await expect(page).toHaveURL(/y1=4/);
  });
});

test.describe('Triangles with edge functions', () => {
  test('two triangles sharing AB: canvas pixels are the core’s, none twice; the probe shows barycentrics', async ({
    page,
  }) => {
    await english(page, '/#/raster/triangles?edge=none');
    const t1 = new Set(rasterizeTriangle([2, 2], [12, 6], [5, 10]).map(([x, y]) => `${x},${y}`));
    const t2 = new Set(rasterizeTriangle([12, 6], [2, 2], [9, 0]).map(([x, y]) => `${x},${y}`));
    for (const k of t1) expect(t2.has(k)).toBe(false);
    const cells = await cellColours(page);
    for (const [k, c] of cells) {
      if (t1.has(k)) expect(c, k).toEqual(SET);
      else if (t2.has(k)) expect(c, k).toEqual([234, 88, 12, 255]);
      else expect(c, k).toEqual(cells.get('15,11'));
    }
    await expect(page.getByText(/Set twice: 0\./)).toBeVisible();
    // The probe pixel with the keyboard: from (7, 4) on AB up to (7, 6), inside triangle 1 only.
    const probe = page.getByRole('button', { name: /^Probe pixel/ });
    await probe.focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await expect(probe).toHaveAccessibleName('Probe pixel (7, 6)');
    await expect(page.locator('.current-pixel')).toContainText(
      'in triangle 1: inside; in triangle 2: outside',
    );
    await expect(page.locator('.live')).toContainText('E AB = 20');
  });

  test('a collinear triangle says it covers nothing', async ({ page }) => {
    await english(page, '/#/raster/triangles?ax=1&ay=1&bx=5&by=5&cx=9&cy=9&pair=0');
    await expect(page.locator('.message')).toContainText('lie on one line');
  });
});

test.describe('Gouraud along the scanline', () => {
  test('every pixel has the core’s interpolated colour; stepping shows the current pixel’s numbers', async ({
    page,
  }) => {
    await english(page, '/#/raster/gouraud');
    const px = [
      ...gouraudSteps(
        [
          [1, 1],
          [14, 4],
          [5, 10],
        ],
        [
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
      ),
    ];
    const cells = await cellColours(page);
    for (const q of px) {
      const c = cells.get(`${q.x},${q.y}`) ?? [];
      const want = q.rgb.map((v) => Math.round(v * 255));
      for (let k = 0; k < 3; k++)
        expect(Math.abs((c[k] ?? 0) - (want[k] ?? 0)), `${q.x},${q.y}`).toBeLessThanOrEqual(1);
    }
    await page.getByRole('slider', { name: 'Step' }).fill('30');
    const cur = px[30];
    if (cur === undefined) throw new Error('no pixel 30');
    const [r, g, b] = cur.rgb.map((v) => Math.round(v * 255));
    await expect(page.locator('.current-pixel')).toHaveText(
      `Pixel (${cur.x}, ${cur.y}): RGB (${r}, ${g}, ${b})`,
    );
    const vertex = page.getByRole('button', { name: 'Vertex C (5, 10)' });
    await vertex.focus();
    await page.keyboard.press('ArrowRight');
    await expect(page).toHaveURL(/cx=6/);
  });
});

test.describe('Antialiased lines', () => {
  test('Wu intensities on the canvas and in the table; every column sums to 1; keyboard half steps', async ({
    page,
  }) => {
    await english(page, '/#/raster/antialias');
    const rows = page.locator('table.data tbody tr');
    await expect(rows).toHaveCount(14);
    await expect(rows.locator('td:last-child')).toHaveText(Array.from({ length: 14 }, () => '1'));
    // The real-size previews: the aliased one has full-strength pixels, the antialiased one partial ones.
    const alphas = await page.locator('canvas.preview').evaluateAll((els) =>
      els.map((el) => {
        const c = el as HTMLCanvasElement;
        const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? new Uint8ClampedArray();
        const out = new Set<number>();
        for (let i = 3; i < d.length; i += 4) if ((d[i] ?? 0) > 0) out.add(d[i] ?? 0);
        return [...out];
      }),
    );
    expect(alphas[0]).toEqual([255]);
    expect((alphas[1] ?? []).length).toBeGreaterThan(5);
    const end = page.getByRole('button', { name: /^End point .* Antialiased \(Xiaolin Wu\) grid$/ });
    await end.focus();
    await page.keyboard.press('ArrowUp');
    await expect(end).toHaveAccessibleName('End point (14, 8) in the Antialiased (Xiaolin Wu) grid');
    await expect(page).toHaveURL(/y1=8/);
  });
});
